//! `hypoid figure`'s options for a paper: PDF, --dpi, --font-size,
//! --metric, --units, --data; and requests it refuses (two modes at once,
//! an option the mode ignores, bad values), each with exit code 2 and the
//! flag named.

use crate::util::run;
use run::{hypoid, scratch};

use std::path::Path;

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn figure(args: &[&str], out: &Path) {
    let mut all = vec!["figure"];
    all.extend_from_slice(args);
    all.extend(["-o", s(out)]);
    let (code, _, err) = hypoid(&all);
    assert_eq!(code, 0, "{args:?}: {err}");
}

/// Checks the PDF's object structure: the header, a cross-reference table
/// whose every offset starts its object, a trailer naming the catalog, and
/// the offset of the table after `startxref`. The content stream's text.
fn pdf_text(bytes: &[u8]) -> String {
    assert!(bytes.starts_with(b"%PDF-"), "a PDF header");
    // offsets are bytes: the header's comment has bytes above 127
    let at = |off: usize, s: &str| {
        bytes
            .get(off..)
            .is_some_and(|b| b.starts_with(s.as_bytes()))
    };
    let text = String::from_utf8_lossy(bytes).into_owned();
    let start: usize = text
        .rsplit("startxref")
        .next()
        .and_then(|t| t.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .expect("startxref and its offset");
    assert!(at(start, "xref"), "startxref points at the table");
    let table = String::from_utf8_lossy(&bytes[start..]).into_owned();
    let mut lines = table.lines().skip(1);
    let head = lines.next().unwrap();
    let count: usize = head.split_whitespace().nth(1).unwrap().parse().unwrap();
    assert!(
        count >= 7,
        "catalog, pages, page, two fonts, content: {count}"
    );
    for (id, line) in lines.take(count).enumerate().skip(1) {
        let off: usize = line[..10].parse().unwrap();
        assert!(at(off, &format!("{id} 0 obj")), "object {id} at {off}");
    }
    assert!(table.contains("trailer") && table.contains("/Root 1 0 R"));
    assert!(text.contains("/Type /Catalog") && text.contains("/Type /Page"));
    assert!(
        text.contains("/BaseFont /Helvetica"),
        "the standard font, nothing embedded"
    );
    assert!(!text.contains("/FontFile"));
    text
}

#[test]
fn a_pdf_is_a_page_of_vector_paths_with_its_title_in_helvetica() {
    let d = scratch("pdf");
    let out = d.join("fig03.pdf");
    figure(&["--preset", "fig03"], &out);
    let text = pdf_text(&std::fs::read(&out).unwrap());
    assert!(
        text.contains("(Fig. 3: light load, rk = 1; time histories at "),
        "the title"
    );
    // 800×560 figure pixels at 100 to the inch: 576 × 403.2 pt
    assert!(text.contains("/MediaBox [0 0 576 403.2]"));
    // the sweeps' strokes: the up sweep's colour, as RGB fractions
    assert!(
        text.contains("0.12156863 0.46666667 0.7058824 RG"),
        "the up sweep's colour"
    );
    // --format says it where the name does not; the two must agree
    let other = d.join("figure.out");
    figure(&["--preset", "fig03", "--format", "pdf"], &other);
    pdf_text(&std::fs::read(&other).unwrap());
    let (code, _, err) = hypoid(&[
        "figure", "--preset", "fig03", "--format", "pdf", "-o", "x.svg",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--format pdf") && err.contains("x.svg"),
        "{err}"
    );
    let (code, _, err) = hypoid(&[
        "figure", "--preset", "fig03", "--format", "eps", "-o", "x.eps",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--format") && err.contains("svg, png, pdf"),
        "{err}"
    );
    assert!(!Path::new("x.svg").exists() && !Path::new("x.eps").exists());
}

#[test]
fn dpi_scales_a_png_and_records_its_resolution() {
    let d = scratch("dpi");
    let (lo, hi) = (d.join("lo.png"), d.join("hi.png"));
    figure(&["--preset", "fig03", "--size", "400x280"], &lo);
    figure(
        &["--preset", "fig03", "--size", "400x280", "--dpi", "300"],
        &hi,
    );
    let dims = |p: &Path| {
        let dec = png::Decoder::new(std::fs::File::open(p).unwrap());
        let r = dec.read_info().unwrap();
        let i = r.info();
        (i.width, i.height, i.pixel_dims.map(|d| d.xppu))
    };
    // 300 dpi: 11811 pixels a metre (300 / 0.0254)
    assert_eq!(dims(&lo), (400, 280, Some(3937)));
    assert_eq!(dims(&hi), (1200, 840, Some(11811)));
    // the same figure three times finer: the title's ink three times as tall
    let ink_rows = |p: &Path, band: u32| {
        let img = image::open(p).unwrap().to_rgb8();
        (0..band)
            .filter(|&y| (0..img.width()).any(|x| img.get_pixel(x, y).0.iter().all(|&c| c < 100)))
            .count() as f64
    };
    let ratio = ink_rows(&hi, 90) / ink_rows(&lo, 30);
    assert!((2.5..=3.5).contains(&ratio), "title ink {ratio}× taller");
    for (args, said) in [
        (&["--dpi", "10"][..], "--dpi"),
        (&["--dpi", "many"][..], "--dpi"),
    ] {
        let mut all = vec!["figure", "--preset", "fig03", "-o", "x.png"];
        all.extend_from_slice(args);
        let (code, _, err) = hypoid(&all);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(said), "{err}");
    }
    let (code, _, err) = hypoid(&["figure", "--preset", "fig03", "--dpi", "300", "-o", "x.svg"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--dpi 300: only a PNG has a resolution"),
        "{err}"
    );
}

#[test]
fn font_size_scales_every_text() {
    let d = scratch("font");
    let sizes = |p: &Path| -> Vec<f64> {
        let text = std::fs::read_to_string(p).unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap();
        let mut v: Vec<f64> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.attribute("font-size")?.parse().ok())
            .collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    };
    let (a, b) = (d.join("a.svg"), d.join("b.svg"));
    figure(&["--preset", "fig03"], &a);
    figure(&["--preset", "fig03", "--font-size", "26"], &b);
    let (sa, sb) = (sizes(&a), sizes(&b));
    // ticks 13 → 26: the smallest text (the legend's, 12 → 25) and the largest
    // (the title's, 17 → 30) grow by the same 13 pixels
    assert_eq!(sa.len(), sb.len(), "{sa:?} {sb:?}");
    let grown: Vec<f64> = sa.iter().zip(&sb).map(|(x, y)| (y - x) * 1.24).collect();
    assert!(grown.iter().all(|g| (g - 13.0).abs() < 0.01), "{grown:?}");
    for bad in ["2", "big", "100"] {
        let (code, _, err) = hypoid(&[
            "figure",
            "--preset",
            "fig03",
            "--font-size",
            bad,
            "-o",
            "x.svg",
        ]);
        assert_eq!(code, 2, "{bad}: {err}");
        assert!(
            err.contains("--font-size") && err.contains("6 to 40"),
            "{err}"
        );
    }
}

/// The CSV's rows as fields.
fn rows(path: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

#[test]
fn metric_and_data_write_the_plotted_series_as_the_sweep_computes_them() {
    let d = scratch("data");
    let out = d.join("pmax.svg");
    let dir = d.join("data");
    figure(
        &["--preset", "fig03", "--metric", "p_max", "--data", s(&dir)],
        &out,
    );
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(
        svg.contains("p max [b]"),
        "the metric's label and unit on the y axis"
    );
    // the second source: the sweep's own CSV, its p_max of every solved up point
    let (_, csv, _) = hypoid(&["sweep", "--preset", "fig03", "--direction", "up"]);
    let head: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = head.iter().position(|h| *h == "p_max").unwrap();
    let mut want: Vec<(f64, f64)> = csv
        .lines()
        .skip(1)
        .filter(|l| l.contains(",ok,"))
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (f[0].parse().unwrap(), f[col].parse().unwrap())
        })
        .collect();
    want.sort_by(|a, b| a.0.total_cmp(&b.0));
    let up = rows(&dir.join("up.csv"));
    assert_eq!(up[0], ["omega", "p_max"]);
    assert_eq!(up.len() - 1, want.len());
    for (r, w) in up[1..].iter().zip(&want) {
        let (x, y): (f64, f64) = (r[0].parse().unwrap(), r[1].parse().unwrap());
        assert!(
            (x - w.0).abs() < 1e-9 && (y - w.1).abs() < 1e-6 * w.1.abs().max(1.0),
            "{r:?} vs {w:?}"
        );
    }
    for f in ["down.csv", "up-double.csv", "figure.py"] {
        assert!(dir.join(f).is_file(), "{f}");
    }
    let script = std::fs::read_to_string(dir.join("figure.py")).unwrap();
    for f in std::fs::read_dir(&dir).unwrap() {
        let name = f.unwrap().file_name().into_string().unwrap();
        if let Some(stem) = name.strip_suffix(".csv") {
            assert!(
                script.contains(&format!("\"{stem}\"")),
                "the script draws {name}"
            );
        }
    }
    // valid Python (compiled, not run: matplotlib is not needed here)
    let ok = std::process::Command::new("python3")
        .args(["-m", "py_compile", s(&dir.join("figure.py"))])
        .status();
    match ok {
        Ok(st) => assert!(st.success(), "figure.py does not compile"),
        Err(e) => eprintln!("python3 not found ({e}): figure.py not compiled"),
    }
    // every mode writes its data: the branches with their runs and letters
    let bdir = d.join("branches");
    figure(
        &["--preset", "fig05d", "--branches", "--data", s(&bdir)],
        &d.join("b.png"),
    );
    let unstable = rows(&bdir.join("branches-unstable.csv"));
    assert_eq!(unstable[0], ["run", "omega", "f_rms"]);
    let events = rows(&bdir.join("events.csv"));
    assert!(
        events[1..]
            .iter()
            .all(|r| ["F", "D", "G", "B", "N"].contains(&r[2].as_str()))
    );
    let tdir = d.join("trace");
    figure(
        &["--preset", "fig03", "--trace", "0.8", "--data", s(&tdir)],
        &d.join("t.svg"),
    );
    assert!(rows(&tdir.join("history.csv")).len() > 100);
    // a file where the directory should be
    let file = d.join("plain");
    std::fs::write(&file, "x").unwrap();
    let (code, _, err) = hypoid(&[
        "figure",
        "--preset",
        "fig03",
        "--data",
        s(&file),
        "-o",
        s(&d.join("z.svg")),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--data") && err.contains("not a directory"),
        "{err}"
    );
    assert!(!d.join("z.svg").exists(), "nothing written");
    for bad in ["f_rmz", "omega"] {
        let (code, _, err) = hypoid(&[
            "figure", "--preset", "fig03", "--metric", bad, "-o", "x.svg",
        ]);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains("--metric") && err.contains("p_max"), "{err}");
    }
}

#[test]
fn units_si_draws_a_gear_preset_in_rpm_and_newtons_or_micrometres() {
    let d = scratch("units");
    let texts = |p: &Path| -> Vec<String> {
        let text = std::fs::read_to_string(p).unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap();
        doc.descendants()
            .filter(|n| n.has_tag_name("text"))
            .map(|n| n.text().unwrap_or("").trim().to_string())
            .collect()
    };
    let (model, si, um) = (d.join("m.svg"), d.join("si.svg"), d.join("um.svg"));
    figure(&["--preset", "automotive-light"], &model);
    figure(&["--preset", "automotive-light", "--units", "si"], &si);
    figure(
        &[
            "--preset",
            "automotive-light",
            "--units",
            "si",
            "--metric",
            "p_max",
        ],
        &um,
    );
    assert!(texts(&model).iter().any(|t| t.starts_with("ω (excitation")));
    assert!(texts(&model).iter().any(|t| t == "F rms [k·b]"));
    assert!(texts(&si).iter().any(|t| t == "pinion speed [rpm]"));
    assert!(texts(&si).iter().any(|t| t == "F rms [N]"));
    assert!(texts(&um).iter().any(|t| t == "p max [µm]"));
    let (code, _, err) = hypoid(&[
        "figure", "--preset", "fig03", "--units", "si", "-o", "x.svg",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--units si") && err.contains("gear section"),
        "{err}"
    );
    let (code, _, err) = hypoid(&[
        "figure", "--preset", "fig03", "--units", "imperial", "-o", "x.svg",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--units"), "{err}");
}

#[test]
fn two_modes_or_an_option_the_mode_ignores_are_refused() {
    for (args, said) in [
        (
            &["--trace", "1", "--orbits"][..],
            "--trace with --orbits: one figure at a time",
        ),
        (
            &["--orbits", "--map", "rk=0.5:1:0.5"][..],
            "--orbits with --map",
        ),
        (&["--branches", "--orbits"][..], "--branches with --orbits"),
        (
            &["--branches", "--trace", "1"][..],
            "--branches with --trace",
        ),
        (
            &["--metric", "p_max", "--orbits"][..],
            "--metric p_max with --orbits",
        ),
        (
            &["--units", "si", "--trace", "1"][..],
            "--units si with --trace",
        ),
        (
            &["--legend", "top-left", "--map", "rk=0.5:1:0.5"][..],
            "--legend with --map",
        ),
        (&["--legend", "middle"][..], "--legend"),
        (
            &["--trace", "1", "--step", "0.1"][..],
            "--step 0.1 with --trace",
        ),
    ] {
        let mut all = vec!["figure", "--preset", "automotive-light", "-o", "x.svg"];
        all.extend_from_slice(args);
        let (code, _, err) = hypoid(&all);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(said), "{args:?}: {err}");
    }
    let (code, _, err) = hypoid(&["figure", "fig05", "--trace", "1", "-o", "x.svg"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("a paper figure with --trace"), "{err}");
    assert!(!Path::new("x.svg").exists());
}
