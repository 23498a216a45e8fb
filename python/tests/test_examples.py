"""The stubs and the examples: the stubs agree with the module (stubtest),
the examples type-check under mypy --strict against them, and the example a
researcher starts from runs and finds the CLI's folds."""

import csv
import io
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def run(args, cwd):
    return subprocess.run(
        [sys.executable, *args], cwd=cwd, capture_output=True, text=True
    )


def test_the_stubs_match_the_module(tmp_path):
    # (from a directory of its own, so that the installed package is the
    # one checked, not python/hypoid's sources)
    allow = ROOT / "python" / "stubtest-allowlist.txt"
    out = run(["-m", "mypy.stubtest", "hypoid", "--allowlist", str(allow)], tmp_path)
    assert out.returncode == 0, out.stdout + out.stderr


def test_the_examples_type_check_strictly(tmp_path):
    out = run(["-m", "mypy", "--strict", "--cache-dir", str(tmp_path / "cache"), str(EXAMPLES)], tmp_path)
    assert out.returncode == 0, out.stdout + out.stderr


def test_the_s_curve_example_draws_fig03_and_finds_the_clis_folds(tmp_path, cli):
    png = tmp_path / "s.png"
    out = run([str(EXAMPLES / "s_curve.py"), str(png)], tmp_path)
    assert out.returncode == 0, out.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert png.stat().st_size > 20_000, "a figure, not an empty canvas"
    printed = [l.split(" = ")[1] for l in out.stdout.splitlines() if l.startswith("fold at")]
    events = tmp_path / "events.csv"
    cli("continue", "--preset", "fig03", "-o", str(tmp_path / "b.csv"), "--events", str(events))
    rows = csv.DictReader(io.StringIO(events.read_text()))
    folds = [r["omega"] for r in rows if r["kind"] == "fold"]
    assert folds, "fig03 has folds"
    assert printed == folds
