//! Sweep settings set by name and text (`rtol=1e-10`, `settle=auto`), as
//! the CLI's flags name them: how Python's keyword settings reach a sweep.
//! The values are parsed here, once, for every front end that takes text.

use super::{DownStart, Method, Settle, SweepSettings};
use crate::names::Named;

/// The settings [`SweepSettings::assign`] takes, by name.
const SETTABLE: &[&str] = &[
    "settle",
    "settle_first",
    "settle_tol",
    "max_periods",
    "shoot_max_periods",
    "transient_max_periods",
    "measure",
    "method",
    "max_evals",
    "down_start",
    "rtol",
];

impl Settle {
    /// `auto` or a number of periods.
    pub fn parse(s: &str) -> Option<Settle> {
        match s {
            "auto" => Some(Settle::Auto),
            _ => s.parse().ok().map(Settle::Fixed),
        }
    }
}

fn whole<T: std::str::FromStr>(v: &str) -> Result<T, String> {
    v.parse()
        .map_err(|_| format!("`{v}` is not a whole number in range"))
}

fn real(v: &str) -> Result<f64, String> {
    v.parse().map_err(|_| format!("`{v}` is not a number"))
}

impl SweepSettings {
    /// Sets the setting `key` to `value`, parsed as its flag's value is
    /// (the range checks are [`SweepSettings::validate`]'s); the error says
    /// what is wrong with the value, or which names there are.
    pub fn assign(&mut self, key: &str, value: &str) -> Result<(), String> {
        match key {
            "settle" => {
                self.settle = Settle::parse(value).ok_or_else(|| {
                    format!("`{value}` is neither `auto` nor a number of periods")
                })?;
            }
            "settle_first" => self.settle_first = whole(value)?,
            "settle_tol" => self.settle_tol = real(value)?,
            "max_periods" => self.max_periods = whole(value)?,
            "shoot_max_periods" => self.shoot_max_periods = whole(value)?,
            "transient_max_periods" => self.transient_max_periods = whole(value)?,
            "measure" => self.measure = whole(value)?,
            "method" => {
                self.method = Method::parse(value)
                    .ok_or_else(|| format!("expected {}", Method::choices()))?;
            }
            "max_evals" => self.max_evals = whole(value)?,
            "down_start" => {
                self.down_start = DownStart::from_flag(value)
                    .or_else(|| DownStart::parse(value))
                    .ok_or_else(|| format!("expected {}", DownStart::flag_choices()))?;
            }
            "rtol" => {
                let r = real(value)?;
                self.tol.rtol = r;
                self.tol.atol = r;
            }
            _ => {
                return Err(format!(
                    "not a sweep setting; the settings are {}",
                    SETTABLE.join(", ")
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each name sets its own field, with the CLI flag's parsing.
    #[test]
    fn each_setting_sets_its_field() {
        let mut s = SweepSettings::default();
        s.assign("settle", "40").unwrap();
        s.assign("rtol", "1e-10").unwrap();
        s.assign("down_start", "up-end").unwrap();
        s.assign("method", "march").unwrap();
        s.assign("measure", "4").unwrap();
        assert_eq!(s.settle, Settle::Fixed(40));
        assert_eq!((s.tol.rtol, s.tol.atol), (1e-10, 1e-10));
        assert_eq!(s.down_start, DownStart::UpEnd);
        assert_eq!(s.method, Method::March);
        assert_eq!(s.measure, 4);
        assert!(
            s.assign("measure", "-1")
                .unwrap_err()
                .contains("whole number")
        );
        assert!(s.assign("settle", "soon").unwrap_err().contains("auto"));
        assert!(s.assign("grid", "1").unwrap_err().contains("rtol"));
    }
}
