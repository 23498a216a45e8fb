//! `hypoid figure`: the SVG parsed, the PNG decoded, against the data the
//! same case's sweep gives.

use crate::util::run;
use run::{hypoid, scratch};

use std::path::Path;

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

const UP: &str = "#1F77B4";
const DOWN: &str = "#D62728";

/// Every element's name, stroke and point count; every text.
struct Svg {
    strokes: Vec<(String, String, usize)>,
    texts: Vec<String>,
    width: String,
}

fn parse(text: &str) -> Svg {
    let doc = roxmltree::Document::parse(text).expect("the SVG is well-formed XML");
    let root = doc.root_element();
    let mut strokes = Vec::new();
    let mut texts = Vec::new();
    for n in doc.descendants().filter(roxmltree::Node::is_element) {
        let name = n.tag_name().name().to_string();
        if name == "text" {
            texts.push(n.text().unwrap_or("").trim().to_string());
        }
        if let Some(stroke) = n.attribute("stroke") {
            let points = match name.as_str() {
                "polyline" => n
                    .attribute("points")
                    .map_or(0, |p| p.split_whitespace().count()),
                "line" => 2,
                _ => 0,
            };
            strokes.push((name, stroke.to_string(), points));
        }
    }
    Svg {
        strokes,
        texts,
        width: root.attribute("width").unwrap_or("").into(),
    }
}

#[test]
fn a_response_is_the_up_sweep_solid_the_down_sweep_dashed_with_labelled_axes() {
    let d = scratch("response");
    let out = d.join("fig03.svg");
    let (code, _, err) = hypoid(&["figure", "--preset", "fig03", "-o", s(&out)]);
    assert_eq!(code, 0, "{err}");
    let svg = parse(&std::fs::read_to_string(&out).unwrap());
    // the second source: the same case's sweep, its solved points
    let (_, csv, _) = hypoid(&["sweep", "--preset", "fig03", "--direction", "up"]);
    let solved = csv.lines().skip(1).filter(|l| l.contains(",ok,")).count();
    let up: Vec<usize> = svg
        .strokes
        .iter()
        .filter(|(n, c, _)| n == "polyline" && c == UP)
        .map(|x| x.2)
        .collect();
    assert!(
        up.contains(&solved),
        "one solid polyline through every up point: {up:?} vs {solved}"
    );
    let down: Vec<usize> = svg
        .strokes
        .iter()
        .filter(|(_, c, _)| c == DOWN)
        .map(|x| x.2)
        .collect();
    assert!(
        down.len() > 50,
        "the down sweep is drawn in dashes: {} pieces",
        down.len()
    );
    assert!(down.iter().filter(|&&n| n <= 2).count() > 50);
    let has = |t: &str| svg.texts.iter().any(|x| x.contains(t));
    assert!(
        has("ω (excitation") && has("F rms [k·b]"),
        "{:?}",
        svg.texts
    );
    assert!(has("Fig. 3: light load"), "the preset's title");
    assert!(has("increasing ω") && has("decreasing ω (dashed)") && has("double impact"));
}

