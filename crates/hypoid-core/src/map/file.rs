//! A map's CSV: the text of a row, and reading back which rows a file holds.

use super::check::RowCheck;
use super::{Axis, Map, ReadError, parse_range};
use crate::export::{POINT_FIELDS, point_fields};
use crate::input::MAX_MAP_LINE;
use crate::integrate::{State, Work};
use crate::model::Mode;
use crate::param::ParamId;
use crate::sweep::{
    Direction, Grid, Impact, Kind, Metrics, SolvedBy, Status, SweepPoint, grid::MAX_POINTS,
};
use serde::ser::{Serialize, SerializeStruct, Serializer};
use std::io::{BufRead, Read};

/// One line of a map: the y value, a point's `sweep` columns, and whether
/// the two sweeps differ at its ω.
struct MapLine<'a> {
    y: ParamId,
    value: f64,
    point: &'a SweepPoint,
    hysteresis: Option<bool>,
    units: Option<&'a crate::units::Scales>,
}

impl Serialize for MapLine<'_> {
    fn serialize<S: Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        let mut s = ser.serialize_struct("MapLine", POINT_FIELDS + 2 + crate::export::SI_FIELDS)?;
        s.serialize_field(self.y.name(), &self.value)?;
        point_fields(&mut s, self.point)?;
        s.serialize_field("hysteresis", &self.hysteresis)?;
        if let Some(u) = self.units {
            let p = self.point;
            crate::export::si_fields(&mut s, u, Some(p.omega), &p.metrics)?;
        }
        s.end()
    }
}

fn csv_lines<'a>(lines: impl IntoIterator<Item = MapLine<'a>>, headers: bool) -> String {
    let mut w = csv::WriterBuilder::new()
        .has_headers(headers)
        .from_writer(Vec::new());
    for l in lines {
        w.serialize(l).expect("map lines serialize to memory");
    }
    let bytes = w.into_inner().expect("an in-memory writer flushes");
    String::from_utf8(bytes).expect("CSV of numbers and names is UTF-8")
}

/// The column names of a map, with the line end.
pub fn header(map: &Map) -> String {
    // the names come from the serializer, so they cannot drift from the rows
    let placeholder = SweepPoint {
        index: 0,
        omega: 1.0,
        direction: Direction::Up,
        metrics: Metrics::NAN,
        impact: Impact::None,
        periods: 0,
        period: None,
        work: Work::default(),
        status: Status::Ok,
        end: State {
            p: 0.0,
            v: 0.0,
            mode: Mode::Drive,
        },
        solved_by: SolvedBy::March,
        newton_iterations: 0,
        floquet: None,
        kind: Kind::Unsettled,
        lyapunov: None,
        chaos01: None,
    };
    let line = MapLine {
        y: map.y.param,
        value: 0.0,
        point: &placeholder,
        hysteresis: None,
        units: map.units.as_ref(),
    };
    let text = csv_lines([line], true);
    let end = text.find('\n').map_or(text.len(), |i| i + 1);
    text[..end].to_string()
}

/// The lines of row `r`: the up sweep, then the down sweep, each in its
/// own order, exactly as `sweep` writes them, between the y value and the
/// hysteresis flag of the cell.
fn row_lines<'a>(
    map: &'a Map,
    r: usize,
    up: &'a [SweepPoint],
    down: &'a [SweepPoint],
) -> Vec<MapLine<'a>> {
    let n = up.len();
    debug_assert_eq!(n, down.len());
    let value = map.y.value(r);
    // up[i] and down[n - 1 - i] are at the same ω
    let ups = (0..n).map(|i| (&up[i], super::differ(&up[i], &down[n - 1 - i])));
    let downs = (0..n).map(|j| (&down[j], super::differ(&up[n - 1 - j], &down[j])));
    ups.chain(downs)
        .map(|(point, hysteresis)| MapLine {
            y: map.y.param,
            value,
            point,
            hysteresis,
            units: map.units.as_ref(),
        })
        .collect()
}

/// Row `r` as CSV lines.
pub fn row_csv(map: &Map, r: usize, up: &[SweepPoint], down: &[SweepPoint]) -> String {
    csv_lines(row_lines(map, r, up, down), false)
}

