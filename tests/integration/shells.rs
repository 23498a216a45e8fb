//! What a shell user gets besides the commands: completion scripts, the
//! manual page, and the explorer's options from its config file.

use crate::util::run;
use run::{hypoid, scratch};
use std::process::Command;

#[test]
fn completions_for_every_shell_and_a_manual_page() {
    for (shell, mark) in [
        ("bash", "_hypoid()"),
        ("zsh", "#compdef hypoid"),
        ("fish", "complete -c hypoid"),
        ("elvish", "hypoid"),
        ("powershell", "hypoid"),
    ] {
        let (code, out, err) = hypoid(&["completions", shell]);
        assert_eq!(code, 0, "{shell}: {err}");
        assert!(out.contains(mark), "{shell}: no {mark}");
        // the subcommands and the explorer's flags are completed
        assert!(
            out.contains("sweep") && out.contains("print-config"),
            "{shell}"
        );
    }
    let (code, _, err) = hypoid(&["completions", "tcsh"]);
    assert_eq!(code, 2, "an unknown shell: {err}");
    let (code, man, err) = hypoid(&["man"]);
    assert_eq!(code, 0, "{err}");
    assert!(man.contains(".TH hypoid 1"), "{man}");
    assert!(
        man.contains("print\\-config") && man.contains("sweep"),
        "{man}"
    );
    // a page per subcommand with --dir
    let dir = scratch("man");
    let (code, _, err) = hypoid(&["man", "--dir", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    for page in [
        "hypoid.1",
        "hypoid-sweep.1",
        "hypoid-map.1",
        "hypoid-trace.1",
    ] {
        let text = std::fs::read_to_string(dir.join(page)).unwrap();
        let title = format!(".TH {} 1", page.trim_end_matches(".1"));
        assert!(text.contains(&title), "{page}: no {title}");
    }
    let (code, _, err) = hypoid(&["man", "--dir", "/nonexistent/here"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("cannot write"), "{err}");
}

/// `--print-config` in a folder of its own as the config home.
fn print_config(home: &std::path::Path, flags: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_hypoid"))
        .arg("--print-config")
        .args(flags)
        .env("XDG_CONFIG_HOME", home)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn the_config_file_sets_defaults_flags_override_it_and_a_bad_one_says_where() {
    let home = scratch("config");
    let (code, out, err) = print_config(&home, &[]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("no config file") && out.contains("fps: 20"),
        "{out}"
    );
    std::fs::create_dir_all(home.join("hypoid")).unwrap();
    let file = home.join("hypoid/config.ron");
    std::fs::write(
        &file,
        "(\n  fps: 8,\n  marker: dot,\n  preset: \"fig03\",\n  mouse: true,\n)\n",
    )
    .unwrap();
    let (code, out, _) = print_config(&home, &["--fps", "30", "--ascii"]);
    assert_eq!(code, 0);
    for want in [
        "fps: 30",
        "marker: dot",
        "preset: \"fig03\"",
        "mouse: true",
        "ascii: true",
    ] {
        assert!(out.contains(want), "no {want} in\n{out}");
    }
    assert!(out.contains(&file.display().to_string()), "{out}");
    std::fs::write(&file, "(\n  fps: 8,\n  colour: true,\n)\n").unwrap();
    let (code, _, err) = print_config(&home, &[]);
    assert_eq!(code, 2);
    assert!(
        err.contains("config.ron:3:3") && err.contains("colour"),
        "{err}"
    );
    // a preset the file names that is not there: the message says where
    std::fs::write(&file, "(\n  preset: \"no-such\",\n)\n").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_hypoid"))
        .env("XDG_CONFIG_HOME", &home)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("config.ron: preset: no-such"), "{err}");
}
