//! `hypoid man`: a manual page beyond clap's boilerplate, with the
//! explorer's keys from the key table, exit status, environment, files and
//! the README's examples, that `man` formats without a warning.

use crate::util::run;
use hypoid::tui::keys::BINDINGS;
use run::{hypoid, scratch};
use std::process::Command;

/// The page's text as it reads, roff's escapes undone.
fn plain(roff: &str) -> String {
    roff.replace("\\*(Aq", "'")
        .replace("\\-", "-")
        .replace("\\(aq", "'")
        .replace("\\(ga", "`")
        .replace("\\(rs", "\\")
        .replace("\\e", "\\")
        .replace("\\&", "")
        .replace("\\fB", "")
        .replace("\\fI", "")
        .replace("\\fR", "")
        .replace("\\fP", "")
        .replace("\\\\", "\\")
}

fn page() -> String {
    let (code, man, err) = hypoid(&["man"]);
    assert_eq!(code, 0, "{err}");
    man
}

/// The text under `.SH heading`, to the next `.SH`.
fn section<'a>(man: &'a str, heading: &str) -> &'a str {
    let start = man
        .find(&format!(".SH \"{heading}\"\n"))
        .or_else(|| man.find(&format!(".SH {heading}\n")))
        .unwrap_or_else(|| panic!("no section {heading}"));
    let rest = &man[start + 4..];
    &rest[..rest.find("\n.SH ").unwrap_or(rest.len())]
}

#[test]
fn the_page_has_every_section_once() {
    let man = page();
    for h in [
        "NAME",
        "SYNOPSIS",
        "DESCRIPTION",
        "OPTIONS",
        "KEYS",
        "EXIT STATUS",
        "ENVIRONMENT",
        "FILES",
        "EXAMPLES",
    ] {
        section(&man, h);
        let n = man.matches(&format!(".SH {h}\n")).count()
            + man.matches(&format!(".SH \"{h}\"\n")).count();
        assert_eq!(n, 1, "{h} appears {n} times");
    }
    // DESCRIPTION says more than NAME's line, not the same again
    let name = plain(section(&man, "NAME"));
    let about = name.lines().nth(1).unwrap().split(" - ").nth(1).unwrap();
    let description = plain(section(&man, "DESCRIPTION"));
    assert!(!description.contains(about), "{description}");
    // the exit codes the commands give
    let exit = plain(section(&man, "EXIT STATUS"));
    for code in ["0", "1", "2", "128+N"] {
        assert!(
            exit.contains(&format!(".TP\n{code}\n")),
            "exit {code}: {exit}"
        );
    }
    assert!(plain(section(&man, "FILES")).contains("hypoid/config.ron"));
}

#[test]
fn every_binding_of_the_key_table_is_on_the_page() {
    let keys = plain(section(&page(), "KEYS"));
    for b in BINDINGS {
        let entry = format!(".TP 10\n{}\n{}\n", b.label, b.what);
        assert!(keys.contains(&entry), "no {entry:?}");
    }
}

/// Every environment variable the source reads: the all-capital string
/// literals of the files that read the environment (`env::var`, or an
/// environment lookup `var: impl Fn(&str)` handed in).
fn variables_read() -> Vec<String> {
    fn walk(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    walk(&root.join("src"), &mut files);
    walk(&root.join("crates/hypoid-core/src"), &mut files);
    let mut vars = Vec::new();
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        if !(text.contains("env::var") || text.contains("var: impl Fn(&str)")) {
            continue;
        }
        for lit in text.split('"').skip(1).step_by(2) {
            let name = lit.len() > 2
                && lit.starts_with(|c: char| c.is_ascii_uppercase())
                && lit
                    .chars()
                    .all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_');
            if name && !vars.iter().any(|v| v == lit) {
                vars.push(lit.to_string());
            }
        }
    }
    vars
}

#[test]
fn every_environment_variable_read_is_on_the_page() {
    let env = plain(section(&page(), "ENVIRONMENT"));
    let vars = variables_read();
    for must in [
        "NO_COLOR",
        "TERM",
        "LC_ALL",
        "XDG_CONFIG_HOME",
        "HYPOID_FAULT",
    ] {
        assert!(
            vars.iter().any(|v| v == must),
            "the scan misses {must}: {vars:?}"
        );
    }
    for v in &vars {
        assert!(env.contains(v.as_str()), "ENVIRONMENT does not name {v}");
    }
}

#[test]
fn the_examples_are_the_readmes() {
    let examples = plain(section(&page(), "EXAMPLES"));
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let (mut n, mut in_block) = (0, false);
    for line in readme.lines().map(str::trim) {
        if line.starts_with("```") {
            in_block = !in_block && (line == "```sh" || line == "```bash");
        } else if in_block && line.contains("cargo run --release -- ") {
            let cmd = line.replace("cargo run --release --", "hypoid");
            assert!(examples.contains(&cmd), "no example {cmd}");
            n += 1;
        }
    }
    assert!(n >= 25, "{n} examples");
}

/// `man -l` formats the page (and a subcommand's) without a warning; where
/// man is not installed, the roff is checked for its structure only.
#[test]
fn man_formats_the_pages() {
    let dir = scratch("man-format");
    let (code, _, err) = hypoid(&["man", "--dir", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    for page in ["hypoid.1", "hypoid-sweep.1", "hypoid-presets.1"] {
        let path = dir.join(page);
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text.matches("\n.TH ").count(), 1, "{page}");
        // no subcommand page repeats its NAME line as DESCRIPTION
        if page != "hypoid.1" {
            assert!(!text.contains(".SH DESCRIPTION"), "{page}");
            assert!(text.contains(".SH \"EXIT STATUS\""), "{page}");
        }
        let Ok(out) = Command::new("man")
            .args(["--warnings", "-l"])
            .arg(&path)
            .env("MANPAGER", "cat")
            .env("PAGER", "cat")
            .env("MANWIDTH", "80")
            .env("LC_ALL", "C.UTF-8")
            .output()
        else {
            eprintln!("man is not installed: the roff structure only");
            continue;
        };
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{page}: {stderr}");
        assert!(stderr.trim().is_empty(), "{page}: {stderr}");
        let shown = String::from_utf8_lossy(&out.stdout);
        if page == "hypoid.1" {
            for h in ["EXIT STATUS", "ENVIRONMENT", "KEYS", "EXAMPLES"] {
                assert!(shown.contains(h), "{h} not shown");
            }
        }
    }
}
