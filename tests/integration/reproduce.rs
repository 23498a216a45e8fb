//! `hypoid reproduce`: the report of Fig. 12 (and Fig. 3's time histories)
//! read back, its numbers checked against reasons of their own: the paper's
//! word that asymmetry alone gives no jump, the closed-form resonance of the
//! linear model, and the same sweeps recomputed through the core.

use hypoid_core::map::differ;
use hypoid_core::{Preset, SweepSettings, collect_both};
use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_hypoid");

fn hypoid(args: &[&str]) -> (i32, String) {
    let out = Command::new(BIN).args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hypoid-rep-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// The cells of the table row of `preset`, by the header's column names.
fn cell(readme: &str, preset: &str, column: &str) -> String {
    let header = readme
        .lines()
        .find(|l| l.starts_with("| panel |"))
        .expect("a panel table");
    let names: Vec<&str> = header.split('|').map(str::trim).collect();
    let at = names
        .iter()
        .position(|n| *n == column)
        .unwrap_or_else(|| panic!("no column {column}"));
    let row = readme
        .lines()
        .find(|l| l.split('|').nth(2).map(str::trim) == Some(preset))
        .unwrap_or_else(|| panic!("no row for {preset}"));
    row.split('|').nth(at).unwrap().trim().to_string()
}

/// The number after the first `marker` after `from` in the text.
fn number_after(text: &str, from: &str, marker: &str) -> f64 {
    let rest = &text[text.find(from).unwrap_or_else(|| panic!("no {from}"))..];
    let rest = &rest[rest.find(marker).unwrap_or_else(|| panic!("no {marker}")) + marker.len()..];
    let num: String = rest
        .chars()
        .take_while(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '+'))
        .collect();
    num.parse()
        .unwrap_or_else(|_| panic!("`{num}` after {marker}"))
}

fn svg_texts(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("the SVG is well-formed XML");
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or("").trim().to_string())
        .collect()
}

#[test]
fn the_fig12_report_measures_what_the_paper_and_the_linear_model_say() {
    let dir = scratch("fig12");
    let (code, err) = hypoid(&[
        "reproduce",
        "--only",
        "fig12,fig03",
        "-o",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    // one progress line per figure
    assert!(err.lines().any(|l| l.starts_with("fig12:")), "{err}");
    assert!(err.lines().any(|l| l.starts_with("fig03:")), "{err}");
    let readme = std::fs::read_to_string(dir.join("README.md")).unwrap();
    for p in ["fig12a", "fig12b", "fig12c", "fig12d", "fig12e", "fig12f"] {
        assert!(readme.contains(p), "{p} not named");
        assert!(readme.contains(&format!("hypoid sweep --preset {p} -f table")));
    }
    assert!(readme.contains("hypoid continue --preset fig12b --ends-only -f table"));
    let sections: Vec<&str> = readme.lines().filter(|l| l.starts_with("## ")).collect();
    assert_eq!(
        sections.len(),
        2,
        "only the figures asked for: {sections:?}"
    );
    assert!(sections[0].starts_with("## Fig. 3:") && sections[1].starts_with("## Fig. 12:"));

    // the paper: asymmetry alone gives no jump, backlash does
    let width = |p| cell(&readme, p, "width").parse::<f64>().unwrap();
    assert_eq!(width("fig12a"), 0.0);
    assert_eq!(width("fig12d"), 0.0);
    assert_eq!(cell(&readme, "fig12a", "fold pairs (width)"), "none");
    assert!(width("fig12b") > 0.1, "backlash gave no multi-valued band");
    // continuation: two S-shaped folds (softening and hardening) at (b)
    let pairs = cell(&readme, "fig12b", "fold pairs (width)");
    assert_eq!(pairs.matches("–").count(), 2, "{pairs}");
    // ... and the width is the differing grid points of the very sweeps,
    // recomputed here through the core, one step (0.01) each
    let (_, p) = Preset::load("fig12b").unwrap();
    let s = SweepSettings {
        grid: p.grid,
        ..SweepSettings::default()
    };
    let (up, down) = collect_both(&p.params, &s);
    let n = up.len();
    let apart = (0..n)
        .filter(|&i| differ(&up[i], &down[n - 1 - i]) == Some(true))
        .count();
    assert!((width("fig12b") - apart as f64 * p.grid.step).abs() < 0.006);

    // the linear model's resonance is at ω = 1 (closed form: the peak of
    // ω²/|1 − ω² + 2iζω| lies at 1/sqrt(1 − 2ζ²) = 1.0025 for ζ = 0.05)
    let claim = &readme[readme
        .find("(b) Backlash lowers the resonance")
        .expect("the claim")..];
    let ltv_at = number_after(claim, "LTV counterpart's", "at ω = ");
    assert!((ltv_at - 1.0).abs() <= 0.02, "LTV peak at ω = {ltv_at}");
    // and backlash softens: 12(b)'s peak lies below it
    let nl_at = number_after(claim, "peak F RMS", "at ω = ");
    assert!(nl_at < ltv_at - 0.05, "{nl_at} vs {ltv_at}");

    // Fig. 3: each time history of the class the paper shows
    for (omega, class) in [
        ("0.5", "no impact"),
        ("1", "single-sided"),
        ("0.8", "double-sided"),
    ] {
        let at = format!("At ω = {omega} the response has {class}");
        let i = readme.find(&at).unwrap_or_else(|| panic!("{at}"));
        let verdict = &readme[i..][readme[i..].find("**So:**").unwrap()..];
        assert!(verdict.starts_with("**So:** holds."), "{at}: {verdict:.40}");
        let texts = svg_texts(&dir.join(format!("fig03-trace-{omega}.svg")));
        assert!(texts.iter().any(|t| t.contains(&format!("ω = {omega}"))));
    }

    // the images: well-formed SVG with every panel's title
    let texts = svg_texts(&dir.join("fig12.svg"));
    for l in ["a", "b", "c", "d", "e", "f"] {
        let title = format!("Fig. 12({l})");
        assert!(texts.iter().any(|t| t.starts_with(&title)), "{title}");
        assert!(readme.contains(&format!("| ({l}) | fig12{l} |")));
    }
    assert!(readme.contains("![fig12](fig12.svg)"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_file_in_the_way_or_an_unknown_figure_is_refused_with_exit_2() {
    let dir = scratch("refuse");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("taken");
    std::fs::write(&file, "x").unwrap();
    let (code, err) = hypoid(&["reproduce", "--only", "fig12", "-o", file.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("not a directory"), "{err}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "x");
    let (code, err) = hypoid(&["reproduce", "--only", "fig11", "-o", dir.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("fig11") && err.contains("fig02") && err.contains("fig12"),
        "{err}"
    );
    assert!(!dir.join("README.md").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
