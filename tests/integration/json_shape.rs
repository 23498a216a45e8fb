//! One JSON shape for every command that writes JSON, as the README says:
//! `{"meta": {...}, "points": [...]}`, the meta naming the program.

use crate::util::run;
use run::{hypoid, scratch};

/// Every command line that writes a JSON document, small and quick.
const JSON_RUNS: &[&[&str]] = &[
    &[
        "sweep", "--preset", "fig03", "--from", "0.7", "--to", "0.8", "--step", "0.05",
    ],
    &[
        "sweep", "--preset", "fig03", "--from", "0.7", "--to", "0.8", "--step", "0.05", "--strobe",
        "4",
    ],
    &[
        "trace",
        "--preset",
        "fig03",
        "--omega",
        "0.8",
        "--periods",
        "1",
        "--samples",
        "20",
    ],
    &[
        "continue", "--preset", "fig03", "--from", "0.7", "--to", "0.9",
    ],
    &[
        "boundaries",
        "--preset",
        "fig02c",
        "--param",
        "rk",
        "--from",
        "0.5",
        "--to",
        "1",
        "--kinds",
        "fold",
    ],
    &[
        "attractors",
        "--preset",
        "fig03",
        "--omega",
        "0.85",
        "--p",
        "0:2:1",
        "--v",
        "-1:1:1",
    ],
    &[
        "stability",
        "--preset",
        "fig03",
        "--from",
        "0.85",
        "--to",
        "0.85",
        "--samples",
        "5",
    ],
    &[
        "waterfall",
        "--preset",
        "fig03",
        "--from",
        "0.8",
        "--to",
        "0.82",
    ],
    &[
        "map",
        "--preset",
        "fig03",
        "--y",
        "rk=0.5:1:0.5",
        "--x",
        "omega=0.7:0.8:0.05",
        "--threads",
        "1",
    ],
];

/// The document's top-level keys, and its points.
fn shape(what: &str, text: &str) -> Vec<serde_json::Value> {
    let doc: serde_json::Value =
        serde_json::from_str(text).unwrap_or_else(|e| panic!("{what}: not JSON ({e}):\n{text}"));
    let keys: Vec<&str> = doc
        .as_object()
        .unwrap_or_else(|| panic!("{what}: not an object"))
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(keys, ["meta", "points"], "{what}");
    let program = doc["meta"]["program"].as_str().unwrap_or_default();
    assert!(
        program.starts_with("hypoid "),
        "{what}: program {program:?}"
    );
    let points = doc["points"]
        .as_array()
        .unwrap_or_else(|| panic!("{what}: points"));
    assert!(!points.is_empty(), "{what}: no points");
    assert!(
        points.iter().all(serde_json::Value::is_object),
        "{what}: a point not an object"
    );
    points.clone()
}

#[test]
fn every_json_document_is_meta_and_points() {
    for args in JSON_RUNS {
        let what = args.join(" ");
        let (code, out, err) = hypoid(&[args, &["-f", "json"][..]].concat());
        assert_eq!(code, 0, "{what}: {err}");
        shape(&what, &out);
    }
}

#[test]
fn the_map_streams_the_same_document_to_a_file() {
    let d = scratch("json-shape-map");
    let map = JSON_RUNS.iter().find(|a| a[0] == "map").unwrap();
    let file = d.join("m.json");
    let (code, _, err) = hypoid(&[map, &["-f", "json", "-o", file.to_str().unwrap()][..]].concat());
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&file).unwrap();
    let points = shape("map -o", &text);
    // 2 rows × 3 frequencies × 2 directions, the axes in meta
    assert_eq!(points.len(), 12);
    let doc: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(doc["meta"]["y"]["name"], "rk");
    assert_eq!(doc["meta"]["y"]["values"], serde_json::json!([0.5, 1.0]));
    assert_eq!(
        doc["meta"]["omega"]["values"],
        serde_json::json!([0.7, 0.75, 0.8])
    );
    assert_eq!(points[0]["rk"], 0.5);
    assert_eq!(points[6]["rk"], 1.0);
    // streamed: one point a line, so a line-wise reader can follow a run
    assert!(text.lines().count() > points.len(), "{text}");
}

#[test]
fn a_trace_document_holds_the_csv_rows() {
    let args = [
        "trace",
        "--preset",
        "automotive-light",
        "--omega",
        "0.8",
        "--periods",
        "1",
    ];
    let si = ["--samples", "10", "--units", "si"];
    let (code, json, err) = hypoid(&[&args[..], &si, &["-f", "json"]].concat());
    assert_eq!(code, 0, "{err}");
    let points = shape("trace", &json);
    let (code, csv, err) = hypoid(&[&args[..], &si].concat());
    assert_eq!(code, 0, "{err}");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(points.len(), lines.count(), "a point per CSV row");
    // the CSV's columns, SI ones too, and nothing else
    let keys: Vec<&str> = points[0]
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    let (mut want, mut got) = (header.clone(), keys);
    want.sort_unstable();
    got.sort_unstable();
    assert_eq!(got, want);
    let doc: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(doc["meta"]["extra"]["omega"], 0.8);
    assert!(doc["meta"]["extra"]["d"].is_number());
}

/// The commands whose `--help` offers json are exactly the ones above, so a
/// new one cannot leave the shape unchecked.
#[test]
fn the_runs_above_cover_every_command_with_json() {
    let (code, help, _) = hypoid(&["--help"]);
    assert_eq!(code, 0);
    let commands = help
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next());
    let mut with_json: Vec<String> = Vec::new();
    for c in commands.filter(|&c| c != "help") {
        let (code, sub, err) = hypoid(&[c, "--help"]);
        assert_eq!(code, 0, "{c}: {err}");
        if sub.contains("json") {
            with_json.push(c.to_string());
        }
    }
    let mut covered: Vec<String> = JSON_RUNS.iter().map(|a| a[0].to_string()).collect();
    // (its document is {meta, attractors, cells}: checked in basins_cli)
    covered.push("basins".into());
    covered.dedup();
    with_json.sort();
    covered.sort();
    assert_eq!(with_json, covered);
}
