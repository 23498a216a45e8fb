use super::*;
use crate::sweep::Grid;

fn tiny() -> Map {
    Map {
        title: "tiny\nmap".into(),
        params: Params::default(),
        settings: SweepSettings {
            grid: Grid {
                from: 0.5,
                to: 0.6,
                step: 0.05,
            },
            ..SweepSettings::default()
        },
        y: Axis::parse("rk=0.5:1.5:0.5").unwrap(),
        units: None,
    }
}

/// The text a run of `shard` writes, rows solved here.
fn text(map: &Map, shard: Shard) -> String {
    let mut t: String = map.meta(shard).iter().map(|l| format!("{l}\n")).collect();
    t += &header(map);
    for r in shard.rows(map.y.len()) {
        let up = map.solve(r, Direction::Up, &|| false).unwrap();
        let down = map.solve(r, Direction::Down, &|| false).unwrap();
        t += &row_csv(map, r, &up, &down);
    }
    t
}

#[test]
fn axes_parse_to_clean_decimals_and_bad_specs_say_why() {
    let a = Axis::parse("rk=0.25:2:0.05").unwrap();
    assert_eq!(a.len(), 36);
    assert_eq!(a.value(3), 0.4);
    assert_eq!(a.row_of(0.4), Some(3));
    assert_eq!(a.row_of(0.41), None);
    let p = Params::default();
    let down = Axis::parse("rk=2:0.25:0.05").unwrap().validate(&p);
    assert!(Violation::joined(&down.unwrap_err()).contains("must be below"));
    assert!(
        Axis::parse("nope=1:2:0.1")
            .unwrap_err()
            .0
            .contains("unknown parameter")
    );
    assert!(
        Axis::parse("rk=1:2")
            .unwrap_err()
            .0
            .contains("NAME=FROM:TO:STEP")
    );
    assert!(
        Axis::parse("rk=1:x:0.1")
            .unwrap_err()
            .0
            .contains("not a finite")
    );
    // rk must stay > 0 over the whole axis
    let neg = Axis::parse("rk=-1:1:0.5").unwrap().validate(&p);
    assert!(Violation::joined(&neg.unwrap_err()).contains("rk"));
    let mut sym = p.clone();
    sym.model = crate::model::Variant::BacklashOnly;
    let ignored = Axis::parse("rk=0.5:1:0.1").unwrap().validate(&sym);
    let ignored = ignored.unwrap_err();
    assert!(ignored[0].message.contains("ignores rk"));
    assert_eq!(ignored[0].fields, ["y"]);
}

#[test]
fn shards_split_the_rows_without_overlap() {
    assert!(Shard::parse("3/3").is_err());
    assert!(Shard::parse("0/0").is_err());
    assert!(Shard::parse("a/3").is_err());
    let mut all: Vec<usize> = (0..3).flat_map(|k| Shard { k, n: 3 }.rows(10)).collect();
    all.sort_unstable();
    assert_eq!(all, (0..10).collect::<Vec<_>>());
    assert_eq!(Shard::parse("1/4").unwrap().rows(10), [1, 5, 9]);
}

#[test]
fn a_row_is_the_sweep_at_its_value_between_y_and_the_hysteresis_flag() {
    let map = tiny();
    let up = map.solve(2, Direction::Up, &|| false).unwrap();
    let down = map.solve(2, Direction::Down, &|| false).unwrap();
    let row = row_csv(&map, 2, &up, &down);
    // the second method: `sweep`'s own writer on sweeps of the row's parameters
    let p = map.row_params(2);
    assert_eq!(p.rk, 1.5);
    let mut both = crate::collect(&p, &map.settings, Direction::Up);
    both.extend(crate::collect(&p, &map.settings, Direction::Down));
    let sweep = crate::export::csv(&both);
    let sweep_rows: Vec<&str> = sweep.lines().skip(1).collect();
    let map_rows: Vec<&str> = row.lines().collect();
    assert_eq!(map_rows.len(), sweep_rows.len());
    for (m, s) in map_rows.iter().zip(&sweep_rows) {
        let (y, rest) = m.split_once(',').unwrap();
        assert_eq!(y, "1.5");
        let (middle, flag) = rest.rsplit_once(',').unwrap();
        assert_eq!(middle, *s);
        assert!(["true", "false", ""].contains(&flag), "{flag}");
    }
    let head = header(&map);
    assert!(head.starts_with("rk,omega,direction,"), "{head}");
    assert!(
        head.ends_with(",stable,kind,lyapunov,chaos01,hysteresis\n"),
        "{head}"
    );
}