/// Rows `(r, up, down)` as columns: the lines [`row_csv`] writes, from the
/// same rows, so the columns are the CSV's by construction.
pub fn rows_columns(
    map: &Map,
    rows: &[(usize, Vec<SweepPoint>, Vec<SweepPoint>)],
) -> Result<crate::export::columns::Columns, crate::export::columns::ColumnError> {
    crate::export::columns::columns(
        rows.iter()
            .flat_map(|(r, up, down)| row_lines(map, *r, up, down)),
    )
}

/// Row `r` as JSON objects, each on a line of its own, separated by commas
/// (the caller puts the comma between rows): the `points` of the document.
pub fn row_json(map: &Map, r: usize, up: &[SweepPoint], down: &[SweepPoint]) -> String {
    let objects: Vec<String> = row_lines(map, r, up, down)
        .iter()
        .map(|l| serde_json::to_string(l).expect("map lines serialize"))
        .collect();
    objects.join(",\n")
}

/// The JSON document up to its points, in the shape of every other
/// command's, `{"meta": …, "points": [`: the meta holds the axes with
/// every value, the parameters and the settings. The rows and `]}` follow,
/// so the document streams row by row.
pub fn json_head(map: &Map) -> String {
    let meta = serde_json::to_string(&json_meta(map)).expect("the meta serializes");
    format!("{{\"meta\":{meta},\"points\":[\n")
}

/// The `meta` of a map's JSON document.
pub fn json_meta(map: &Map) -> serde_json::Value {
    let g = map.settings.grid;
    let mut meta = serde_json::json!({
        "program": format!("hypoid {}", env!("CARGO_PKG_VERSION")),
        "title": map.title,
        "y": {
            "name": map.y.param.name(), "from": map.y.from, "to": map.y.to, "step": map.y.step,
            "values": (0..map.y.len()).map(|i| map.y.value(i)).collect::<Vec<_>>(),
        },
        "omega": {
            "from": g.from, "to": g.to, "step": g.step,
            "values": g.omegas(Direction::Up),
        },
        "params": map.params,
        "settings": map.settings,
    });
    if let Some(u) = &map.units {
        // what the SI columns were scaled by, as the CSV's `# units:` line
        meta["units"] = serde_json::json!({
            "system": "si", "omega_n_rad_s": u.omega_n, "force_n": u.force,
            "length_m": u.length, "pinion_teeth": u.teeth,
        });
    }
    meta
}

/// Lines `start..end` (bytes) of a file that are one row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span {
    pub y: f64,
    pub start: u64,
    pub end: u64,
    pub lines: usize,
}

/// What a map file holds, as far as it is whole.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// The `#` lines, without line ends.
    pub meta: Vec<String>,
    /// The column names, with the line end.
    pub header: String,
    pub axis: Axis,
    pub grid: Grid,
    /// The rows whose lines are all there, in file order.
    pub rows: Vec<Span>,
    /// Where the whole part ends (bytes).
    pub complete: u64,
    /// The row the file ends in the middle of: an interrupted write.
    pub partial: Option<Span>,
}

/// The y axis and ω grid a map's `#` lines give.
fn axes(meta: &[String]) -> Result<(Axis, Grid), ReadError> {
    let find = |prefix: &str| {
        meta.iter()
            .find_map(|l| l.strip_prefix(prefix))
            .and_then(|rest| rest.split(" (").next())
            .ok_or_else(|| ReadError::new(format!("no `{prefix}` line")))
    };
    let axis = Axis::parse(find("# y: ")?)?;
    let (name, from, to, step) = parse_range(find("# x: ")?)?;
    let grid = Grid { from, to, step };
    if name != "omega" || grid.validate().is_err() || axis.from >= axis.to || axis.step <= 0.0 {
        return Err(ReadError::new("the axes in its `#` lines are not valid"));
    }
    if axis.len() > super::MAX_ROWS || grid.len() > MAX_POINTS {
        return Err(ReadError::new("its axes are larger than a map may be"));
    }
    Ok((axis, grid))
}

