//! Map rows checked against the map before `merge` or `--resume` keeps
//! them: each tampered line refused at its `FILE:LINE`.

use super::{TINY, hypoid, s, scratch, shards};

/// `text` with line `n` (1-based) changed by `f` (removed where it gives
/// nothing).
fn with_line(text: &str, n: usize, f: impl Fn(&str) -> String) -> String {
    text.lines()
        .enumerate()
        .map(|(i, l)| if i + 1 == n { f(l) } else { l.to_string() })
        .filter(|l| !l.is_empty())
        .map(|l| l + "\n")
        .collect()
}

/// The 1-based number of the first line of `text` that starts with `prefix`.
fn line_of(text: &str, prefix: &str) -> usize {
    text.lines().position(|l| l.starts_with(prefix)).unwrap() + 1
}

fn set_cell(line: &str, col: usize, value: &str) -> String {
    let mut cells: Vec<&str> = line.split(',').collect();
    cells[col] = value;
    cells.join(",")
}

#[test]
fn rows_that_do_not_belong_are_refused_by_merge_and_resume_at_their_file_and_line() {
    let d = scratch("rows");
    let parts = shards(&d);
    let good = std::fs::read_to_string(&parts[1]).unwrap();
    let header = std::fs::read_to_string(&parts[1]).unwrap();
    let cols: Vec<&str> = header
        .lines()
        .find(|l| l.starts_with("rk,"))
        .unwrap()
        .split(',')
        .collect();
    let status = cols.iter().position(|c| *c == "status").unwrap();
    let row = line_of(&good, "0.6,");
    let shard = line_of(&good, "# shard:");
    let tampered: Vec<(&str, String, usize)> = vec![
        (
            "omega",
            with_line(&good, row + 1, |l| set_cell(l, 1, "1.015")),
            row + 1,
        ),
        (
            "extra column",
            with_line(&good, row, |l| format!("{l},7")),
            row,
        ),
        (
            "NaN status",
            with_line(&good, row, |l| set_cell(l, status, "NaN")),
            row,
        ),
        (
            "bogus status",
            with_line(&good, row, |l| set_cell(l, status, "bogus")),
            row,
        ),
        (
            "changed shard",
            with_line(&good, shard, |_| "# shard: 2/3".into()),
            0,
        ),
        (
            "no shard line",
            with_line(&good, shard, |_| String::new()),
            0,
        ),
    ];
    for (what, text, line) in &tampered {
        let bad = d.join("s.1.csv");
        std::fs::write(&bad, text).unwrap();
        let out = d.join("merged.csv");
        let (code, _, err) = hypoid(&["merge", s(&parts[0]), s(&bad), s(&parts[2]), "-o", s(&out)]);
        assert_eq!(code, 2, "{what}: {err}");
        if *line > 0 {
            assert!(err.contains(&format!("s.1.csv:{line}:")), "{what}: {err}");
        } else {
            assert!(
                err.contains("s.1.csv") && err.contains("shard"),
                "{what}: {err}"
            );
        }
        assert!(!out.exists(), "{what}");
    }
    std::fs::write(&parts[1], &good).unwrap();
    // a partial map with a tampered row: what --resume would keep
    let whole = d.join("whole.csv");
    let mut args = TINY.to_vec();
    args.extend(["-o", s(&whole)]);
    assert_eq!(hypoid(&args).0, 0);
    let text = std::fs::read_to_string(&whole).unwrap();
    let row = line_of(&text, "0.6,");
    let cols = text
        .lines()
        .find(|l| l.starts_with("rk,"))
        .unwrap()
        .split(',')
        .count();
    for (what, bad, line) in [
        (
            "omega",
            with_line(&text, row, |l| set_cell(l, 1, "1.02")),
            row,
        ),
        (
            "extra column",
            with_line(&text, row, |l| format!("{l},7")),
            row,
        ),
        (
            "bogus status",
            with_line(&text, row + 2, |l| set_cell(l, status, "bogus")),
            row + 2,
        ),
        (
            "a cell cut",
            with_line(&text, row, |l| l.rsplit_once(',').unwrap().0.to_string()),
            row,
        ),
    ] {
        let target = d.join("z.csv");
        // the tampered row and one more line: the run was cut inside row 3
        let keep: String = bad
            .lines()
            .take(row + 7)
            .map(|l| format!("{l}\n"))
            .collect();
        std::fs::write(d.join("z.csv.partial"), &keep).unwrap();
        let mut args = TINY.to_vec();
        args.extend(["--resume", "-o", s(&target)]);
        let (code, _, err) = hypoid(&args);
        assert_eq!(code, 2, "{what}: {err}");
        assert!(
            err.contains(&format!("z.csv.partial:{line}:")),
            "{what} ({cols} columns): {err}"
        );
        assert!(!target.exists(), "{what}");
    }
}
