//! The request checked whole, before anything is solved: the format, one
//! mode at a time, and no option the mode would ignore, refused in the
//! order the CLI has always refused them.

use super::field::{Field, Given, RequestError};
use super::{FigureRequest, Mode};
use crate::style::{BASE_DPI, FONT};
use crate::{Kind, Place, Style};
use hypoid_core::spectrum::Signal;
use hypoid_core::waterfall::TOP_ORDER;
use hypoid_core::{Direction, short};

type Checked<T> = Result<T, RequestError>;

/// A sweep choice as the CLI writes it.
pub(super) fn directions_word(d: &[Direction]) -> &'static str {
    match d {
        [Direction::Up] => "up",
        [Direction::Down] => "down",
        _ => "both",
    }
}

fn signal_word(s: Signal) -> &'static str {
    match s {
        Signal::Force => "f",
        Signal::Displacement => "p",
    }
}

impl FigureRequest {
    /// The format: the extension's, or `format`'s where it says none; the
    /// two must agree.
    pub fn kind(&self) -> Checked<Kind> {
        match (Kind::by_extension(&self.output), self.format) {
            (Some(e), Some(f)) if e != f => Err(RequestError::Bad {
                given: Given::with(Field::Format, f.name()),
                why: format!("the file {} says {}", self.output.display(), e.name()),
            }),
            (Some(k), _) | (None, Some(k)) => Ok(k),
            (None, None) => Err(RequestError::NoFormat(self.output.clone())),
        }
    }

    /// The modes given, in the request's order (bare: the CLI names a
    /// mode without its value).
    fn modes(&self) -> Vec<Given> {
        [
            (self.figure.is_some(), Field::Figure),
            (self.trace.is_some(), Field::Trace),
            (self.orbits, Field::Orbits),
            (self.map.is_some(), Field::Map),
            (self.basins.is_some(), Field::Basins),
            (self.stability, Field::Stability),
            (self.waterfall, Field::Waterfall),
        ]
        .into_iter()
        .filter(|&(on, _)| on)
        .map(|(_, f)| Given::bare(f))
        .collect()
    }

    /// The mode asked for; two modes, or an option the mode ignores,
    /// refused.
    pub fn mode(&self, kind: Kind) -> Checked<Mode> {
        let given = self.modes();
        if given.len() > 1 {
            return Err(RequestError::Modes(given));
        }
        let mode = match (self.trace, self.orbits, self.map, self.basins) {
            (Some(w), _, _, _) => Mode::Trace(w),
            (_, true, _, _) => Mode::Orbits,
            (_, _, Some(y), _) => Mode::Map(y),
            (_, _, _, Some(w)) => Mode::Basins(w),
            _ if self.stability => Mode::Stability,
            _ if self.waterfall => Mode::Waterfall {
                direction: match self.direction {
                    Some([Direction::Down]) => Direction::Down,
                    _ => Direction::Up,
                },
                signal: self.signal.unwrap_or(Signal::Force),
                top: self.orders.unwrap_or(TOP_ORDER),
            },
            _ => Mode::Response,
        };
        let what = given.into_iter().next();
        let refuse = |given: Given, why: &'static str| RequestError::Ignored {
            given,
            mode: what.clone(),
            why,
        };
        self.boxed(&mode, &refuse)?;
        self.spectral(&mode, &refuse)?;
        if !matches!(mode, Mode::Response) {
            if self.branches {
                return Err(refuse(
                    Given::bare(Field::Branches),
                    "the branches are drawn on a frequency response only",
                ));
            }
            if let Some(m) = self.metric {
                return Err(refuse(
                    Given::with(Field::Metric, m.name()),
                    "only a frequency response draws a metric",
                ));
            }
            if self.si && !matches!(mode, Mode::Waterfall { .. }) {
                return Err(refuse(
                    Given::with(Field::Units, "si"),
                    "only a frequency response and the waterfall are drawn in SI units",
                ));
            }
        }
        if let Mode::Trace(_) = mode {
            let grid = [
                (Field::From, self.from),
                (Field::To, self.to),
                (Field::Step, self.step),
            ];
            if let Some((field, Some(v))) = grid.into_iter().find(|g| g.1.is_some()) {
                return Err(refuse(
                    Given::with(field, short(v)),
                    "the time history is of one ω, not a grid",
                ));
            }
        }
        if matches!(mode, Mode::Map(_) | Mode::Waterfall { .. }) && self.legend.is_some() {
            return Err(refuse(
                Given::bare(Field::Legend),
                "the key is always beside the axes",
            ));
        }
        if let Some(d) = self.dpi
            && kind != Kind::Png
        {
            return Err(RequestError::Bad {
                given: Given::with(Field::Dpi, d.to_string()),
                why: format!(
                    "only a PNG has a resolution (a {} is drawn to scale)",
                    kind.name().to_uppercase()
                ),
            });
        }
        Ok(mode)
    }

    /// A box, sample or thread option given to a figure that takes none.
    fn boxed(
        &self,
        mode: &Mode,
        refuse: &dyn Fn(Given, &'static str) -> RequestError,
    ) -> Checked<()> {
        let boxed = matches!(mode, Mode::Basins(_) | Mode::Stability);
        let follow = (self.follow_periods
            != hypoid_core::basin::BasinSettings::default().max_periods)
            .then(|| Given::with(Field::FollowPeriods, self.follow_periods.to_string()));
        let box_fields = [
            self.p.map(|_| Given::bare(Field::P)),
            self.v.map(|_| Given::bare(Field::V)),
            self.threads
                .map(|t| Given::with(Field::Threads, t.to_string())),
            follow,
        ];
        if !boxed && let Some(g) = box_fields.into_iter().flatten().next() {
            return Err(refuse(
                g,
                "only {basins} and {stability} follow initial states",
            ));
        }
        let sampled = [
            self.samples
                .map(|n| Given::with(Field::Samples, n.to_string())),
            (self.seed != 1).then(|| Given::with(Field::Seed, self.seed.to_string())),
        ];
        if !matches!(mode, Mode::Stability)
            && let Some(g) = sampled.into_iter().flatten().next()
        {
            let why = if boxed {
                "the basin map is of the {p} × {v} grid's nodes"
            } else {
                "only {stability} draws random initial states"
            };
            return Err(refuse(g, why));
        }
        Ok(())
    }

    /// A waterfall option given to another figure; both sweeps to one.
    fn spectral(
        &self,
        mode: &Mode,
        refuse: &dyn Fn(Given, &'static str) -> RequestError,
    ) -> Checked<()> {
        if matches!(mode, Mode::Waterfall { .. }) {
            if let Some(d @ [_, _]) = self.direction {
                return Err(refuse(
                    Given::with(Field::Direction, directions_word(d)),
                    "one sweep a figure (up or down)",
                ));
            }
            return Ok(());
        }
        let given = [
            self.direction
                .map(|d| Given::with(Field::Direction, directions_word(d))),
            self.signal
                .map(|s| Given::with(Field::Signal, signal_word(s))),
            self.orders.map(|o| Given::with(Field::Orders, short(o))),
        ];
        match given.into_iter().flatten().next() {
            Some(g) => Err(refuse(g, "only {waterfall} draws a spectrum")),
            None => Ok(()),
        }
    }

    /// The drawing's style: the resolution, the font size, the legend.
    pub fn style(&self) -> Style {
        Style {
            scale: f64::from(self.dpi.unwrap_or(BASE_DPI)) / f64::from(BASE_DPI),
            font: self.font_size.unwrap_or(FONT),
            legend: self.legend.unwrap_or(Place::Auto),
        }
    }
}
