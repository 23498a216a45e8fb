"""Branches and boundary curves from Python against the CLI, a second way to
the same numbers: `case.branches()` is `hypoid continue` and its `--events`
file, `case.boundaries()` is `hypoid boundaries` and its `--events` file,
column for column and bit for bit; the refusals name the keyword."""

import warnings

import pytest

import hypoid
from compare import assert_table_is_csv


def cli_with_events(cli, tmp_path, *args, check=True):
    events = tmp_path / "events.csv"
    done = cli(*args, "--events", str(events), check=check)
    return done, events.read_text()


# (preset, the CLI's flags, the same as keywords)
CONTINUATIONS = [
    ("fig03", [], {}),
    ("fig05d", [], {}),
    ("table1-heavy", ["--ends-only"], {"ends_only": True}),
    (
        "fig03",
        ["--param", "rk", "--from", "0.5", "--to", "1.5", "--omega", "0.8"],
        {"param": "rk", "lo": 0.5, "hi": 1.5, "omega": 0.8},
    ),
]


@pytest.mark.parametrize("name,flags,kw", CONTINUATIONS)
def test_branches_and_their_events_are_the_clis(cli, tmp_path, name, flags, kw):
    done, events = cli_with_events(cli, tmp_path, "continue", "--preset", name, *flags)
    table = hypoid.load(name).branches(**kw)
    assert_table_is_csv(table, done.stdout, f"{name} {flags}")
    assert_table_is_csv(table.events, events, f"{name} {flags} events")
    # the events are there to compare: each of these has some
    assert len(table.events) > 0
    meta = table.meta
    assert meta["preset"] == name
    assert meta["extra"]["param"] == kw.get("param", "omega")
    assert meta["extra"]["ends_only"] == kw.get("ends_only", False)


def test_the_meta_is_the_clis_json_meta(cli):
    import json

    flags = ["--param", "rk", "--from", "0.5", "--to", "1.5", "--omega", "0.8"]
    done = cli("continue", "--preset", "fig03", *flags, "-f", "json")
    table = hypoid.load("fig03").branches(param="rk", lo=0.5, hi=1.5, omega=0.8)
    assert table.meta == json.loads(done.stdout)["meta"]


BOUNDARIES = [
    ("fig02c", ["--param", "rk", "--from", "0.25", "--to", "1", "--kinds", "fold"],
     {"param": "rk", "lo": 0.25, "hi": 1.0, "kinds": ["fold"]}),
    ("fig02c", ["--param", "rk", "--from", "0.25", "--to", "1"],
     {"param": "rk", "lo": 0.25, "hi": 1.0}),
]


@pytest.mark.parametrize("name,flags,kw", BOUNDARIES)
def test_boundaries_and_their_events_are_the_clis(cli, tmp_path, name, flags, kw):
    done, events = cli_with_events(cli, tmp_path, "boundaries", "--preset", name, *flags)
    table = hypoid.load(name).boundaries(**kw)
    assert_table_is_csv(table, done.stdout, f"{name} {flags}")
    assert_table_is_csv(table.events, events, f"{name} {flags} events")
    assert len(table) > 0 and len(table.events) > 0
    assert table.meta["extra"]["kinds"] == kw.get("kinds", ["fold", "period_doubling", "grazing"])


@pytest.mark.parametrize(
    "kw,keyword",
    [
        ({"param": "rkk"}, "param=rkk"),
        ({"param": "rk"}, "param=rk: give lo and hi"),
        ({"lo": 1.0, "hi": 0.5}, "lo=1 hi=0.5: need from < to"),
        ({"lo": 0.0}, "lo=0: ω must be > 0"),
        ({"max_step": 0.0}, "max_step=0: largest step = 0"),
        ({"max_step": -1.0}, "max_step=-1: "),
        ({"max_points": 1}, "max_points=1: "),
        ({"rtol": 1.0}, "rtol=1: "),
        ({"omega": 0.9}, "omega: with param omega"),
        ({"param": "rk", "lo": 0.5, "hi": 1.0, "omega": -1.0}, "omega=-1: must be > 0"),
        ({"param": "rk", "lo": 0.5, "hi": 1.0, "ends_only": True}, "ends_only: with param rk"),
        ({"param": "eta", "lo": -1.0, "hi": 1.0}, "lo=-1: "),
    ],
)
def test_branches_refuse_bad_input_naming_the_keyword(kw, keyword):
    with pytest.raises(ValueError) as e:
        hypoid.load("fig03").branches(**kw)
    assert str(e.value).startswith(keyword), str(e.value)


