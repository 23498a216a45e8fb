//! `hypoid waterfall`: its rows are the core's spectrum of each sweep
//! point (a second path: the spectrum of the point's own trace), and bad
//! input exits 2 naming the flag.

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
        for (r, (o, a)) in mine.iter().zip(sp.order.iter().zip(&sp.amplitude)) {
            assert_eq!(r[2].parse::<f64>().unwrap(), *o);
            assert_eq!(r[3].parse::<f64>().unwrap(), *a, "ω {} order {o}", pt.omega);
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
