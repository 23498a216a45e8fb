//! Higher mesh harmonics: absent ones change nothing, and a linear pair
//! driven by a multi-harmonic transmission error responds with the sum of
//! the closed-form responses to each harmonic.

use hypoid_core::harmonics::Harmonics;
use hypoid_core::{Direction, Grid, Params, SweepSettings, collect, collect_both};

fn settings(from: f64, to: f64, step: f64) -> SweepSettings {
    SweepSettings {
        grid: Grid { from, to, step },
        ..SweepSettings::default()
    }
}

#[test]
fn zero_higher_harmonics_give_the_very_same_sweep() {
    let base = Params::default();
    let mut zeros = base.clone();
    zeros.harmonics = Harmonics {
        lambda_p: vec![(0.0, 0.3)],
        lambda_g: vec![(0.0, -0.2), (0.0, 0.1)],
        e: vec![(0.0, 0.5)],
        k1: vec![(0.0, 0.7), (0.0, 0.0), (0.0, -0.4)],
        k2: vec![(0.0, 0.9)],
    };
    let s = settings(0.5, 1.5, 0.05);
    let (u0, d0) = collect_both(&base, &s);
    let (u1, d1) = collect_both(&zeros, &s);
    // bit for bit: every added term is an exact zero
    assert_eq!(u0, u1);
    assert_eq!(d0, d1);
    // and a harmonic that is there changes the response
    let mut some = base.clone();
    some.harmonics.k1 = vec![(0.1, 0.3)];
    let u2 = collect(&some, &s, Direction::Up);
    let moved = u0
        .iter()
        .zip(&u2)
        .map(|(a, b)| (a.metrics.f_rms - b.metrics.f_rms).abs())
        .fold(0.0, f64::max);
    assert!(
        moved > 1e-3,
        "a second stiffness harmonic of 0.1 moved F RMS by {moved}"
    );
}

/// p'' + 2ζp' + p = (1+η)Tp + Σ (jω)² e_j cos(jωt + φ_j) (d = 0, rk = 1,
/// constant stiffness and radii): each harmonic's steady state has the
/// amplitude (jω)² e_j / √((1 − (jω)²)² + (2ζjω)²), F = p + 2ζp' carries
/// it times √(1 + (2ζjω)²), and the RMS of the sum is √(Σ F_j² / 2).
#[test]
fn a_multi_harmonic_transmission_error_gives_the_sum_of_the_linear_responses() {
    let zeta = 0.05;
    let e = [(0.2, 0.74), (0.1, -0.3), (0.05, 0.5)];
    let p = Params {
        zeta,
        ea: e[0].0,
        phi_e: e[0].1,
        harmonics: Harmonics {
            e: e[1..].to_vec(),
            ..Harmonics::default()
        },
        ..crate::util::common::linear_oscillator()
    };
    let pts = collect(&p, &settings(0.3, 1.5, 0.15), Direction::Up);
    assert_eq!(pts.len(), 9);
    for pt in &pts {
        let w = pt.omega;
        let sum: f64 = e
            .iter()
            .enumerate()
            .map(|(i, (a, _))| {
                let jw = (i + 1) as f64 * w;
                let amp =
                    jw * jw * a / ((1.0 - jw * jw).powi(2) + (2.0 * zeta * jw).powi(2)).sqrt();
                let f = amp * (1.0 + (2.0 * zeta * jw).powi(2)).sqrt();
                f * f / 2.0
            })
            .sum();
        let exact = sum.sqrt();
        let rel = (pt.metrics.f_rms - exact).abs() / exact;
        assert!(
            rel < 1e-6,
            "ω = {w}: F RMS {} against {exact} ({rel:e})",
            pt.metrics.f_rms
        );
        assert_eq!(pt.period, Some(1), "ω = {w}");
    }
}

#[test]
fn harmonics_that_could_make_a_stiffness_negative_are_refused() {
    let mut p = Params::default();
    p.harmonics.k1 = vec![(0.6, 0.0), (0.4, 0.0)];
    let errs = p.validate().unwrap_err();
    assert!(
        errs.iter().any(|v| v.message.contains("harmonics k1")),
        "{errs:?}"
    );
    let mut p = Params::default();
    p.harmonics.e = vec![(0.1, 0.0); 16];
    let errs = p.validate().unwrap_err();
    assert!(
        errs.iter().any(|v| v.message.contains("more than j = 2")),
        "{errs:?}"
    );
    let mut p = Params::default();
    p.harmonics.lambda_g = vec![(f64::NAN, 0.0)];
    assert!(p.validate().is_err());
}

