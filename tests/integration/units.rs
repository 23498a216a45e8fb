//! Physical units: a gear section's derivation against the dimensionless
//! case it stands for, the SI columns, and a conflict named in both places.

use crate::util::run;
use run::{hypoid, scratch};

const GRID: [&str; 6] = ["--from", "0.6", "--to", "1.2", "--step", "0.05"];

/// automotive-light by hand: m_em = 1/(0.025²/0.002 + 0.1²/0.08) = 1/0.4375
/// kg, ωn² = 3e8 · 0.4375; η = 0.4, rk = 0.9, T̃p = 0.025·200/(5e-5·ωn²·0.002)
/// = 5/13.125, ẽa = 10 µm / 50 µm = 0.2, ζ = 0.05.
fn by_hand() -> Vec<String> {
    let tp = 5.0 / 13.125;
    ["rk=0.9", "eta=0.4", "ea=0.2", "zeta=0.05"]
        .iter()
        .map(std::string::ToString::to_string)
        .chain([format!("tp={tp}")])
        .collect()
}

#[test]
fn a_gear_section_gives_the_sweep_of_its_dimensionless_equivalent() {
    let (code, gear, err) =
        hypoid(&[&["sweep", "--preset", "automotive-light"][..], &GRID].concat());
    assert_eq!(code, 0, "{err}");
    let mut args: Vec<String> = ["sweep", "--preset", "table1-heavy"]
        .map(String::from)
        .to_vec();
    for kv in by_hand() {
        args.extend(["--set".into(), kv]);
    }
    args.extend(GRID.map(String::from));
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, plain, err) = hypoid(&a);
    assert_eq!(code, 0, "{err}");
    // the derived values equal the hand-computed ones to an ulp or two (0.4 is
    // 0.01·0.002/(0.000625·0.08) in floating point), so the sweeps agree
    // to that, field for field, and take the same steps
    let (g, p): (Vec<&str>, Vec<&str>) = (gear.lines().collect(), plain.lines().collect());
    assert_eq!(g.len(), p.len());
    assert_eq!(g[0], p[0]);
    for (a, b) in g.iter().zip(&p).skip(1) {
        for (x, y) in a.split(',').zip(b.split(',')) {
            match (x.parse::<f64>(), y.parse::<f64>()) {
                (Ok(x), Ok(y)) => assert!((x - y).abs() <= 1e-9 * x.abs().max(1.0), "{a}\n{b}"),
                _ => assert_eq!(x, y, "{a}\n{b}"),
            }
        }
    }
}

#[test]
fn si_columns_are_the_model_columns_scaled_by_the_hand_computed_factors() {
    let (code, out, err) = hypoid(
        &[
            &[
                "sweep",
                "--preset",
                "automotive-light",
                "--units",
                "si",
                "--direction",
                "up",
            ][..],
            &GRID,
        ]
        .concat(),
    );
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| {
        head.iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("no {name}: {head:?}"))
    };
    let omega_n = (3e8f64 * 0.4375).sqrt();
    let mut rows = 0;
    for l in lines {
        let c: Vec<&str> = l.split(',').collect();
        let num = |name: &str| c[col(name)].parse::<f64>().unwrap();
        let w = num("omega");
        let rpm = w * omega_n / (2.0 * std::f64::consts::PI) * 60.0 / 11.0;
        assert!((num("pinion_rpm") - rpm).abs() < 1e-9 * rpm, "{l}");
        assert!((num("mesh_hz") * 60.0 / 11.0 - rpm).abs() < 1e-9 * rpm);
        // F in N is F in k1m·b = 3e8 · 50e-6 = 15 kN; p in µm is p in b = 50 µm
        assert!((num("f_rms_n") - 15_000.0 * num("f_rms")).abs() < 1e-9 * num("f_rms_n"));
        assert!((num("p_max_um") - 50.0 * num("p_max")).abs() < 1e-9 * num("p_max_um").abs());
        rows += 1;
    }
    assert_eq!(rows, 13);
    // trace: t in seconds, F in N
    let (code, tr, err) = hypoid(&[
        "trace",
        "--preset",
        "automotive-light",
        "--omega",
        "1",
        "--units",
        "si",
    ]);
    assert_eq!(code, 0, "{err}");
    let head: Vec<&str> = tr.lines().next().unwrap().split(',').collect();
    assert_eq!(head, ["t", "p", "v", "f", "t_s", "p_um", "v_m_s", "f_n"]);
    let last: Vec<f64> = tr
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    assert!((last[4] - last[0] / omega_n).abs() < 1e-12 * last[4].abs().max(1.0));
    assert!((last[7] - 15_000.0 * last[3]).abs() < 1e-9 * last[7].abs().max(1.0));
}

#[test]
fn a_conflict_names_both_places_and_si_needs_a_gear_section() {
    let dir = scratch("units");
    let (_, text, _) = hypoid(&["presets", "show", "automotive-light"]);
    let bad = text.replace("    gear: (", "    params: (rk: 1.24),\n    gear: (");
    let path = dir.join("conflict.ron");
    std::fs::write(&path, &bad).unwrap();
    let (code, _, err) = hypoid(&["sweep", "--preset", path.to_str().unwrap()]);
    assert_eq!(code, 2);
    let line = bad.lines().position(|l| l.contains("rk: 1.24")).unwrap() + 1;
    assert!(err.contains(&format!("conflict.ron:{line}:")), "{err}");
    assert!(
        err.contains("rk = 1.24") && err.contains("gear section") && err.contains("0.9"),
        "{err}"
    );
    // an agreeing value is no conflict
    std::fs::write(
        &path,
        text.replace("    gear: (", "    params: (rk: 0.9),\n    gear: ("),
    )
    .unwrap();
    let (code, _, err) = hypoid(&[
        "sweep",
        "--preset",
        path.to_str().unwrap(),
        "--from",
        "0.9",
        "--to",
        "1",
        "--step",
        "0.1",
    ]);
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = hypoid(&["sweep", "--preset", "fig03", "--units", "si"]);
    assert_eq!(code, 2);
    assert!(err.contains("no gear section"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_map_in_si_says_so_in_its_lines_and_columns() {
    let (code, out, err) = hypoid(&[
        "map",
        "--preset",
        "automotive-light",
        "--y",
        "k1a=0:0.1:0.05",
        "--x",
        "omega=0.9:1:0.05",
        "--units",
        "si",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.lines()
            .any(|l| l.starts_with("# units: si (ωn = 11456.4")),
        "{out}"
    );
    let head = out.lines().find(|l| !l.starts_with('#')).unwrap();
    assert!(head.ends_with(",hysteresis,pinion_rpm,mesh_hz,f_rms_n,f_mean_n,f_max_n,f_min_n,p_rms_um,p_mean_um,p_max_um,p_min_um"), "{head}");
}
