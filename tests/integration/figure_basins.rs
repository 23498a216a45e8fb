//! `figure --basins` and `figure --stability`, each against a second
//! source: the sweeps' steady states, the issue's numbers, the core's
//! `stability`; and the flags refused where no initial states are followed.

use crate::util::run::{hypoid, scratch};
use hypoid_core::basin::{BasinSettings, stability};
use hypoid_core::{
    ContinuationSettings, Family, Grid, Preset, SweepSettings, branches_complete, collect_both,
};
use std::collections::BTreeSet;
use std::ops::ControlFlow;

fn num(n: roxmltree::Node, a: &str) -> f64 {
    n.attribute(a)
        .and_then(|v| v.parse().ok())
        .unwrap_or(f64::NAN)
}

fn settings(p: &Preset) -> SweepSettings {
    SweepSettings {
        grid: p.grid,
        ..SweepSettings::default()
    }
}

#[test]
fn the_basin_map_has_a_colour_per_attractor_a_legend_entry_each_and_rings_at_the_orbits() {
    let d = scratch("map");
    let out = d.join("b.svg");
    let (code, _, err) = hypoid(&[
        "figure",
        "--preset",
        "fig03",
        "--basins",
        "0.85",
        "--p",
        "-2:8:0.25",
        "--v",
        "-6:6:0.25",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("well-formed SVG");
    let els: Vec<roxmltree::Node> = doc
        .descendants()
        .filter(roxmltree::Node::is_element)
        .collect();
    let texts: Vec<String> = els
        .iter()
        .filter(|n| n.tag_name().name() == "text")
        .map(|n| n.text().unwrap_or("").trim().to_string())
        .collect();
    // the issue's two stable orbits and the saddle between them, named
    for f in ["2.787", "0.883"] {
        let entry = texts
            .iter()
            .find(|t| t.starts_with('#') && t.contains(&format!("F RMS {f}")))
            .unwrap_or_else(|| panic!("no legend entry of F RMS {f}: {texts:?}"));
        assert!(
            entry.contains("period 1") && entry.contains(" ± "),
            "{entry}"
        );
    }
    assert!(
        texts
            .iter()
            .any(|t| t.contains("double-sided, F RMS 2.787"))
    );
    assert!(
        texts
            .iter()
            .any(|t| t.contains("single-sided, F RMS 0.883"))
    );
    assert!(
        texts
            .iter()
            .any(|t| t.starts_with("saddle") && t.contains("F RMS 1.429"))
    );
    // the cells: every rectangle but the white page; two colour classes, one
    // per attractor, the legend's swatches the same two colours
    let rects: Vec<(f64, f64, f64, f64, &str)> = els
        .iter()
        .filter(|n| n.tag_name().name() == "rect")
        .filter_map(|n| {
            let fill = n.attribute("fill")?;
            (fill != "#FFFFFF").then(|| {
                (
                    num(*n, "x"),
                    num(*n, "y"),
                    num(*n, "width"),
                    num(*n, "height"),
                    fill,
                )
            })
        })
        .filter(|r| r.4 != "none" && r.4 != "#000000")
        .collect();
    let fills: BTreeSet<&str> = rects.iter().map(|r| r.4).collect();
    let swatches: BTreeSet<&str> = els
        .iter()
        .filter(|n| n.tag_name().name() == "circle" && num(**n, "r") == 5.0)
        .filter_map(|n| n.attribute("fill"))
        .filter(|f| *f != "none")
        .collect();
    assert_eq!(fills.len(), 2, "{fills:?}");
    assert_eq!(fills, swatches);
    // the cells fill the axes: p −2.125 … 8.125, v −6.125 … 6.125
    let left = rects.iter().map(|r| r.0).fold(f64::INFINITY, f64::min);
    let right = rects.iter().map(|r| r.0 + r.2).fold(0.0, f64::max);
    let top = rects.iter().map(|r| r.1).fold(f64::INFINITY, f64::min);
    let bottom = rects.iter().map(|r| r.1 + r.3).fold(0.0, f64::max);
    let at = |p: f64, v: f64| {
        (
            left + (p + 2.125) / 10.25 * (right - left),
            bottom - (v + 6.125) / 12.25 * (bottom - top),
        )
    };
    let rings: Vec<(f64, f64)> = els
        .iter()
        .filter(|n| n.tag_name().name() == "circle" && n.attribute("stroke") == Some("#000000"))
        .map(|n| (num(*n, "cx"), num(*n, "cy")))
        .collect();
    // the second source: the sweeps end on the two orbits at ω = 0.85
    let (_, p) = Preset::load("fig03").unwrap();
    let (up, down) = collect_both(&p.params, &settings(&p));
    let at_085: Vec<[f64; 2]> = up
        .iter()
        .chain(&down)
        .filter(|q| (q.omega - 0.85).abs() < 1e-9)
        .map(|q| [q.end.p, q.end.v])
        .collect();
    assert_eq!(at_085.len(), 2);
    for x in at_085 {
        let (px, py) = at(x[0], x[1]);
        assert!(
            rings
                .iter()
                .any(|r| (r.0 - px).abs() <= 2.0 && (r.1 - py).abs() <= 2.0),
            "no ring at the orbit {x:?} (pixel {px:.1}, {py:.1}): {rings:?}"
        );
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn the_stability_figure_draws_a_curve_per_attractor_at_the_cores_fractions() {
    let d = scratch("stability");
    let (out, data) = (d.join("s.svg"), d.join("data"));
    let (code, _, err) = hypoid(&[
        "figure",
        "--preset",
        "fig03",
        "--stability",
        "--from",
        "0.8",
        "--to",
        "0.9",
        "--step",
        "0.05",
        "--samples",
        "120",
        "--seed",
        "7",
        "--p",
        "-2:8:0.1",
        "--v",
        "-6:6:0.1",
        "--data",
        data.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    // the second path: the core's stability, branches as `continue` finds them
    let (_, p) = Preset::load("fig03").unwrap();
    let mut s = settings(&p);
    (s.grid.from, s.grid.to, s.grid.step) = (0.8, 0.9, 0.05);
    let cs = ContinuationSettings {
        from: 0.8,
        to: 0.9,
        tol: s.tol,
        ..ContinuationSettings::default()
    };
    let (branches, _) = branches_complete(&Family::in_omega(&p.params, cs), &s, &|| false);
    let bs = BasinSettings {
        sweep: s.clone(),
        ..BasinSettings::default()
    };
    let g = |from: f64, to: f64| Grid {
        from,
        to,
        step: 0.1,
    };
    let rows = stability(
        &p.params,
        &bs,
        &[0.8, 0.85, 0.9],
        (g(-2.0, 8.0), g(-6.0, 6.0)),
        (120, 7),
        (&branches, &cs),
        &|| false,
        &mut |_| ControlFlow::Continue(()),
    );
    assert!(rows.iter().filter(|r| r.omega == 0.85).count() >= 2);
    // every curve's points, from its data file
    let mut curves: Vec<Vec<(f64, f64)>> = Vec::new();
    for i in 0.. {
        let Ok(csv) = std::fs::read_to_string(data.join(format!("curve-{i}.csv"))) else {
            break;
        };
        curves.push(
            csv.lines()
                .skip(1)
                .map(|l| {
                    let c: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
                    (c[1], c[2])
                })
                .collect(),
        );
    }
    // each attractor's fraction is a point of one curve at its ω, and no
    // curve has two points at one ω
    for r in &rows {
        let on: Vec<usize> = (0..curves.len())
            .filter(|&i| curves[i].contains(&(r.omega, r.attractor.fraction)))
            .collect();
        assert_eq!(
            on.len(),
            1,
            "ω {} f {}: {on:?}",
            r.omega,
            r.attractor.fraction
        );
    }
    let points: usize = curves.iter().map(Vec::len).sum();
    assert_eq!(points, rows.len(), "{curves:?}");
    for c in &curves {
        let ws: BTreeSet<u64> = c.iter().map(|p| p.0.to_bits()).collect();
        assert_eq!(ws.len(), c.len(), "{c:?}");
    }
    // and the SVG draws each curve in a colour of its own
    let text = std::fs::read_to_string(&out).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let strokes: BTreeSet<&str> = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "polyline")
        .filter_map(|n| n.attribute("stroke"))
        .filter(|s| *s != "#000000")
        .collect();
    assert!(strokes.len() >= curves.len(), "{strokes:?}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn box_and_sample_flags_are_refused_where_the_figure_takes_none() {
    let d = scratch("refuse");
    let out = d.join("x.svg");
    let o = out.to_str().unwrap();
    for (args, says) in [
        (
            vec!["--p", "-2:8:0.1"],
            "--p with a response: only --basins and --stability follow initial states",
        ),
        (
            vec!["--trace", "0.85", "--threads", "2"],
            "--threads 2 with --trace: only --basins and --stability",
        ),
        (
            vec!["--basins", "0.85", "--samples", "10"],
            "--samples 10 with --basins: the basin map is of the --p × --v grid's nodes",
        ),
        (
            vec!["--orbits", "--seed", "3"],
            "--seed 3 with --orbits: only --stability draws random initial states",
        ),
        (
            vec!["--basins", "0.85", "--stability"],
            "--basins with --stability: one figure at a time",
        ),
        (vec!["--basins", "-1"], "--basins -1: ω must be > 0"),
        (
            vec!["--stability", "--metric", "f_max"],
            "--metric f_max with --stability",
        ),
    ] {
        let mut all = vec!["figure", "--preset", "fig03", "-o", o];
        all.extend(args.iter().copied());
        let (code, _, err) = hypoid(&all);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} wrote a figure");
    }
    let _ = std::fs::remove_dir_all(&d);
}
