//! The rows of the parameter panel: what each shows, how a step or typed
//! text changes it, and whether it differs from the preset. Every change is
//! checked with the core's validation before it is accepted.

mod error;
mod gear;
mod range;

pub use error::RowError;
pub use range::{MAP_ROWS, MapRange};

use hypoid_core::names::Named;
use hypoid_core::units::{FIELDS, GearData};
use hypoid_core::{Metric, ParamId, Params, Settle, SweepSettings, Variant};

/// Everything the panel edits: the case, the sweep, and what is plotted.
#[derive(Clone, Debug, PartialEq)]
pub struct Setup {
    pub params: Params,
    pub settings: SweepSettings,
    /// What the chart plots.
    pub metric: Metric,
    /// The map's y axis, while the map is shown.
    pub map: Option<MapRange>,
    /// The preset's gear section: it decides ζ, η, rk, Tp and ea.
    pub gear: Option<GearData>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Row {
    Model,
    Param(ParamId),
    From,
    To,
    Step,
    Settle,
    Measure,
    Metric,
    /// The map's y range.
    MapFrom,
    MapTo,
    /// Quantity `i` of the gear section (`units::FIELDS`).
    Gear(usize),
}

/// The rows, in panel order; with a gear section, its quantities after the
/// parameters.
pub fn all(gear: bool) -> Vec<Row> {
    let mut rows = vec![Row::Model];
    rows.extend(ParamId::ALL.iter().map(|&p| Row::Param(p)));
    if gear {
        rows.extend((0..FIELDS.len()).map(Row::Gear));
    }
    rows.extend([
        Row::From,
        Row::To,
        Row::Step,
        Row::Settle,
        Row::Measure,
        Row::Metric,
    ]);
    rows
}

/// The rows while the map is shown: its y range too.
pub fn with_map(gear: bool) -> Vec<Row> {
    let mut rows = all(gear);
    rows.extend([Row::MapFrom, Row::MapTo]);
    rows
}

/// Shortest readable number: up to 6 significant decimals, no trailing zeros.
pub fn num(v: f64) -> String {
    let a = v.abs();
    // (beyond these, six decimals are dozens of digits, or a bare 0)
    if a != 0.0 && a.is_finite() && !(1e-4..1e9).contains(&a) {
        let s = format!("{v:.5e}");
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        return format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'));
    }
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// Removes the float noise that repeated steps accumulate (0.1 + 0.2).
fn tidy(v: f64) -> f64 {
    (v * 1e10).round() / 1e10
}

fn settle_count(s: Settle) -> f64 {
    match s {
        Settle::Auto => 0.0,
        Settle::Fixed(n) => f64::from(n),
    }
}

/// Why a candidate setup is refused, if it is.
pub fn check(s: &Setup) -> Result<(), RowError> {
    let mut errs = s.params.validate().err().unwrap_or_default();
    errs.extend(s.settings.validate().err().unwrap_or_default());
    if !errs.is_empty() {
        return Err(RowError::Invalid(errs));
    }
    match s.map {
        Some(m) => Ok(m.axis().validate(&s.params)?),
        None => Ok(()),
    }
}

/// A value of parameter `p` as shown.
fn param_text(p: ParamId, v: f64) -> String {
    let v = num(v);
    if p.spec().angle { format!("{v}π") } else { v }
}

impl Row {
    pub fn label(self) -> &'static str {
        match self {
            Row::Model => "model",
            Row::Param(p) => p.spec().label,
            Row::From => "ω from",
            Row::To => "ω to",
            Row::Step => "ω step",
            Row::Settle => "settle",
            Row::Measure => "measure",
            Row::Metric => "plot",
            Row::MapFrom => "map from",
            Row::MapTo => "map to",
            Row::Gear(i) => gear::label(i),
        }
    }

    /// The value as shown; angles in units of π.
    pub fn value(self, s: &Setup) -> String {
        let g = &s.settings.grid;
        match self {
            Row::Model => s.params.model.name().into(),
            Row::Param(p) => param_text(p, s.params.get(p)),
            Row::Gear(i) => gear::value(s, i),
            Row::MapFrom | Row::MapTo => match s.map {
                Some(m) => {
                    let v = if self == Row::MapFrom { m.from } else { m.to };
                    format!("{} {}", m.param.spec().label, param_text(m.param, v))
                }
                None => "-".into(),
            },
            Row::From => num(g.from),
            Row::To => num(g.to),
            Row::Step => num(g.step),
            Row::Settle => match s.settings.settle {
                Settle::Auto => "auto".into(),
                Settle::Fixed(n) => format!("{n} periods"),
            },
            Row::Measure => format!("{} periods", s.settings.measure),
            Row::Metric => s.metric.label().into(),
        }
    }

    /// The text the editor starts with: the value, without units.
    pub fn edit_text(self, s: &Setup) -> String {
        match self {
            Row::Param(p) => num(s.params.get(p)),
            Row::Gear(i) => gear::edit_text(s, i),
            Row::Settle => match s.settings.settle {
                Settle::Auto => "auto".into(),
                Settle::Fixed(n) => n.to_string(),
            },
            Row::Measure => s.settings.measure.to_string(),
            Row::Metric => s.metric.name().into(),
            Row::MapFrom => s.map.map_or(String::new(), |m| num(m.from)),
            Row::MapTo => s.map.map_or(String::new(), |m| num(m.to)),
            _ => self.value(s),
        }
    }

    /// Whether `c` can be part of what this row takes: a number (and π, or
    /// `auto` for settle) for the numeric rows, a name for the choices.
    pub fn accepts(self, c: char) -> bool {
        match self {
            Row::Model | Row::Metric => c.is_alphanumeric() || c == '_',
            Row::Settle => c.is_ascii_digit() || "auto".contains(c),
            _ => c.is_ascii_digit() || ".-+eEπpi".contains(c),
        }
    }

    /// Rows that pick from a list ignore the step.
    pub fn is_choice(self) -> bool {
        matches!(self, Row::Model | Row::Metric)
    }

    fn is_integer(self) -> bool {
        matches!(self, Row::Settle | Row::Measure)
    }

    pub fn default_step(self) -> f64 {
        match self {
            Row::Model | Row::Metric | Row::Measure => 1.0,
            Row::Settle => 10.0,
            Row::Param(p) => p.spec().step,
            Row::Gear(_) => gear::STEP,
            Row::From | Row::To => 0.1,
            Row::MapFrom | Row::MapTo => 0.05,
            Row::Step => 0.005,
        }
    }

    /// The step after `[` (grow = false) or `]`; integer rows stay ≥ 1.
    pub fn rescale_step(self, step: f64, grow: bool) -> f64 {
        let s = tidy(if grow { step * 10.0 } else { step / 10.0 });
        if self.is_integer() {
            s.max(1.0)
        } else {
            s.max(1e-9)
        }
    }

    /// Whether changing this row needs a new sweep: the metric only
    /// replots, and a parameter the model ignores changes nothing.
    pub fn resweeps(self, s: &Setup) -> bool {
        self != Row::Metric && !self.ignored(s)
    }

    /// A parameter the gear section of `s` decides.
    pub fn decided(self, s: &Setup) -> bool {
        matches!(self, Row::Param(p) if gear::decided(s, p).is_some())
    }

    /// A parameter the model variant of `s` does not read.
    pub fn ignored(self, s: &Setup) -> bool {
        matches!(self, Row::Param(p) if !p.used_by(s.params.model))
    }

    /// What the status line says after the row changed to its value in `s`:
    /// the value, and for the plotted metric what it is.
    pub fn message(self, s: &Setup) -> String {
        let said = format!("{} = {}", self.label(), self.value(s));
        match self {
            Row::Metric => format!("{said} [{}]: {}", s.metric.unit(), s.metric.description()),
            _ => said,
        }
    }

    /// `s` moved by `dir` (±1) steps; refused if the result is invalid.
    pub fn nudge(self, s: &Setup, dir: i32, step: f64) -> Result<Setup, RowError> {
        match self {
            Row::Gear(i) => return gear::nudge(s, i, dir, step),
            Row::Param(p) => {
                if let Some(why) = gear::decided(s, p) {
                    return Err(why);
                }
            }
            _ => {}
        }
        let mut out = s.clone();
        let delta = f64::from(dir) * step;
        let cycle = |i: usize, n: usize| (i as i64 + i64::from(dir)).rem_euclid(n as i64) as usize;
        match self {
            Row::Model => {
                let all = Variant::all();
                let i = all.iter().position(|v| *v == s.params.model);
                out.params.model = all[cycle(i.unwrap_or(0), all.len())];
            }
            Row::Metric => {
                let i = Metric::ALL.iter().position(|m| *m == s.metric);
                out.metric = Metric::ALL[cycle(i.unwrap_or(0), Metric::ALL.len())];
            }
            Row::Param(p) => out.params.set(p, tidy(s.params.get(p) + delta)),
            Row::Gear(_) => {}
            Row::MapFrom | Row::MapTo => {
                if let Some(m) = out.map.as_mut() {
                    let end = if self == Row::MapFrom {
                        &mut m.from
                    } else {
                        &mut m.to
                    };
                    *end = tidy(*end + delta);
                }
            }
            Row::From => out.settings.grid.from = tidy(s.settings.grid.from + delta),
            Row::To => out.settings.grid.to = tidy(s.settings.grid.to + delta),
            Row::Step => out.settings.grid.step = tidy(s.settings.grid.step + delta),
            Row::Settle => {
                let n = (settle_count(s.settings.settle) + delta).round();
                out.settings.settle = if n < 1.0 {
                    Settle::Auto
                } else {
                    Settle::Fixed(n as u32)
                };
            }
            Row::Measure => {
                let n = (f64::from(s.settings.measure) + delta).round();
                out.settings.measure = n.max(0.0) as u32;
            }
        }
        check(&out).map(|()| out)
    }

    /// `s` with this row set from typed text; refused if unreadable or invalid.
    pub fn parse(self, s: &Setup, text: &str) -> Result<Setup, RowError> {
        let t = text.trim();
        if let Row::Param(p) = self
            && let Some(why) = gear::decided(s, p)
        {
            return Err(why);
        }
        let mut out = s.clone();
        let number = || {
            let bare = t.trim_end_matches('π').trim_end_matches("pi").trim();
            bare.parse::<f64>().map_err(|_| RowError::NotANumber {
                row: self.label(),
                text: t.into(),
            })
        };
        let count = || {
            t.parse::<u32>().map_err(|_| RowError::NotACount {
                row: self.label(),
                text: t.into(),
            })
        };
        match self {
            Row::Model => out.params.set_text("model", t)?,
            Row::Param(p) => out.params.set(p, number()?),
            Row::Gear(i) => return gear::with(s, i, number()?),
            Row::MapFrom | Row::MapTo => {
                let v = number()?;
                if let Some(m) = out.map.as_mut() {
                    *(if self == Row::MapFrom {
                        &mut m.from
                    } else {
                        &mut m.to
                    }) = v;
                }
            }
            Row::From => out.settings.grid.from = number()?,
            Row::To => out.settings.grid.to = number()?,
            Row::Step => out.settings.grid.step = number()?,
            Row::Settle => {
                out.settings.settle = if t.eq_ignore_ascii_case("auto") {
                    Settle::Auto
                } else {
                    Settle::Fixed(count()?)
                }
            }
            Row::Measure => out.settings.measure = count()?,
            Row::Metric => {
                out.metric = Metric::parse(t).ok_or_else(|| RowError::UnknownMetric(t.into()))?;
            }
        }
        check(&out).map(|()| out)
    }

    /// `s` with this row taken from `original`.
    pub fn restore(self, s: &Setup, original: &Setup) -> Setup {
        let mut out = s.clone();
        let (o, og) = (&original.params, &original.settings);
        match self {
            Row::Model => out.params.model = o.model,
            Row::Param(p) => out.params.set(p, o.get(p)),
            Row::Gear(i) => {
                let v = original.gear.as_ref().map(|g| g.get(i));
                if let (Some(g), Some(v)) = (out.gear.as_mut(), v) {
                    g.set(i, v);
                    let g = g.clone();
                    g.apply(&mut out.params);
                }
            }
            Row::From => out.settings.grid.from = og.grid.from,
            Row::To => out.settings.grid.to = og.grid.to,
            Row::Step => out.settings.grid.step = og.grid.step,
            Row::Settle => out.settings.settle = og.settle,
            Row::Measure => out.settings.measure = og.measure,
            Row::Metric => out.metric = original.metric,
            // the default range around the value
            Row::MapFrom | Row::MapTo => {
                out.map = s.map.map(|m| MapRange {
                    rows: m.rows,
                    ..MapRange::around(m.param, s.params.get(m.param))
                });
            }
        }
        out
    }

    /// Whether the row differs from the preset (the map's range is not of it).
    pub fn changed(self, s: &Setup, original: &Setup) -> bool {
        !matches!(self, Row::MapFrom | Row::MapTo) && self.value(s) != self.value(original)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default setup, shared with the other row tests.
    pub(super) fn setup() -> Setup {
        Setup {
            params: Params::default(),
            settings: SweepSettings::default(),
            metric: Metric::FRms,
            map: None,
            gear: None,
        }
    }

    #[test]
    fn numbers_show_short_at_any_size() {
        assert_eq!(num(2.01), "2.01");
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(1e300), "1e300");
        assert_eq!(num(7.777777777e63), "7.77778e63");
        assert_eq!(num(-2.5e-7), "-2.5e-7");
        assert_eq!(num(123456789.0), "123456789");
    }

    #[test]
    fn angles_show_in_units_of_pi_and_accept_a_pi_suffix() {
        let s = setup();
        assert_eq!(Row::Param(ParamId::PhiK1).value(&s), "-0.57π");
        let t = Row::Param(ParamId::PhiK1).parse(&s, "0.25π").unwrap();
        assert_eq!(t.params.phi_k1, 0.25);
    }

    #[test]
    fn settle_steps_down_to_auto_and_invalid_grids_are_refused() {
        let mut s = setup();
        s.settings.settle = Settle::Fixed(5);
        let t = Row::Settle.nudge(&s, -1, 10.0).unwrap();
        assert_eq!(t.settings.settle, Settle::Auto);
        let e = Row::From.parse(&s, "3").unwrap_err().to_string();
        assert!(e.contains("below"), "{e}");
        assert!(Row::Measure.nudge(&setup(), -1, 1.0).is_err());
    }

    #[test]
    fn steps_accumulate_without_float_noise() {
        let mut s = setup();
        for _ in 0..3 {
            s = Row::Param(ParamId::Zeta).nudge(&s, 1, 0.1).unwrap();
        }
        assert_eq!(Row::Param(ParamId::Zeta).value(&s), "0.35");
        assert_eq!(Row::Measure.rescale_step(1.0, false), 1.0);
    }
}
