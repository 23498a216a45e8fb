//! What made an output: program, preset, every parameter, the sweep's
//! settings (grid, method, tolerances). JSON documents carry it as `meta`;
//! CSV carries it, when asked, as leading `# key: value` lines, which
//! `pandas.read_csv(f, comment="#")`, `numpy.loadtxt` and gnuplot skip.

use crate::model::Params;
use crate::sweep::SweepSettings;
use serde::Serialize;
use serde_json::Value;

#[derive(Clone, Debug, Serialize)]
pub struct Meta {
    /// `hypoid 0.1.0`.
    pub program: String,
    /// The preset's name or path, as given.
    pub preset: String,
    pub title: String,
    pub params: Params,
    pub settings: SweepSettings,
    /// What else the command was asked (the continuation's range, say).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub extra: Option<Value>,
}

impl Meta {
    pub fn new(preset: &str, title: &str, params: &Params, settings: &SweepSettings) -> Meta {
        Meta {
            program: format!("hypoid {}", env!("CARGO_PKG_VERSION")),
            preset: preset.into(),
            title: title.into(),
            params: params.clone(),
            settings: settings.clone(),
            extra: None,
        }
    }

    /// `# key: value` lines, one per field, values as JSON where not text.
    pub fn csv_lines(&self) -> String {
        let one_line = |s: &str| s.replace(|c: char| c.is_control(), " ");
        let json = |v: Value| v.to_string();
        let mut out = format!(
            "# program: {}\n# preset: {}\n# title: {}\n# params: {}\n# settings: {}\n",
            self.program,
            one_line(&self.preset),
            one_line(&self.title),
            json(serde_json::to_value(&self.params).expect("parameters serialize")),
            json(serde_json::to_value(&self.settings).expect("settings serialize")),
        );
        if let Some(e) = &self.extra {
            out += &format!("# extra: {e}\n");
        }
        out
    }

    /// A JSON document, the one shape of every command's:
    /// `{"meta": …, "points": [rows]}`, pretty, with a line end. The rows
    /// are written as they serialize, with no tree of values between (a
    /// trace's may be millions).
    pub fn document(&self, points: impl Serialize) -> String {
        #[derive(Serialize)]
        struct Document<'a, P> {
            meta: &'a Meta,
            points: P,
        }
        let doc = Document { meta: self, points };
        let mut s = serde_json::to_string_pretty(&doc).expect("a document serializes");
        s.push('\n');
        s
    }
}