#[test]
fn a_file_reads_back_as_its_rows_and_a_cut_one_as_whole_rows_and_a_partial() {
    let map = tiny();
    let t = text(&map, Shard::WHOLE);
    let l = read_layout(t.as_bytes()).unwrap();
    assert_eq!(l.meta, map.meta(Shard::WHOLE));
    assert_eq!(l.rows.len(), 3);
    assert_eq!(l.rows[2].end as usize, t.len());
    assert_eq!(l.partial, None);
    // cut in the middle of the third row's fourth line
    let cut = l.rows[2].start as usize + 3 * (l.rows[2].end - l.rows[2].start) as usize / 5;
    let c = read_layout(&t.as_bytes()[..cut]).unwrap();
    assert_eq!(c.rows.len(), 2);
    assert_eq!(c.complete, l.rows[1].end);
    assert_eq!(c.partial.map(|p| p.y), Some(1.5));
    // resuming it keeps the two whole rows
    let expect = Shard::WHOLE.rows(3);
    let meta = map.meta(Shard::WHOLE);
    let h = header(&map);
    assert_eq!(resume_point(&c, &meta, &h, &expect), Ok((2, l.rows[1].end)));
    // not for another map
    let mut other = map.clone();
    other.params.tp = 2.0;
    let e = resume_point(&c, &other.meta(Shard::WHOLE), &h, &expect)
        .unwrap_err()
        .to_string();
    assert!(e.contains("another map") && e.contains("params"), "{e}");
    // cut inside the # lines: not a map yet
    assert!(read_layout(&t.as_bytes()[..20]).is_err());
    assert!(read_layout("omega,x\n1,2\n".as_bytes()).is_err());
}

#[test]
fn merging_needs_every_row_once_from_parts_of_one_map() {
    let map = tiny();
    let parts: Vec<String> = (0..2).map(|k| text(&map, Shard { k, n: 2 })).collect();
    let names: Vec<String> = vec!["a.csv".into(), "b.csv".into()];
    let layouts: Vec<Layout> = parts
        .iter()
        .map(|t| read_layout(t.as_bytes()).unwrap())
        .collect();
    let pieces = plan_merge(&names, &layouts).unwrap();
    let whole = text(&map, Shard::WHOLE);
    let mut merged: String = map
        .meta(Shard::WHOLE)
        .iter()
        .map(|l| format!("{l}\n"))
        .collect();
    merged += &layouts[0].header;
    for p in &pieces {
        merged += &parts[p.file][p.start as usize..p.end as usize];
    }
    assert_eq!(merged, whole);
    // a missing part
    let e = plan_merge(&names[..1], &layouts[..1])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("1 of 3 rows") && e.contains("rk = 1)") && e.contains("shard 1/2"),
        "{e}"
    );
    // a doubled part
    let twice = [layouts[0].clone(), layouts[0].clone(), layouts[1].clone()];
    let e = plan_merge(&["a".into(), "a2".into(), "b".into()], &twice)
        .unwrap_err()
        .to_string();
    assert!(e.contains("doubled") && e.contains("a2"), "{e}");
    // a part of another map
    let mut other = map.clone();
    other.params.zeta = 0.06;
    let o = read_layout(text(&other, Shard { k: 1, n: 2 }).as_bytes()).unwrap();
    let e = plan_merge(&names, &[layouts[0].clone(), o])
        .unwrap_err()
        .to_string();
    assert!(e.contains("another map") && e.contains("b.csv"), "{e}");
}

#[test]
fn hysteresis_is_unknown_without_a_period_and_false_on_one_orbit() {
    let map = tiny();
    let up = map.solve(1, Direction::Up, &|| false).unwrap();
    assert_eq!(differ(&up[0], &up[0]), Some(false));
    let mut chaotic = up[0];
    chaotic.period = None;
    assert_eq!(differ(&chaotic, &chaotic), None);
    let mut other = up[0];
    other.metrics.f_rms *= 1.01;
    assert_eq!(differ(&up[0], &other), Some(true));
    let mut failed = up[0];
    failed.status = Status::Diverged;
    assert_eq!(differ(&failed, &up[0]), None);
}

#[test]
fn an_unsettled_point_makes_no_hysteresis_where_its_values_would() {
    let map = tiny();
    let up = map.solve(1, Direction::Up, &|| false).unwrap();
    let mut other = up[0];
    other.metrics.f_rms *= 1.01;
    assert_eq!(differ(&up[0], &other), Some(true));
    // a transient over its budget is no branch: unknown, either side
    let mut transient = other;
    transient.kind = crate::sweep::Kind::Unsettled;
    assert_eq!(differ(&up[0], &transient), None);
    assert_eq!(differ(&transient, &up[0]), None);
    // chaotic against periodic keeps its reading
    let mut chaotic = other;
    chaotic.kind = crate::sweep::Kind::Chaotic;
    assert_eq!(differ(&up[0], &chaotic), Some(true));
}

#[test]
fn shards_of_maps_with_other_settings_name_the_setting_and_both_values() {
    let map = tiny();
    let mut other = map.clone();
    other.settings.tol.rtol = 1e-9;
    let a = read_layout(text(&map, Shard { k: 0, n: 2 }).as_bytes()).unwrap();
    let b = read_layout(text(&other, Shard { k: 1, n: 2 }).as_bytes()).unwrap();
    let e = plan_merge(&["a.csv".into(), "b.csv".into()], &[a, b])
        .unwrap_err()
        .to_string();
    let default = SweepSettings::default().tol.rtol;
    assert!(
        e.contains("settings.tol.rtol is 1e-9 against") && e.contains(&format!("{default:e}")),
        "{e}"
    );
}
