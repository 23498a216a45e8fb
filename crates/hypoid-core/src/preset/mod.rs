//! Presets: RON files, one per paper case, embedded in the binary; a path to a
//! RON file works too. Every error names its place as `file:line:col`; so
//! does every warning of a value the model does not read ([`Warning`]).

mod ignored;
mod locate;
mod read;
mod suggest;
pub mod table;

pub use ignored::Warning;
pub use locate::value_position;
pub use read::{MAX_PRESET_BYTES, decode, read_text};
pub use suggest::nearest_names;

use crate::model::Params;
use crate::sweep::Grid;
use crate::units::{DERIVED, GearData};
use crate::violation::Violation;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;

include!(concat!(env!("OUT_DIR"), "/embedded_presets.rs"));

/// The preset the explorer opens on.
pub const DEFAULT: &str = "table1-heavy";

/// One case: the parameters, the grid, and what the paper shows of it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Preset {
    /// What the case is and which figure panel it reproduces.
    pub title: String,
    /// Parameters left out are Table 1's (heavy load).
    #[serde(default)]
    pub params: Params,
    #[serde(default)]
    pub grid: Grid,
    /// Frequencies whose time histories the paper shows (Fig. 3).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub trace_omegas: Vec<f64>,
    /// The paper draws the LTV counterpart beside this case (Fig. 12).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub compare_ltv: bool,
    /// The pair's dimensional quantities: they decide ζ, η, rk, Tp and ea,
    /// and give results in rpm, Hz, N and µm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gear: Option<GearData>,
    /// A CSV of the mesh parameters over one mesh cycle (path relative to
    /// the preset's folder): their series come from its Fourier series.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mesh_table: Option<String>,
}

/// A preset as loaded: its name (the file stem for a path), the preset,
/// and what in it the model does not read.
#[derive(Clone, Debug, PartialEq)]
pub struct Loaded {
    pub name: String,
    pub preset: Preset,
    pub warnings: Vec<Warning>,
}

/// One thing wrong, and where.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// 1-based; 0 when the problem is with the file as a whole.
    pub line: usize,
    pub col: usize,
    pub message: String,
}

/// Everything wrong with one preset source.
#[derive(Clone, Debug, PartialEq)]
pub struct PresetError {
    /// The file (or embedded name) the text came from.
    pub origin: String,
    pub problems: Vec<Problem>,
}

impl fmt::Display for PresetError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.problems.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            if p.line == 0 {
                // about the file as a whole: no position to give
                write!(f, "{}: {}", self.origin, p.message)?;
            } else {
                write!(f, "{}:{}:{}: {}", self.origin, p.line, p.col, p.message)?;
            }
        }
        Ok(())
    }
}

impl std::error::Error for PresetError {}

/// RON's span of a bad value starts at the blank after the colon; point at
/// the value itself when it stands on the same line.
fn skip_blanks(text: &str, line: usize, col: usize) -> (usize, usize) {
    let Some(l) = text.lines().nth(line.wrapping_sub(1)) else {
        return (line, col);
    };
    let rest = l.chars().skip(col.saturating_sub(1));
    let blanks = rest.clone().take_while(|c| c.is_whitespace()).count();
    if rest.count() > blanks {
        (line, col + blanks)
    } else {
        (line, col)
    }
}

/// Why a preset has no SI scales.
pub const NO_GEAR: &str = "the preset has no gear section (the pair's inertias, radii, stiffnesses, backlash, torque; see `hypoid presets show automotive-light`)";

