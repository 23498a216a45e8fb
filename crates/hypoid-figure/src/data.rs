//! `--data DIR`: the series a figure plots, one CSV each, beside a short
//! matplotlib script (`figure.py`) that draws the figure again from them.
//! The script needs only matplotlib and Python's own `csv` module.

use hypoid_files::WriteError;
use plotters::style::RGBColor;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// How a series is drawn.
#[derive(Clone, Debug)]
pub enum Look {
    /// A line: width, dash (on, off) or solid. A first column `run` splits
    /// it into pieces.
    Line(RGBColor, f64, Option<(f64, f64)>),
    /// Markers: `o` circle, `^` triangle; filled or outlined.
    Dots(RGBColor, char, bool),
    /// Event letters: columns x, y, letter.
    Letters,
    /// Map cells: columns x, y, colour.
    Cells,
    /// Boxes: columns named x0, x1, y0, y1 and colour (others are data).
    Boxes,
    /// A colour bar of this name beside the axes: columns value, colour,
    /// the scale sampled from its bottom to its top.
    ColourBar(String),
}

#[derive(Clone, Debug)]
pub struct Series {
    /// The CSV's name, without the extension.
    pub name: String,
    pub label: Option<String>,
    pub look: Look,
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Series {
    /// A series of (x, y) points with these column names.
    pub fn xy(
        name: &str,
        label: Option<&str>,
        look: Look,
        header: [&str; 2],
        pts: &[(f64, f64)],
    ) -> Series {
        Series {
            name: name.into(),
            label: label.map(str::to_string),
            look,
            header: header
                .iter()
                .map(std::string::ToString::to_string)
                .collect(),
            rows: pts.iter().map(|&(x, y)| vec![num(x), num(y)]).collect(),
        }
    }
}

/// A number as the CSV writes it: shortest round-trip form.
pub fn num(v: f64) -> String {
    format!("{v}")
}

/// One pair of axes.
#[derive(Clone, Debug, Default)]
pub struct Axes {
    pub title: String,
    pub x: String,
    pub y: String,
    pub series: Vec<Series>,
}

/// A figure's data: its axes in a grid of `cols` columns.
#[derive(Clone, Debug, Default)]
pub struct Sketch {
    pub title: Option<String>,
    pub cols: usize,
    pub axes: Vec<Axes>,
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.into()
    }
}

/// A Python string literal (JSON's escapes are Python's too).
fn py(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_else(|_| "\"\"".into())
}

fn hex(c: RGBColor) -> String {
    format!("\"#{:02x}{:02x}{:02x}\"", c.0, c.1, c.2)
}

const PRELUDE: &str = r#"import csv
import os

import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))


