//! Section 3.2: the mesh stiffness variations k1a and k2a (Figs. 5–8).

use super::little::little_change;
use super::region::{Trend, region_claim};
use super::{
    Claim, Look, RESONANCE_END, SUPER, Verdict, all_of, claim, describe_resonance, increasing,
    jump_pair, looks, only_double_sided, peaks, sweeps_of,
};
use crate::reproduce::measure::Lean;
use crate::reproduce::solve::Solved;
use crate::reproduce::text::{self, pct};
use hypoid_core::Impact;

/// A superharmonic peak counts when it stands this far above its valleys,
/// relative to its height: far above the solver's error (1e-6), and below
/// what the figure shows as a bump.
const PROMINENT: f64 = 0.01;

/// The superharmonic peaks near ω = 0.5 of some panels, in words, and
/// whether each is there.
fn superharmonic(ls: &[&Look]) -> (String, Vec<bool>) {
    let mut words = Vec::new();
    let mut there = Vec::new();
    for l in ls {
        match l.superharmonic() {
            Some(p) if p.prominence >= PROMINENT * p.f_rms => {
                words.push(format!(
                    "{} a {}peak at ω = {}, F RMS {}, {:.1} % above its valleys",
                    l.letter(),
                    if p.prominence < 0.1 * p.f_rms {
                        "small "
                    } else {
                        ""
                    },
                    text::w(p.omega),
                    text::f(p.f_rms),
                    100.0 * p.prominence / (p.f_rms - p.prominence)
                ));
                there.push(true);
            }
            Some(p) => {
                words.push(format!(
                    "{} only a ripple at ω = {} ({:.1} % of its height)",
                    l.letter(),
                    text::w(p.omega),
                    100.0 * p.prominence / p.f_rms
                ));
                there.push(false);
            }
            None => {
                words.push(format!(
                    "{} no local maximum in ω {}–{}",
                    l.letter(),
                    SUPER.0,
                    SUPER.1
                ));
                there.push(false);
            }
        }
    }
    (words.join("; "), there)
}

/// Jumps and coast-flank impacts above the resonance.
fn high(l: &Look) -> String {
    format!(
        "{} {} band(s) above ω = {RESONANCE_END} ({}), {} double-sided points there",
        l.letter(),
        l.high().len(),
        text::list(l.high().iter().map(text::band).collect(), 3, "none"),
        l.count(Impact::Double, RESONANCE_END)
    )
}

fn more_at_high(paper: &str, base: &Look, l: &Look) -> Claim {
    let (nb, nl) = (base.high().len(), l.high().len());
    let (db, dl) = (
        base.count(Impact::Double, RESONANCE_END),
        l.count(Impact::Double, RESONANCE_END),
    );
    claim(
        paper,
        format!("{}; {}.", high(base), high(l)),
        Verdict::of(nl > nb && dl > db, nl > nb || dl > db),
        all_of(&[base, l]),
    )
}

fn grows(paper: &str, ls: &[&Look]) -> Claim {
    let p: Vec<f64> = ls.iter().map(|l| l.peak_f()).collect();
    claim(
        paper,
        format!(
            "peak F RMS {} ({} from first to last).",
            peaks(ls),
            pct(p[p.len() - 1] / p[0])
        ),
        Verdict::of(increasing(&p), p[p.len() - 1] > p[0]),
        sweeps_of(ls),
    )
}

pub fn fig05(fig: &Solved) -> Vec<Claim> {
    let l = looks(fig);
    let [a, b, c, d] = [&l[0], &l[1], &l[2], &l[3]];
    let (words, there) = superharmonic(&[a, b, c, d]);
    vec![
        little_change(
            "From k1a = k2a = 0 to 0.1 the response changes little.",
            a,
            &[b, c],
        ),
        more_at_high(
            "At 0.2 more jumps and double-sided impacts appear at higher frequencies.",
            a,
            d,
        ),
        claim(
            "At 0.2 a superharmonic (\"parametric\") resonance appears at ω ≈ 0.5.",
            words + ".",
            Verdict::of(there[3] && !there[0], there[3]),
            sweeps_of(&[a, d]),
        ),
        grows("The amplitude grows with the variation.", &[a, b, c, d]),
    ]
}

