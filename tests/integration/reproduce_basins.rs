//! The report's coexistence readings: a band's middle, the double-sided
//! share against a grid's (a second method), the README's section, and the
//! table over every preset for the notes.

use crate::util::run::{hypoid, scratch};
use hypoid::reproduce::basins::{SAMPLES, double_share, middle, readings};
use hypoid::reproduce::measure::{Band, Lean, bands};
use hypoid_core::basin::BasinSettings;
use hypoid_core::basin::Census;
use hypoid_core::map::differ;
use hypoid_core::{Grid, Impact, Preset, SweepSettings, collect_both};

fn settings(p: &Preset) -> SweepSettings {
    SweepSettings {
        grid: p.grid,
        ..SweepSettings::default()
    }
}
#[test]
fn a_bands_middle_is_its_middle_grid_point() {
    let b = |from: f64, points: usize| Band {
        from,
        to: from + (points - 1) as f64 * 0.01,
        points,
        lean: Lean::Softening,
        periods_differ: false,
    };
    let g = Grid {
        from: 0.3,
        to: 1.2,
        step: 0.01,
    };
    // the grid's own decimals: 0.71, not 0.7100000000000001
    assert_eq!(middle(&b(0.65, 13), g), 0.71);
    assert_eq!(middle(&b(0.82, 8), g), 0.85);
    assert_eq!(middle(&b(0.5, 1), g), 0.5);
}

#[test]
fn the_reports_double_sided_share_agrees_with_the_grids_within_three_standard_errors() {
    let (_, p) = Preset::load("fig03").unwrap();
    let s = settings(&p);
    let k = Census::new(&p.params, &s, &|| false);
    let rs = readings(&s, &k);
    assert!(!rs.is_empty(), "fig03 has coexistence bands");
    let bs = BasinSettings {
        sweep: s.clone(),
        threads: 2,
        ..BasinSettings::default()
    };
    let mut double_somewhere = false;
    for r in &rs {
        assert_eq!(r.basins.cells.len(), SAMPLES);
        // the second method: every node of the box's grid
        let mut unheard = |_: &hypoid_core::basin::Basins| std::ops::ControlFlow::Continue(());
        let mut progress = hypoid_core::basin::Progress {
            cancel: &|| false,
            on_batch: &mut unheard,
        };
        let grid = k.basins_at(&bs, (r.omega, k.box_at(r.omega)), None, &mut progress);
        let (fg, seg) = double_share(&grid.attractors, grid.cells.len());
        let (fs, ses) = r.double;
        double_somewhere |= fs > 0.0;
        let tol = 3.0 * ses.hypot(seg);
        assert!(
            (fs - fg).abs() <= tol.max(1.0 / SAMPLES as f64),
            "ω {}: samples {fs} ± {ses}, grid {fg} ± {seg}",
            r.omega
        );
    }
    assert!(double_somewhere, "a double-sided attractor in some band");
}

/// The lead's table: every preset's coexistence bands and the double-sided
/// attractor's share at each band's middle
/// (`cargo test --release --test integration every_preset -- --ignored --nocapture`).
#[test]
#[ignore = "a table for the notes: every preset solved (about a minute)"]
fn every_presets_coexistence_bands_and_double_sided_share() {
    println!("| preset | up ≠ down | middle ω | double-sided share | attractors |");
    println!("|---|---|---|---|---|");
    for (name, _) in hypoid_core::preset::embedded() {
        let (_, p) = Preset::load(name).unwrap();
        let s = settings(&p);
        let k = Census::new(&p.params, &s, &|| false);
        if bands(&k.up, &k.down).is_empty() {
            println!("| {name} | none | | | |");
            continue;
        }
        for r in readings(&s, &k) {
            let attracting: Vec<_> = r
                .basins
                .attractors
                .iter()
                .filter(|a| a.kind.attracts())
                .collect();
            let total: f64 = attracting.iter().map(|a| a.fraction).sum();
            assert!(total <= 1.0 + 1e-12 && r.double.0 <= total + 1e-12);
            let doubles = attracting
                .iter()
                .filter(|a| a.impact == Impact::Double)
                .count();
            let list: Vec<String> = attracting
                .iter()
                .map(|a| {
                    format!(
                        "{} {:.1}%",
                        hypoid::figure::basins::describe(a),
                        100.0 * a.fraction
                    )
                })
                .collect();
            println!(
                "| {name} | {:.2}–{:.2} {} | {:.2} | {} | {} |",
                r.band.from,
                r.band.to,
                r.band.lean.word(),
                r.omega,
                if doubles == 0 {
                    "no double-sided attractor".to_string()
                } else {
                    format!("{:.1} ± {:.1} %", 100.0 * r.double.0, 100.0 * r.double.1)
                },
                list.join("; ")
            );
        }
    }
}

#[test]
fn the_report_reads_every_coexistence_band_of_fig03_and_draws_its_basins() {
    let dir = scratch("report");
    let (code, _, err) = hypoid(&["reproduce", "--only", "fig03", "-o", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let readme = std::fs::read_to_string(dir.join("README.md")).unwrap();
    let at = readme
        .find("### Which response the gear takes where two coexist")
        .expect("the section");
    let section = &readme[at..];
    let section = &section[..section[4..].find("\n### ").map_or(section.len(), |i| i + 4)];
    // one row per band where the sweeps differ, recomputed through the core
    let (_, p) = Preset::load("fig03").unwrap();
    let (up, down) = collect_both(&p.params, &settings(&p));
    let n = up.len();
    let differing: Vec<f64> = (0..n)
        .filter(|&i| differ(&up[i], &down[n - 1 - i]) == Some(true))
        .map(|i| up[i].omega)
        .collect();
    let runs = differing
        .windows(2)
        .filter(|w| w[1] - w[0] > 1.5 * p.grid.step)
        .count()
        + 1;
    let rows = section
        .lines()
        .filter(|l| l.starts_with("| fig03 |"))
        .count();
    assert_eq!(rows, runs, "{section}");
    // the double-sided share is a percentage with its SE, the issue's
    // double-sided orbit (F RMS 2.787) among the attractors at 0.85
    let row = section
        .lines()
        .find(|l| l.starts_with("| fig03 |") && l.contains("| 0.85 |"))
        .expect("a band whose middle is 0.85");
    assert!(
        row.contains("double-sided, F RMS 2.787") && row.contains(" ± "),
        "{row}"
    );
    // the basin map, as `figure --basins` draws it
    assert!(section.contains("![basins at ω = 0.85](fig03-basins-0.85.svg)"));
    let svg = std::fs::read_to_string(dir.join("fig03-basins-0.85.svg")).unwrap();
    let doc = roxmltree::Document::parse(&svg).expect("well-formed SVG");
    assert!(
        doc.descendants()
            .any(|n| n.text().is_some_and(|t| t.contains("F RMS 0.883")))
    );
    let _ = std::fs::remove_dir_all(&dir);
}
