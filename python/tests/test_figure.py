"""hypoid.figure against `hypoid figure`: the same request writes the same
bytes (the CLI is the second method: it parses flags, Python keywords,
and both reach the figure crate by their own paths), and a refused
request names the keywords and writes nothing."""

import re

import pytest

import hypoid

# a few points each: the claim is byte identity, not the physics
GRID = (0.6, 0.9, 0.1)
GRID_FLAGS = ["--from", "0.6", "--to", "0.9", "--step", "0.1"]


def both(cli, tmp_path, name, flags, **kwargs):
    """The CLI's file and Python's for one request, as bytes."""
    ours, theirs = tmp_path / f"py-{name}", tmp_path / f"cli-{name}"
    cli("figure", *flags, "-o", str(theirs))
    hypoid.figure(str(ours), **kwargs)
    return ours.read_bytes(), theirs.read_bytes()


@pytest.mark.parametrize(
    "name, flags, kwargs",
    [
        (
            "response.svg",
            ["--preset", "fig03", *GRID_FLAGS],
            dict(case="fig03", omega=GRID),
        ),
        (
            "branches.svg",
            ["--preset", "fig03", "--branches", "--metric", "p_max", *GRID_FLAGS],
            dict(case="fig03", omega=GRID, branches=True, metric="p_max"),
        ),
        ("trace.svg", ["--preset", "fig03", "--trace", "1.0"], dict(case="fig03", trace=1.0)),
        (
            "orbits.svg",
            ["--preset", "fig03", "--orbits", *GRID_FLAGS],
            dict(case="fig03", orbits=True, omega=GRID),
        ),
        (
            "waterfall.svg",
            ["--preset", "fig03", "--waterfall", *GRID_FLAGS],
            dict(case="fig03", waterfall=True, omega=GRID),
        ),
        (
            "waterfall-down-p.svg",
            [
                "--preset", "fig03", "--waterfall", "--direction", "down",
                "--signal", "p", "--orders", "4", *GRID_FLAGS,
            ],
            dict(
                case="fig03", waterfall=True, direction="down", signal="p",
                orders=4.0, omega=GRID,
            ),
        ),
        (
            "map.svg",
            ["--preset", "fig03", "--map", "rk=0.5:1.0:0.25", *GRID_FLAGS],
            dict(case="fig03", map="rk=0.5:1.0:0.25", omega=GRID),
        ),
        (
            "paper.svg",
            ["fig05", *GRID_FLAGS],
            dict(figure="fig05", omega=GRID),
        ),
        (
            "response.png",
            ["--preset", "fig03", "--dpi", "150", *GRID_FLAGS],
            dict(case="fig03", omega=GRID, dpi=150),
        ),
        (
            "response.pdf",
            ["--preset", "fig03", "--legend", "outside", "--font-size", "15", *GRID_FLAGS],
            dict(case="fig03", omega=GRID, legend="outside", font_size=15.0),
        ),
    ],
)
def test_the_bytes_are_the_clis(cli, tmp_path, name, flags, kwargs):
    ours, theirs = both(cli, tmp_path, name, flags, **kwargs)
    assert len(theirs) > 1000
    assert ours == theirs


def test_the_cli_writes_the_same_bytes_twice(cli, tmp_path):
    """What makes a byte comparison meaningful: nothing in the file
    (time, randomness) differs between two runs of one request."""
    for kind in ("svg", "png", "pdf"):
        a, b = tmp_path / f"a.{kind}", tmp_path / f"b.{kind}"
        for out in (a, b):
            cli("figure", "--preset", "fig03", *GRID_FLAGS, "-o", str(out))
        assert a.read_bytes() == b.read_bytes(), kind


def test_a_case_changed_with_with_draws_what_set_draws(cli, tmp_path):
    case = hypoid.load("fig03").with_(rk=1.2)
    ours, theirs = both(
        cli, tmp_path, "set.svg",
        ["--preset", "fig03", "--set", "rk=1.2", *GRID_FLAGS],
        case=case, omega=GRID,
    )
    assert ours == theirs
    # and the change is drawn: not the unchanged case's figure
    plain = tmp_path / "plain.svg"
    hypoid.figure(str(plain), case="fig03", omega=GRID)
    assert plain.read_bytes() != ours


