//! `hypoid waterfall`: its rows are the spectrum of each sweep point (a
//! second path: the spectrum of a trace from the point's end state, the
//! same orbit, so equal to the solver's tolerance), and bad input exits 2
//! naming the flag.

use crate::util::run;
use hypoid_core::spectrum::{Signal, spectrum};
use hypoid_core::waterfall::SAMPLES_PER_PERIOD;
use hypoid_core::{Direction, Grid, Preset, SweepSettings, collect, trace};
use run::hypoid;

#[test]
fn each_row_is_the_spectrum_of_that_points_trace() {
    let (code, out, err) = hypoid(&[
        "waterfall",
        "--preset",
        "fig05d",
        "--from",
        "1.45",
        "--to",
        "1.46",
        "--direction",
        "up",
        "--signal",
        "p",
        "--orders",
        "3",
    ]);
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    assert_eq!(
        lines.next(),
        Some("omega,direction,order,amplitude,period,kind")
    );
    let rows: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    let p = Preset::load("fig05d").unwrap().1.params;
    let s = SweepSettings {
        grid: Grid {
            from: 1.45,
            to: 1.46,
            step: 0.01,
        },
        ..SweepSettings::default()
    };
    for pt in collect(&p, &s, Direction::Up) {
        let m = pt.period.unwrap();
        let (_, tr) = trace(
            &p,
            &s,
            pt.omega,
            Some(pt.end),
            m,
            SAMPLES_PER_PERIOD,
            &|| false,
        )
        .unwrap();
        let sp = spectrum(&tr, Signal::Displacement, SAMPLES_PER_PERIOD, 3.0).unwrap();
        let mine: Vec<&Vec<String>> = rows
            .iter()
            .filter(|r| r[0].parse::<f64>().unwrap() == pt.omega)
            .collect();
        assert_eq!(mine.len(), sp.order.len(), "ω {}", pt.omega);
        let largest = sp.amplitude.iter().fold(0.0f64, |m, &a| m.max(a));
        for (r, (o, a)) in mine.iter().zip(sp.order.iter().zip(&sp.amplitude)) {
            assert_eq!(r[2].parse::<f64>().unwrap(), *o);
            let got = r[3].parse::<f64>().unwrap();
            assert!(
                (got - a).abs() <= 1e-6 * largest,
                "ω {} order {o}: {got} against {a}",
                pt.omega
            );
            assert_eq!(r[4], m.to_string());
        }
    }
}

#[test]
fn bad_orders_exit_2_naming_the_flag() {
    for bad in ["0", "41", "-1", "nan"] {
        let (code, _, err) = hypoid(&["waterfall", "--orders", bad]);
        assert_eq!(code, 2, "--orders {bad}: {err}");
        assert!(err.contains("--orders"), "{err}");
    }
}

#[test]
fn si_columns_are_the_hand_conversion_for_automotive_light() {
    // the preset's gear section, by hand: m = 1/(λp²/Ip + λg²/Ig), ωn =
    // √(k1m/m), a mesh cycle per pinion tooth (11), b = 50 µm
    let m = 1.0 / (0.025f64.powi(2) / 0.002 + 0.1f64.powi(2) / 0.08);
    let wn = (3.0e8 / m).sqrt();
    let (b_um, force_n) = (50.0, 3.0e8 * 50.0e-6);
    for (signal, unit, scale) in [("p", "amplitude_um", b_um), ("f", "amplitude_n", force_n)] {
        let (code, text, err) = hypoid(&[
            "waterfall",
            "--preset",
            "automotive-light",
            "--from",
            "0.5",
            "--to",
            "0.51",
            "--direction",
            "up",
            "--orders",
            "2",
            "--units",
            "si",
            "--signal",
            signal,
        ]);
        assert_eq!(code, 0, "{err}");
        let mut lines = text.lines();
        let head: Vec<&str> = lines.next().unwrap().split(',').collect();
        assert_eq!(head[6..], ["frequency_hz", "pinion_rpm", unit], "{head:?}");
        let mut n = 0;
        for l in lines {
            let f: Vec<f64> = l
                .split(',')
                .enumerate()
                .filter(|(i, _)| ![1, 5].contains(i))
                .map(|(_, x)| x.parse().unwrap())
                .collect();
            let (omega, order, amp, hz, rpm, si) = (f[0], f[1], f[2], f[4], f[5], f[6]);
            let mesh_hz = omega * wn / (2.0 * std::f64::consts::PI);
            assert!((hz - order * mesh_hz).abs() < 1e-9 * hz, "{l}");
            assert!((rpm - 60.0 * mesh_hz / 11.0).abs() < 1e-9 * rpm, "{l}");
            assert!((si - amp * scale).abs() < 1e-9 * si.abs(), "{l}");
            n += 1;
        }
        assert_eq!(n, 4);
    }
    // a preset without a gear section has no SI
    let (code, _, err) = hypoid(&["waterfall", "--preset", "fig03", "--units", "si"]);
    assert_eq!(code, 2, "{err}");
}
