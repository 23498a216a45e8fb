"""Cases and sweeps from Python against the CLI, a second way to the same
numbers: the same presets, the same columns, the same f64 values (the
CSV's shortest round-trip decimals read back), the same refusals."""

import threading
import time

import numpy as np
import pytest

import hypoid
from compare import read_csv, same


def test_the_presets_are_the_clis(cli):
    listed = [line.split()[0] for line in cli("presets").stdout.splitlines() if line.strip()]
    assert hypoid.presets() == listed


@pytest.mark.parametrize("name", hypoid.presets())
def test_a_presets_sweep_is_the_clis_csv(cli, name):
    header, rows = read_csv(cli("sweep", "--preset", name).stdout)
    table = hypoid.load(name).sweep()
    assert table.columns == header
    assert len(table) == len(rows)
    arrays = table.to_numpy()
    for j, col in enumerate(header):
        a = arrays[col]
        for i, row in enumerate(rows):
            assert same(a[i].item() if hasattr(a[i], "item") else a[i], row[j]), (
                f"{name} {col} row {i}: {a[i]!r} against {row[j]!r}"
            )


def test_a_changed_case_sweeps_as_set_does(cli):
    header, rows = read_csv(
        cli("sweep", "--preset", "fig03", "--set", "rk=0.5", "--from", "0.6", "--to", "1.0").stdout
    )
    case = hypoid.load("fig03").with_(rk=0.5)
    assert case.params["rk"] == 0.5
    assert hypoid.load("fig03").params["rk"] == 1.0, "with_ changes a copy"
    arrays = case.sweep(omega=(0.6, 1.0, 0.01)).to_numpy()
    f = header.index("f_rms")
    assert [float(r[f]).hex() for r in rows] == [float(x).hex() for x in arrays["f_rms"]]


def test_a_bad_parameter_is_refused_in_the_clis_words(cli):
    said = cli("sweep", "--preset", "fig03", "--set", "rk=-1", check=False)
    assert said.returncode == 2
    with pytest.raises(ValueError) as e:
        hypoid.load("fig03").with_(rk=-1)
    assert str(e.value) in said.stderr, (str(e.value), said.stderr)
    with pytest.raises(ValueError, match="unknown parameter `bogus`"):
        hypoid.load("fig03").with_(bogus=1)
    with pytest.raises(ValueError, match="direction `sideways`"):
        hypoid.load("fig03").sweep(direction="sideways")
    with pytest.raises(ValueError, match="step"):
        hypoid.load("fig03").sweep(omega=(0.5, 1.0, 0.0))


def test_a_bad_preset_file_names_its_line_and_column(cli, tmp_path):
    bad = tmp_path / "bad.ron"
    bad.write_text('(title: "x", params: (rk: 1.0, bogus: 2))\n')
    said = cli("sweep", "--preset", str(bad), check=False)
    assert said.returncode == 2
    with pytest.raises(ValueError) as e:
        hypoid.load(str(bad))
    assert f"{bad}:1:" in str(e.value)
    assert str(e.value) in said.stderr


def test_columns_are_typed_and_read_only():
    a = hypoid.load("fig05d").sweep(omega=(1.3, 1.9, 0.05)).to_numpy()
    assert a["omega"].dtype == np.float64
    assert a["rhs_evals"].dtype == np.int64
    # an optional integer is a float column, NaN where missing (chaos has no period)
    assert a["period"].dtype == np.float64
    kinds = set(a["kind"])
    assert "chaotic" in kinds and "periodic" in kinds
    assert np.isnan(a["period"][a["kind"] == "chaotic"]).all()
    with pytest.raises(ValueError):
        a["omega"][0] = 0.0


def test_a_sweep_releases_the_gil():
    # This thread keeps running Python in the middle of a sweep on another:
    # with the GIL held through the sweep it could run only before or after.
    case = hypoid.load("table1-heavy")
    span = []
    done = threading.Event()

    def work():
        t0 = time.perf_counter()
        case.sweep(omega=(0.2, 2.0, 0.002))
        span.extend([t0, time.perf_counter()])
        done.set()

    t = threading.Thread(target=work)
    seen = []
    t.start()
    while not done.is_set():
        seen.append(time.perf_counter())
    t.join()
    t0, t1 = span
    middle = [x for x in seen if t0 + 0.25 * (t1 - t0) < x < t1 - 0.25 * (t1 - t0)]
    assert middle, f"no Python ran during the middle half of a {t1 - t0:.3f} s sweep"
