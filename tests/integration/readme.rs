//! Every command line of the README runs as written, in order, in a folder
//! of its own (later examples read the files earlier ones write): exit 0.
//! The explorer and the test command are left to `tests/tui_e2e.rs` and to
//! this suite itself; the cluster recipes to `tests/schedulers.rs`.

use crate::util::run;
use run::scratch;
use std::process::Command;

/// The `cargo run --release -- …` lines of the README's shell blocks.
fn examples() -> Vec<String> {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let mut out = Vec::new();
    let mut in_block = false;
    for line in readme.lines() {
        if line.starts_with("```") {
            in_block = !in_block && (line == "```sh" || line == "```bash");
            continue;
        }
        let cmd = line.trim();
        if in_block && cmd.contains("cargo run --release -- ") {
            out.push(cmd.to_string());
        }
    }
    out
}

#[test]
fn every_readme_example_runs_as_written() {
    let all = examples();
    assert!(all.len() >= 25, "only {} examples found", all.len());
    let dir = scratch("readme");
    let bin = env!("CARGO_BIN_EXE_hypoid");
    for example in &all {
        let line = example.replace("cargo run --release --", bin);
        let out = Command::new("sh")
            .arg("-c")
            .arg(&line)
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "README: `{example}` failed ({}):\n{}",
            out.status,
            String::from_utf8_lossy(&out.stderr)
        );
    }
    // what they said they write is there
    for f in [
        "fig05d.csv",
        "rk.csv",
        "fig03-rk.csv",
        "tp.json",
        "fig05.png",
        "report/README.md",
        "man/hypoid-sweep.1",
    ] {
        assert!(dir.join(f).is_file(), "no {f}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
