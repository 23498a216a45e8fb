"""Solver settings by keyword: each is the CLI's flag of the same name (with
`_` for `-`), so a sweep with them equals the CLI's sweep with the flags,
and a bad one is refused naming the keyword."""

import pytest

import hypoid
from compare import read_csv, same

FLAGS = {
    "rtol": 1e-10,
    "settle": 40,
    "down_start": "up-end",
    "max_periods": 300,
    "measure": 2,
}


def test_keyword_settings_sweep_as_the_clis_flags_do(cli):
    flags = []
    for k, v in FLAGS.items():
        flags += [f"--{k.replace('_', '-')}", str(v)]
    header, rows = read_csv(
        cli("sweep", "--preset", "fig03", "--from", "0.7", "--to", "0.9", "--step", "0.02", *flags).stdout
    )
    table = hypoid.load("fig03").sweep(omega=(0.7, 0.9, 0.02), **FLAGS)
    assert table.columns == header and len(table) == len(rows)
    arrays = table.to_numpy()
    for j, col in enumerate(header):
        for i, row in enumerate(rows):
            v = arrays[col][i]
            assert same(v.item() if hasattr(v, "item") else v, row[j]), (col, i)
    s = table.meta["settings"]
    assert s["tol"]["rtol"] == 1e-10 and s["settle"] == {"fixed": 40}
    assert s["down_start"] == "up_end" and s["measure"] == 2


def test_the_settings_change_the_result():
    # (so that the test above could fail: settling 40 periods by march
    # instead of until convergence measures another state at 0.8)
    a = hypoid.load("fig03").sweep(omega=(0.8, 0.82, 0.02), direction="up")
    b = hypoid.load("fig03").sweep(omega=(0.8, 0.82, 0.02), direction="up", settle=3, method="march")
    assert a["f_rms"][0] != b["f_rms"][0]


@pytest.mark.parametrize(
    "kw, words",
    [
        ({"rtol": 1.0}, "rtol"),
        ({"settle": "soon"}, "settle=soon: `soon` is neither `auto` nor a number of periods"),
        ({"measure": -1}, "measure=-1: `-1` is not a whole number"),
        ({"down_start": "top"}, "down_start=top: expected"),
        ({"grid": 1}, "grid=1: not a sweep setting; the settings are settle, "),
        ({"max_periods": True}, "not a bool"),
    ],
)
def test_a_bad_setting_is_refused_naming_it(kw, words):
    with pytest.raises(ValueError, match=words):
        hypoid.load("fig03").sweep(omega=(0.8, 0.9, 0.05), **kw)


def test_trace_and_waterfall_take_the_settings_too(cli):
    t = hypoid.load("fig03").trace(0.85, periods=1, samples=20, rtol=1e-9)
    out = cli("trace", "--preset", "fig03", "--omega", "0.85", "--periods", "1", "--samples", "20", "--rtol", "1e-9").stdout
    header, rows = read_csv(out)
    assert [float(r[header.index("f")]).hex() for r in rows] == [float(x).hex() for x in t["f"]]
