use super::*;
use crate::branch::{ContParam, Event};

fn fig03() -> Preset {
    Preset::load("fig03").expect("an embedded preset").1
}

/// The CLI's spelling.
fn flag(f: Field, v: Option<&str>) -> String {
    let flag = f.name().replace('_', "-");
    v.map_or_else(|| format!("--{flag}"), |v| format!("--{flag} {v}"))
}

fn python(f: Field, v: Option<&str>) -> String {
    let name = match f {
        Field::From => "lo",
        Field::To => "hi",
        f => f.name(),
    };
    v.map_or_else(|| name.to_string(), |v| format!("{name}={v}"))
}

fn refused(r: &ContinueRequest) -> RequestError {
    r.resolve(&fig03(), &mut |_| {}).expect_err("refused")
}

#[test]
fn a_refusal_names_its_fields_in_each_front_ends_spelling() {
    let e = refused(&ContinueRequest {
        from: Some(1.0),
        to: Some(0.5),
        ..ContinueRequest::default()
    });
    assert_eq!(e.words(&flag), "--from 1 --to 0.5: need from < to");
    assert_eq!(e.words(&python), "lo=1 hi=0.5: need from < to");
    // the fields a message names are spelled too
    let e = refused(&ContinueRequest {
        omega: Some(1.0),
        ..ContinueRequest::default()
    });
    assert_eq!(
        e.words(&python),
        "omega: with param omega, ω is the parameter (its range is lo/hi); omega fixes ω for param NAME"
    );
}

#[test]
fn every_bad_setting_is_refused_at_once_at_its_field() {
    let e = refused(&ContinueRequest {
        max_step: Some(-1.0),
        max_points: 1,
        ..ContinueRequest::default()
    });
    let words = e.words(&python);
    assert_eq!(e.0.len(), 2, "{words}");
    assert!(
        words.starts_with("max_step=-1: largest step = -1"),
        "{words}"
    );
    assert!(
        words.contains("; max_points=1: points per branch = 1"),
        "{words}"
    );
}

#[test]
fn a_model_parameter_needs_its_range_and_valid_ends() {
    let rk = ContParam::Param(ParamId::Rk);
    let e = refused(&ContinueRequest {
        param: rk,
        ..ContinueRequest::default()
    });
    assert_eq!(e.words(&flag), "--param rk: give --from and --to");
    let eta = ContParam::Param(ParamId::Eta);
    let e = refused(&ContinueRequest {
        param: eta,
        from: Some(-1.0),
        to: Some(1.0),
        ..ContinueRequest::default()
    });
    assert!(
        e.words(&flag).starts_with("--from -1: "),
        "{}",
        e.words(&flag)
    );
}

#[test]
fn the_default_largest_step_is_never_refused() {
    // a range a million times 0.5 wide: the default grows with it
    let run = ContinueRequest {
        from: Some(1.0),
        to: Some(1e6 + 1.0),
        ..ContinueRequest::default()
    }
    .resolve(&fig03(), &mut |_| {})
    .expect("the default step fits the range");
    assert_eq!(run.settings.max_step, 1.0);
    assert_eq!(run.settings.initial_step, 0.01);
}

#[test]
fn boundaries_take_a_model_parameter_and_the_three_kinds() {
    let p = fig03();
    let mut r = BoundariesRequest::new(ContParam::Omega, 0.3, 1.0);
    let e = r.resolve(&p, &mut |_| {}).expect_err("ω is the other axis");
    assert!(
        e.words(&flag).starts_with("--param: a model parameter"),
        "{}",
        e.words(&flag)
    );
    r.param = ContParam::Param(ParamId::Rk);
    r.kinds = vec![Event::End];
    let e = r.resolve(&p, &mut |_| {}).expect_err("no curve of ends");
    assert_eq!(e.words(&python), "kinds: fold, period_doubling or grazing");
    r.kinds = BOUNDARY_KINDS.to_vec();
    r.to = 0.3;
    let e = r.resolve(&p, &mut |_| {}).expect_err("one value");
    assert_eq!(e.words(&flag), "--from 0.3 --to 0.3: need two values");
}
