//! `hypoid reproduce`'s readings of issue 19 through the binary and the
//! core: with no stiffness variation the phase angles drop out of the
//! equations (bit-identical sweeps); the jump region's two readings
//! recomputed from the report's own fold-pair table; the scorecard and the
//! paper's title at the top; the down sweep's start said.

use hypoid_core::{
    Direction, DownStart, Preset, SweepPoint, SweepSettings, collect, collect_both, export,
};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_hypoid");

fn sweeps(name: &str, k: f64) -> (Vec<SweepPoint>, Vec<SweepPoint>) {
    let (_, mut p) = Preset::load(name).unwrap();
    (p.params.k1a, p.params.k2a) = (k, k);
    let s = SweepSettings {
        grid: p.grid,
        ..SweepSettings::default()
    };
    collect_both(&p.params, &s)
}

fn bits((up, down): (Vec<SweepPoint>, Vec<SweepPoint>)) -> Vec<u64> {
    up.iter()
        .chain(&down)
        .map(|p| p.metrics.f_rms.to_bits())
        .collect()
}

#[test]
fn with_no_stiffness_variation_other_phase_angles_give_bit_identical_sweeps() {
    // k·cos(ωt + φ) is 0 for every φ: the angles are not in the equations
    for (a, b) in [("fig09a", "fig09c"), ("fig10a", "fig10g")] {
        let (pa, pb) = (Preset::load(a).unwrap().1, Preset::load(b).unwrap().1);
        assert!(
            pa.params.phi_k1 != pb.params.phi_k1 || pa.params.phi_k2 != pb.params.phi_k2,
            "{a} and {b} have the same angles"
        );
        assert_eq!(bits(sweeps(a, 0.0)), bits(sweeps(b, 0.0)), "{a} / {b}");
        // with a variation the angles do act: the sweeps differ
        assert_ne!(bits(sweeps(a, 0.05)), bits(sweeps(b, 0.05)), "{a} / {b}");
    }
}

/// The cell of `preset`'s row under `column`.
fn cell<'a>(readme: &'a str, preset: &str, column: &str) -> &'a str {
    let header = readme.lines().find(|l| l.starts_with("| panel |")).unwrap();
    let at = header
        .split('|')
        .position(|n| n.trim() == column)
        .unwrap_or_else(|| panic!("no column {column}"));
    let row = readme
        .lines()
        .find(|l| l.split('|').nth(2).map(str::trim) == Some(preset))
        .unwrap_or_else(|| panic!("no row {preset}"));
    row.split('|').nth(at).unwrap().trim()
}

/// The period-1 fold pairs of the primary resonance (below ω = 1.2) in a
/// fold-pairs cell: `0.6359–0.7384 (0.1025), …`.
fn resonance_pairs(cell: &str) -> Vec<(f64, f64)> {
    cell.split("), ")
        .filter(|p| !p.contains("period"))
        .filter_map(|p| {
            let (lo, rest) = p.split_once('–')?;
            let hi = rest.split_whitespace().next()?;
            Some((lo.trim().parse().ok()?, hi.parse().ok()?))
        })
        .filter(|(lo, _)| *lo < 1.2)
        .collect()
}

/// Span from the first fold to the last, and the length of the union.
fn span_and_union(pairs: &[(f64, f64)]) -> (f64, f64) {
    let mut v = pairs.to_vec();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    let span = v.iter().map(|p| p.1).fold(f64::MIN, f64::max) - v[0].0;
    // measure of the union by sweeping a fine ω grid over the intervals
    let n: u32 = 200_000;
    let lo = v[0].0;
    let covered = (0..n)
        .filter(|i| {
            let w = lo + (f64::from(*i) + 0.5) * span / f64::from(n);
            v.iter().any(|p| (p.0..=p.1).contains(&w))
        })
        .count();
    (span, covered as f64 / f64::from(n) * span)
}

fn count(text: &str, verdict: &str) -> usize {
    text.matches(&format!("**So:** {verdict}.")).count()
}

