//! `hypoid continue`: every branch of periodic orbits through a parameter
//! range, stable or not, with its events.

use crate::cli::{CaseArgs, CliError, Format, Units, emit, load_case};
use clap::Args;
use hypoid_core::names::Named;
use hypoid_core::{
    ContParam, ContinuationSettings, Event, Grid, Seed, Status, SweepSettings, Tolerances,
    branches, collect_both, export,
};
use std::path::PathBuf;

fn param(s: &str) -> Result<ContParam, String> {
    ContParam::parse(s)
        .ok_or_else(|| format!("expected omega or one of {}", hypoid_core::ParamId::names()))
}

#[derive(Args, Debug)]
pub struct ContinueCmd {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The parameter to continue in: omega (ω) or a model parameter (rk, tp, k1a, …).
    #[arg(long, default_value = "omega", value_parser = param)]
    pub param: ContParam,
    /// Start of the range (default for omega: the preset's grid).
    #[arg(long, allow_hyphen_values = true)]
    pub from: Option<f64>,
    /// End of the range (default for omega: the preset's grid).
    #[arg(long, allow_hyphen_values = true)]
    pub to: Option<f64>,
    /// The fixed frequency when continuing in a model parameter.
    #[arg(long, allow_negative_numbers = true)]
    pub omega: Option<f64>,
    /// Largest arclength step in (p, v, parameter).
    #[arg(long, default_value_t = ContinuationSettings::default().max_step)]
    pub max_step: f64,
    /// Start only from the steady states at the range's ends, not also from
    /// every periodic point of the up and down sweeps (which find the
    /// isolated branches; omega only).
    #[arg(long)]
    pub ends_only: bool,
    /// Most points per branch.
    #[arg(long, default_value_t = ContinuationSettings::default().max_points)]
    pub max_points: usize,
    /// Relative and absolute local error tolerance of the integrator.
    #[arg(long, default_value_t = Tolerances::default().rtol)]
    pub rtol: f64,
    /// CSV: begin with `# key: value` lines saying what made it (program,
    /// preset, every parameter, grid, method, tolerances); JSON always
    /// carries them as `meta`. pandas reads it with `comment="#"`.
    #[arg(long)]
    pub meta: bool,
    /// `si` adds the columns in physical units, each named with its unit
    /// (pinion_rpm, mesh_hz, f_rms_n, p_max_um, …); the preset needs a gear
    /// section (see `hypoid presets show automotive-light`).
    #[arg(long, value_enum, default_value = "model")]
    pub units: Units,
    /// One row per branch point (csv, json) or aligned columns (table).
    #[arg(long, short = 'f', value_enum, default_value = "csv")]
    pub format: Format,
    /// Write to this file instead of standard output (`-`: standard output);
    /// a regular file is replaced atomically, a device written in place.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
}

pub fn run_continue(cmd: &ContinueCmd) -> Result<(), CliError> {
    let (_, preset) = load_case(&cmd.case)?;
    let bad = |m: String| Err(CliError::Input(m));
    let (from, to) = match (cmd.param, cmd.from, cmd.to) {
        (ContParam::Omega, f, t) => (f.unwrap_or(preset.grid.from), t.unwrap_or(preset.grid.to)),
        (_, Some(f), Some(t)) => (f, t),
        (p, _, _) => return bad(format!("--param {}: give --from and --to", p.name())),
    };
    if !(from.is_finite() && to.is_finite() && from < to) {
        return bad(format!("--from {from} --to {to}: need from < to"));
    }
    if cmd.param == ContParam::Omega && from <= 0.0 {
        return bad(format!("--from {from}: ω must be > 0"));
    }
    // the whole range must be valid for the parameter
    if let ContParam::Param(id) = cmd.param {
        for (flag, v) in [("--from", from), ("--to", to)] {
            let mut p = preset.params.clone();
            p.set(id, v);
            if let Err(e) = p.validate() {
                return bad(format!(
                    "{flag} {v}: {}",
                    hypoid_core::Violation::joined(&e)
                ));
            }
        }
    }
    let omega = cmd.omega.unwrap_or(1.0);
    if !(omega.is_finite() && omega > 0.0) {
        return bad(format!(
            "--omega {}: must be > 0",
            hypoid_core::short(omega)
        ));
    }
    if !(cmd.max_step > 0.0 && cmd.max_step.is_finite()) || cmd.max_points < 2 {
        return bad("--max-step must be > 0 and --max-points at least 2".into());
    }
    let tol = Tolerances {
        rtol: cmd.rtol,
        atol: cmd.rtol,
    };
    let s = ContinuationSettings {
        from,
        to,
        max_step: cmd.max_step,
        initial_step: cmd
            .max_step
            .min(ContinuationSettings::default().initial_step),
        max_points: cmd.max_points,
        tol,
        ..ContinuationSettings::default()
    };
    let sweep = SweepSettings {
        tol,
        grid: Grid {
            from,
            to,
            step: preset.grid.step,
        },
        ..SweepSettings::default()
    };
    let units = crate::cli::scales(&preset, cmd.units)?;
    let mut meta = export::Meta::new(&cmd.case.preset, &preset.title, &preset.params, &sweep);
    meta.extra = Some(serde_json::json!({
        "param": cmd.param.name(), "from": from, "to": to, "omega": omega,
        "max_step": cmd.max_step, "max_points": cmd.max_points, "ends_only": cmd.ends_only,
    }));
    let seeds: Vec<Seed> = if cmd.param == ContParam::Omega && !cmd.ends_only {
        let (up, down) = collect_both(&preset.params, &sweep);
        up.iter()
            .chain(&down)
            .filter(|p| p.status == Status::Ok)
            .filter_map(|p| {
                Some(Seed {
                    x: [p.end.p, p.end.v],
                    mu: p.omega,
                    m: p.period? as usize,
                })
            })
            .collect()
    } else {
        Vec::new()
    };
    let (found, _) = branches(
        &preset.params,
        cmd.param,
        omega,
        &s,
        &sweep,
        &seeds,
        &|| false,
    );
    for (i, b) in found.iter().enumerate() {
        let events: Vec<String> = b
            .events
            .iter()
            .map(|e| format!("{} at {} = {:.6}", e.event.name(), cmd.param.name(), e.mu))
            .collect();
        crate::out::stderr(&format!(
            "branch {i}: {} points, ended: {}; {}",
            b.points.len(),
            b.end.name(),
            if events.is_empty() {
                "no events".into()
            } else {
                events.join(", ")
            }
        ));
    }
    let text = match cmd.format {
        Format::Csv => crate::cli::csv_with(
            &meta,
            cmd.meta,
            export::branches_csv(&found, units.as_ref()),
        ),
        Format::Json => export::branches_json(&found, &meta, units.as_ref()),
        Format::Table => export::branches_table(&found),
    };
    emit(&cmd.output, &text)
}

