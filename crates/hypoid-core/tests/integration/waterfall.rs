//! The order waterfall against a closed form (a linear time-invariant
//! oscillator) and against what a period doubling must show (fig05d).

use hypoid_core::spectrum::{Signal, spectrum};
use hypoid_core::waterfall::{SAMPLES_PER_PERIOD, point_spectrum, waterfall, window};
use hypoid_core::{
    Direction, Grid, Preset, SweepSettings, Tolerances, collect, collect_both_sampled, trace,
};

fn settings(from: f64, to: f64) -> SweepSettings {
    SweepSettings {
        grid: Grid {
            from,
            to,
            step: 0.01,
        },
        ..SweepSettings::default()
    }
}

#[test]
fn a_linear_oscillator_has_one_line_at_order_one_its_closed_form() {
    // constant stiffness, no radius variation: p'' + 2ζp' + p = forcing at ω
    let p = crate::util::common::linear_oscillator();
    let w = 0.7;
    // (the default tolerance, 1e-8, keeps F within about 1e-7: the issue's
    // 1e-9 bound on the other orders needs a tighter one)
    let s = SweepSettings {
        tol: Tolerances {
            rtol: 1e-11,
            atol: 1e-11,
        },
        ..settings(0.65, 0.7)
    };
    let up = collect_both_sampled(&p, &s, SAMPLES_PER_PERIOD, hypoid_core::Until::NEVER).0;
    let (at, steady) = up.last().unwrap();
    assert!((at.omega - w).abs() < 1e-12);
    let steady = steady.as_ref().expect("the sweep's samples");
    // |p| = ω²·ea / √((1−ω²)² + (2ζω)²); F = p + 2ζp' adds the damping's share
    let amp = w * w * p.ea / ((1.0 - w * w).powi(2) + (2.0 * p.zeta * w).powi(2)).sqrt();
    let f_amp = amp * (1.0 + (2.0 * p.zeta * w).powi(2)).sqrt();
    for (signal, want) in [(Signal::Displacement, amp), (Signal::Force, f_amp)] {
        let sp = steady.spectrum(signal, 6.0).unwrap();
        assert_eq!(
            sp.order,
            [1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
            "period 1: whole orders"
        );
        let one = sp.amplitude[0];
        assert!(
            (one - want).abs() < 1e-6 * want,
            "{signal:?}: {one} against {want}"
        );
        for (o, a) in sp.order.iter().zip(&sp.amplitude).skip(1) {
            assert!(*a < 1e-9 * one, "{signal:?}: order {o} has {a}");
        }
    }
}

#[test]
fn fig05d_doubles_its_period_into_half_orders_and_not_before() {
    let p = Preset::load("fig05d").unwrap().1.params;
    let s = settings(1.1, 1.5);
    let up = collect(&p, &s, Direction::Up);
    let at = |w: f64| up.iter().find(|x| (x.omega - w).abs() < 1e-9).unwrap();
    let (doubled, single) = (at(1.46), at(1.2));
    assert_eq!((doubled.period, single.period), (Some(2), Some(1)));
    let rows = waterfall(&p, &s, &[Direction::Up], (Signal::Force, 6.0));
    let line = |w: f64, o: f64| {
        rows.iter()
            .find(|l| (l.omega - w).abs() < 1e-9 && (l.order - o).abs() < 1e-9)
            .map(|l| l.amplitude)
    };
    // period 2: its own window is two mesh periods, so order 0.5 is a line
    let (half, one) = (line(1.46, 0.5).unwrap(), line(1.46, 1.0).unwrap());
    assert!(half > 0.01 * one, "order 0.5 {half} against order 1 {one}");
    // period 1: whole orders only; over two periods (a second window) the
    // half order is nothing but the integration's error
    assert!(line(1.2, 0.5).is_none() && line(1.2, 1.0).is_some());
    let (_, tr) = trace(
        &p,
        &s,
        1.2,
        Some(single.end),
        2,
        SAMPLES_PER_PERIOD,
        &|| false,
    )
    .unwrap();
    let sp = spectrum(&tr, Signal::Force, SAMPLES_PER_PERIOD, 6.0).unwrap();
    let (h, o) = (sp.amplitude[0], sp.amplitude[1]);
    assert_eq!((sp.order[0], sp.order[1]), (0.5, 1.0));
    assert!(h < 1e-6 * o, "order 0.5 {h} against order 1 {o}");
    assert!(
        (o - line(1.2, 1.0).unwrap()).abs() < 1e-9 * o,
        "the two windows' order 1"
    );
}

/// The samples the sweep's measurement takes against a second method: a
/// trace from each point's end state over its window, resampled. Periodic
/// points are the same orbit, so their spectra agree to the solver's
/// tolerance; every solved point has its samples (the fallback to a trace
/// is a safeguard only).
#[test]
fn the_sweeps_own_samples_give_the_spectrum_a_trace_from_its_end_gives() {
    for (name, from, to) in [("table1-heavy", 0.5, 1.3), ("fig05d", 0.6, 1.8)] {
        let p = Preset::load(name).unwrap().1.params;
        let s = SweepSettings {
            grid: Grid {
                from,
                to,
                step: 0.02,
            },
            ..SweepSettings::default()
        };
        let (up, down) =
            collect_both_sampled(&p, &s, SAMPLES_PER_PERIOD, hypoid_core::Until::NEVER);
        let mut periodic = 0;
        for (pt, steady) in up.iter().chain(&down) {
            if pt.status != hypoid_core::Status::Ok {
                continue;
            }
            let steady = steady
                .as_ref()
                .unwrap_or_else(|| panic!("{name} {:?} ω {}: no samples", pt.direction, pt.omega));
            assert_eq!(
                steady.periods() as u32,
                window(pt, &s),
                "{name} ω {}",
                pt.omega
            );
            if pt.period.is_none() {
                continue;
            }
            periodic += 1;
            for signal in [Signal::Force, Signal::Displacement] {
                let a = steady.spectrum(signal, 6.0).unwrap();
                let b = point_spectrum(&p, &s, pt, (signal, 6.0), &|| false).unwrap();
                assert_eq!(a.order, b.order);
                let scale = a.amplitude.iter().fold(0.0f64, |m, &x| m.max(x));
                for (o, (x, y)) in a.order.iter().zip(a.amplitude.iter().zip(&b.amplitude)) {
                    assert!(
                        (x - y).abs() <= 1e-5 * scale,
                        "{name} {:?} ω {} {signal:?} order {o}: {x} against {y}",
                        pt.direction,
                        pt.omega
                    );
                }
            }
        }
        assert!(periodic > 40, "{name}: {periodic} periodic points");
    }
}