impl Preset {
    /// The SI scales of its gear section, where SI units are asked for
    /// (`--units si`); refused, in [`NO_GEAR`]'s words, without one.
    pub fn scales(&self, si: bool) -> Result<Option<crate::units::Scales>, &'static str> {
        match (si, &self.gear) {
            (false, _) => Ok(None),
            (true, Some(g)) => Ok(Some(g.scales())),
            (true, None) => Err(NO_GEAR),
        }
    }

    /// Whether `id` may be set on this case: a parameter the gear section
    /// derives is changed there, not directly.
    pub fn settable(&self, id: crate::ParamId) -> Result<(), Violation> {
        match crate::units::derived_by(id.name()).filter(|_| self.gear.is_some()) {
            Some(by) => Err(Violation::new(
                id.name(),
                format!(
                    "{} is derived from the preset's gear section: change {by} there instead",
                    id.name()
                ),
            )),
            None => Ok(()),
        }
    }

    /// Parses and validates a preset; `origin` names the source in errors.
    /// A mesh table is read relative to the working folder.
    pub fn parse(text: &str, origin: &str) -> Result<Preset, PresetError> {
        Preset::parse_in(text, origin, None)
    }

    /// The same, a mesh table read relative to `dir`.
    pub fn parse_in(text: &str, origin: &str, dir: Option<&Path>) -> Result<Preset, PresetError> {
        Preset::parse_with_warnings(text, origin, dir).map(|(p, _)| p)
    }

    /// The same, with what in it the model does not read.
    pub fn parse_with_warnings(
        text: &str,
        origin: &str,
        dir: Option<&Path>,
    ) -> Result<(Preset, Vec<Warning>), PresetError> {
        // `gear: (…)`, not `gear: Some((…))`
        let options = ron::Options::default()
            .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
        let mut preset: Preset = options.from_str(text).map_err(|e| {
            let (line, col) = skip_blanks(text, e.span.start.line, e.span.start.col);
            PresetError {
                origin: origin.to_string(),
                problems: vec![Problem {
                    line,
                    col,
                    message: e.code.to_string(),
                }],
            }
        })?;
        let mut problems = Vec::new();
        let mut table_warnings = Vec::new();
        // at the value the violation is about, else at its section
        let mut push = |section: &[&str], v: Violation| {
            let at = |field: Option<&str>| {
                let path: Vec<&str> = section.iter().copied().chain(field).collect();
                locate::value_position(text, &path)
            };
            let (line, col) = v
                .fields
                .iter()
                .find_map(|f| at(Some(f)))
                .or_else(|| at(None).filter(|_| !section.is_empty()))
                .unwrap_or((0, 0));
            problems.push(Problem {
                line,
                col,
                message: v.message,
            });
        };
        if let Some(gear) = &preset.gear {
            match gear.validate() {
                Err(errs) => errs.into_iter().for_each(|v| push(&["gear"], v)),
                Ok(()) => {
                    // a value the file gives both ways must agree
                    let derived = gear.derived();
                    for (field, d) in DERIVED.iter().zip(derived) {
                        let Some(id) = crate::param::ParamId::parse(field) else {
                            continue;
                        };
                        let given = preset.params.get(id);
                        let stated = locate::value_position(text, &["params", field]).is_some();
                        if stated && (given - d).abs() > 1e-9 * d.abs().max(1.0) {
                            let message = format!(
                                "params {field} = {given} conflicts with the gear section, which makes it {}: give it one way only",
                                crate::violation::short(d)
                            );
                            push(&["params"], Violation::new(id.name(), message));
                        }
                    }
                    gear.apply(&mut preset.params);
                }
            }
        }
        if let Some(t) = preset.mesh_table.clone() {
            let path = dir.map_or_else(|| Path::new(&t).to_path_buf(), |d| d.join(&t));
            match read::read_text(&path, &t, crate::input::Kind::MeshTable) {
                Err(e) => push(
                    &[],
                    Violation::new("mesh_table", format!("mesh_table: {e}")),
                ),
                Ok(csv) => {
                    // its places are shown as a path from here
                    let shown = path.display().to_string();
                    let cols = table::columns(&csv, &shown).unwrap_or_default();
                    let given = |c: &&(&str, &str, &str)| cols.iter().any(|g| g.0 == c.0);
                    // a series the table gives is not also given by hand
                    for (col, amp, phase) in table::COLUMNS.iter().filter(given) {
                        for field in [amp, phase] {
                            if locate::value_position(text, &["params", field]).is_some() {
                                let Some(id) = crate::param::ParamId::parse(field) else {
                                    continue;
                                };
                                let message = format!(
                                    "params {field} is given by the mesh table's {col} column too: give it in one place"
                                );
                                push(&["params"], Violation::new(id.name(), message));
                            }
                        }
                    }
                    match table::apply(&mut preset.params, &csv, &shown) {
                        Err(m) => {
                            push(&[], Violation::new("mesh_table", format!("mesh_table {m}")));
                        }
                        Ok(()) => {
                            let p = &preset.params;
                            table_warnings = ignored::in_table(&csv, &shown, &cols, p);
                        }
                    }
                }
            }
        }
        for v in preset.params.validate().err().unwrap_or_default() {
            push(&["params"], v);
        }
        for v in preset.grid.validate().err().unwrap_or_default() {
            push(&["grid"], v);
        }
        for w in &preset.trace_omegas {
            if !(w.is_finite() && *w > 0.0) {
                let message = format!("trace_omegas: {w} is not a frequency > 0");
                push(&[], Violation::new("trace_omegas", message));
            }
        }
        if problems.is_empty() {
            let mut warnings = ignored::in_params(text, origin, &preset.params);
            warnings.append(&mut table_warnings);
            Ok((preset, warnings))
        } else {
            Err(PresetError {
                origin: origin.to_string(),
                problems,
            })
        }
    }

    /// An embedded preset by name, or a RON file by path. Returns the name
    /// (the file stem for a path) with the preset.
    pub fn load(name_or_path: &str) -> Result<(String, Preset), PresetError> {
        Preset::load_with_warnings(name_or_path).map(|l| (l.name, l.preset))
    }

    /// The same, with what in it the model does not read.
    pub fn load_with_warnings(name_or_path: &str) -> Result<Loaded, PresetError> {
        let loaded = |name: String, (preset, warnings): (Preset, Vec<Warning>)| Loaded {
            name,
            preset,
            warnings,
        };
        if let Some((name, text)) = EMBEDDED.iter().find(|(n, _)| *n == name_or_path) {
            let origin = format!("presets/{name}.ron");
            let p = Preset::parse_with_warnings(text, &origin, None)?;
            return Ok(loaded(name.to_string(), p));
        }
        let path = Path::new(name_or_path);
        let fail = |message: String| PresetError {
            origin: name_or_path.to_string(),
            problems: vec![Problem {
                line: 0,
                col: 0,
                message,
            }],
        };
        if !path.exists() {
            let hint = match nearest_names(name_or_path).as_slice() {
                [] => String::new(),
                names => format!("; did you mean {}?", suggest::one_of(names)),
            };
            return Err(fail(format!(
                "no embedded preset of this name and no such file{hint} (`hypoid presets` lists the names)"
            )));
        }
        let text = read::read_text(path, name_or_path, crate::input::Kind::Preset)?;
        let name = path.file_stem().map_or_else(
            || name_or_path.to_string(),
            |s| s.to_string_lossy().into_owned(),
        );
        let p = Preset::parse_with_warnings(&text, name_or_path, path.parent())?;
        Ok(loaded(name, p))
    }

    /// The preset as RON text that [`Preset::parse`] reads back.
    pub fn to_ron(&self) -> String {
        let cfg = ron::ser::PrettyConfig::new()
            .struct_names(false)
            .extensions(ron::extensions::Extensions::IMPLICIT_SOME);
        // a mesh table's series are in the parameters by now
        let flat = Preset {
            mesh_table: None,
            ..self.clone()
        };
        let body = ron::ser::to_string_pretty(&flat, cfg).expect("a preset always serializes");
        // (a title of several lines would end the comment and become RON)
        let heading: Vec<&str> = self.title.lines().collect();
        format!(
            "// {}\n// Angles are in units of pi; parameters left out are Table 1's.\n{body}\n",
            heading.join(" ")
        )
    }
}