def load(name):
    with open(os.path.join(HERE, name + ".csv"), newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def line(ax, name, **kw):
    head, rows = load(name)
    runs = {}
    for r in rows:
        runs.setdefault(r[0] if head[0] == "run" else "", []).append(r[-2:])
    for piece in runs.values():
        ax.plot([float(r[0]) for r in piece], [float(r[1]) for r in piece], **kw)
        kw.pop("label", None)


def dots(ax, name, **kw):
    _, rows = load(name)
    ax.scatter([float(r[0]) for r in rows], [float(r[1]) for r in rows], **kw)


def letters(ax, name):
    # one letter for an event found twice at one place; letters that would
    # touch are stacked upwards (display pixels)
    _, rows = load(name)
    ax.autoscale_view()
    placed = []
    for x, y, letter in rows:
        x, y = float(x), float(y)
        px, py = ax.transData.transform((x, y))
        if any(p[0] == letter and abs(p[1] - px) <= 3 and abs(p[2] - py) <= 3 for p in placed):
            continue
        ax.plot(x, y, "k.", markersize=4)
        dy = 4
        while any(abs(p[1] - px) < 10 and abs(p[3] - (py + dy)) < 12 for p in placed):
            dy += 12
        placed.append((letter, px, py, py + dy))
        points = 72 / ax.figure.dpi
        ax.annotate(letter, (x, y), xytext=(4 * points, dy * points), textcoords="offset points")


def cells(ax, name):
    _, rows = load(name)
    ax.scatter([float(r[0]) for r in rows], [float(r[1]) for r in rows],
               c=[r[2] for r in rows], marker="s", s=30, linewidths=0)


def boxes(ax, name):
    head, rows = load(name)
    col = {h: i for i, h in enumerate(head)}
    get = lambda r, h: float(r[col[h]])
    ax.bar([get(r, "x0") for r in rows], [get(r, "y1") - get(r, "y0") for r in rows],
           width=[get(r, "x1") - get(r, "x0") for r in rows],
           bottom=[get(r, "y0") for r in rows], align="edge",
           color=[r[col["colour"]] for r in rows], linewidth=0)
    ax.margins(0)


def colour_bar(ax, name, label):
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import ListedColormap, Normalize
    _, rows = load(name)
    v = [float(r[0]) for r in rows]
    scale = ScalarMappable(Normalize(min(v), max(v)), ListedColormap([r[1] for r in rows]))
    ax.figure.colorbar(scale, ax=ax, label=label)

"#;

impl Sketch {
    /// The script that draws the sketch from its CSVs, `w`×`h` pixels at 100 dpi.
    pub fn script(&self, (w, h): (u32, u32)) -> String {
        let cols = self.cols.clamp(1, self.axes.len().max(1));
        let rows = self.axes.len().div_ceil(cols).max(1);
        let mut s = String::from(
            "\"\"\"Draws the figure again from the CSV files beside this script\n(written by `hypoid figure --data`); it needs matplotlib.\"\"\"\n\n",
        );
        s += PRELUDE;
        let _ = writeln!(
            s,
            "fig, grid = plt.subplots({rows}, {cols}, figsize=({:.2}, {:.2}), squeeze=False)",
            f64::from(w) / 100.0,
            f64::from(h) / 100.0
        );
        if let Some(t) = &self.title {
            let _ = writeln!(s, "fig.suptitle({})", py(t));
        }
        for (i, a) in self.axes.iter().enumerate() {
            let _ = writeln!(s, "\nax = grid[{}][{}]", i / cols, i % cols);
            let _ = writeln!(s, "ax.set_title({}, fontsize=10)", py(&a.title));
            let _ = writeln!(s, "ax.set_xlabel({})", py(&a.x));
            let _ = writeln!(s, "ax.set_ylabel({})", py(&a.y));
            for se in &a.series {
                let label = se
                    .label
                    .as_ref()
                    .map_or(String::new(), |l| format!(", label={}", py(l)));
                let n = py(&se.name);
                let _ = match &se.look {
                    Look::Line(c, width, dash) => {
                        let ls = dash.map_or("\"-\"".into(), |(a, b)| format!("(0, ({a}, {b}))"));
                        writeln!(
                            s,
                            "line(ax, {n}, color={}, linewidth={width}, linestyle={ls}{label})",
                            hex(*c)
                        )
                    }
                    Look::Dots(c, m, filled) => {
                        // a cross has no face: its colour is its stroke
                        let colours = match (*m, *filled) {
                            ('x', _) => format!("color={}", hex(*c)),
                            (_, true) => format!("facecolors={0}, edgecolors={0}", hex(*c)),
                            (_, false) => format!("facecolors=\"none\", edgecolors={}", hex(*c)),
                        };
                        writeln!(s, "dots(ax, {n}, marker=\"{m}\", s=12, {colours}{label})")
                    }
                    Look::Letters => writeln!(s, "letters(ax, {n})"),
                    Look::Cells => writeln!(s, "cells(ax, {n})"),
                    Look::Boxes => writeln!(s, "boxes(ax, {n})"),
                    Look::ColourBar(name) => writeln!(s, "colour_bar(ax, {n}, {})", py(name)),
                };
            }
            if a.series.iter().any(|x| x.label.is_some()) {
                s += "ax.legend(loc=\"best\", fontsize=8)\n";
            }
        }
        s += "\nfig.tight_layout()\nfig.savefig(os.path.join(HERE, \"figure.png\"), dpi=200)\n";
        s
    }

    /// Writes every series as `<name>.csv` and the script as `figure.py`
    /// into `dir` (made if missing); the files written.
    pub fn write(&self, dir: &Path, size: (u32, u32)) -> Result<Vec<String>, DataError> {
        if dir.exists() && !dir.is_dir() {
            return Err(DataError::NotADirectory(dir.to_path_buf()));
        }
        std::fs::create_dir_all(dir).map_err(|e| DataError::CannotMake {
            path: dir.to_path_buf(),
            source: e,
        })?;
        let mut files = Vec::new();
        let put =
            |name: &str, text: &str| hypoid_files::atomic_write(&dir.join(name), text.as_bytes());
        for se in self.axes.iter().flat_map(|a| &a.series) {
            let mut text = se
                .header
                .iter()
                .map(|h| csv_field(h))
                .collect::<Vec<_>>()
                .join(",");
            text.push('\n');
            for r in &se.rows {
                text += &r.iter().map(|f| csv_field(f)).collect::<Vec<_>>().join(",");
                text.push('\n');
            }
            let name = format!("{}.csv", se.name);
            put(&name, &text)?;
            files.push(name);
        }
        put("figure.py", &self.script(size))?;
        files.push("figure.py".into());
        Ok(files)
    }
}

/// Why `--data DIR` could not be written.
#[derive(Debug, thiserror::Error)]
pub enum DataError {
    #[error("--data {}: not a directory", .0.display())]
    NotADirectory(PathBuf),
    #[error("--data {}: cannot make the directory: {source}", .path.display())]
    CannotMake {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error(transparent)]
    Write(#[from] WriteError),
}
