//! Running the real binary from the command-line tests.
// (each test file uses a part of it)
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::Command;

/// Exit code, standard output and standard error of `hypoid ARGS…`.
pub fn hypoid(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_hypoid"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// An empty folder of this test process's own, named after the calling
/// module too: all modules share one process, and `units` and
/// `figure_options` both ask for "units".
#[track_caller]
pub fn scratch(name: &str) -> PathBuf {
    let file = std::panic::Location::caller().file();
    let module = file
        .rsplit_once("integration/")
        .map_or(file, |(_, m)| m)
        .trim_end_matches(".rs")
        .replace('/', "-");
    let d = std::env::temp_dir().join(format!("hypoid-{}-{module}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}
