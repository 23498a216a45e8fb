"""Traces and the order waterfall against the CLI's CSV, and Ctrl-C
ending a long call."""


import pytest

import hypoid
from compare import assert_table_is_csv as equal_tables
from compare import seconds_to_stop


@pytest.mark.parametrize("name,omega", [("fig03", 0.8), ("fig05d", 1.46), ("table1-heavy", 1.0)])
def test_a_trace_is_the_clis(cli, name, omega):
    text = cli("trace", "--preset", name, "--omega", str(omega), "--periods", "2").stdout
    equal_tables(hypoid.load(name).trace(omega, periods=2), text, f"{name} at {omega}")


@pytest.mark.parametrize("signal", ["f", "p"])
def test_the_waterfall_is_the_clis(cli, signal):
    args = ["--preset", "fig05d", "--from", "1.2", "--to", "1.9", "--step", "0.05"]
    text = cli("waterfall", *args, "--signal", signal, "--orders", "3").stdout
    table = hypoid.load("fig05d").waterfall(omega=(1.2, 1.9, 0.05), signal=signal, orders=3)
    equal_tables(table, text, f"waterfall of {signal}")
    # a period-2 point's half order, which a period-1 point lacks (the paper)
    a = table.to_numpy()
    at = (abs(a["omega"] - 1.45) < 1e-9) & (a["direction"] == "up")
    assert 0.5 in set(a["order"][at])


def test_bad_trace_and_waterfall_requests_are_refused():
    case = hypoid.load("fig03")
    with pytest.raises(ValueError, match="omega -1: must be > 0"):
        case.trace(-1.0)
    with pytest.raises(ValueError, match="signal `q`"):
        case.waterfall(signal="q")
    with pytest.raises(ValueError, match="orders 41"):
        case.waterfall(orders=41)
    # the CLI's limit: refused before anything is solved or held
    with pytest.raises(ValueError, match=r"periods=100000 × samples=101 = 10100000 samples, more than the limit of 10000000"):
        case.trace(1.0, periods=100_000, samples=101)


def test_ctrl_c_ends_a_long_sweep_within_half_a_second():
    # a sweep of many seconds, interrupted as a user would
    took = seconds_to_stop("case = hypoid.load('fig05d')", "case.sweep(omega=(0.2, 2.0, 0.0002))")
    assert took < 0.5, f"{took:.3f} s after the signal"
