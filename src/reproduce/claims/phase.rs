//! Section 3.3: the mesh stiffness phase angles φk1 and φk2, with
//! k1a = k2a = 0.2 (Figs. 9 and 10). Panels (b)–(d) move φk1, (e)–(g) φk2.

use super::little::little_change;
use super::region::{Trend, region_claim};
use super::{
    Claim, Look, Verdict, all_of, claim, describe_resonance, looks, only_double_sided, peaks,
    sweeps_of,
};
use crate::reproduce::measure::Lean;
use crate::reproduce::solve::Solved;
use crate::reproduce::text::{self, pct};
use hypoid_core::Impact;

/// The largest factor by which a panel's peak differs from the baseline's
/// (up or down alike: 2.0 for half or double).
fn factor(base: &Look, ls: &[&Look]) -> f64 {
    ls.iter()
        .map(|l| {
            let r = l.peak_f() / base.peak_f();
            r.max(1.0 / r)
        })
        .fold(1.0, f64::max)
}

/// Jumps larger: the biggest jump of the resonance and the width between
/// its folds, both.
pub fn larger(paper: &str, base: &Look, l: &Look) -> Claim {
    let size = l.resonance_jump() > base.resonance_jump();
    let width = l.resonance_fold_width() > base.resonance_fold_width();
    claim(
        paper,
        format!(
            "{}; {}. Biggest jump {} against {}, fold pairs {} wide against {}.",
            describe_resonance(base),
            describe_resonance(l),
            text::f(l.resonance_jump()),
            text::f(base.resonance_jump()),
            text::w4(l.resonance_fold_width()),
            text::w4(base.resonance_fold_width())
        ),
        Verdict::of(size && width, size || width),
        all_of(&[base, l]),
    )
}

fn amplitude(paper: &str, base: &Look, l: &Look, up: bool) -> Claim {
    let r = l.peak_f() / base.peak_f();
    claim(
        paper,
        format!("peak F RMS {} ({}).", peaks(&[base, l]), pct(r)),
        Verdict::of(
            if up { r > 1.05 } else { r < 0.8 },
            if up { r > 1.0 } else { r < 0.95 },
        ),
        sweeps_of(&[base, l]),
    )
}

/// Bands above the resonance in words.
fn high(l: &Look) -> String {
    text::list(l.high().iter().map(text::band).collect(), 3, "none")
}

/// Their width, at grid resolution.
fn high_width(l: &Look) -> f64 {
    super::measure::total_width(&l.high(), l.step())
}

fn phi_k1_more(l: &[Look]) -> Claim {
    let a = &l[0];
    let (f1, f2) = (
        factor(a, &[&l[1], &l[2], &l[3]]),
        factor(a, &[&l[4], &l[5], &l[6]]),
    );
    claim(
        "A change of φk1 moves the response more than one of φk2.",
        format!(
            "the peak moves by up to a factor {f1:.2} over (b)–(d) (φk1) and {f2:.2} over (e)–(g) (φk2): peak F RMS {}.",
            peaks(&l.iter().collect::<Vec<_>>())
        ),
        Verdict::of(f1 > f2, false),
        sweeps_of(&l.iter().collect::<Vec<_>>()),
    )
}

pub fn fig09(fig: &Solved) -> Vec<Claim> {
    let l = looks(fig);
    let [a, b, c, d, e, f, g] = [&l[0], &l[1], &l[2], &l[3], &l[4], &l[5], &l[6]];
    let jumps = !a.bands.is_empty() && a.count(Impact::Double, 0.0) > 0;
    let mut out = vec![
        claim(
            "At the baseline angles there are jumps and tooth impacts.",
            format!(
                "{}; {} double-sided points.",
                describe_resonance(a),
                a.count(Impact::Double, 0.0)
            ),
            Verdict::of(jumps, false),
            a.commands(),
        ),
        claim(
            "φk1 = −0.07π: the jumps become a little more prevalent, at the resonance and above.",
            format!(
                "{}; {}. Bands above the resonance: (a) {}; (b) {}.",
                describe_resonance(a),
                describe_resonance(b),
                high(a),
                high(b)
            ),
            Verdict::of(
                b.resonance_fold_width() > a.resonance_fold_width()
                    && b.high().len() >= a.high().len(),
                b.resonance_fold_width() > a.resonance_fold_width(),
            ),
            all_of(&[a, b]),
        ),
        region_claim(
            "φk1 = 0.43π: the jump region at the resonance narrows.",
            &[a, c],
            Trend::Narrower,
        ),
        claim(
            "φk1 = 0.43π: no jump at higher frequencies.",
            format!(
                "bands above the resonance: (a) {} (width {:.2}); (c) {} (width {:.2}).",
                high(a),
                high_width(a),
                high(c),
                high_width(c)
            ),
            Verdict::of(c.high().is_empty(), high_width(c) < high_width(a)),
            all_of(&[a, c]),
        ),
        amplitude(
            "φk1 = 0.43π: the amplitude drops considerably.",
            a,
            c,
            false,
        ),
        claim(
            "φk1 = 0.93π: the jumps diminish further.",
            format!(
                "up ≠ down over {:.2} at (c), {:.2} at (d) (all bands, grid resolution); {}.",
                super::measure::total_width(&c.bands, c.step()),
                super::measure::total_width(&d.bands, d.step()),
                describe_resonance(d)
            ),
            Verdict::of(
                super::measure::total_width(&d.bands, d.step())
                    < super::measure::total_width(&c.bands, c.step()),
                false,
            ),
            all_of(&[c, d]),
        ),
        little_change(
            "φk2 = −0.25π: no significant change from the baseline.",
            a,
            &[e],
        ),
        amplitude("φk2 = 0.25π: the amplitude grows.", a, f, true),
        region_claim(
            "φk2 = 0.75π: the jump region at the resonance widens.",
            &[a, g],
            Trend::Wider,
        ),
        amplitude("φk2 = 0.75π: the amplitude grows further.", f, g, true),
        only_double_sided(
            "φk2 changes only the double-sided impact response.",
            a,
            &[e, f, g],
        ),
        phi_k1_more(&l),
    ];
    out.extend(super::small::small(fig, "light load"));
    out.extend(super::small::zero(fig, "light load"));
    out
}

