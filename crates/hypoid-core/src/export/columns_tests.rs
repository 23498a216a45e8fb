//! The columns against the CSV they must equal.

use super::*;
use crate::preset::Preset;
use crate::sweep::{Grid, SweepSettings, collect_both};

/// The columns against a second reading of the same rows: the CSV
/// writer's text, parsed back (an empty cell is a missing value).
#[test]
fn a_sweeps_columns_are_its_csv_read_back() {
    let preset = Preset::load("fig05d").unwrap().1;
    let s = SweepSettings {
        grid: Grid {
            from: 1.2,
            to: 1.9,
            step: 0.05,
        },
        ..SweepSettings::default()
    };
    let (mut pts, down) = collect_both(&preset.params, &s);
    pts.extend(down);
    let cols = crate::export::sweep_columns(&pts, None).unwrap();
    let text = crate::export::csv(&pts);
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let names: Vec<&str> = cols.iter().map(|c| c.0.as_str()).collect();
    assert_eq!(names, header);
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), pts.len());
    let mut kinds = [0; 4];
    for (j, (name, col)) in cols.iter().enumerate() {
        assert_eq!(col.len(), rows.len(), "{name}");
        for (i, row) in rows.iter().enumerate() {
            let cell = row[j];
            match col {
                Column::Float(v) => {
                    let want = if cell.is_empty() {
                        f64::NAN
                    } else {
                        cell.parse().unwrap()
                    };
                    assert!(
                        v[i].to_bits() == want.to_bits() || (v[i].is_nan() && want.is_nan()),
                        "{name} row {i}: {} against {cell}",
                        v[i]
                    );
                    kinds[0] += 1;
                }
                Column::Int(v) => {
                    assert_eq!(v[i].to_string(), cell, "{name} row {i}");
                    kinds[1] += 1;
                }
                Column::Bool(v) => {
                    assert_eq!(
                        v[i].map(|b| b.to_string()).unwrap_or_default(),
                        cell,
                        "{name}"
                    );
                    kinds[2] += 1;
                }
                Column::Text(v) => {
                    assert_eq!(v[i].as_deref().unwrap_or(""), cell, "{name} row {i}");
                    kinds[3] += 1;
                }
            }
        }
    }
    // every kind of column is there: the test reads each way
    assert!(kinds.iter().all(|&k| k > 0), "{kinds:?}");
}

#[test]
fn rows_of_other_fields_are_refused() {
    #[derive(Serialize)]
    struct A {
        x: f64,
    }
    #[derive(Serialize)]
    struct B {
        y: f64,
    }
    #[derive(Serialize)]
    #[serde(untagged)]
    enum Row {
        A(A),
        B(B),
    }
    let err = columns([Row::A(A { x: 1.0 }), Row::B(B { y: 2.0 })]).unwrap_err();
    assert!(err.to_string().contains("row 1"), "{err}");
}