/// Shooting's period map carries the higher harmonics in its variational
/// equations too: it finds the orbits marching settles into.
#[test]
fn shooting_and_marching_agree_with_stiffness_and_radius_harmonics() {
    let mut p = Params::default();
    p.harmonics.k1 = vec![(0.03, 0.4), (0.01, -0.2)];
    p.harmonics.k2 = vec![(0.02, 0.1)];
    p.harmonics.lambda_p = vec![(0.005, 0.3)];
    let shoot = settings(0.6, 1.4, 0.1);
    let march = SweepSettings {
        method: hypoid_core::Method::March,
        ..shoot.clone()
    };
    let a = collect(&p, &shoot, Direction::Up);
    let b = collect(&p, &march, Direction::Up);
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.period, y.period, "ω = {}", x.omega);
        let rel = (x.metrics.f_rms - y.metrics.f_rms).abs() / y.metrics.f_rms;
        assert!(
            rel < 1e-5,
            "ω = {}: {} against {}",
            x.omega,
            x.metrics.f_rms,
            y.metrics.f_rms
        );
    }
    assert!(
        a.iter().any(|x| x.floquet.is_some()),
        "shooting found orbits"
    );
}

#[test]
fn a_preset_gives_harmonics_inside_its_parameters() {
    let text = "(title: \"h\", params: (harmonics: (k1: [(0.02, 0.3)], e: [(0.1, 0.0)])))";
    let p = hypoid_core::Preset::parse(text, "h.ron").unwrap();
    assert_eq!(p.params.harmonics.k1, vec![(0.02, 0.3)]);
    let bad = "(title: \"h\",\n params: (\n  harmonics: (k1: [(0.99, 0.3)]),\n ),\n)";
    let e = hypoid_core::Preset::parse(bad, "h.ron")
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("h.ron:3:") && e.contains("harmonics k1"),
        "{e}"
    );
}

/// A table over one mesh cycle, in N/m and in units of b: its Fourier
/// series, normalized by the stiffness's mean, are the parameters.
#[test]
fn a_mesh_table_gives_the_series_of_its_samples() {
    use std::f64::consts::PI;
    let dir = std::env::temp_dir().join(format!("hypoid-table-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let n = 48;
    let mut csv = String::from("angle_deg,k1,e\n");
    for k in 0..=n {
        // the closing row (360°, equal to 0°) is counted once
        let th = 2.0 * PI * f64::from(k) / f64::from(n);
        let k1 = 3e8 * (1.0 + 0.05 * (th - 0.57 * PI).cos() + 0.02 * (2.0 * th + 0.3 * PI).cos());
        let e = 0.49 * (th + 0.74 * PI).cos() + 0.1 * (3.0 * th).cos();
        csv += &format!("{},{k1},{e}\n", 360.0 * f64::from(k) / f64::from(n));
    }
    std::fs::write(dir.join("lta.csv"), &csv).unwrap();
    let preset = dir.join("case.ron");
    std::fs::write(
        &preset,
        "(title: \"from a table\", mesh_table: \"lta.csv\")",
    )
    .unwrap();
    let (_, p) =
        hypoid_core::Preset::load(preset.to_str().unwrap()).unwrap_or_else(|e| panic!("{e}"));
    let near = |a: f64, b: f64| (a - b).abs() < 1e-9;
    assert!(
        near(p.params.k1a, 0.05) && near(p.params.phi_k1, -0.57),
        "{:?}",
        p.params
    );
    assert_eq!(p.params.harmonics.k1.len(), 1);
    assert!(near(p.params.harmonics.k1[0].0, 0.02) && near(p.params.harmonics.k1[0].1, 0.3));
    assert!(near(p.params.ea, 0.49) && near(p.params.phi_e, 0.74));
    assert!(near(p.params.harmonics.e[0].0, 0.0) && near(p.params.harmonics.e[1].0, 0.1));
    // the same sweep as the series given by hand
    let mut by_hand = Params::default();
    (by_hand.k1a, by_hand.phi_k1, by_hand.ea, by_hand.phi_e) = (0.05, -0.57, 0.49, 0.74);
    by_hand.harmonics.k1 = vec![(0.02, 0.3)];
    by_hand.harmonics.e = vec![(0.0, 0.0), (0.1, 0.0)];
    let s = settings(0.8, 1.2, 0.1);
    let a = collect(&p.params, &s, Direction::Up);
    let b = collect(&by_hand, &s, Direction::Up);
    for (x, y) in a.iter().zip(&b) {
        assert!(
            (x.metrics.f_rms - y.metrics.f_rms).abs() < 1e-7 * y.metrics.f_rms,
            "ω = {}",
            x.omega
        );
    }
    // a series given both ways: refused at the parameter
    std::fs::write(
        &preset,
        "(title: \"x\",\n params: (\n  k1a: 0.1,\n ),\n mesh_table: \"lta.csv\")",
    )
    .unwrap();
    let e = hypoid_core::Preset::load(preset.to_str().unwrap())
        .unwrap_err()
        .to_string();
    assert!(e.contains("case.ron:3:") && e.contains("mesh table"), "{e}");
    // a bad cell: the table's line
    std::fs::write(dir.join("lta.csv"), "k1\n1\nx\n1\n").unwrap();
    std::fs::write(&preset, "(title: \"x\", mesh_table: \"lta.csv\")").unwrap();
    let e = hypoid_core::Preset::load(preset.to_str().unwrap())
        .unwrap_err()
        .to_string();
    assert!(e.contains("lta.csv:3:1: column k1: `x`"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
