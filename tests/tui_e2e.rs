//! The real binary in a pseudo-terminal: it draws the chart, takes keys,
//! shows help, quits on `q` with exit code 0 and leaves the alternate screen.

use portable_pty::{CommandBuilder, PtySize, native_pty_system};
use std::io::{Read, Write};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

struct Session {
    screen: Arc<Mutex<vt100::Parser>>,
    writer: Box<dyn Write + Send>,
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

    s.send("q");
    let deadline = Instant::now() + Duration::from_secs(10);
    let status = loop {
        if let Some(st) = child.try_wait().unwrap() {
            break st;
        }
        assert!(Instant::now() < deadline, "still running after q");
        std::thread::sleep(Duration::from_millis(50));
    };
    assert!(status.success(), "exit status {status:?}");
    std::thread::sleep(Duration::from_millis(200));
    let parser = s.screen.lock().unwrap();
    assert!(
        !parser.screen().alternate_screen(),
        "left in the alternate screen"
    );
    assert!(!parser.screen().hide_cursor(), "cursor left hidden");
}

/// A session of the explorer in a pseudo-terminal, with its child process.
fn launch() -> (Session, Box<dyn portable_pty::Child + Send + Sync>) {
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
    cmd.env_remove("NO_COLOR");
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
        let deadline = Instant::now() + Duration::from_secs(10);
        let status = loop {
            if let Some(st) = child.try_wait().unwrap() {
                break st;
            }
            assert!(Instant::now() < deadline, "SIG{name}: still running");
            std::thread::sleep(Duration::from_millis(50));
        };
        assert_eq!(status.exit_code(), 128 + number, "SIG{name}");
        std::thread::sleep(Duration::from_millis(200));
        let parser = s.screen.lock().unwrap();
        assert!(
            !parser.screen().alternate_screen(),
            "SIG{name}: left in the alternate screen"
        );
        assert!(
            !parser.screen().hide_cursor(),
            "SIG{name}: cursor left hidden"
        );
    }
}
