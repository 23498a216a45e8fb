//! `figure --waterfall`: what the paper says fig05d does (a period doubling
//! near ω 1.46, chaos in parts of 1.6–2.0), a linear oscillator's closed
//! form, the hand conversion to pinion rpm, the painted cells against the
//! plotted data, and the waterfall's flags refused elsewhere.

use crate::util::run::{hypoid, scratch};
use std::collections::BTreeMap;
use std::path::Path;

/// A CSV's rows as maps from its header's names.
fn csv(path: &Path) -> Vec<BTreeMap<String, String>> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    lines
        .map(|l| {
            head.iter()
                .map(|h| (*h).to_string())
                .zip(l.split(',').map(str::to_string))
                .collect()
        })
        .collect()
}

fn f(row: &BTreeMap<String, String>, k: &str) -> f64 {
    row[k].parse().unwrap()
}

/// The figure of `args` as SVG, its data in the folder; the cells' rows.
fn drawn(name: &str, args: &[&str]) -> (std::path::PathBuf, Vec<BTreeMap<String, String>>) {
    let d = scratch(name);
    let out = d.join("w.svg");
    let data = d.join("data");
    let mut all = vec!["figure", "--waterfall", "-o", out.to_str().unwrap()];
    all.extend(["--data", data.to_str().unwrap()]);
    all.extend(args);
    let (code, _, err) = hypoid(&all);
    assert_eq!(code, 0, "{err}");
    let cells = csv(&data.join("cells.csv"));
    (d, cells)
}

#[test]
fn fig05d_paints_half_orders_where_it_doubles_its_period_and_a_floor_where_chaotic() {
    let (_, cells) = drawn("fig05d", &["--preset", "fig05d"]);
    let at = |w: f64| -> Vec<&BTreeMap<String, String>> {
        cells
            .iter()
            .filter(|c| (f(c, "omega") - w).abs() < 1e-9)
            .collect()
    };
    // the paper: period 2 near ω 1.46, so order 0.5 is a line well above
    // the −80 dB floor; at 1.2, period 1, there is none
    let half = at(1.46)
        .into_iter()
        .find(|c| f(c, "order") == 0.5)
        .expect("a cell at order 0.5 at ω 1.46");
    assert!(f(half, "db") > -60.0, "{half:?}");
    let single = at(1.2);
    assert!(!single.is_empty());
    assert!(
        single.iter().all(|c| f(c, "order").fract() == 0.0),
        "{single:?}"
    );
    // a chaotic point's 32-period window: lines every 1/32 order, each cell
    // 1/32 tall, more than half of the 6 × 32 above the floor somewhere in
    // 1.6–2.0
    let broad = (160..=200)
        .map(|k| at(f64::from(k) / 100.0))
        .max_by_key(Vec::len)
        .unwrap();
    assert!(broad.len() > 96, "{} cells", broad.len());
    for c in &broad {
        let tall = f(c, "y1") - f(c, "y0");
        assert!(
            (tall - 1.0 / 32.0).abs() < 1e-9 || f(c, "y1") == 6.0,
            "{c:?}"
        );
    }
}

#[test]
fn a_linear_oscillator_is_one_line_at_order_one_at_its_closed_form_level() {
    let d = scratch("lti");
    let preset = d.join("lti.ron");
    std::fs::write(
        &preset,
        "(\n    title: \"LTI oscillator\",\n    params: (model: ltv, k1a: 0.0, lambda_pa: 0.0, lambda_ga: 0.0),\n    grid: (from: 0.5, to: 1.5, step: 0.05),\n)\n",
    )
    .unwrap();
    let (_, cells) = drawn("lti-fig", &["--preset", preset.to_str().unwrap()]);
    // p'' + 2ζp' + p = ea ω² cos ωt: |F| = |p + 2ζp'| =
    // ω² ea √(1 + (2ζω)²) / √((1 − ω²)² + (2ζω)²); the other orders are
    // nothing (far under −80 dB)
    let zeta = 0.05;
    let force = |w: f64| {
        let c = 2.0 * zeta * w;
        w * w * (1.0 + c * c).sqrt() / ((1.0 - w * w).powi(2) + c * c).sqrt()
    };
    let omegas: Vec<f64> = (0..=20).map(|k| 0.5 + 0.05 * f64::from(k)).collect();
    let max = omegas.iter().map(|&w| force(w)).fold(0.0, f64::max);
    assert_eq!(cells.len(), omegas.len(), "{cells:?}");
    for c in &cells {
        assert_eq!(f(c, "order"), 1.0, "{c:?}");
        let w = f(c, "omega");
        let want = 20.0 * (force(w) / max).log10();
        assert!(
            (f(c, "db") - want).abs() < 1e-3,
            "ω {w}: {c:?} against {want} dB"
        );
    }
}