#[test]
fn the_report_reads_the_jump_region_two_ways_and_opens_with_a_scorecard() {
    let dir = std::env::temp_dir().join(format!("hypoid-rep-{}-readings", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = Command::new(BIN)
        .args(["reproduce", "--only", "fig09", "-o", dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let readme = std::fs::read_to_string(dir.join("README.md")).unwrap();

    // the paper's title and the scorecard before anything else
    let top = &readme[..readme.find("How to read").expect("the head")];
    assert!(top.contains("Effect of tooth mesh stiffness asymmetric nonlinearity"));
    let row = top
        .lines()
        .find(|l| l.starts_with("| Fig. 9:"))
        .expect("a scorecard row for Fig. 9");
    let n: Vec<usize> = row
        .split('|')
        .skip(2)
        .filter_map(|c| c.trim().parse().ok())
        .collect();
    let body = &readme[readme.find("## Fig. 9").unwrap()..];
    let counted = [
        count(body, "holds"),
        count(body, "holds in part"),
        count(body, "does not hold"),
    ];
    assert_eq!(n, counted, "{row}");

    // φk1 = 0.43π narrows the region: both readings recomputed from the
    // table's fold pairs, whatever the verdict
    let claim = &body[body
        .find("the jump region at the resonance narrows")
        .unwrap()..];
    let claim = &claim[..claim.find("Recompute").unwrap()];
    let (sa, ua) = span_and_union(&resonance_pairs(cell(
        &readme,
        "fig09a",
        "fold pairs (width)",
    )));
    let (sc, uc) = span_and_union(&resonance_pairs(cell(
        &readme,
        "fig09c",
        "fold pairs (width)",
    )));
    for (words, a, c) in [
        ("from the first fold to the last", sa, sc),
        ("the union of the fold pairs", ua, uc),
    ] {
        let at = claim
            .find(words)
            .unwrap_or_else(|| panic!("{words}: {claim}"));
        let said = &claim[at..];
        let verdict = said.find("hold").unwrap();
        let reading = &said[..verdict];
        let num = |l: &str| -> f64 {
            let r = &reading[reading.find(l).unwrap() + l.len()..];
            r.split([',', ' '])
                .find(|t| !t.is_empty())
                .unwrap()
                .parse()
                .unwrap()
        };
        // the table rounds each fold to 1e-4
        assert!((num("(a) ") - a).abs() < 3e-4, "{words}: {reading} vs {a}");
        assert!((num("(c) ") - c).abs() < 3e-4, "{words}: {reading} vs {c}");
        let holds = said[verdict..].starts_with("holds");
        assert_eq!(holds, c < a, "{words}: {reading}");
    }

    // with no variation the angles have no effect: holds
    let zero = &body[body.find("no effect at all").unwrap()..];
    assert!(zero[zero.find("**So:**").unwrap()..].starts_with("**So:** holds."));
    // which down-sweep start was used, and where the other one differs:
    // each panel's chained down sweep solved again through `collect_both`
    // with `DownStart::UpEnd` (the command's path), counted as bands are
    assert!(body.contains("the decreasing sweep starts from rest at the top of the range"));
    let said = &body[body.find("(`--down-start up-end`) it ").unwrap()..];
    let said = &said[..said.find('\n').unwrap()];
    for l in "abcdefg".chars() {
        let name = format!("fig09{l}");
        let (_, p) = Preset::load(&name).unwrap();
        let s = SweepSettings {
            grid: p.grid,
            ..SweepSettings::default()
        };
        let chained = SweepSettings {
            down_start: DownStart::UpEnd,
            ..s.clone()
        };
        let rest = collect(&p.params, &s, Direction::Down);
        let (_, up_end) = collect_both(&p.params, &chained);
        let n = rest
            .iter()
            .zip(&up_end)
            .filter(|(a, b)| export::differ(a, b) == Some(true))
            .count();
        let listed = said.contains(&format!("({l}) at {n} point"));
        assert_eq!(n > 0, listed, "{name}: {n} points differ; {said}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