#[derive(Args, Debug)]
pub struct BoundariesCmd {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The second parameter (rk, tp, k1a, …): the events of the ω-branches
    /// at --from are continued in it up to --to.
    #[arg(long, value_parser = param)]
    pub param: ContParam,
    #[arg(long, allow_hyphen_values = true)]
    pub from: f64,
    #[arg(long, allow_hyphen_values = true)]
    pub to: f64,
    /// Which events: fold, period_doubling, grazing (comma-separated).
    #[arg(long, default_value = "fold,period_doubling,grazing", value_delimiter = ',', value_parser = crate::cli::named::<Event>)]
    pub kinds: Vec<Event>,
    /// Largest arclength step in (p, v, ω, parameter).
    #[arg(long, default_value_t = ContinuationSettings::default().max_step)]
    pub max_step: f64,
    /// CSV: begin with `# key: value` lines saying what made it (program,
    /// preset, every parameter, grid, method, tolerances); JSON always
    /// carries them as `meta`. pandas reads it with `comment="#"`.
    #[arg(long)]
    pub meta: bool,
    /// One row per curve point (csv, json).
    #[arg(long, short = 'f', value_enum, default_value = "csv")]
    pub format: Format,
    /// Write to this file instead of standard output (`-`: standard output);
    /// a regular file is replaced atomically, a device written in place.
    #[arg(long, short = 'o')]
    pub output: Option<PathBuf>,
}

pub fn run_boundaries(cmd: &BoundariesCmd) -> Result<(), CliError> {
    let (_, preset) = load_case(&cmd.case)?;
    let bad = |m: String| Err(CliError::Input(m));
    let Some(id) = cmd.param.param_id() else {
        return bad("--param: a model parameter (rk, tp, …); ω is the curves' other axis".into());
    };
    if !(cmd.from.is_finite() && cmd.to.is_finite() && cmd.from != cmd.to) {
        return bad(format!(
            "--from {} --to {}: need two values",
            cmd.from, cmd.to
        ));
    }
    if cmd
        .kinds
        .iter()
        .any(|k| matches!(k, Event::End | Event::NeimarkSacker))
    {
        return bad("--kinds: fold, period_doubling or grazing".into());
    }
    let params = preset.params.clone();
    for (flag, v) in [("--from", cmd.from), ("--to", cmd.to)] {
        let mut p = params.clone();
        p.set(id, v);
        if let Err(e) = p.validate() {
            return bad(format!(
                "{flag} {v}: {}",
                hypoid_core::Violation::joined(&e)
            ));
        }
    }
    let grid = preset.grid;
    let mut meta = export::Meta::new(
        &cmd.case.preset,
        &preset.title,
        &params,
        &SweepSettings::default(),
    );
    let kinds: Vec<&str> = cmd.kinds.iter().map(|k| k.name()).collect();
    meta.extra = Some(serde_json::json!({
        "param": id.name(), "from": cmd.from, "to": cmd.to, "kinds": kinds,
        "max_step": cmd.max_step, "omega": [grid.from, grid.to],
    }));
    let curves = hypoid_core::boundaries(
        &params,
        id,
        &cmd.kinds,
        (cmd.from, cmd.to),
        (grid.from, grid.to),
        cmd.max_step,
        &|| false,
    );
    for (i, c) in curves.iter().enumerate() {
        let start = c.points.first().map_or(f64::NAN, |p| p.omega);
        crate::out::stderr(&format!(
            "curve {i}: {} from ω = {start:.6} at {} = {}: {} points, ended: {}",
            c.kind.name(),
            id.name(),
            cmd.from,
            c.points.len(),
            c.end.name()
        ));
    }
    let text = match cmd.format {
        Format::Json => export::boundaries_json(&curves, &meta),
        _ => crate::cli::csv_with(&meta, cmd.meta, export::boundaries_csv(&curves)),
    };
    emit(&cmd.output, &text)
}
