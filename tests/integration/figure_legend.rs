//! `hypoid figure`'s legends and event letters, read back from the SVG: the
//! legend's box covers none of the points and lines drawn before it, it has
//! an entry for every kind of series and marker drawn, and no two event
//! letters share a place.

use crate::util::run;
use run::{hypoid, scratch};

/// What a figure drew before its legend, and the legend itself.
struct Drawn {
    /// Polylines and polygons (data, axes, ticks): their points.
    lines: Vec<(String, Vec<(f64, f64)>)>,
    /// Circles: centre and stroke or fill.
    dots: Vec<(f64, f64)>,
    /// Texts before the legend: position, content, font size.
    texts: Vec<((f64, f64), String, f64)>,
    /// The legend's box: left, top, right, bottom.
    legend: Option<(f64, f64, f64, f64)>,
    /// The texts in the legend.
    entries: Vec<String>,
}

fn f(n: roxmltree::Node, a: &str) -> f64 {
    n.attribute(a)
        .and_then(|v| v.parse().ok())
        .unwrap_or(f64::NAN)
}

fn points(s: &str) -> Vec<(f64, f64)> {
    s.split_whitespace()
        .filter_map(|p| {
            let (x, y) = p.split_once(',')?;
            Some((x.parse().ok()?, y.parse().ok()?))
        })
        .collect()
}

fn read(path: &std::path::Path) -> Drawn {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("well-formed SVG");
    let mut d = Drawn {
        lines: vec![],
        dots: vec![],
        texts: vec![],
        legend: None,
        entries: vec![],
    };
    for n in doc.descendants().filter(roxmltree::Node::is_element) {
        let name = n.tag_name().name();
        // the legend: the outlined white box drawn last of all boxes
        if name == "rect" && n.attribute("fill") == Some("none") {
            let (x, y) = (f(n, "x"), f(n, "y"));
            d.legend = Some((x, y, x + f(n, "width"), y + f(n, "height")));
            continue;
        }
        if let Some(l) = d.legend {
            if name == "text" {
                let (x, y) = (f(n, "x"), f(n, "y"));
                if x >= l.0 && x <= l.2 && y >= l.1 && y <= l.3 {
                    d.entries.push(n.text().unwrap_or("").trim().into());
                }
            }
            continue;
        }
        match name {
            "polyline" | "polygon" => d.lines.push((
                n.attribute("stroke")
                    .or(n.attribute("fill"))
                    .unwrap_or("")
                    .into(),
                points(n.attribute("points").unwrap_or("")),
            )),
            "circle" => d.dots.push((f(n, "cx"), f(n, "cy"))),
            "text" => d.texts.push((
                (f(n, "x"), f(n, "y")),
                n.text().unwrap_or("").trim().into(),
                f(n, "font-size"),
            )),
            _ => {}
        }
    }
    d
}

fn inside((x, y): (f64, f64), l: (f64, f64, f64, f64)) -> bool {
    x > l.0 && x < l.2 && y > l.1 && y < l.3
}

/// Nothing drawn before the legend lies in its box: no point, no dot, no
/// stretch of a line (each segment sampled every half pixel).
fn covers_nothing(d: &Drawn, what: &str) {
    let l = d.legend.unwrap_or_else(|| panic!("{what}: no legend"));
    for &p in &d.dots {
        assert!(
            !inside(p, l),
            "{what}: the legend {l:?} covers the dot {p:?}"
        );
    }
    for (stroke, pts) in &d.lines {
        for w in pts.windows(2) {
            let (a, b) = (w[0], w[1]);
            let n = ((b.0 - a.0).hypot(b.1 - a.1) * 2.0).ceil().max(1.0) as usize;
            for k in 0..=n {
                let t = k as f64 / n as f64;
                let p = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
                assert!(
                    !inside(p, l),
                    "{what}: the legend {l:?} covers a {stroke} line at {p:?}"
                );
            }
        }
    }
    for (p, t, _) in &d.texts {
        assert!(
            !inside(*p, l),
            "{what}: the legend {l:?} covers the text {t:?}"
        );
    }
}

fn svg(args: &[&str], name: &str) -> Drawn {
    let dir = scratch(name);
    let out = dir.join("f.svg");
    let mut all = vec!["figure"];
    all.extend_from_slice(args);
    all.extend(["-o", out.to_str().unwrap()]);
    let (code, _, err) = hypoid(&all);
    assert_eq!(code, 0, "{args:?}: {err}");
    read(&out)
}