def test_a_refusal_says_what_the_cli_says_at_its_flag(cli):
    """The same check made once in the core: the words after the field are
    the CLI's."""
    done = cli("continue", "--preset", "fig03", "--max-step", "0", check=False)
    assert done.returncode == 2
    cli_says = done.stderr.strip().removeprefix("hypoid: --max-step 0: ")
    with pytest.raises(ValueError) as e:
        hypoid.load("fig03").branches(max_step=0.0)
    assert str(e.value) == "max_step=0: " + cli_says


@pytest.mark.parametrize(
    "kw,keyword",
    [
        ({"param": "omega"}, "param: a model parameter"),
        ({"param": "rk", "lo": 0.5, "hi": 0.5}, "lo=0.5 hi=0.5: need two values"),
        ({"kinds": ["end"]}, "kinds: fold, period_doubling or grazing"),
        ({"kinds": ["folds"]}, "kinds=folds: expected"),
        ({"max_step": 0.0}, "max_step=0: "),
    ],
)
def test_boundaries_refuse_bad_input_naming_the_keyword(kw, keyword):
    args = {"param": "rk", "lo": 0.25, "hi": 1.0, **kw}
    with pytest.raises(ValueError) as e:
        hypoid.load("fig02c").boundaries(**args)
    assert str(e.value).startswith(keyword), str(e.value)


def test_a_run_at_its_budget_returns_what_was_traced_and_warns_as_the_cli(cli, tmp_path):
    flags = ["--max-evals", "100000"]
    done, events = cli_with_events(cli, tmp_path, "continue", "--preset", "fig03", *flags,
                                   check=False)
    assert done.returncode == 1
    with pytest.warns(UserWarning) as caught:
        table = hypoid.load("fig03").branches(max_evals=100000)
    assert_table_is_csv(table, done.stdout, "budget")
    assert_table_is_csv(table.events, events, "budget events")
    said = done.stderr.strip().splitlines()[-1].removeprefix("hypoid: ")
    assert [str(w.message) for w in caught] == [said.replace("(--max-evals)", "(max_evals)")]


def test_boundaries_at_their_budget_warn_as_the_cli(cli):
    done = cli("boundaries", "--preset", "fig02c", "--param", "rk", "--from", "0.25",
               "--to", "1", "--max-evals", "100000", check=False)
    assert done.returncode == 1
    with pytest.warns(UserWarning) as caught:
        table = hypoid.load("fig02c").boundaries("rk", 0.25, 1.0, max_evals=100000)
    assert_table_is_csv(table, done.stdout, "budget")
    said = done.stderr.strip().splitlines()[-1].removeprefix("hypoid: ")
    assert [str(w.message) for w in caught] == [said.replace("(--max-evals)", "(max_evals)")]


def test_a_parameter_the_model_ignores_is_warned_of_as_the_cli_does(cli):
    # the LTV model has one stiffness ratio: rk is not read
    flags = ["--param", "rk", "--from", "0.5", "--to", "0.6", "--max-evals", "1"]
    done = cli("continue", "--preset", "fig03", "--set", "model=ltv", *flags, check=False)
    said = [l for l in done.stderr.splitlines() if l.startswith("warning: ")]
    assert len(said) == 1 and "ignores this parameter" in said[0], done.stderr
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        hypoid.load("fig03").with_(model="ltv").branches(param="rk", lo=0.5, hi=0.6, max_evals=1)
    words = [str(w.message) for w in caught]
    assert said[0].replace("warning: --param rk: ", "param=rk: ") == words[0], words


def test_progress_is_drawn_on_request(capfd):
    hypoid.load("fig03").branches(hi=1.0)
    assert "branches" not in capfd.readouterr().err
    hypoid.load("fig03").branches(hi=1.0, progress=True)
    assert "branches" in capfd.readouterr().err


def test_nothing_to_continue_is_the_empty_table_of_the_clis_columns_and_a_warning(cli, tmp_path):
    flags = ["--param", "rk", "--from", "0.9", "--to", "1.0", "--kinds", "period_doubling"]
    done, events = cli_with_events(cli, tmp_path, "boundaries", "--preset", "fig03", *flags,
                                   check=False)
    assert done.returncode == 1
    with pytest.warns(UserWarning) as caught:
        table = hypoid.load("fig03").boundaries("rk", 0.9, 1.0, kinds=["period_doubling"])
    assert len(table) == 0 and len(table.events) == 0
    assert_table_is_csv(table, done.stdout, "no curve")
    assert_table_is_csv(table.events, events, "no event")
    said = done.stderr.strip().splitlines()[-1].removeprefix("hypoid: ")
    assert [str(w.message) for w in caught] == [said]
