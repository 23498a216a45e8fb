//! `--down-start rest|up-end` on the commands and in the explorer: taken,
//! honoured, recorded in the meta and said on the status line.

use crate::util::run::{hypoid, scratch};
use crate::util::screen::{render, text};
use hypoid::tui::app::{App, Effect};
use hypoid::tui::theme::Theme;
use hypoid_core::DownStart;

fn json(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = hypoid(args);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).unwrap()
}

#[test]
fn a_chained_sweep_starts_down_where_up_ended_and_its_meta_says_so() {
    // fig03 up to 0.88 ends up on the resonant branch; from rest the top
    // point is on the low one
    let args = [
        "sweep", "--preset", "fig03", "--from", "0.84", "--to", "0.88",
    ];
    let f_rms = |d: &serde_json::Value, dir: &str| -> Vec<f64> {
        let pts = d["points"].as_array().unwrap();
        let of = pts.iter().filter(|p| p["direction"] == dir);
        of.map(|p| p["f_rms"].as_f64().unwrap()).collect()
    };
    let chained = json(&[&args[..], &["--format", "json", "--down-start", "up-end"]].concat());
    assert_eq!(chained["meta"]["settings"]["down_start"], "up_end");
    let (up, down) = (f_rms(&chained, "up"), f_rms(&chained, "down"));
    let (a, b) = (*up.last().unwrap(), down[0]);
    assert!((a - b).abs() <= 1e-9 * a, "{a} against {b}");
    let rest = json(&[&args[..], &["--format", "json"]].concat());
    assert_eq!(rest["meta"]["settings"]["down_start"], "rest");
    assert!(f_rms(&rest, "down")[0] < 0.5 * a);
}

#[test]
fn a_bad_down_start_is_bad_input_naming_the_choices() {
    for cmd in ["sweep", "map", "figure"] {
        let (code, _, err) = hypoid(&[cmd, "--down-start", "chained"]);
        assert_eq!(code, 2, "{cmd}: {err}");
        assert!(err.contains("expected rest or up-end"), "{cmd}: {err}");
    }
}

#[test]
fn the_map_and_the_figure_take_it_and_the_figure_says_so() {
    let dir = scratch("down-start");
    let map = dir.join("m.csv");
    let (code, _, err) = hypoid(&[
        "map",
        "--preset",
        "fig03",
        "--x",
        "omega=0.84:0.88:0.02",
        "--y",
        "rk=1:1.2:0.2",
        "--down-start",
        "up-end",
        "-o",
        map.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&map).unwrap();
    assert!(text.contains(r#""down_start":"up_end""#), "{text}");
    let svg = dir.join("f.svg");
    let (code, _, err) = hypoid(&[
        "figure",
        "--preset",
        "fig03",
        "--from",
        "0.84",
        "--to",
        "0.88",
        "--down-start",
        "up-end",
        "-o",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let legend = std::fs::read_to_string(&svg).unwrap();
    assert!(legend.contains("decreasing ω (dashed), from the up end"));
    // from rest, the default, the legend is as it always was
    let (code, _, err) = hypoid(&[
        "figure",
        "--preset",
        "fig03",
        "--from",
        "0.84",
        "--to",
        "0.88",
        "-o",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let legend = std::fs::read_to_string(&svg).unwrap();
    assert!(legend.contains("decreasing ω (dashed)") && !legend.contains("up end"));
}

#[test]
fn the_explorer_sweeps_chained_says_so_and_keeps_it_for_the_next_case() {
    let mut app = App::load("fig03").unwrap();
    let status = |app: &App| text(&render(app, &Theme::color(), 120, 40));
    assert!(!status(&app).contains("from the up end"));
    app.set_down_start(DownStart::UpEnd);
    let fx = app.restart();
    let Some(Effect::Sweep(job)) = fx.first() else {
        panic!("{fx:?}")
    };
    assert_eq!(job.settings.down_start, DownStart::UpEnd);
    assert!(
        status(&app).contains("↓from the up end"),
        "{}",
        status(&app)
    );
    // a case opened later is swept the same way, and not "modified" by it
    app.load_preset("fig05d");
    assert_eq!(app.setup.settings.down_start, DownStart::UpEnd);
    assert!(!app.is_modified());
}

#[test]
fn the_config_file_and_the_flag_set_it() {
    let home = scratch("down-start-config");
    let print = |flags: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_hypoid"))
            .arg("--print-config")
            .args(flags)
            .env("XDG_CONFIG_HOME", &home)
            .output()
            .unwrap();
        String::from_utf8(out.stdout).unwrap()
    };
    assert!(print(&[]).contains("down_start: rest"));
    let chained = print(&["--down-start", "up-end"]);
    assert!(chained.contains("down_start: up_end"), "{chained}");
    // the file written back is read as it was printed
    std::fs::create_dir_all(home.join("hypoid")).unwrap();
    std::fs::write(home.join("hypoid/config.ron"), &chained).unwrap();
    assert!(print(&[]).contains("down_start: up_end"));
}
