//! What must hold for any bytes read as a map file (a shard, a partial
//! map): the reader names a line inside the input, or gives whole rows of
//! the map's own lines within the bytes it was given; `merge`'s and
//! `--resume`'s plans on what it gives never panic.

use hypoid_core::map::{Shard, plan_merge, read_layout, resume_point};

pub fn map_bytes(bytes: &[u8]) {
    let lines = bytes.split(|&b| b == b'\n').count();
    let l = match read_layout(bytes) {
        Ok(l) => l,
        Err(e) => {
            let line = e.line.expect("the reader names a line");
            assert!(
                (1..=lines + 1).contains(&line),
                "line {line} of {lines}: {}",
                e.message
            );
            assert!(!e.message.is_empty(), "an empty message");
            return;
        }
    };
    let per_row = 2 * l.grid.len();
    let mut end = 0;
    for s in &l.rows {
        assert!(
            end <= s.start && s.start < s.end,
            "rows overlap or are empty"
        );
        assert!(s.end <= l.complete && l.complete <= bytes.len() as u64);
        let text = &bytes[s.start as usize..s.end as usize];
        assert_eq!(text.split(|&b| b == b'\n').count() - 1, per_row);
        assert_eq!(s.lines, per_row);
        for line in text.split(|&b| b == b'\n').filter(|l| !l.is_empty()) {
            let y = std::str::from_utf8(line.split(|&b| b == b',').next().unwrap()).unwrap();
            assert_eq!(y.parse::<f64>().ok(), Some(s.y), "a line of another row");
        }
        end = s.end;
    }
    if let Some(p) = &l.partial {
        assert!(p.start >= l.complete && p.end <= bytes.len() as u64);
    }
    // the whole part alone reads back as the same rows
    let again = read_layout(&bytes[..l.complete as usize]).expect("the whole part reads");
    assert_eq!(again.rows, l.rows);
    assert_eq!(again.partial, None);
    let _ = plan_merge(&["fuzz".into()], std::slice::from_ref(&l));
    let _ = plan_merge(&["a".into(), "b".into()], &[l.clone(), l.clone()]);
    let rows = Shard::WHOLE.rows(l.axis.len());
    let _ = resume_point(&l, &l.meta, &l.header, &rows);
}
