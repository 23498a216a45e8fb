//! What the scheduler tests share: finding the tools (or skipping), scratch
//! folders, commands with a deadline, comparing files.

pub mod slurm;

use std::io::Write;
use std::os::unix::fs::PermissionsExt;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// Where daemons live when root's PATH lacks them.
const SBIN: [&str; 3] = ["/usr/local/sbin", "/usr/sbin", "/sbin"];

/// `name` on PATH (or in an sbin folder), as an executable file.
pub fn find_tool(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH").unwrap_or_default();
    std::env::split_paths(&path)
        .chain(SBIN.iter().map(PathBuf::from))
        .map(|dir| dir.join(name))
        .find(|p| {
            p.metadata()
                .is_ok_and(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
        })
}

/// The tools' paths in the order asked, or None after saying the test is
/// skipped; with HYPOID_REQUIRE_SCHEDULERS=1 a missing tool fails the test.
pub fn tools_or_skip(what: &str, tools: &[&str], packages: &str) -> Option<Vec<PathBuf>> {
    let found: Vec<Option<PathBuf>> = tools.iter().map(|t| find_tool(t)).collect();
    let missing: Vec<&str> = tools
        .iter()
        .zip(&found)
        .filter(|(_, f)| f.is_none())
        .map(|(t, _)| *t)
        .collect();
    if missing.is_empty() {
        return Some(found.into_iter().flatten().collect());
    }
    let missing = missing.join(", ");
    assert!(
        std::env::var("HYPOID_REQUIRE_SCHEDULERS").as_deref() != Ok("1"),
        "{what} not installed (missing {missing}) and HYPOID_REQUIRE_SCHEDULERS=1 \
         requires it: apt-get install {packages}"
    );
    // Straight to the process's stderr: the test harness captures eprintln!
    // of a passing test, and a skip must show.
    let _ = writeln!(
        std::io::stderr(),
        "skipped: {what} not installed (apt-get install {packages}; \
         HYPOID_REQUIRE_SCHEDULERS=1 makes this a failure); missing {missing}"
    );
    None
}

/// A folder of its own under the temp dir, emptied first; removed when the
/// test passes, kept (and named) when it fails.
pub struct Scratch(pub PathBuf);

impl Scratch {
    pub fn new(name: &str) -> Scratch {
        let dir =
            std::env::temp_dir().join(format!("hypoid-schedulers-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Scratch(dir)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if std::thread::panicking() {
            let _ = writeln!(std::io::stderr(), "kept for a look: {}", self.0.display());
        } else {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

/// The test binary's folder first on PATH, so that jobs find this `hypoid`.
pub fn path_with_hypoid() -> std::ffi::OsString {
    let bin = Path::new(env!("CARGO_BIN_EXE_hypoid")).parent().unwrap();
    let rest = std::env::var_os("PATH").unwrap_or_default();
    let dirs = std::iter::once(bin.to_path_buf()).chain(std::env::split_paths(&rest));
    std::env::join_paths(dirs).unwrap()
}

pub struct Ran {
    pub status: ExitStatus,
    pub stdout: String,
    pub stderr: String,
}

impl Ran {
    /// The output, for a failure message.
    pub fn said(&self) -> String {
        format!(
            "{}\n--- stdout\n{}--- stderr\n{}",
            self.status, self.stdout, self.stderr
        )
    }
}

/// Runs `cmd` in a process group of its own to the end, or kills the group at
/// the deadline and panics. Output goes through files in `dir` (no pipe to
/// fill up).
pub fn run(cmd: &mut Command, dir: &Path, timeout: Duration) -> Ran {
    static N: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let (out, err) = (
        dir.join(format!("run{n}.out")),
        dir.join(format!("run{n}.err")),
    );
    let what = format!("{cmd:?}");
    let mut child = cmd
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out).unwrap())
        .stderr(std::fs::File::create(&err).unwrap())
        .process_group(0)
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start {what}: {e}"));
    let deadline = Instant::now() + timeout;
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if Instant::now() > deadline {
            // the whole group: parallel's jobs too
            let _ = Command::new("kill")
                .args(["-KILL", "--", &format!("-{}", child.id())])
                .status();
            let _ = child.wait();
            panic!(
                "{what} did not end within {timeout:?}\n--- stdout\n{}--- stderr\n{}",
                read(&out),
                read(&err)
            );
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    Ran {
        status,
        stdout: read(&out),
        stderr: read(&err),
    }
}

/// A file's text, or why not (for failure messages).
pub fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| format!("({}: {e})\n", path.display()))
}

/// The last `n` lines of a file, headed by its name.
pub fn tail(path: &Path, n: usize) -> String {
    let text = read(path);
    let lines: Vec<&str> = text.lines().collect();
    let from = lines.len().saturating_sub(n);
    format!("--- {}\n{}\n", path.display(), lines[from..].join("\n"))
}

/// The merged map is the single run's, byte for byte.
pub fn assert_same_bytes(merged: &Path, single: &Path) {
    let (a, b) = (
        std::fs::read(merged).unwrap(),
        std::fs::read(single).unwrap(),
    );
    if a == b {
        return;
    }
    let (ta, tb) = (String::from_utf8_lossy(&a), String::from_utf8_lossy(&b));
    let diff = ta
        .lines()
        .zip(tb.lines())
        .enumerate()
        .find(|(_, (x, y))| x != y)
        .map_or_else(
            || "one is a prefix of the other".into(),
            |(i, (x, y))| format!("line {}: merged `{x}`, single `{y}`", i + 1),
        );
    panic!(
        "{} ({} bytes, {} lines) differs from {} ({} bytes, {} lines): {diff}",
        merged.display(),
        a.len(),
        ta.lines().count(),
        single.display(),
        b.len(),
        tb.lines().count()
    );
}