/// The embedded presets: (name, RON text), sorted by name.
pub fn embedded() -> &'static [(&'static str, &'static str)] {
    EMBEDDED
}

/// RON files in a folder (the explorer lists `./presets`), sorted by name,
/// each parsed or with its error.
pub fn files_in(dir: &Path) -> Vec<(String, Result<Preset, PresetError>)> {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut out: Vec<_> = rd
        .filter_map(|e| {
            let p = e.ok()?.path();
            if p.extension()? != "ron" {
                return None;
            }
            let origin = p.display().to_string();
            Some((
                p.file_stem()?.to_string_lossy().into_owned(),
                read::read_text(&p, &origin, crate::input::Kind::Preset)
                    .and_then(|t| Preset::parse(&t, &origin)),
            ))
        })
        .collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_embedded_preset_parses_and_validates() {
        assert_eq!(embedded().len(), 51);
        for (name, text) in embedded() {
            let p = Preset::parse(text, name).unwrap_or_else(|e| panic!("{e}"));
            assert!(!p.title.is_empty(), "{name} has no title");
        }
    }

    #[test]
    fn a_saved_preset_reads_back_identically() {
        let (_, p) = Preset::load("fig12b").unwrap();
        let back = Preset::parse(&p.to_ron(), "saved").unwrap();
        assert_eq!(p, back);
        assert!(back.compare_ltv);
        // with a gear section: it and the parameters it decides agree
        let (_, g) = Preset::load("automotive-heavy").unwrap();
        let back = Preset::parse(&g.to_ron(), "saved").unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(g, back);
        assert!(back.gear.is_some() && (back.params.tp - 2.0).abs() < 0.01);
        // a title of two lines (found by fuzzing: its second line became RON)
        let two = Preset {
            title: "first\n(second".into(),
            ..p
        };
        assert_eq!(Preset::parse(&two.to_ron(), "saved"), Ok(two));
    }

    #[test]
    fn validation_errors_point_at_the_field() {
        let text = "(\n  title: \"x\",\n  params: (\n    rk: -1.0,\n  ),\n)\n";
        let e = Preset::parse(text, "f.ron").unwrap_err();
        assert_eq!(e.to_string(), "f.ron:4:9: rk = -1: must be > 0");
    }
}
