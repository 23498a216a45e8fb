"""Attractors, basins and basin stability from Python against the CLI's
`attractors`, `basins` and `stability`: the same rows, bit for bit, the
same meta, refusals naming the keyword."""

import json
import pathlib

import pytest

import hypoid
from compare import assert_table_is_csv as equal_tables
from compare import body, same, seconds_to_stop

ROOT = pathlib.Path(__file__).resolve().parents[2]

BOX = ["--p", "-1:3:0.5", "--v", "-2:2:0.5"]
P, V = (-1.0, 3.0, 0.5), (-2.0, 2.0, 0.5)


def test_the_attractors_are_the_clis(cli):
    args = ["attractors", "--preset", "fig03", "--omega", "0.85", *BOX]
    table = hypoid.load("fig03").attractors(0.85, p=P, v=V)
    equal_tables(table, cli(*args).stdout, "attractors")
    assert len(table) >= 1
    # the meta is the CLI's JSON meta
    assert table.meta == json.loads(cli(*args, "-f", "json").stdout)["meta"]


def test_random_initial_states_are_the_clis(cli):
    args = ["attractors", "--preset", "fig03", "--omega", "0.85", *BOX]
    text = cli(*args, "--samples", "40", "--seed", "7").stdout
    table = hypoid.load("fig03").attractors(0.85, p=P, v=V, samples=40, seed=7, threads=1)
    equal_tables(table, text, "sampled attractors")
    assert table.meta["extra"]["samples"] == 40 and table.meta["extra"]["seed"] == 7


def test_the_default_box_is_the_clis(cli):
    text = cli("attractors", "--preset", "fig03", "--omega", "0.85", "--samples", "30").stdout
    table = hypoid.load("fig03").attractors(0.85, samples=30)
    equal_tables(table, text, "attractors in the default box")


def test_the_basins_are_the_clis(cli):
    text = cli("basins", "--preset", "fig03", "--omega", "0.85", *BOX).stdout
    table = hypoid.load("fig03").basins(0.85, p=P, v=V)
    equal_tables(table, body(text), "cells")
    # each attractor as the file's `# attractor:` line carries its row
    lines = [json.loads(l.split(": ", 1)[1]) for l in text.splitlines() if l.startswith("# attractor: ")]
    part = table.attractors.to_numpy()
    assert len(table.attractors) == len(lines) >= 1
    for i, row in enumerate(lines):
        for col in table.attractors.columns:
            v = part[col][i]
            v = v.item() if hasattr(v, "item") else v
            cell = row[col]
            cell = "" if cell is None else ("true" if cell is True else str(cell) if not isinstance(cell, float) else repr(cell))
            assert same(v, cell), f"attractor {i} {col}: {v!r} against {row[col]!r}"
    assert table.meta["extra"] == {"omega": 0.85, "p": "-1:3:0.5 (9 nodes)", "v": "-2:2:0.5 (9 nodes)", "follow_periods": 120}


def test_basin_stability_is_the_clis(cli):
    grid = ["--from", "0.8", "--to", "0.9", "--step", "0.05"]
    text = cli("stability", "--preset", "fig03", *grid, "--samples", "20", *BOX).stdout
    table = hypoid.load("fig03").stability((0.8, 0.9, 0.05), p=P, v=V, samples=20)
    equal_tables(table, body(text), "stability")
    assert set(table.to_numpy()["omega"]) == {0.8, 0.85, 0.9}


def test_bad_basin_requests_name_the_keyword():
    case = hypoid.load("fig03")
    for call, match in [
        (lambda: case.attractors(-1.0), r"omega=-1: ω must be a finite number > 0"),
        (lambda: case.attractors(0.85, p=(1.0, 0.0, 0.1)), r"p=\(1, 0, 0.1\): TO must be above FROM"),
        (lambda: case.basins(0.85, v=(0.0, 1.0, 0.0)), r"v=\(0, 1, 0\): the step must be > 0"),
        (lambda: case.basins(0.85, p=(0, 100, 0.05), v=(0, 100, 0.05)), r"p × v: 4004001 cells"),
        (lambda: case.attractors(0.85, samples=0), r"samples=0: must be from 1"),
        (lambda: case.attractors(0.85, follow_periods=0), r"follow_periods=0"),
        (lambda: case.basins(0.85, threads=0), r"threads=0"),
        (lambda: case.stability((1.0, 0.5, 0.1)), r"omega to 0.5: must be finite and at least omega from"),
        (lambda: case.stability((0.5, 1.0, 1e-9)), r"omega step 1e-9: .* frequencies: more than"),
    ]:
        with pytest.raises(ValueError, match=match):
            call()


def test_ctrl_c_ends_the_census_sweeps_within_half_a_second(tmp_path):
    # a grid so fine that the census's two sweeps take seconds: the signal
    # lands in them, not in the continuation or the cells
    ron = (ROOT / "presets" / "fig05d.ron").read_text().replace("step: 0.01", "step: 0.0002")
    preset = tmp_path / "fine.ron"
    preset.write_text(ron)
    took = seconds_to_stop(
        f"case = hypoid.load({str(preset)!r})",
        "case.attractors(1.5, p=(-1, 3, 0.5), v=(-2, 2, 0.5))",
        wait=0.3,
    )
    assert took < 0.5, f"{took:.3f} s after the signal"
