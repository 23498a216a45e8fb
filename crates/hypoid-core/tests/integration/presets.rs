//! Presets: the paper's cases as files, and malformed files rejected at the
//! right place. Each fixture under `fixtures/bad/` states on its first line
//! where its error is and what it says: `// expect: LINE:COL words`.

use hypoid_core::Variant;
use hypoid_core::preset::{Preset, embedded};

#[test]
fn every_malformed_fixture_fails_at_its_stated_place() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/bad");
    let mut n = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        // (the tables the mesh_table fixtures read are beside them)
        if path.extension().is_none_or(|e| e != "ron") {
            continue;
        }
        // (lossy: a fixture may hold bytes that are not UTF-8 on purpose)
        let text = String::from_utf8_lossy(&std::fs::read(&path).unwrap()).into_owned();
        let expect = text
            .trim_start_matches('\u{feff}')
            .lines()
            .next()
            .unwrap()
            .trim_start_matches("// expect:")
            .trim();
        let (place, words) = expect.split_once(' ').unwrap_or((expect, ""));
        let origin = path.display().to_string();
        let err = Preset::load(&origin).expect_err(&origin).to_string();
        let want = format!("{origin}:{place}: ");
        assert!(
            err.starts_with(&want),
            "{err}\n  expected it to start with {want}"
        );
        assert!(
            err.contains(words.trim()),
            "{err}\n  expected it to say {words}"
        );
        n += 1;
    }
    assert!(n >= 60, "only {n} fixtures");
}

#[test]
fn presets_name_every_panel_of_the_paper() {
    let names: Vec<&str> = embedded().iter().map(|(n, _)| *n).collect();
    let mut expected = vec![
        "table1-heavy".to_string(),
        "table1-light".into(),
        "fig03".into(),
        // besides the paper's: pairs in physical units
        "automotive-light".into(),
        "automotive-heavy".into(),
    ];
    for (fig, panels) in [
        ("02", "abcd"),
        ("04", "abcd"),
        ("05", "abcd"),
        ("06", "abcd"),
        ("07", "abcde"),
        ("08", "abcde"),
        ("09", "abcdefg"),
        ("10", "abcdefg"),
        ("12", "abcdef"),
    ] {
        expected.extend(panels.chars().map(|c| format!("fig{fig}{c}")));
    }
    for e in &expected {
        assert!(names.contains(&e.as_str()), "missing preset {e}");
    }
    assert_eq!(names.len(), expected.len());
}

/// The values MODEL.md's case table gives for a few panels.
#[test]
fn presets_carry_the_papers_parameters() {
    use Variant::*;
    let get = |n: &str| Preset::load(n).unwrap().1;
    let light = 0.4;
    let p = get("fig02a").params;
    assert_eq!((p.tp, p.rk), (light, 0.25));
    let p = get("fig04d").params;
    assert_eq!((p.tp, p.rk), (2.01, 2.0));
    let p = get("fig05d").params;
    assert_eq!((p.tp, p.k1a, p.k2a), (light, 0.2, 0.2));
    let p = get("fig08e").params;
    assert_eq!((p.tp, p.k1a, p.k2a), (2.01, 0.05, 0.2));
    let p = get("fig09c").params;
    assert_eq!((p.tp, p.k1a, p.phi_k1, p.phi_k2), (light, 0.2, 0.43, -0.75));
    let p = get("fig10g").params;
    assert_eq!((p.tp, p.phi_k1, p.phi_k2), (2.01, -0.57, 0.75));
    let f3 = get("fig03");
    assert_eq!((f3.params.tp, f3.params.rk), (light, 1.0));
    assert_eq!(f3.trace_omegas, vec![0.5, 1.0, 0.8]);
    let models: Vec<Variant> = "abcdef"
        .chars()
        .map(|c| get(&format!("fig12{c}")).params.model)
        .collect();
    assert_eq!(
        models,
        [
            AsymmetryOnly,
            BacklashOnly,
            Full,
            AsymmetryOnly,
            BacklashOnly,
            Full
        ]
    );
    assert!(get("fig12e").compare_ltv && get("fig12e").params.tp == 2.01);
    // Table 1 baseline elsewhere
    let b = get("table1-heavy").params;
    assert_eq!(
        (b.zeta, b.eta, b.rk, b.ea, b.phi_e, b.phi_k1, b.phi_k2),
        (0.05, 0.74, 1.24, 0.49, 0.74, -0.57, -0.75)
    );
    let g = get("fig07c").grid;
    assert_eq!((g.from, g.to, g.step), (0.2, 2.0, 0.01));
}

