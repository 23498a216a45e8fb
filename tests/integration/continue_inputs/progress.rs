//! The progress line of a long run.

use super::run::{hypoid, scratch};

/// Progress goes to standard error where it is a terminal (a pseudo-terminal
/// here), and the summary after it; elsewhere only the summary.
#[test]
fn progress_shows_on_a_terminal_only() {
    use portable_pty::{CommandBuilder, PtySize, native_pty_system};
    use std::io::Read;
    let dir = scratch("progress");
    let file = dir.join("fig03.csv");
    let args = ["continue", "-p", "fig03", "-o", file.to_str().unwrap()];
    let pty = native_pty_system()
        .openpty(PtySize {
            rows: 24,
            cols: 120,
            pixel_width: 0,
            pixel_height: 0,
        })
        .unwrap();
    let mut cmd = CommandBuilder::new(env!("CARGO_BIN_EXE_hypoid"));
    cmd.args(args);
    cmd.env("TERM", "xterm-256color");
    let mut child = pty.slave.spawn_command(cmd).unwrap();
    drop(pty.slave);
    let mut reader = pty.master.try_clone_reader().unwrap();
    let seen = std::thread::spawn(move || {
        let mut all = Vec::new();
        let mut buf = [0u8; 4096];
        while let Ok(n) = reader.read(&mut buf) {
            if n == 0 {
                break;
            }
            all.extend_from_slice(&buf[..n]);
        }
        String::from_utf8_lossy(&all).into_owned()
    });
    let status = child.wait().unwrap();
    drop(pty.master);
    let seen = seen.join().unwrap();
    assert_eq!(status.exit_code(), 0, "{seen}");
    assert!(seen.contains("continue"), "{seen}");
    assert!(seen.contains(" points, "), "no progress line: {seen}");
    assert!(seen.contains("branch 0: "), "{seen}");
    // not a terminal: the summary alone
    let (code, _, err) = hypoid(&args);
    assert_eq!(code, 0);
    assert!(err.lines().all(|l| l.starts_with("branch ")), "{err}");
}
