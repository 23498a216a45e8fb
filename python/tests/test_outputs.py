"""A table's other readers: Arrow (the PyCapsule protocol, read here by
polars, which the CI installs), polars, and the progress bar. The columns
themselves equal the CLI's CSV (test_case.py); here each reader must hold
those very values, with a null where the CSV's cell is empty."""

import os
import resource
import subprocess
import sys

import numpy as np
import polars as pl
import pytest

import hypoid

POLARS_TYPE = {"f": pl.Float64, "i": pl.Int64}


@pytest.fixture(scope="module")
def sweep():
    # fig05d both ways: every column type, and empty cells (stable, where a
    # point has no orbit)
    return hypoid.load("fig05d").sweep(omega=(1.3, 1.8, 0.02))


def same_values(table, frame):
    arrays = table.to_numpy()
    assert frame.columns == table.columns
    assert frame.height == len(table)
    for name in table.columns:
        a, col = arrays[name], frame[name]
        if a.dtype.kind in POLARS_TYPE:
            assert col.dtype == POLARS_TYPE[a.dtype.kind], name
            got = col.to_numpy()
            # bit for bit, NaN included
            assert a.view(np.uint64 if a.dtype.kind == "f" else np.int64).tolist() == got.view(
                np.uint64 if a.dtype.kind == "f" else np.int64
            ).tolist(), name
        else:
            assert col.to_list() == a.tolist(), name
            kinds = {type(x) for x in a if x is not None}
            assert col.dtype == (pl.Boolean if kinds == {bool} else pl.String), name


def test_polars_holds_the_columns_values(sweep):
    frame = sweep.to_polars()
    same_values(sweep, frame)
    assert frame["stable"].null_count() > 0, "the case has empty cells"


def test_arrow_capsules_give_the_same_table_to_any_reader(sweep):
    arrow = sweep.to_arrow()
    assert len(arrow) == len(sweep)
    # the stream, read twice (each request exports afresh), and the table
    # itself as a stream
    same_values(sweep, pl.DataFrame(arrow))
    same_values(sweep, pl.DataFrame(arrow))
    same_values(sweep, pl.DataFrame(sweep))
    schema, array = arrow.__arrow_c_array__()
    assert type(schema).__name__ == "PyCapsule" and type(array).__name__ == "PyCapsule"


def test_a_trace_reads_the_same():
    t = hypoid.load("fig03").trace(0.85, periods=2, samples=50)
    same_values(t, t.to_polars())


def test_exports_free_what_they_hold():
    t = hypoid.load("table1-heavy").sweep(omega=(0.2, 2.0, 0.005))
    def rss():
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB
    for _ in range(20):
        pl.DataFrame(t.to_arrow())
        t.to_arrow().__arrow_c_array__()
    before = rss()
    # each export holds ~130 KiB: a leak of each would be ~80 MiB here
    for _ in range(300):
        pl.DataFrame(t.to_arrow())
        t.to_arrow().__arrow_c_array__()
        t.__arrow_c_stream__()
    assert rss() - before < 20_000


def test_progress_counts_the_points_on_stderr_and_leaves_no_line():
    code = (
        "import hypoid\n"
        "t = hypoid.load('table1-heavy').sweep(omega=(0.2, 2.0, 0.0005), progress=True)\n"
        "print(len(t))\n"
    )
    env = dict(os.environ)
    # the plain bar (tqdm, where installed, draws its own)
    env["PYTHONPATH"] = os.pathsep.join(sys.path)
    out = subprocess.run(
        [sys.executable, "-c", "import sys; sys.modules['tqdm'] = None\n" + code],
        capture_output=True, env=env, check=True,
    )
    assert out.stdout.strip() == b"7202"
    # (read as bytes: text mode would turn each \r into a line end)
    err = out.stderr.decode()
    frames = [f for f in err.split("\r") if f.strip()]
    assert len(frames) > 1, "no progress drawn"
    # drawn at once (nothing done, the total not yet known), then counting
    assert frames[0].startswith("sweep: 0, "), frames[0]
    frames = frames[1:]
    assert all(f.startswith("sweep: ") and "/7202" in f for f in frames), frames[:3]
    counts = [int(f.split(": ")[1].split("/")[0]) for f in frames]
    assert counts == sorted(counts) and counts[-1] <= 7202
    # the last thing written clears the line
    assert err.endswith("\r") and not err.split("\r")[-2].strip()


def test_progress_is_off_by_default(capfd):
    hypoid.load("fig03").sweep(omega=(0.5, 0.7, 0.01))
    assert capfd.readouterr().err == ""
