//! Section 4: the models with asymmetric stiffness only, backlash only and
//! both, each against its linear time-varying (LTV) counterpart (Fig. 12:
//! (a)–(c) light load, (d)–(f) heavy).

use super::region::{Trend, region_claim, trend};
use super::{Claim, Look, Verdict, all_of, claim, describe_resonance, jump_pair};
use crate::reproduce::measure::{self, pairs};
use crate::reproduce::solve::Solved;
use crate::reproduce::text::{self, ltv_cmd, pct};

/// A panel's resonance against its LTV counterpart's.
struct Against {
    omega: f64,
    f: f64,
    ltv_omega: f64,
    ltv_f: f64,
}

impl Against {
    fn of(l: &Look) -> Against {
        let (omega, f) = l.peak();
        let (ltv_omega, ltv_f) = l
            .case
            .ltv
            .as_deref()
            .and_then(measure::peak)
            .unwrap_or((f64::NAN, f64::NAN));
        Against {
            omega,
            f,
            ltv_omega,
            ltv_f,
        }
    }

    fn shift(&self) -> f64 {
        self.omega - self.ltv_omega
    }

    fn words(&self, l: &Look) -> String {
        format!(
            "{} peak F RMS {} at ω = {}, its LTV counterpart's {} at ω = {} (shift {:+.2}, amplitude {})",
            l.letter(),
            text::f(self.f),
            text::w(self.omega),
            text::f(self.ltv_f),
            text::w(self.ltv_omega),
            self.shift(),
            pct(self.f / self.ltv_f)
        )
    }
}

/// The largest relative difference of F RMS between the two sweeps, where
/// both are settled.
fn apart(l: &Look) -> (f64, f64) {
    pairs(&l.case.panel.up, &l.case.panel.down)
        // a transient is neither sweep's steady state
        .filter(|(u, d)| u.kind.settled() && d.kind.settled())
        .map(|(u, d)| {
            let (a, b) = (u.metrics.f_rms, d.metrics.f_rms);
            ((a - b).abs() / a.abs().max(b.abs()).max(1e-12), u.omega)
        })
        .fold((0.0, f64::NAN), |m, x| if x.0 > m.0 { x } else { m })
}

fn coincide(l: &Look) -> (String, bool) {
    let (r, at) = apart(l);
    let words = format!(
        "{} up ≠ down width {:.2}; largest difference of the two sweeps {} (ω = {}); {} fold(s) on the continued branch",
        l.letter(),
        measure::total_width(&l.bands, l.step()),
        text::rel(r),
        text::w(at),
        super::super::events::located(&l.case.panel.branches, hypoid_core::Event::Fold).len()
    );
    (words, l.bands.is_empty() && l.pairs.is_empty())
}

fn with_ltv(ls: &[&Look]) -> Vec<String> {
    let mut out = all_of(ls);
    out.extend(ls.iter().map(|l| ltv_cmd(l.name())));
    out
}

pub fn fig12(fig: &Solved) -> Vec<Claim> {
    let l = super::looks(fig);
    let [a, b, c, d, e, f] = [&l[0], &l[1], &l[2], &l[3], &l[4], &l[5]];
    let [va, vb, vd, ve] = [a, b, d, e].map(Against::of);
    let (words_a, same_a) = coincide(a);
    let (words_d, same_d) = coincide(d);
    let mut out = vec![
        claim(
            "(a) Asymmetric stiffness alone: the increasing and decreasing sweeps coincide exactly, no jump.",
            words_a + ".",
            Verdict::of(same_a, false),
            a.commands(),
        ),
        claim(
            "(a) It shifts the resonance slightly from the LTV one.",
            va.words(a) + ".",
            Verdict::of(
                va.shift().abs() > 0.0 && va.shift().abs() <= 0.1,
                va.shift().abs() > 0.0,
            ),
            with_ltv(&[a]),
        ),
        jump_pair(
            "(b) Backlash alone: a pair of softening and hardening jumps.",
            b,
        ),
        claim(
            "(b) Backlash lowers the resonance below the LTV one.",
            vb.words(b) + ".",
            Verdict::of(vb.shift() < 0.0, false),
            with_ltv(&[b]),
        ),
        region_claim(
            "(c) Both together widen the region between the jumps.",
            &[b, c],
            Trend::Wider,
        ),
    ];
    let heavy = [
        ("(d) sweeps coincide", same_d),
        (
            "(e) a softening and a hardening jump",
            jump_pair("", e).verdict == Verdict::Holds,
        ),
        ("(e) resonance below the LTV one", ve.shift() < 0.0),
        (
            "(f) wider than (e) under both readings of the jump region",
            trend(&[e, f], Trend::Wider).0 == Verdict::Holds,
        ),
    ];
    let held: Vec<&str> = heavy.iter().filter(|h| h.1).map(|h| h.0).collect();
    let failed: Vec<&str> = heavy.iter().filter(|h| !h.1).map(|h| h.0).collect();
    out.push(claim(
        "(d)–(f) At heavy load the trends are the same.",
        format!(
            "{} of the 4 light-load trends recur: {}; not: {}. {words_d}; {}; {}; {}.",
            held.len(),
            text::list(
                held.iter().map(std::string::ToString::to_string).collect(),
                4,
                "none"
            ),
            text::list(
                failed
                    .iter()
                    .map(std::string::ToString::to_string)
                    .collect(),
                4,
                "none"
            ),
            describe_resonance(e),
            ve.words(e),
            trend(&[e, f], Trend::Wider).1
        ),
        Verdict::of(failed.is_empty(), !held.is_empty()),
        with_ltv(&[d, e, f]),
    ));
    let jumps_from_backlash =
        a.bands.is_empty() && d.bands.is_empty() && !b.bands.is_empty() && !e.bands.is_empty();
    let weaker = va.shift().abs() < vb.shift().abs() && vd.shift().abs() < ve.shift().abs();
    out.push(claim(
        "Asymmetry moves amplitude and resonance less than backlash does, and the jumps come from backlash.",
        format!(
            "bands where the sweeps differ: (a) {}, (d) {} without backlash; (b) {}, (e) {} with it. Resonance shifts against LTV: (a) {:+.2}, (b) {:+.2}, (d) {:+.2}, (e) {:+.2}.",
            a.bands.len(),
            d.bands.len(),
            b.bands.len(),
            e.bands.len(),
            va.shift(),
            vb.shift(),
            vd.shift(),
            ve.shift()
        ),
        Verdict::of(jumps_from_backlash && weaker, jumps_from_backlash || weaker),
        with_ltv(&[a, b, d, e]),
    ));
    let effect = |v: &Against| (v.f / v.ltv_f - 1.0).abs();
    let light_more = va.shift().abs() > vd.shift().abs() && effect(&va) > effect(&vd);
    let some = va.shift().abs() > vd.shift().abs() || effect(&va) > effect(&vd);
    out.push(claim(
        "Asymmetry matters a little more at light load than at heavy load.",
        format!("{}; {}.", va.words(a), vd.words(d)),
        Verdict::of(light_more, some),
        with_ltv(&[a, d]),
    ));
    out
}