#[test]
fn the_orbit_diagrams_legend_keeps_off_the_chaotic_band() {
    let d = svg(&["--preset", "fig05d", "--orbits"], "legend-orbits");
    assert!(d.dots.len() > 500, "{} dots", d.dots.len());
    covers_nothing(&d, "--orbits");
    assert_eq!(d.entries, ["increasing ω", "decreasing ω"]);
}

#[test]
fn the_time_histories_legend_covers_no_part_of_p_of_t() {
    let d = svg(&["--preset", "fig03", "--trace", "0.8"], "legend-trace");
    covers_nothing(&d, "--trace 0.8");
    assert_eq!(d.entries, ["+d (drive flank)", "−d (coast flank)", "p(t)"]);
}

#[test]
fn the_branches_legend_explains_every_line_marker_and_letter_and_no_letters_collide() {
    let d = svg(&["--preset", "fig05d", "--branches"], "legend-branches");
    covers_nothing(&d, "--branches");
    let has = |t: &str| d.entries.iter().any(|e| e == t);
    // the branches' lines: dark grey, solid where stable, dotted where not
    // (dotted: drawn in pieces of two points)
    let grey: Vec<usize> = d
        .lines
        .iter()
        .filter(|(s, _)| s == "#3C3C3C")
        .map(|(_, p)| p.len())
        .collect();
    assert!(grey.iter().any(|&n| n > 2), "a solid run");
    assert!(grey.iter().filter(|&&n| n == 2).count() > 20, "dotted runs");
    assert!(
        has("stable branch") && has("unstable branch (dotted)"),
        "{:?}",
        d.entries
    );
    let letters: Vec<_> = d
        .texts
        .iter()
        .filter(|(_, t, _)| ["F", "D", "G", "B", "N"].contains(&t.as_str()))
        .collect();
    assert!(letters.len() >= 5, "{letters:?}");
    for (name, letter) in [
        ("fold", "F"),
        ("period doubling", "D"),
        ("grazing", "G"),
        ("branch point", "B"),
        ("Neimark–Sacker", "N"),
    ] {
        let drawn = letters.iter().any(|l| l.1 == letter);
        assert_eq!(
            has(name),
            drawn,
            "{letter} drawn: {drawn}, legend {:?}",
            d.entries
        );
    }
    for m in ["increasing ω", "decreasing ω (dashed)", "double impact"] {
        assert!(has(m), "{m}: {:?}", d.entries);
    }
    // letters are centred on their place: two within a letter's size touch
    for (i, a) in letters.iter().enumerate() {
        for b in &letters[i + 1..] {
            let size = a.2.max(b.2);
            let apart = (a.0.0 - b.0.0).abs() >= 0.8 * size || (a.0.1 - b.0.1).abs() >= 0.8 * size;
            assert!(
                apart,
                "{} at {:?} and {} at {:?} overlap",
                a.1, a.0, b.1, b.0
            );
        }
    }
}

#[test]
fn a_legend_goes_where_it_is_asked_or_nowhere() {
    let plot = |d: &Drawn| {
        // the plotting area: the y axis's line and the x axis's
        let xs: Vec<f64> = d
            .lines
            .iter()
            .flat_map(|l| l.1.iter().map(|p| p.0))
            .collect();
        xs.iter().copied().fold(f64::INFINITY, f64::min)
    };
    let tl = svg(&["--preset", "fig03", "--legend", "top-left"], "legend-tl");
    let br = svg(
        &["--preset", "fig03", "--legend", "bottom-right"],
        "legend-br",
    );
    let (a, b) = (tl.legend.unwrap(), br.legend.unwrap());
    assert!(a.0 < 200.0 && a.1 < 100.0, "top-left: {a:?}");
    assert!(b.2 > 600.0 && b.3 > 400.0, "bottom-right: {b:?}");
    assert!(a.0 > plot(&tl), "inside the axes");
    let out = svg(&["--preset", "fig03", "--legend", "outside"], "legend-out");
    let o = out.legend.unwrap();
    let right = out
        .lines
        .iter()
        .flat_map(|l| l.1.iter().map(|p| p.0))
        .fold(0.0f64, f64::max);
    assert!(
        o.0 > right,
        "beside the axes: {o:?}, the axes end at {right}"
    );
    let none = svg(&["--preset", "fig03", "--legend", "none"], "legend-none");
    assert!(none.legend.is_none());
}
