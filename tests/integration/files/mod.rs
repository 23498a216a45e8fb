//! Every file safe: one writer per target, readers that take only regular
//! files, write-protected targets left alone, and map rows checked against
//! the map before `merge` or `--resume` keeps them.

mod rows;
use crate::util::run;
use run::{hypoid, scratch};

use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_hypoid");
/// 3 rows of 3 frequencies: a second's work.
const TINY: [&str; 7] = [
    "map",
    "-p",
    "table1-light",
    "--y",
    "rk=0.5:0.7:0.1",
    "--x",
    "omega=1:1.02:0.01",
];

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// `hypoid ARGS` that must end within `secs`: a reader that blocks fails
/// the test instead of hanging it.
fn within(secs: u64, args: &[&str]) -> (i32, String) {
    let mut child = Command::new(BIN)
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut err).unwrap();
            return (status.code().unwrap_or(-1), err);
        }
        if start.elapsed() > Duration::from_secs(secs) {
            child.kill().unwrap();
            let _ = child.wait();
            panic!("hypoid {args:?} still running after {secs} s");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn mkfifo(p: &Path) {
    assert!(Command::new("mkfifo").arg(p).status().unwrap().success());
}

/// The three shards of the tiny map, written to `dir/s.K.csv`.
fn shards(dir: &Path) -> Vec<PathBuf> {
    (0..3)
        .map(|k| {
            let out = dir.join(format!("s.{k}.csv"));
            let shard = format!("{k}/3");
            let mut args = TINY.to_vec();
            args.extend(["--shard", &shard, "-o", s(&out)]);
            let (code, _, err) = hypoid(&args);
            assert_eq!(code, 0, "{err}");
            out
        })
        .collect()
}

#[test]
fn a_second_writer_of_one_target_is_refused_naming_the_first_and_a_dead_ones_lock_blocks_nobody() {
    let d = scratch("two-writers");
    let out = d.join("cc.csv");
    // long enough to be running while the others try
    let mut first = Command::new(BIN)
        .args(["map", "-p", "table1-light", "--y", "rk=0.25:2:0.05"])
        .args(["--threads", "1", "-o", s(&out)])
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let lock = d.join(".cc.csv.lock");
    let start = Instant::now();
    while !std::fs::read_to_string(&lock).is_ok_and(|t| t.starts_with(&first.id().to_string())) {
        assert!(start.elapsed() < Duration::from_secs(20), "no lock taken");
        std::thread::sleep(Duration::from_millis(20));
    }
    let pid = format!("process {}", first.id());
    let mut second = TINY.to_vec();
    second.extend(["--set", "tp=0.5", "-o", s(&out)]);
    let (code, _, err) = hypoid(&second);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains(&pid) && err.contains("cc.csv"), "{err}");
    // any other write to the same target too
    let (code, _, err) = hypoid(&["sweep", "--from", "1", "--to", "1.01", "-o", s(&out)]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains(&pid), "{err}");
    // killed outright: its lock file stays, with a pid that is gone
    first.kill().unwrap();
    first.wait().unwrap();
    assert!(lock.exists());
    let mut again = TINY.to_vec();
    again.extend(["-o", s(&out)]);
    let (code, _, err) = hypoid(&again);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.contains("# y: rk=0.5:0.7:0.1"), "{text}");
    assert!(!lock.exists(), "a finished writer removes its lock file");
}

#[test]
fn devices_fifos_and_links_to_them_are_refused_at_once_naming_the_files_kind() {
    let d = scratch("readers");
    let parts = shards(&d);
    let out = d.join("x.csv");
    let (code, err) = within(
        10,
        &[
            "merge",
            s(&parts[0]),
            "/dev/zero",
            s(&parts[2]),
            "-o",
            s(&out),
        ],
    );
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("/dev/zero") && err.contains("not a regular file"),
        "{err}"
    );
    let fifo = d.join("s.1.fifo");
    mkfifo(&fifo);
    let (code, err) = within(
        10,
        &["merge", s(&parts[0]), s(&fifo), s(&parts[2]), "-o", s(&out)],
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("s.1.fifo") && err.contains("a map"), "{err}");
    assert!(!out.exists());
    // --resume where the partial file is a link to /dev/zero, or a FIFO
    for (name, make) in [
        (
            "z",
            &(|p: &Path| std::os::unix::fs::symlink("/dev/zero", p).unwrap()) as &dyn Fn(&Path),
        ),
        ("f", &|p: &Path| mkfifo(p)),
    ] {
        let target = d.join(format!("{name}.csv"));
        make(&d.join(format!("{name}.csv.partial")));
        let mut args = TINY.to_vec();
        args.extend(["--resume", "-o", s(&target)]);
        let (code, err) = within(10, &args);
        assert_eq!(code, 2, "{name}: {err}");
        assert!(
            err.contains(".partial") && err.contains("not a regular file"),
            "{err}"
        );
    }
    // a mesh table and a config file are named as what they are
    let preset = d.join("table.ron");
    std::fs::write(&preset, "(title: \"t\", mesh_table: \"/dev/zero\")\n").unwrap();
    let (code, err) = within(
        10,
        &["sweep", "-p", s(&preset), "--from", "1", "--to", "1.01"],
    );
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("mesh table") && !err.contains("preset (a RON"),
        "{err}"
    );
    let home = d.join("config");
    std::fs::create_dir_all(home.join("hypoid")).unwrap();
    std::os::unix::fs::symlink("/dev/zero", home.join("hypoid/config.ron")).unwrap();
    let out = Command::new(BIN)
        .arg("--print-config")
        .env("XDG_CONFIG_HOME", &home)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("config file") && !err.contains("preset"),
        "{err}"
    );
}