#[test]
fn a_paper_figure_has_every_panel_and_a_png_is_drawn_with_the_embedded_font() {
    let d = scratch("grid");
    let out = d.join("fig05.svg");
    let (code, _, err) = hypoid(&["figure", "fig05", "-o", s(&out), "--step", "0.02"]);
    assert_eq!(code, 0, "{err}");
    let svg = parse(&std::fs::read_to_string(&out).unwrap());
    assert_eq!(svg.width, "1600");
    for p in ["(a)", "(b)", "(c)", "(d)"] {
        assert!(
            svg.texts.iter().any(|t| t.contains(&format!("Fig. 5{p}"))),
            "{p}"
        );
    }
    // Fig. 12 draws the LTV counterpart beside each case, as the paper does
    let ltv = d.join("fig12b.svg");
    let (code, _, err) = hypoid(&["figure", "--preset", "fig12b", "-o", s(&ltv)]);
    assert_eq!(code, 0, "{err}");
    let svg12 = parse(&std::fs::read_to_string(&ltv).unwrap());
    assert!(svg12.texts.iter().any(|t| t == "LTV counterpart"));
    assert!(
        !svg.texts.iter().any(|t| t == "LTV counterpart"),
        "not on Fig. 5"
    );
    // with a gear section: the axes in pinion rpm and newtons
    let auto = d.join("auto.svg");
    let (code, _, err) = hypoid(&[
        "figure",
        "--preset",
        "automotive-light",
        "--units",
        "si",
        "-o",
        s(&auto),
    ]);
    assert_eq!(code, 0, "{err}");
    let si = parse(&std::fs::read_to_string(&auto).unwrap());
    assert!(
        si.texts.iter().any(|t| t == "pinion speed [rpm]"),
        "{:?}",
        si.texts
    );
    assert!(si.texts.iter().any(|t| t == "F rms [N]"));
    // ticks at round rpm: 2000 … 18000 on ω 0.2–2 (9946 rpm at ω = 1)
    assert!(si.texts.iter().any(|t| t == "10000"), "{:?}", si.texts);
    let png = d.join("fig03.png");
    let (code, _, err) = hypoid(&[
        "figure",
        "--preset",
        "fig03",
        "-o",
        s(&png),
        "--size",
        "640x400",
    ]);
    assert_eq!(code, 0, "{err}");
    let img = image::open(&png).expect("a PNG").to_rgb8();
    assert_eq!(img.dimensions(), (640, 400));
    // the title's text, set in the embedded font: dark pixels in the top rows
    let dark = (0..640)
        .flat_map(|x| (0..30).map(move |y| (x, y)))
        .filter(|&(x, y)| img.get_pixel(x, y).0.iter().all(|&c| c < 128))
        .count();
    assert!(
        dark > 100,
        "no text drawn in the title band ({dark} dark pixels)"
    );
    // the up sweep's colour is there
    assert!(img.pixels().any(|p| p.0 == [31, 119, 180]));
}

#[test]
fn a_trace_shows_the_contact_surfaces_and_a_map_its_classes() {
    let d = scratch("others");
    let tr = d.join("tr.svg");
    let (code, _, err) = hypoid(&[
        "figure",
        "--preset",
        "fig03",
        "--trace",
        "0.8",
        "-o",
        s(&tr),
    ]);
    assert_eq!(code, 0, "{err}");
    let svg = parse(&std::fs::read_to_string(&tr).unwrap());
    assert!(svg.texts.iter().any(|t| t == "+d (drive flank)"));
    assert!(svg.texts.iter().any(|t| t == "t / T") && svg.texts.iter().any(|t| t == "p′ = dp/dt"));
    // the orbit diagram: fig05d's period doublings fork into several dots
    let orb = d.join("orbits.svg");
    let (code, _, err) = hypoid(&[
        "figure",
        "--preset",
        "fig05d",
        "--orbits",
        "--from",
        "1.3",
        "--to",
        "2",
        "--step",
        "0.02",
        "-o",
        s(&orb),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&orb).unwrap();
    let svg = parse(&text);
    assert!(svg.texts.iter().any(|t| t == "p(kT) (units of b)"));
    // more dots than steady states (36 ω × 2 sweeps): some orbits are not period 1
    assert!(
        text.matches("<circle").count() > 100,
        "{} dots",
        text.matches("<circle").count()
    );
    let map = d.join("map.svg");
    let (code, _, err) = hypoid(&[
        "figure",
        "--preset",
        "fig03",
        "--map",
        "rk=0.5:1.5:0.25",
        "--from",
        "0.5",
        "--to",
        "1.5",
        "--step",
        "0.05",
        "-o",
        s(&map),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&map).unwrap();
    // one filled rectangle per cell (5 rows × 21 frequencies), besides the key's
    let cells = text.matches("<rect").count();
    assert!(cells >= 5 * 21, "{cells} rectangles");
    let svg = parse(&text);
    assert!(svg.texts.iter().any(|t| t == "up ≠ down") && svg.texts.iter().any(|t| t == "double"));
}

#[test]
fn a_bad_figure_request_exits_2() {
    for (args, said) in [
        (
            &["figure", "--preset", "fig03", "-o", "x.txt"][..],
            ".svg, .png or .pdf",
        ),
        (
            &["figure", "fig99", "-o", "x.svg"][..],
            "no figure of that name",
        ),
        (
            &[
                "figure", "--preset", "fig03", "--size", "10x10", "-o", "x.svg",
            ][..],
            "WIDTHxHEIGHT",
        ),
    ] {
        let (code, _, err) = hypoid(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(said), "{args:?}: {err}");
    }
}