/// A byte-order mark is skipped; a device, a FIFO or a huge file is refused
/// without reading it.
#[test]
fn preset_files_are_read_only_when_sane() {
    let dir = std::env::temp_dir().join(format!("hypoid-preset-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bom = dir.join("bom.ron");
    std::fs::write(&bom, b"\xEF\xBB\xBF(title: \"with a BOM\")\n").unwrap();
    assert_eq!(
        Preset::load(bom.to_str().unwrap()).unwrap().1.title,
        "with a BOM"
    );
    let e = Preset::load("/dev/zero").unwrap_err().to_string();
    assert!(e.contains("not a regular file"), "{e}");
    let big = dir.join("big.ron");
    std::fs::write(&big, vec![b' '; 2 << 20]).unwrap();
    let e = Preset::load(big.to_str().unwrap()).unwrap_err().to_string();
    assert!(e.contains("limit of 1048576"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A value the model does not read is a warning at its place, the preset
/// still loaded: rk and the coast side's column of a mesh table under
/// `ltv`; the full model reads them all; the paper's
/// presets have none.
#[test]
fn values_the_model_ignores_are_warned_of_at_their_place() {
    use hypoid_core::preset::Warning;
    let dir = std::env::temp_dir().join(format!("hypoid-ignored-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("t.csv"), "k1,k2\n1.0,2.0\n1.1,2.2\n0.9,1.8\n").unwrap();
    let text = "(\n  title: \"x\",\n  params: (\n    model: ltv,\n    rk: 0.5,\n    tp: 0.4,\n  ),\n  mesh_table: \"t.csv\",\n)\n";
    let preset = dir.join("ltv.ron");
    std::fs::write(&preset, text).unwrap();
    let origin = preset.to_str().unwrap();
    let loaded = Preset::load_with_warnings(origin).unwrap_or_else(|e| panic!("{e}"));
    let at = |origin: &str, line, col, message: &str| Warning {
        origin: origin.to_string(),
        line,
        col,
        message: message.to_string(),
    };
    let table = dir.join("t.csv").display().to_string();
    assert_eq!(
        loaded.warnings,
        [
            at(
                origin,
                5,
                9,
                "params rk = 0.5: the ltv model ignores this parameter"
            ),
            at(&table, 1, 4, "column k2: the ltv model ignores this column"),
        ]
    );
    // still taken: k2/mean = 1, 1.1, 0.9 has a = (2/3)·|0.1·e^{i2π/3} −
    // 0.1·e^{i4π/3}| = 0.2/√3
    let p = &loaded.preset.params;
    assert!(
        (p.k2a - 0.2 / 3f64.sqrt()).abs() < 1e-12 && p.rk == 0.5,
        "{p:?}"
    );
    assert_eq!(
        loaded.warnings[0].to_string(),
        format!("{origin}:5:9: params rk = 0.5: the ltv model ignores this parameter")
    );
    std::fs::write(&preset, text.replace("ltv", "full")).unwrap();
    assert_eq!(Preset::load_with_warnings(origin).unwrap().warnings, []);
    for (name, _) in embedded() {
        let w = Preset::load_with_warnings(name).unwrap().warnings;
        assert!(w.is_empty(), "{name}: {w:?}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