def test_solver_settings_are_the_clis_flags(cli, tmp_path):
    ours, theirs = both(
        cli, tmp_path, "settle.svg",
        ["--preset", "fig03", "--settle", "3", "--method", "march", *GRID_FLAGS],
        case="fig03", omega=GRID, settle=3, method="march",
    )
    assert ours == theirs
    plain = tmp_path / "plain.svg"
    hypoid.figure(str(plain), case="fig03", omega=GRID)
    assert plain.read_bytes() != ours, "the settings reach the solver"
    with pytest.raises(ValueError, match="settle=soon: `soon` is neither"):
        hypoid.figure(str(tmp_path / "x.svg"), case="fig03", settle="soon")
    assert not (tmp_path / "x.svg").exists()


def test_data_writes_the_clis_files(cli, tmp_path):
    cli("figure", "--preset", "fig03", *GRID_FLAGS, "-o", str(tmp_path / "c.svg"),
        "--data", str(tmp_path / "cli"))
    hypoid.figure(str(tmp_path / "p.svg"), case="fig03", omega=GRID, data=str(tmp_path / "py"))
    names = sorted(p.name for p in (tmp_path / "cli").iterdir())
    assert "figure.py" in names
    assert sorted(p.name for p in (tmp_path / "py").iterdir()) == names
    for n in names:
        assert (tmp_path / "py" / n).read_bytes() == (tmp_path / "cli" / n).read_bytes(), n


@pytest.mark.parametrize(
    "kwargs, flags, words",
    [
        (
            dict(trace=1.0, waterfall=True),
            ["--trace", "1.0", "--waterfall"],
            ["trace=1.0", "waterfall=True"],
        ),
        (
            dict(orbits=True, orders=3.0),
            ["--orbits", "--orders", "3"],
            ["orders=3.0", "orbits=True"],
        ),
        (
            dict(trace=1.0, omega=GRID),
            ["--trace", "1.0", "--from", "0.6"],
            ["omega=(0.6, 0.9, 0.1)", "trace=1.0"],
        ),
        (dict(samples=10), ["--samples", "10"], ["samples=10", "a response"]),
        (dict(waterfall=True, direction="both"), ["--waterfall", "--direction", "both"],
         ["direction='both'", "waterfall=True"]),
        (dict(dpi=200), ["--dpi", "200"], ["dpi=200"]),
    ],
)
def test_a_refusal_names_the_keywords_gives_the_clis_reason_and_writes_nothing(
    cli, tmp_path, kwargs, flags, words
):
    out = tmp_path / "never.svg"
    with pytest.raises(ValueError) as e:
        hypoid.figure(str(out), case="fig03", **kwargs)
    message = str(e.value)
    for w in words:
        assert w in message, message
    assert not out.exists()
    assert list(tmp_path.iterdir()) == []
    # the reason is the CLI's, in keywords for flags
    r = cli("figure", "--preset", "fig03", *flags, "-o", str(out), check=False)
    assert r.returncode != 0 and not out.exists()
    theirs = r.stderr.strip().split(": ", 1)[1].split(": ", 1)[-1]
    ours = message.split(": ", 1)[-1]
    for flag in ("basins", "stability", "waterfall", "trace", "orbits", "map", "p", "v"):
        theirs = theirs.replace(f"--{flag}", f"{flag}=")
    assert ours == theirs, (ours, r.stderr)


def test_a_bad_keyword_value_is_refused_by_name(tmp_path):
    out = tmp_path / "never.svg"
    for kwargs, key in [
        (dict(size=(10, 560)), "size="),
        (dict(metric="f_rmss"), "metric="),
        (dict(signal="q", waterfall=True), "signal="),
        (dict(format="gif"), "format="),
        (dict(trace=-1.0), "trace="),
        (dict(map="nope=0:1:0.5"), "map="),
    ]:
        with pytest.raises(ValueError, match=key):
            hypoid.figure(str(out), case="fig03", **kwargs)
        assert not out.exists()


def test_a_data_path_that_is_a_file_is_refused_naming_the_keyword(tmp_path):
    taken = tmp_path / "taken"
    taken.write_text("a file, not a directory")
    out = tmp_path / "f.svg"
    # refused with the request's checks, before anything is solved
    with pytest.raises(ValueError, match=re.escape(f"data='{taken}': not a directory")):
        hypoid.figure(str(out), case="fig03", omega=(0.6, 0.7, 0.05), data=str(taken))
    assert taken.read_text() == "a file, not a directory"
