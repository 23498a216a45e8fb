//! A case as the subcommands load it: the preset with `--set` applied and
//! validated, the sweep settings from the flags, each refusal naming the
//! flag and value that gave it.

use super::args::{CaseArgs, GridArgs, SolveArgs, Units, Which};
use crate::error::CliError;
use hypoid_core::export;
use hypoid_core::names::Named;
use hypoid_core::preset::Preset;
use hypoid_core::{self as core, Params, SweepPoint, SweepSettings, Tolerances, Violation};

type Result<T> = std::result::Result<T, CliError>;

/// The scales `--units si` asks for: from the preset's gear section.
pub fn scales(preset: &Preset, units: Units) -> Result<Option<hypoid_core::units::Scales>> {
    preset
        .scales(units == Units::Si)
        .map_err(|why| CliError::Input(format!("--units si: {why}")))
}

/// CSV text, after the `# key: value` lines of `meta` when asked.
pub fn csv_with(meta: &export::Meta, on: bool, csv: String) -> String {
    if on { meta.csv_lines() + &csv } else { csv }
}

/// The preset with `--set` overrides applied, validated.
pub fn load_case(case: &CaseArgs) -> Result<(String, Preset)> {
    let loaded = Preset::load_with_warnings(&case.preset)?;
    for w in &loaded.warnings {
        crate::out::stderr(&format!("warning: {w}"));
    }
    let (name, mut preset) = (loaded.name, loaded.preset);
    let mut given = Vec::new();
    for kv in &case.set {
        let at = |e: &dyn std::fmt::Display| CliError::input_at(format!("--set {kv}"), e);
        let id = preset.params.assign(kv).map_err(|e| at(&e))?;
        if let Some(id) = id {
            preset.settable(id).map_err(|e| at(&e))?;
        }
        given.extend(id);
    }
    preset
        .params
        .validate()
        .map_err(|e| CliError::Input(format!("invalid parameters: {}", Violation::joined(&e))))?;
    // (after every --set: a later `model=` decides)
    let model = preset.params.model;
    for id in given.iter().filter(|id| !id.used_by(model)) {
        crate::out::stderr(&format!(
            "warning: --set {}: the {} model ignores this parameter",
            id.name(),
            model.name()
        ));
    }
    Ok((name, preset))
}

/// Violations as one bad-input error, each after the flag and value that
/// gave it (`--rtol 0: integration tolerance …`) where `flag` knows one.
pub fn refused(errs: &[Violation], flag: impl Fn(&str) -> Option<String>) -> CliError {
    let parts: Vec<String> = errs
        .iter()
        .map(|v| match v.fields.iter().find_map(|f| flag(f)) {
            Some(given) => format!("{given}: {}", v.message),
            None => v.message.clone(),
        })
        .collect();
    CliError::Input(parts.join("; "))
}

pub fn settings(preset: &Preset, grid: &GridArgs, solve: &SolveArgs) -> Result<SweepSettings> {
    let mut g = preset.grid;
    g.from = grid.from.unwrap_or(g.from);
    g.to = grid.to.unwrap_or(g.to);
    g.step = grid.step.unwrap_or(g.step);
    let s = SweepSettings {
        grid: g,
        settle: solve.settle,
        settle_first: solve.settle_first,
        settle_tol: solve.settle_tol,
        max_periods: solve.max_periods,
        shoot_max_periods: solve.shoot_max_periods,
        transient_max_periods: solve.transient_max_periods,
        measure: solve.measure,
        method: solve.method,
        max_evals: solve.max_evals,
        down_start: solve.down_start,
        tol: Tolerances {
            rtol: solve.rtol,
            atol: solve.rtol,
        },
        ..SweepSettings::default()
    };
    let given = |flag: &str, v: Option<f64>| v.map(|v| format!("{flag} {}", core::short(v)));
    s.validate().map_err(|e| {
        let e = refused(&e, |field| match field {
            "from" => given("--from", grid.from),
            "to" => given("--to", grid.to),
            "step" => given("--step", grid.step),
            "settle_tol" => given("--settle-tol", Some(solve.settle_tol)),
            "rtol" => given("--rtol", Some(solve.rtol)),
            _ => None,
        });
        CliError::Input(format!("invalid settings: {}", e.message()))
    })?;
    Ok(s)
}

pub fn solve_sweeps(params: &Params, s: &SweepSettings, which: Which) -> Vec<SweepPoint> {
    core::collect_in(params, s, which.directions(), core::Until::NEVER)
}