#[test]
fn in_si_the_speed_is_the_hand_conversion_to_pinion_rpm() {
    // automotive-light by hand, as the waterfall's SI test: ωn = √(k1m/m),
    // m = 1/(λp²/Ip + λg²/Ig), a mesh cycle per pinion tooth (11)
    let m = 1.0 / (0.025f64.powi(2) / 0.002 + 0.1f64.powi(2) / 0.08);
    let wn = (3.0e8 / m).sqrt();
    let rpm = |w: f64| 60.0 * w * wn / (2.0 * std::f64::consts::PI) / 11.0;
    let args = [
        "--preset",
        "automotive-light",
        "--from",
        "0.5",
        "--to",
        "0.6",
    ];
    let (d, cells) = drawn(
        "si",
        &[&args[..], &["--units", "si", "--step", "0.05"]].concat(),
    );
    assert!(!cells.is_empty());
    for c in &cells {
        let (x, x0, x1) = (f(c, "pinion_rpm"), f(c, "x0"), f(c, "x1"));
        let w = [0.5, 0.55, 0.6]
            .into_iter()
            .find(|&w| (rpm(w) - x).abs() < 1e-6 * x)
            .unwrap_or_else(|| panic!("{x} rpm is none of the grid's"));
        assert!((x0 - rpm(w - 0.025)).abs() < 1e-6 * x0, "{c:?}");
        assert!((x1 - rpm(w + 0.025)).abs() < 1e-6 * x1, "{c:?}");
        assert!(c.contains_key("amplitude_n"));
    }
    let svg = std::fs::read_to_string(d.join("w.svg")).unwrap();
    assert!(svg.contains("pinion speed [rpm]"));
    assert!(svg.contains(" N)"), "the colour bar names newtons");
}

/// Every rectangle's fill in the SVG.
fn fills(svg: &str) -> Vec<String> {
    let doc = roxmltree::Document::parse(svg).expect("well-formed SVG");
    doc.descendants()
        .filter(|n| n.tag_name().name() == "rect")
        .filter_map(|n| n.attribute("fill"))
        .map(str::to_ascii_lowercase)
        .collect()
}

#[test]
fn the_svg_paints_every_plotted_cell_and_its_title_names_signal_and_sweep() {
    let args = ["--preset", "fig05d", "--from", "1.4", "--to", "1.7"];
    let (d, cells) = drawn(
        "svg",
        &[&args[..], &["--signal", "p", "--direction", "down"]].concat(),
    );
    let svg = std::fs::read_to_string(d.join("w.svg")).unwrap();
    let painted = fills(&svg);
    let mut want: BTreeMap<String, usize> = BTreeMap::new();
    for c in &cells {
        *want.entry(c["colour"].clone()).or_default() += 1;
    }
    // each cell's colour is painted at least as often as it is plotted
    // (the colour bar's slices may share one)
    for (colour, n) in &want {
        let got = painted.iter().filter(|p| *p == colour).count();
        assert!(got >= *n, "{colour}: {got} painted, {n} plotted");
    }
    assert!(svg.contains("transmission error p") && svg.contains("down sweep"));
    assert!(svg.contains("Fig. 5(d)"));
    // the script beside the data draws the boxes and the colour bar
    let script = d.join("data").join("figure.py");
    let text = std::fs::read_to_string(&script).unwrap();
    assert!(text.contains("boxes(ax, \"cells\")") && text.contains("colour_bar(ax,"));
    match std::process::Command::new("python3")
        .args(["-m", "py_compile", script.to_str().unwrap()])
        .status()
    {
        Ok(st) => assert!(st.success(), "figure.py does not compile"),
        Err(e) => eprintln!("python3 not found ({e}): figure.py not compiled"),
    }
}

#[test]
fn each_format_is_written_whole_and_valid() {
    let d = scratch("formats");
    for (ext, magic) in [
        ("png", &b"\x89PNG\r\n\x1a\n"[..]),
        ("pdf", b"%PDF-"),
        ("svg", b"<svg"),
    ] {
        let out = d.join(format!("w.{ext}"));
        let (code, _, err) = hypoid(&[
            "figure",
            "--preset",
            "fig05d",
            "--waterfall",
            "--from",
            "1.4",
            "--to",
            "1.5",
            "-o",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
        let bytes = std::fs::read(&out).unwrap();
        assert!(bytes.starts_with(magic), "{ext}");
    }
    // nothing but the three files: no temporary left beside them
    let names: Vec<String> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 3, "{names:?}");
}

#[test]
fn the_waterfalls_flags_elsewhere_and_bad_values_exit_2_naming_the_flag() {
    let d = scratch("refused");
    let out = d.join("w.svg");
    let o = out.to_str().unwrap();
    let cases: [(&[&str], &str); 9] = [
        (&["--direction", "down"], "--direction down"),
        (&["--signal", "p"], "--signal p"),
        (&["--orders", "3"], "--orders 3"),
        (&["--trace", "1.0", "--signal", "p"], "--signal p"),
        (
            &["--waterfall", "--map", "rk=0.5:1:0.5"],
            "one figure at a time",
        ),
        (&["--waterfall", "--direction", "both"], "--direction both"),
        (&["--waterfall", "--orders", "41"], "--orders"),
        (&["--waterfall", "--units", "si"], "si"),
        (&["--waterfall", "--legend", "none"], "--legend"),
    ];
    for (args, named) in cases {
        let mut all = vec!["figure", "--preset", "fig05d", "-o", o];
        all.extend(args);
        let (code, _, err) = hypoid(&all);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(named), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} wrote a file");
    }
}
