"""What the tests compare with: the CLI's CSV read back (a column's value
against its cell, bit for bit for floats), and a process interrupted as a
user would interrupt it."""

import csv
import io
import math
import signal
import subprocess
import sys
import time

import numpy as np
import pytest


def read_csv(text):
    rows = list(csv.reader(io.StringIO(text)))
    return rows[0], rows[1:]


def same(value, cell):
    """A column's value against the CSV's cell: bit for bit for floats."""
    if cell == "":
        return value is None or (isinstance(value, float) and math.isnan(value))
    if isinstance(value, (bool, np.bool_)):
        return cell == ("true" if value else "false")
    if isinstance(value, (float, np.floating)):
        return float(value).hex() == float(cell).hex()
    if isinstance(value, (int, np.integer)):
        return int(value) == int(cell)
    return value == cell


def assert_table_is_csv(table, text, what):
    header, rows = read_csv(text)
    assert table.columns == header, what
    assert len(table) == len(rows), what
    arrays = table.to_numpy()
    for j, col in enumerate(header):
        a = arrays[col]
        for i, row in enumerate(rows):
            v = a[i].item() if hasattr(a[i], "item") else a[i]
            assert same(v, row[j]), f"{what} {col} row {i}: {a[i]!r} against {row[j]!r}"


def body(text):
    """A file's CSV after its `#` lines."""
    return "".join(l for l in text.splitlines(keepends=True) if not l.startswith("#"))


def seconds_to_stop(setup, call, wait=0.5):
    """Runs `setup` then `call` (Python source) in a new interpreter, sends
    it SIGINT `wait` seconds into `call`, and gives how long it took to end
    after the signal; fails unless it ended with KeyboardInterrupt, before
    `call` finished."""
    code = f"import hypoid\n{setup}\nprint('ready', flush=True)\n{call}\nprint('finished', flush=True)\n"
    p = subprocess.Popen(
        [sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    assert p.stdout.readline().strip() == "ready"
    time.sleep(wait)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    try:
        p.wait(timeout=10)
    except subprocess.TimeoutExpired:
        p.kill()
        pytest.fail(f"{call} went on after Ctrl-C")
    took = time.monotonic() - sent
    out, err = p.communicate()
    assert "KeyboardInterrupt" in err, err
    assert "finished" not in out
    return took
