//! Section 3.1: the mean mesh stiffness ratio rk (Figs. 2–4).

use super::little;
use super::region::{Trend, region_claim};
use super::{
    Claim, Look, Verdict, claim, describe_resonance, increasing, jump_pair, looks,
    only_double_sided, peaks, sweeps_of,
};
use crate::reproduce::measure::Lean;
use crate::reproduce::solve::Solved;
use crate::reproduce::text::{self, pct, trace_cmd};
use hypoid_core::Impact;

pub fn fig02(fig: &Solved) -> Vec<Claim> {
    let l = looks(fig);
    let [a, b, c, d] = [&l[0], &l[1], &l[2], &l[3]];
    let mut out = Vec::new();

    let (soft, hard) = (a.leaning(Lean::Softening), a.leaning(Lean::Hardening));
    out.push(claim(
        "At rk = 0.25 the primary resonance has a softening jump.",
        describe_resonance(a) + ".",
        Verdict::of(!soft.is_empty() && hard.is_empty(), !soft.is_empty()),
        a.commands(),
    ));

    out.push(jump_pair(
        "At rk = 0.5 a hardening jump appears besides the softening one, at a higher frequency.",
        b,
    ));

    out.push(region_claim(
        "As rk grows from 0.5 to 2 the multi-valued region between the jumps widens.",
        &[b, c, d],
        Trend::Wider,
    ));

    let p: Vec<f64> = [a, b, c, d].iter().map(|l| l.peak_f()).collect();
    out.push(claim(
        "The dynamic mesh force grows with rk.",
        format!(
            "peak F RMS {} ({} from (a) to (d)).",
            peaks(&[a, b, c, d]),
            pct(p[3] / p[0])
        ),
        Verdict::of(increasing(&p), p[3] > p[0]),
        sweeps_of(&[a, b, c, d]),
    ));

    out.push(only_double_sided(
        "Only the double-sided impact region changes with rk; the no-impact and single-sided regions stay nearly the same (rk acts only in coast contact).",
        a,
        &[b, c, d],
    ));
    out
}

/// The impact class the paper shows at each of Fig. 3's frequencies.
const PAPER_CLASSES: [(f64, Impact); 3] = [
    (0.5, Impact::None),
    (1.0, Impact::Single),
    (0.8, Impact::Double),
];

pub fn fig03(fig: &Solved) -> Vec<Claim> {
    let mut out = Vec::new();
    let Some(case) = fig.case("fig03") else {
        return out;
    };
    for (omega, class) in PAPER_CLASSES {
        let Some(t) = fig.traces.iter().find(|t| t.omega == omega) else {
            continue;
        };
        let (up, down) = at_both(case, omega);
        let range = match class {
            Impact::None => "p stays above 1",
            Impact::Single => "p dips below 1 but stays above −1",
            Impact::Double => "p also goes below −1",
        };
        out.push(claim(
            &format!(
                "At ω = {omega} the response has {}: {range}.",
                text::class(class)
            ),
            format!(
                "p from {:.3} to {:.3} over the steady state ({}); the sweeps there: ↑ {}, ↓ {}.",
                t.p_min,
                t.p_max,
                text::class(t.point.impact),
                up,
                down
            ),
            Verdict::of(t.point.impact == class, false),
            vec![trace_cmd("fig03", omega), text::sweep_cmd("fig03")],
        ));
    }
    let l = Look::new(case);
    let impacting = |from: f64, to: f64| {
        [&case.panel.up, &case.panel.down].iter().any(|s| {
            s.iter()
                .filter(|p| (from..=to).contains(&p.omega))
                .all(|p| p.impact != Impact::None)
        })
    };
    let inside = l.bands.iter().filter(|b| impacting(b.from, b.to)).count();
    out.push(claim(
        "The jumps come with tooth impacts.",
        format!(
            "{} of the {} bands where the sweeps differ have impacts on one sweep at every point ({}).",
            inside,
            l.bands.len(),
            text::list(l.bands.iter().map(text::band).collect(), 4, "no band")
        ),
        Verdict::of(inside == l.bands.len() && inside > 0, inside > 0),
        l.commands(),
    ));
    out
}

/// The classes of the two sweeps at ω.
fn at_both(case: &crate::reproduce::solve::Case, omega: f64) -> (String, String) {
    let find = |s: &[hypoid_core::SweepPoint]| {
        s.iter()
            .find(|p| (p.omega - omega).abs() < 1e-9)
            .map_or("not on the grid", |p| text::class(p.impact))
            .to_string()
    };
    (find(&case.panel.up), find(&case.panel.down))
}

pub fn fig04(fig: &Solved, light: Option<&Solved>) -> Vec<Claim> {
    let l = looks(fig);
    let [a, b, c, d] = [&l[0], &l[1], &l[2], &l[3]];
    let mut out = Vec::new();
    let ratio = d.peak_f() / a.peak_f();
    let light_ratio = light.map(|f| {
        let m = looks(f);
        m[3].peak_f() / m[0].peak_f()
    });
    let compared = match light_ratio {
        Some(r) => format!(
            "; at light load (Fig. 2) the same change of rk moves the peak {}",
            pct(r)
        ),
        None => "; run with fig02 to compare with light load".into(),
    };
    let (each, verdict) = little::pointwise(a, &[b, c, d]);
    out.push(claim(
        "At heavy load rk hardly changes the response.",
        format!(
            "{each}. Peak F RMS {} ({} from rk = 0.25 to 2){compared}. {}; {}.",
            peaks(&[a, b, c, d]),
            pct(ratio),
            describe_resonance(a),
            describe_resonance(d)
        ),
        verdict,
        sweeps_of(&[a, b, c, d]),
    ));
    if let Some(r) = light_ratio {
        out.push(claim(
            "So a larger rk worsens the dynamics mainly at light load.",
            format!(
                "the peak grows {} at light load and {} at heavy load from rk = 0.25 to 2.",
                pct(r),
                pct(ratio)
            ),
            Verdict::of(r - 1.0 > 2.0 * (ratio - 1.0).abs(), r > ratio),
            vec![text::sweep_cmd("fig02a"), text::sweep_cmd("fig02d")]
                .into_iter()
                .chain(sweeps_of(&[a, d]))
                .collect(),
        ));
    }
    out.push(only_double_sided(
        "As at light load, only the double-sided impact response depends on rk.",
        a,
        &[b, c, d],
    ));
    out
}
