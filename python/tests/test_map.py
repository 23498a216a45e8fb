"""A map from Python against `hypoid map`: the same lines in the same
order, bit for bit, the same JSON meta; refusals naming the keyword; and
Ctrl-C ending a long map within half a second."""

import json

import pytest

import hypoid
from compare import assert_table_is_csv as equal_tables
from compare import body, seconds_to_stop

ARGS = ["map", "--preset", "fig03", "--y", "rk=0.5:1.5:0.5", "--x", "omega=0.6:1.05:0.05"]


def test_a_map_is_the_clis(cli):
    case = hypoid.load("fig03")
    table = case.map("rk=0.5:1.5:0.5", x=(0.6, 1.05, 0.05))
    text = body(cli(*ARGS).stdout)
    equal_tables(table, text, "map")
    assert len(table) == 3 * 10 * 2
    assert table.columns[0] == "rk" and table.columns[-1] == "hysteresis"
    assert table.meta == json.loads(cli(*ARGS, "-f", "json").stdout)["meta"]
    # the tuple form is the same axis, on any number of threads
    again = case.map(("rk", 0.5, 1.5, 0.5), x=(0.6, 1.05, 0.05), threads=1)
    equal_tables(again, text, "map of a tuple axis on one thread")


def test_bad_maps_name_the_keyword():
    case = hypoid.load("fig03")
    for call, match in [
        (lambda: case.map("zz=0:1:0.1"), r"y=zz=0:1:0.1: .*unknown parameter `zz`"),
        (lambda: case.map("rk=2:1:0.1"), r"y=rk=2:1:0.1: from 2 must be below to 1"),
        (lambda: case.map(("rk", 1.0)), r"y: expected"),
        (lambda: case.map("rk=1:2:0.5", x=(1.0, 0.5, 0.1)), r"x=\(1, 0.5, 0.1\): "),
        (lambda: case.map("rk=1:2:0.5", threads=0), r"threads=0"),
    ]:
        with pytest.raises(ValueError, match=match):
            call()


def test_ctrl_c_ends_a_long_map_within_half_a_second():
    took = seconds_to_stop(
        "case = hypoid.load('fig05d')", "case.map('rk=0.25:2:0.01', x=(0.2, 2.0, 0.001))"
    )
    assert took < 0.5, f"{took:.3f} s after the signal"

