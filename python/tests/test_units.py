"""SI columns and the map's solver settings, by keyword as the CLI's flags:
`units="si"` adds the columns `--units si` adds (pinion_rpm, mesh_hz,
f_rms_n, p_max_um, …), from the preset's gear section."""

import pytest

import hypoid
from compare import assert_table_is_csv, body

CASE = "automotive-light"


def test_a_sweep_in_si_is_the_clis(cli):
    out = cli("sweep", "--preset", CASE, "--from", "0.6", "--to", "0.9", "--step", "0.05", "--units", "si")
    table = hypoid.load(CASE).sweep(omega=(0.6, 0.9, 0.05), units="si")
    assert "pinion_rpm" in table.columns and "f_rms_n" in table.columns
    assert_table_is_csv(table, out.stdout, "sweep si")


def test_a_trace_and_a_waterfall_in_si_are_the_clis(cli):
    out = cli("trace", "--preset", CASE, "--omega", "0.8", "--periods", "1", "--samples", "20", "--units", "si")
    assert_table_is_csv(hypoid.load(CASE).trace(0.8, periods=1, samples=20, units="si"), out.stdout, "trace si")
    out = cli("waterfall", "--preset", CASE, "--from", "0.6", "--to", "0.9", "--step", "0.05", "--direction", "up", "--units", "si")
    table = hypoid.load(CASE).waterfall(omega=(0.6, 0.9, 0.05), direction="up", units="si")
    assert_table_is_csv(table, out.stdout, "waterfall si")


def test_branches_in_si_are_the_clis(cli):
    out = cli("continue", "--preset", CASE, "--units", "si")
    assert_table_is_csv(hypoid.load(CASE).branches(units="si"), out.stdout, "continue si")


def test_a_map_takes_units_and_the_solvers_flags_as_the_cli(cli):
    args = ["map", "--preset", CASE, "--y", "k1a=0.1:0.2:0.1", "--x", "omega=0.6:0.8:0.1", "--units", "si", "--rtol", "1e-9", "--settle", "50"]
    table = hypoid.load(CASE).map("k1a=0.1:0.2:0.1", x=(0.6, 0.8, 0.1), units="si", rtol=1e-9, settle=50)
    assert_table_is_csv(table, body(cli(*args).stdout), "map si")
    assert table.meta["settings"]["tol"]["rtol"] == 1e-9


def test_units_are_refused_naming_the_keyword():
    with pytest.raises(ValueError, match="units=si: the preset has no gear section"):
        hypoid.load("fig03").sweep(units="si")
    with pytest.raises(ValueError, match="units=imperial: expected model or si"):
        hypoid.load(CASE).branches(units="imperial")
    with pytest.raises(ValueError, match="settle=soon"):
        hypoid.load("fig03").map("rk=0.5:1:0.5", x=(0.6, 0.8, 0.1), settle="soon")