pub fn fig10(fig: &Solved, light: Option<&Solved>) -> Vec<Claim> {
    let l = looks(fig);
    let [a, b, c, d] = [&l[0], &l[1], &l[2], &l[3]];
    let mut out = Vec::new();
    if let Some(light) = light.and_then(|f| f.cases.first()) {
        let la = Look::new(light);
        let (wl, wh) = (la.resonance_fold_width(), a.resonance_fold_width());
        let (nl, nh) = (la.count(Impact::Double, 0.0), a.count(Impact::Double, 0.0));
        out.push(claim(
            "At the baseline there are fewer jumps and impacts than at light load (Fig. 9(a)).",
            format!(
                "fold pairs of the resonance {} wide here, {} at light load; up ≠ down over {:.2} against {:.2} (all bands); double-sided points {nh} against {nl}.",
                text::w4(wh),
                text::w4(wl),
                super::measure::total_width(&a.bands, a.step()),
                super::measure::total_width(&la.bands, la.step())
            ),
            Verdict::of(wh < wl && nh < nl, wh < wl || nh < nl),
            vec![text::sweep_cmd("fig09a"), text::sweep_cmd("fig10a")],
        ));
    }
    out.push(larger(
        "φk1 = −0.07π: the jumps at the resonance grow.",
        a,
        b,
    ));
    let (soft, hard) = (c.leaning(Lean::Softening), c.leaning(Lean::Hardening));
    out.push(claim(
        "φk1 = 0.43π: only a softening jump and fewer impacts at the resonance.",
        format!(
            "{}; double-sided points {} against {} at (a).",
            describe_resonance(c),
            c.count(Impact::Double, 0.0),
            a.count(Impact::Double, 0.0)
        ),
        Verdict::of(
            !soft.is_empty() && hard.is_empty() && c.resonance_pairs().len() <= 1,
            !soft.is_empty(),
        )
        .and(Verdict::of(
            c.count(Impact::Double, 0.0) < a.count(Impact::Double, 0.0),
            false,
        )),
        all_of(&[a, c]),
    ));
    out.push(amplitude(
        "φk1 = 0.43π: the amplitude drops considerably.",
        a,
        c,
        false,
    ));
    let single = d.count(Impact::Single, 0.0);
    let double = d.count(Impact::Double, 0.0);
    let pairs = d.resonance_pairs();
    out.push(claim(
        "φk1 = 0.93π: no jump at all, only single-sided impacts at the resonance.",
        format!(
            "{}; above the resonance {}; {single} single-sided and {double} double-sided points.{}",
            describe_resonance(d),
            high(d),
            if pairs.is_empty() || !d.resonance().is_empty() {
                ""
            } else {
                " So the continued branch still folds where the sweeps see no jump: one narrower than the grid step."
            }
        ),
        Verdict::of(
            d.resonance().is_empty() && pairs.is_empty() && double == 0,
            d.resonance().is_empty() && double == 0,
        ),
        d.commands(),
    ));
    let [e, f, g] = [&l[4], &l[5], &l[6]];
    let rs: Vec<f64> = [e, f, g].iter().map(|l| l.peak_f() / a.peak_f()).collect();
    let ws: Vec<f64> = [e, f, g].iter().map(|l| l.resonance_fold_width()).collect();
    let up = rs.iter().filter(|r| **r > 1.0).count();
    let larger = ws.iter().filter(|w| **w > a.resonance_fold_width()).count();
    // the little change is the rest of the response: point by point
    let (rest, little) = super::little::pointwise(a, &[e, f, g]);
    out.push(claim(
        "φk2 from −0.25π to 0.75π: little change except a little larger jumps and a higher amplitude.",
        format!(
            "peak F RMS {} ({}, {}, {}); fold pairs of the resonance (a) {}, (e) {}, (f) {}, (g) {}. The rest of the response: {rest}.",
            peaks(&[a, e, f, g]),
            pct(rs[0]),
            pct(rs[1]),
            pct(rs[2]),
            text::w4(a.resonance_fold_width()),
            text::w4(ws[0]),
            text::w4(ws[1]),
            text::w4(ws[2])
        ),
        Verdict::of(up == 3 && larger == 3, up + larger > 0).and(little),
        all_of(&[a, e, f, g]),
    ));
    out.push(only_double_sided(
        "φk2 changes only the double-sided impact response.",
        a,
        &[e, f, g],
    ));
    out.push(phi_k1_more(&l));
    out.extend(super::small::small(fig, "heavy load"));
    out.extend(super::small::zero(fig, "heavy load"));
    out
}
