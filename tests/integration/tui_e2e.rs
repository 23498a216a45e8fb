//! The real binary in a pseudo-terminal: it draws the chart, takes keys,
//! shows help, quits on `q` with exit code 0 and leaves the alternate screen.

use portable_pty::{CommandBuilder, PtySize, native_pty_system};
use std::io::{Read, Write};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

struct Session {
    screen: Arc<Mutex<vt100::Parser>>,
    writer: Box<dyn Write + Send>,
    /// Kept open: the terminal's modes live as long as its master does.
    master: Box<dyn portable_pty::MasterPty + Send>,
}

impl Session {
    fn contents(&self) -> String {
        self.screen.lock().unwrap().screen().contents()
    }

    fn wait_for(&self, what: &str, ok: impl Fn(&str) -> bool) -> String {
        let deadline = Instant::now() + Duration::from_secs(60);
        loop {
            let text = self.contents();
            if ok(&text) {
                return text;
            }
            assert!(
                Instant::now() < deadline,
                "timed out waiting for {what}:\n{text}"
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    /// The terminal as the explorer must leave it: main screen, cursor shown,
    /// line editing and echo back on (what `stty -a` shows).
    fn assert_restored(&self, what: &str) {
        std::thread::sleep(Duration::from_millis(200));
        {
            let parser = self.screen.lock().unwrap();
            assert!(
                !parser.screen().alternate_screen(),
                "{what}: left in the alternate screen"
            );
            assert!(!parser.screen().hide_cursor(), "{what}: cursor left hidden");
        }
        let tty = self.master.tty_name().expect("the pty's name");
        let out = std::process::Command::new("stty")
            .arg("-a")
            .arg("-F")
            .arg(&tty)
            .output()
            .unwrap();
        let modes = String::from_utf8_lossy(&out.stdout);
        let on = |flag: &str| modes.split_whitespace().any(|w| w == flag);
        for flag in ["icanon", "echo", "isig", "opost"] {
            assert!(on(flag), "{what}: {flag} left off:\n{modes}");
        }
    }

    /// `q`, exit code 0, the terminal restored.
    fn quit(&mut self, child: &mut Box<dyn portable_pty::Child + Send + Sync>, what: &str) {
        self.send("q");
        assert_eq!(wait_exit(child, what), 0, "{what}");
        self.assert_restored(what);
    }

    fn send(&mut self, keys: &str) {
        self.writer.write_all(keys.as_bytes()).unwrap();
        self.writer.flush().unwrap();
    }
}

#[test]
fn the_explorer_runs_in_a_terminal_and_quits_cleanly() {
    let (mut s, mut child) = launch();
    let text = s.wait_for("both sweeps", |t| {
        t.contains("↑181/181") && t.contains("↓181/181")
    });
    assert!(s.screen.lock().unwrap().screen().alternate_screen());
    assert!(
        text.contains("table1-heavy") && text.contains("F rms vs ω"),
        "{text}"
    );
    assert!(text.contains('□'), "no points on the chart:\n{text}");

    // tp one step up: the preset is marked modified and the sweep reruns
    s.send("j");
    s.send("\x1b[C");
    s.wait_for("the change", |t| {
        t.contains("Tp = 2.11") && t.contains("(modified)")
    });
    s.wait_for("the new sweep", |t| {
        t.contains("↓181/181") && t.contains("[done]")
    });

    s.send("?");
    s.wait_for("help", |t| t.contains("Esc closes)"));
    s.send("?");
    s.wait_for("help to close", |t| !t.contains("Esc closes)"));

    s.quit(&mut child, "q");
}

/// A session of the explorer in a pseudo-terminal, with its child process.
fn launch() -> (Session, Box<dyn portable_pty::Child + Send + Sync>) {
    launch_with(None)
}

/// The same, with `HYPOID_FAULT` set to inject a panic.
fn launch_with(fault: Option<&str>) -> (Session, Box<dyn portable_pty::Child + Send + Sync>) {
    launch_env(fault, &[])
}

/// The same, with more environment.
fn launch_env(
    fault: Option<&str>,
    env: &[(&str, &str)],
) -> (Session, Box<dyn portable_pty::Child + Send + Sync>) {
    let pty = native_pty_system()
        .openpty(PtySize {
            rows: 24,
            cols: 80,
            pixel_width: 0,
            pixel_height: 0,
        })
        .unwrap();
    let mut cmd = CommandBuilder::new(env!("CARGO_BIN_EXE_hypoid"));
    cmd.env("TERM", "xterm-256color");
    // (a UTF-8 locale, whatever the test's own: else the explorer is ASCII)
    cmd.env("LANG", "C.UTF-8");
    cmd.env_remove("LC_ALL");
    cmd.env_remove("LC_CTYPE");
    cmd.env_remove("NO_COLOR");
    match fault {
        Some(f) => cmd.env("HYPOID_FAULT", f),
        None => cmd.env_remove("HYPOID_FAULT"),
    }
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.cwd(std::env::temp_dir());
    let child = pty.slave.spawn_command(cmd).unwrap();
    drop(pty.slave);
    let screen = Arc::new(Mutex::new(vt100::Parser::new(
        std::num::NonZeroU16::new(24).unwrap(),
        std::num::NonZeroU16::new(80).unwrap(),
        0,
    )));
    let mut reader = pty.master.try_clone_reader().unwrap();
    let sink = screen.clone();
    std::thread::spawn(move || {
        let mut buf = [0u8; 8192];
        while let Ok(n) = reader.read(&mut buf) {
            if n == 0 {
                break;
            }
            sink.lock().unwrap().process(&buf[..n]);
        }
    });
    let s = Session {
        screen,
        writer: pty.master.take_writer().unwrap(),
        master: pty.master,
    };

    (s, child)
}

/// An SSH hang-up, a terminate, a quit or an interrupt: the explorer leaves
/// the alternate screen, shows the cursor and exits with 128 + the signal.
#[test]
fn every_ending_signal_restores_the_terminal() {
    for (name, number) in [("TERM", 15), ("HUP", 1), ("QUIT", 3), ("INT", 2)] {
        let (s, mut child) = launch();
        s.wait_for("the chart", |t| t.contains("F rms vs ω"));
        let pid = child.process_id().expect("a pid").to_string();
        let sent = std::process::Command::new("kill")
            .args([format!("-{name}"), pid])
            .status()
            .unwrap();
        assert!(sent.success());
        let what = format!("SIG{name}");
        assert_eq!(wait_exit(&mut child, &what), 128 + number, "{what}");
        s.assert_restored(&format!("SIG{name}"));
    }
}

fn wait_exit(child: &mut Box<dyn portable_pty::Child + Send + Sync>, what: &str) -> u32 {
    let deadline = Instant::now() + Duration::from_secs(10);
    loop {
        if let Some(st) = child.try_wait().unwrap() {
            return st.exit_code();
        }
        assert!(Instant::now() < deadline, "{what}: still running");
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// A panic in the UI thread: the terminal is restored before the message,
/// which stays readable on the main screen, and the exit code is Rust's 101.
#[test]
fn a_panic_in_the_ui_restores_the_terminal_and_says_why() {
    let (mut s, mut child) = launch_with(Some("ui"));
    s.wait_for("the chart", |t| t.contains("F rms vs ω"));
    s.send("j");
    assert_eq!(wait_exit(&mut child, "UI panic"), 101);
    s.assert_restored("a UI panic");
    let text = s.contents();
    assert!(text.contains("injected fault (HYPOID_FAULT=ui)"), "{text}");
}

/// A panic in a solver thread: the explorer stays up, says so in the status
/// line, and still quits cleanly on `q`.
#[test]
fn a_panic_in_a_worker_is_shown_and_the_explorer_goes_on() {
    let (mut s, mut child) = launch_with(Some("worker"));
    s.wait_for("the panic reported", |t| t.contains("solver panicked"));
    s.send("j");
    s.send("\x1b[C");
    s.wait_for("a change to be taken", |t| {
        t.contains("2.11") && t.contains("(modified)")
    });
    s.quit(&mut child, "q after a worker panic");
}

/// The Ctrl-C key (raw mode makes it a key, not a signal) quits like `q`.
#[test]
fn the_ctrl_c_key_quits_cleanly() {
    let (mut s, mut child) = launch();
    s.wait_for("the chart", |t| t.contains("F rms vs ω"));
    s.send("\x03");
    assert_eq!(wait_exit(&mut child, "Ctrl-C"), 0);
    s.assert_restored("Ctrl-C");
}

/// 5,000 pasted characters, as a terminal sends them with bracketed paste:
/// in normal mode they run as no keys (nothing saved, nothing quit); in the
/// value editor they are cut to its length; either way the explorer answers
/// the next key at once.
#[test]
fn a_long_paste_never_runs_as_keys_nor_wedges_input() {
    let paste = |body: &str| format!("\x1b[200~{body}\x1b[201~");
    let (mut s, mut child) = launch();
    s.wait_for("the chart", |t| t.contains("F rms vs ω"));
    // in normal mode: text full of keys (s saves, e exports, q quits)
    let keys = "see the plot? q ".repeat(313);
    s.send(&paste(&keys[..5000]));
    s.wait_for("the hint", |t| t.contains("paste ignored"));
    assert!(child.try_wait().unwrap().is_none(), "a paste quit");
    // in the editor: Enter on Tp, 5,000 digits, Enter
    s.send("j\r");
    s.send(&paste(&"7".repeat(5000)));
    s.wait_for("the cut", |t| t.contains("paste cut to"));
    s.send("\r");
    s.wait_for("the value taken, in short form", |t| {
        t.contains("Tp = 7.77778e63")
    });
    s.send("?");
    s.wait_for("help", |t| t.contains("Esc closes)"));
    s.send("q");
    s.quit(&mut child, "q after the pastes");
}

/// Esc then a key, sent together as a slow link bundles them: the editor
/// closes and the key acts on its own; it is never typed.
#[test]
fn esc_then_a_key_closes_the_editor_and_is_not_typed() {
    let (mut s, mut child) = launch();
    s.wait_for("the chart", |t| t.contains("F rms vs ω"));
    s.send("j\r");
    s.wait_for("the editor's cursor", |t| t.contains("2.01▏"));
    s.send("\x1bj");
    s.wait_for("the editor closed", |t| !t.contains('▏'));
    let text = s.contents();
    assert!(!text.contains("2.01j"), "the key was typed:\n{text}");
    s.quit(&mut child, "q after Esc-j");
}

/// The C locale gets the ASCII fallback with no option given, and a dumb
/// terminal is told what works instead of being drawn on.
#[test]
fn a_c_locale_gets_ascii_and_a_dumb_terminal_a_message() {
    let (mut s, mut child) = launch_env(None, &[("LC_ALL", "C")]);
    // the whole first frame: its chart title comes before the rows below it
    let text = s.wait_for("the chart and the rows", |t| {
        t.contains("F rms vs w") && t.contains("lambda_pa")
    });
    assert!(text.is_ascii(), "{text}");
    assert!(text.contains("lambda_pa"), "{text}");
    s.quit(&mut child, "q in ASCII");

    let (s, mut child) = launch_env(None, &[("TERM", "dumb")]);
    assert_ne!(wait_exit(&mut child, "TERM=dumb"), 0);
    let text = s.wait_for("the message", |t| t.contains("TERM=dumb"));
    assert!(text.contains("hypoid sweep"), "{text}");
}