/// One line into `buf`, at most [`MAX_MAP_LINE`] bytes: a file without line
/// ends (`/dev/zero` copied to a file) cannot fill the memory.
fn read_line(r: &mut impl BufRead, buf: &mut Vec<u8>, line: usize) -> Result<usize, ReadError> {
    buf.clear();
    let n = r
        .by_ref()
        .take(MAX_MAP_LINE as u64 + 1)
        .read_until(b'\n', buf)
        .map_err(|e| ReadError::at(line, e.to_string()))?;
    if n > MAX_MAP_LINE {
        return Err(ReadError::at(
            line,
            format!("longer than {MAX_MAP_LINE} bytes: not a line of a map"),
        ));
    }
    Ok(n)
}

/// Reads a map file: its `#` lines, its header and the byte span of every
/// whole row; a row cut short at the end (a killed writer) is `partial`.
/// A file that is not a map, a row short of lines in the middle, or a line
/// that does not belong where it stands (another ω, an extra column, a
/// status that is none) is an error at that line.
pub fn read_layout(mut r: impl BufRead) -> Result<Layout, ReadError> {
    let mut buf = Vec::new();
    let mut at = 0u64;
    let mut line_no = 0usize;
    let mut meta = Vec::new();
    let fail = |line: usize, message: String| ReadError::at(line, message);
    // the `#` lines and the header: whole lines only
    let header = loop {
        line_no += 1;
        let n = read_line(&mut r, &mut buf, line_no)?;
        if n == 0 || buf.last() != Some(&b'\n') {
            return Err(fail(line_no, "ends before the column names".into()));
        }
        at += n as u64;
        let text = std::str::from_utf8(&buf)
            .map_err(|_| fail(line_no, "not UTF-8 text".into()))?
            .to_string();
        match text.strip_suffix('\n') {
            Some(l) if l.starts_with('#') => meta.push(l.to_string()),
            _ => break text,
        }
    };
    // any version: whether the versions agree is for the reader to judge
    if !meta
        .first()
        .is_some_and(|l| l.starts_with("# hypoid ") && l.ends_with(" map"))
    {
        return Err(fail(
            1,
            "not a hypoid map (no `# hypoid … map` line)".into(),
        ));
    }
    let (axis, grid) = axes(&meta).map_err(|e| fail(1, format!("not a readable map: {e}")))?;
    let check = RowCheck::new(&header, axis, &grid);
    let per_row = check.per_row();
    let mut rows = Vec::new();
    let mut open: Option<(String, Span)> = None;
    let mut complete = at;
    let mut last_whole = true;
    loop {
        let n = read_line(&mut r, &mut buf, line_no + 1)?;
        if n == 0 {
            break;
        }
        line_no += 1;
        let whole = buf.last() == Some(&b'\n');
        last_whole = whole;
        let first = buf.split(|&b| b == b',').next().unwrap_or(&[]);
        let key = String::from_utf8_lossy(first).into_owned();
        let y = key.parse::<f64>().map_err(|_| {
            fail(
                line_no,
                format!("`{key}` is not a value of {}", axis.param.name()),
            )
        })?;
        let same = matches!(&open, Some((k, s)) if *k == key && s.lines < per_row);
        if !same {
            if let Some((k, s)) = open.take() {
                if s.lines < per_row {
                    return Err(fail(
                        line_no - 1,
                        format!(
                            "the row {} = {k} has {} of its {per_row} lines",
                            axis.param.name(),
                            s.lines
                        ),
                    ));
                }
                rows.push(s);
                complete = s.end;
            }
            open = Some((
                key,
                Span {
                    y,
                    start: at,
                    end: at,
                    lines: 0,
                },
            ));
        }
        if whole {
            // (a last line cut short is an interrupted write, cut off anyway)
            let k = open.as_ref().map_or(0, |(_, s)| s.lines);
            let text =
                std::str::from_utf8(&buf).map_err(|_| fail(line_no, "not UTF-8 text".into()))?;
            check.check(text, k).map_err(|e| fail(line_no, e.message))?;
        }
        at += n as u64;
        if let Some((_, s)) = &mut open {
            s.end = at;
            s.lines += 1;
        }
        if !whole {
            break;
        }
    }
    let mut partial = None;
    if let Some((_, s)) = open {
        if s.lines == per_row && last_whole {
            rows.push(s);
            complete = s.end;
        } else {
            partial = Some(s);
        }
    }
    Ok(Layout {
        meta,
        header,
        axis,
        grid,
        rows,
        complete,
        partial,
    })
}