pub fn fig06(fig: &Solved, light: Option<&Solved>) -> Vec<Claim> {
    let l = looks(fig);
    let [a, b, c, d] = [&l[0], &l[1], &l[2], &l[3]];
    let soft = |l: &Look| !l.leaning(Lean::Softening).is_empty();
    let (words, there) = superharmonic(&[a, b, c, d]);
    let mut out = vec![
        claim(
            "Without variation (0) there is a small softening jump and no double-sided impact.",
            format!(
                "{}; {} double-sided points.",
                describe_resonance(a),
                a.count(Impact::Double, 0.0)
            ),
            Verdict::of(soft(a) && a.count(Impact::Double, 0.0) == 0, soft(a)),
            a.commands(),
        ),
        {
            let grows = super::phase::larger("", a, b);
            let double = b.count(Impact::Double, 0.0);
            claim(
                "At 0.05 the jump grows and double-sided impacts occur at the resonance.",
                format!("{} {double} double-sided points at (b).", grows.measured),
                grows.verdict.and(Verdict::of(double > 0, false)),
                grows.commands,
            )
        },
    ];
    out.push(jump_pair(
        "At 0.1 a softening and a hardening jump occur near the resonance.",
        c,
    ));
    out.push(jump_pair("At 0.2 both jumps occur at the resonance.", d));
    out.push(region_claim(
        "At 0.2 the region between the jumps is wider than at 0.1.",
        &[c, d],
        Trend::Wider,
    ));
    let prom = |l: &Look| l.superharmonic().map_or(0.0, |p| p.prominence);
    out.push(claim(
        "A superharmonic resonance at ω ≈ 0.5 appears at 0.1 and is more evident at 0.2.",
        words + ".",
        Verdict::of(
            there[2] && there[3] && prom(d) > prom(c),
            there[2] || there[3],
        ),
        sweeps_of(&[a, b, c, d]),
    ));
    out.push(grows(
        "The amplitude grows considerably with the variation.",
        &[a, b, c, d],
    ));
    if let Some(light) = light {
        let m = looks(light);
        let (rl, rh) = (m[3].peak_f() / m[0].peak_f(), d.peak_f() / a.peak_f());
        out.push(claim(
            "So the variation worsens the dynamics especially at heavy load.",
            format!(
                "from 0 to 0.2 the peak grows {} at heavy load, {} at light load (Fig. 5).",
                pct(rh),
                pct(rl)
            ),
            Verdict::of(rh > rl, false),
            vec![text::sweep_cmd("fig05a"), text::sweep_cmd("fig05d")]
                .into_iter()
                .chain(sweeps_of(&[a, d]))
                .collect(),
        ));
    }
    out
}

/// The claims both load cases of the unequal variations share.
fn k2a_and_k1a(out: &mut Vec<Claim>, l: &[Look]) {
    let [a, c, e] = [&l[0], &l[2], &l[4]];
    out.push(little_change(
        "Raising k2a from 0.05 to 0.2 leaves the response almost unchanged.",
        a,
        &[&l[3], e],
    ));
    let (r1, r2) = (c.peak_f() / a.peak_f(), e.peak_f() / a.peak_f());
    out.push(claim(
        "So k1a affects the response more than k2a.",
        format!(
            "raising k1a from 0.05 to 0.2 moves the peak {}, raising k2a the same {}.",
            pct(r1),
            pct(r2)
        ),
        Verdict::of(
            (r1 - 1.0).abs() > 2.0 * (r2 - 1.0).abs(),
            (r1 - 1.0).abs() > (r2 - 1.0).abs(),
        ),
        sweeps_of(&[a, c, e]),
    ));
    out.push(only_double_sided(
        "k2a acts only through double-sided impacts.",
        a,
        &[&l[3], e],
    ));
}

pub fn fig07(fig: &Solved) -> Vec<Claim> {
    let l = looks(fig);
    let [a, b, c] = [&l[0], &l[1], &l[2]];
    let (words, there) = superharmonic(&[a, c]);
    let mut out = vec![
        little_change(
            "Raising k1a from 0.05 to 0.1 changes the response little.",
            a,
            &[b],
        ),
        region_claim(
            "At k1a = 0.2 the jump region at the resonance widens.",
            &[a, c],
            Trend::Wider,
        ),
        more_at_high(
            "At k1a = 0.2 more jumps and double-sided impacts occur at higher frequencies.",
            a,
            c,
        ),
        claim(
            "At k1a = 0.2 a superharmonic resonance is seen at ω ≈ 0.5.",
            words + ".",
            Verdict::of(there[1], false),
            sweeps_of(&[a, c]),
        ),
        grows(
            "The amplitude grows as k1a goes from 0.05 to 0.2.",
            &[a, b, c],
        ),
    ];
    out.insert(0, super::unequal::clear_jumps(a));
    k2a_and_k1a(&mut out, &l);
    out
}

pub fn fig08(fig: &Solved, light: Option<&Solved>) -> Vec<Claim> {
    let l = looks(fig);
    let [a, b, c] = [&l[0], &l[1], &l[2]];
    let soft = |l: &Look| !l.leaning(Lean::Softening).is_empty();
    let (words, there) = superharmonic(&[a, b, c]);
    let prom = |l: &Look| l.superharmonic().map_or(0.0, |p| p.prominence);
    let mut out = vec![
        claim(
            "At k1a = 0.05 there are a softening jump and tooth impacts.",
            format!(
                "{}; {} double-sided points.",
                describe_resonance(a),
                a.count(Impact::Double, 0.0)
            ),
            Verdict::of(soft(a) && a.count(Impact::Double, 0.0) > 0, soft(a)),
            a.commands(),
        ),
        jump_pair(
            "At k1a = 0.1 a hardening jump joins the softening one at the resonance.",
            b,
        ),
        claim(
            "A superharmonic resonance at ω ≈ 0.5 appears at k1a = 0.1 and is clearer at 0.2.",
            words + ".",
            Verdict::of(
                there[1] && there[2] && prom(c) > prom(b),
                there[1] || there[2],
            ),
            sweeps_of(&[a, b, c]),
        ),
        super::phase::larger(
            "At k1a = 0.2 the jumps are larger, over a wider frequency region.",
            a,
            c,
        ),
        grows(
            "The force grows considerably as k1a goes from 0.05 to 0.2.",
            &[a, b, c],
        ),
    ];
    k2a_and_k1a(&mut out, &l);
    if let Some(light) = light {
        out.push(super::unequal::especially_heavy(&looks(light), &l));
    }
    out
}