/// The effective uid, from the owner of this process's /proc entry.
fn euid() -> u32 {
    use std::os::unix::fs::MetadataExt;
    std::fs::metadata("/proc/self").unwrap().uid()
}

const NOBODY: u32 = 65534;

/// `hypoid ARGS` in `dir`, as user nobody where the test runs as root (root
/// may write anything, so the shell's `>` would too).
fn as_user(dir: &Path, args: &[&str]) -> (i32, String) {
    let bin = dir.join("hypoid");
    if !bin.exists() {
        std::fs::copy(BIN, &bin).unwrap();
        std::fs::set_permissions(&bin, std::fs::Permissions::from_mode(0o755)).unwrap();
    }
    let mut cmd = Command::new(&bin);
    cmd.args(args).current_dir(dir);
    if euid() == 0 {
        use std::os::unix::process::CommandExt;
        cmd.uid(NOBODY).gid(NOBODY);
    }
    let out = cmd.output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_target_the_user_could_not_write_with_the_shell_is_refused_and_left_as_it_was() {
    use std::os::unix::fs::MetadataExt;
    let d = scratch("protected");
    let root = euid() == 0;
    if root {
        std::os::unix::fs::chown(&d, Some(NOBODY), Some(NOBODY)).unwrap();
    }
    let parts = shards(&d);
    for p in &parts {
        std::fs::set_permissions(p, std::fs::Permissions::from_mode(0o644)).unwrap();
    }
    let keep = |name: &str| {
        let p = d.join(name);
        std::fs::write(&p, "precious\n").unwrap();
        if root {
            std::os::unix::fs::chown(&p, Some(NOBODY), Some(NOBODY)).unwrap();
        }
        std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o444)).unwrap();
        p
    };
    let map: Vec<&str> = TINY[..].iter().copied().chain(["-o", "keep.csv"]).collect();
    let merge = ["merge", "s.0.csv", "s.1.csv", "s.2.csv", "-o", "keep.csv"];
    let figure = [
        "figure",
        "-p",
        "table1-light",
        "--from",
        "1",
        "--to",
        "1.02",
        "-o",
        "keep.svg",
    ];
    let sweep = [
        "sweep",
        "-p",
        "table1-light",
        "--from",
        "1",
        "--to",
        "1.01",
        "-o",
        "keep.csv",
    ];
    for args in [&sweep[..], &map, &merge, &figure] {
        let name = args.last().unwrap();
        let p = keep(name);
        let (code, err) = as_user(&d, args);
        assert_eq!(code, 1, "{args:?}: {err}");
        assert!(
            err.contains(name) && err.contains("ermission denied"),
            "{err}"
        );
        assert_eq!(
            std::fs::read_to_string(&p).unwrap(),
            "precious\n",
            "{args:?}"
        );
        let names: Vec<String> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.contains("keep"))
            .collect();
        assert_eq!(names, [name.to_string()], "{args:?} left files behind");
        std::fs::remove_file(&p).unwrap();
    }
    if root {
        // someone else's protected file in a folder anyone may write
        let open = d.join("shared");
        std::fs::create_dir(&open).unwrap();
        std::fs::set_permissions(&open, std::fs::Permissions::from_mode(0o777)).unwrap();
        let theirs = open.join("keep.csv");
        std::fs::write(&theirs, "precious\n").unwrap();
        std::fs::set_permissions(&theirs, std::fs::Permissions::from_mode(0o444)).unwrap();
        let mut args = sweep.to_vec();
        *args.last_mut().unwrap() = "shared/keep.csv";
        let (code, err) = as_user(&d, &args);
        assert_eq!(code, 1, "{err}");
        let m = std::fs::metadata(&theirs).unwrap();
        assert_eq!(
            (m.uid(), std::fs::read_to_string(&theirs).unwrap().as_str()),
            (0, "precious\n")
        );
    }
}

#[test]
fn a_map_stopped_by_sigterm_says_that_resume_continues_its_partial_file() {
    let d = scratch("sigterm");
    let out = d.join("m.csv");
    let child = Command::new(BIN)
        .args(["map", "-p", "table1-light", "--y", "rk=0.25:2:0.05"])
        .args(["--threads", "1", "-o", s(&out)])
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while !d.join(".m.csv.lock").exists() {
        assert!(start.elapsed() < Duration::from_secs(20), "no lock taken");
        std::thread::sleep(Duration::from_millis(20));
    }
    let pid = child.id().to_string();
    assert!(
        Command::new("kill")
            .args(["-TERM", &pid])
            .status()
            .unwrap()
            .success()
    );
    let done = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&done.stderr);
    assert_eq!(done.status.code(), Some(143), "{err}");
    assert!(
        err.contains("m.csv.partial") && err.contains("--resume"),
        "{err}"
    );
    assert!(d.join("m.csv.partial").exists() && !out.exists());
}
