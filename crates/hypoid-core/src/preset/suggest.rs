//! The embedded preset names nearest to one that was mistyped, for the
//! "did you mean" of a preset that is not found.

use super::EMBEDDED;

/// Most names one suggestion lists.
const MOST_SUGGESTED: usize = 8;

/// The embedded names nearest to a mistyped one: case ignored, a lone digit
/// read as zero-padded (`fig3` is `fig03`); the names it begins (`fig5`:
/// the panels `fig05a`–`fig05d`), else those at most two edits away (one
/// for a short name), every one at the least distance, in order.
pub fn nearest_names(typed: &str) -> Vec<&'static str> {
    let lower = typed.to_lowercase();
    let padded = zero_padded(&lower);
    let names = || EMBEDDED.iter().map(|(n, _)| *n);
    let begun: Vec<&str> = names()
        .filter(|n| n.starts_with(&lower) || n.starts_with(&padded))
        .collect();
    if !lower.is_empty() && begun.len() <= MOST_SUGGESTED && !begun.is_empty() {
        return begun;
    }
    let distance =
        |name: &str| strsim::levenshtein(&lower, name).min(strsim::levenshtein(&padded, name));
    let most = if lower.chars().count() <= 4 { 1 } else { 2 };
    let best = names().map(distance).min().unwrap_or(0);
    if best > most {
        return Vec::new();
    }
    let near: Vec<&str> = names().filter(|n| distance(n) == best).collect();
    if near.len() > MOST_SUGGESTED {
        return Vec::new();
    }
    near
}

/// `a`, `a or b`, `a, b or c`.
pub(super) fn one_of(names: &[&str]) -> String {
    match names {
        [] => String::new(),
        [one] => one.to_string(),
        [rest @ .., last] => format!("{} or {last}", rest.join(", ")),
    }
}

/// `fig3a` as `fig03a`: a digit standing alone between letters (or at an
/// end) gets a leading zero, as the paper's figure numbers have.
fn zero_padded(s: &str) -> String {
    let chars: Vec<char> = s.chars().collect();
    let mut out = String::with_capacity(s.len() + 2);
    for (i, &c) in chars.iter().enumerate() {
        let digit = |j: Option<usize>| {
            j.and_then(|j| chars.get(j))
                .is_some_and(char::is_ascii_digit)
        };
        if c.is_ascii_digit() && !digit(i.checked_sub(1)) && !digit(Some(i + 1)) {
            out.push('0');
        }
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::preset::Preset;

    #[test]
    fn a_mistyped_name_is_answered_with_the_nearest_names() {
        assert_eq!(nearest_names("fig3"), ["fig03"], "zero padding");
        assert_eq!(nearest_names("FIG03"), ["fig03"], "case");
        assert_eq!(
            nearest_names("fig5"),
            ["fig05a", "fig05b", "fig05c", "fig05d"]
        );
        assert_eq!(nearest_names("fig7a"), ["fig07a"]);
        assert_eq!(nearest_names("table1-haevy"), ["table1-heavy"]);
        assert_eq!(nearest_names("Table1"), ["table1-heavy", "table1-light"]);
        assert_eq!(nearest_names("automotive-hevy"), ["automotive-heavy"]);
        // far from every name, or a path: no guess
        for far in ["nope", "gearbox", "cases/my-case.ron", ""] {
            assert!(
                nearest_names(far).is_empty(),
                "{far}: {:?}",
                nearest_names(far)
            );
        }
        let e = Preset::load("fig3").unwrap_err().to_string();
        assert!(
            e.starts_with("fig3: no embedded preset") && e.contains("did you mean fig03?"),
            "{e}"
        );
    }
}
