//! The trace panel: p(t) at the cursor frequency over a few periods with the
//! contact surfaces p = ±d (the paper's Fig. 3 b–d), and the phase portrait
//! p' against p.

use super::super::app::{App, TraceState};
use super::super::theme::{Theme, arrow};
use super::axis;
use hypoid_core::SweepPoint;
use hypoid_core::Trace;
use hypoid_core::names::Named;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Chart, Dataset, GraphType, Paragraph};

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let [time_area, phase_area] =
        Layout::horizontal([Constraint::Percentage(60), Constraint::Fill(1)]).areas(area);
    let trace = match &app.results.trace {
        TraceState::Ready { direction, trace } => {
            let arrow = arrow(*direction);
            let title = format!(" p(t) ω {:.3}{arrow} ", trace.omega);
            Some((trace, title, *direction))
        }
        _ => None,
    };
    let Some((tr, title, direction)) = trace else {
        let text = match &app.results.trace {
            TraceState::Pending { omega, direction } => {
                format!("tracing ω {omega:.3} on the {} branch…", direction.name())
            }
            TraceState::Failed(e) => format!("trace failed: {e}"),
            _ => "the trace at the cursor appears once its point is solved".into(),
        };
        let style = if matches!(app.results.trace, TraceState::Failed(_)) {
            theme.error
        } else {
            theme.dim
        };
        let block = Block::bordered()
            .border_style(theme.dim)
            .title(Line::styled(" Time history ", theme.title));
        frame.render_widget(Paragraph::new(Line::styled(text, style)).block(block), area);
        return;
    };
    let marker = app.chart.marker.marker();
    let point = app
        .results
        .main
        .get(direction)
        .iter()
        .find(|p| (p.omega - tr.omega).abs() < 1e-12);
    let stability = point.map(|p| stability_line(p, theme)).unwrap_or_default();
    // in SI where the chart is (`u`): p and ±d in µm, p' in m/s, F in N
    let scales = app.si_scales();
    let scaled = scales.map(|s| in_si(tr, &s));
    let (tr, units) = match &scaled {
        Some(t) => (t, Units::SI),
        None => (tr, Units::MODEL),
    };
    render_time(
        frame,
        time_area,
        tr,
        (&title, stability),
        (marker, units),
        theme,
    );
    match app.chart.spectrum {
        Some(signal) => super::spectrum::render(frame, phase_area, app, (signal, units), theme),
        None => render_phase(frame, phase_area, tr, (marker, units), theme),
    }
}

/// The axis names of p, p' and F: the model's, or SI's.
#[derive(Clone, Copy)]
pub struct Units {
    pub p: &'static str,
    pub v: &'static str,
    pub f: &'static str,
}

impl Units {
    const MODEL: Units = Units {
        p: "p",
        v: "p'",
        f: "F",
    };
    const SI: Units = Units {
        p: "p µm",
        v: "p' m/s",
        f: "F N",
    };
}

/// The trace with p, d in µm, p' in m/s and F in N (t stays in periods).
fn in_si(tr: &Trace, s: &hypoid_core::units::Scales) -> Trace {
    Trace {
        omega: tr.omega,
        d: s.micrometres(tr.d),
        t: tr.t.clone(),
        p: tr.p.iter().map(|&p| s.micrometres(p)).collect(),
        v: tr.v.iter().map(|&v| s.metres_per_second(v)).collect(),
        f: tr.f.iter().map(|&f| s.newtons(f)).collect(),
    }
}

/// How the traced point was solved and its Floquet multipliers.
fn stability_line(p: &SweepPoint, theme: &Theme) -> Line<'static> {
    let how = format!(" {}", p.solved_by.name().replace('_', "+"));
    let Some(f) = p.floquet else {
        let what = match p.period {
            None => " no period found".to_string(),
            Some(m) => format!(" period {m}"),
        };
        return Line::from(vec![
            Span::styled(what, theme.dim),
            Span::styled(format!("{how} "), theme.dim),
        ]);
    };
    let [(re, im), (re2, _)] = f.multipliers;
    let period = match p.period {
        Some(m) if m > 1 => format!(" P{m}"),
        _ => String::new(),
    };
    let near = f.near_bifurcation();
    // the multipliers themselves while stable; their modulus where it decides
    let (text, style) = if !f.stable() {
        (format!(" |μ| {:.3} unstable", f.max_modulus()), theme.error)
    } else if near {
        (
            format!(" |μ| {:.3} near bifurcation", f.max_modulus()),
            theme.error,
        )
    } else if im != 0.0 {
        (
            theme.spell(&format!(" μ {re:.2}±{:.2}i stable", im.abs())),
            theme.dim,
        )
    } else {
        (format!(" μ {re:.2}, {re2:.2} stable"), theme.dim)
    };
    Line::from(vec![
        Span::styled(text, style),
        Span::styled(format!("{period}{how} "), theme.dim),
    ])
}

fn line_set(data: &[(f64, f64)], marker: ratatui::symbols::Marker, style: Style) -> Dataset<'_> {
    Dataset::default()
        .data(data)
        .graph_type(GraphType::Line)
        .marker(marker)
        .style(style)
}

fn render_time(
    frame: &mut Frame,
    area: Rect,
    tr: &Trace,
    (title, stability): (&str, Line<'static>),
    (marker, units): (ratatui::symbols::Marker, Units),
    theme: &Theme,
) {
    let period = 2.0 * std::f64::consts::PI / tr.omega;
    let pts: Vec<(f64, f64)> =
        tr.t.iter()
            .zip(&tr.p)
            .map(|(t, p)| (t / period, *p))
            .collect();
    let t_end = pts.last().map_or(1.0, |p| p.0);
    let (lo, hi) = axis::range(tr.p.iter().copied().chain(tr.surfaces())).unwrap_or((-1.0, 1.0));
    let inner_h = area.height.saturating_sub(2);
    let y_max = axis::fit_y(inner_h.saturating_sub(1), (inner_h * 2 / 3).max(3) as usize);
    let x_max = axis::fit_x(
        0.0,
        t_end,
        area.width.saturating_sub(8),
        (area.width / 10).max(2) as usize,
    );
    let walls: Vec<[(f64, f64); 2]> = tr.surfaces().map(|p| [(0.0, p), (t_end, p)]).collect();
    let block = Block::bordered()
        .border_style(theme.dim)
        .title(Line::styled(title.to_string(), theme.title))
        .title(Line::styled(theme.spell(" ─±d "), theme.contact).right_aligned())
        .title_bottom(stability);
    let chart = with_walls(&walls, &pts, marker, theme);
    let x = axis::Scale {
        title: "t/T",
        lo: 0.0,
        hi: t_end,
        ticks: x_max,
    };
    let y = axis::Scale {
        title: units.p,
        lo,
        hi,
        ticks: y_max,
    };
    axis::render_chart(frame, area, (block, chart), (x, y), marker, theme.axis);
}

/// The trajectory over the contact surfaces.
fn with_walls<'a>(
    walls: &'a [[(f64, f64); 2]],
    pts: &'a [(f64, f64)],
    marker: ratatui::symbols::Marker,
    theme: &Theme,
) -> Chart<'a> {
    let mut sets: Vec<_> = walls
        .iter()
        .map(|w| line_set(w, marker, theme.contact))
        .collect();
    sets.push(line_set(pts, marker, theme.trace));
    Chart::new(sets).legend_position(None)
}

fn render_phase(
    frame: &mut Frame,
    area: Rect,
    tr: &Trace,
    (marker, units): (ratatui::symbols::Marker, Units),
    theme: &Theme,
) {
    let pts: Vec<(f64, f64)> = tr.p.iter().zip(&tr.v).map(|(p, v)| (*p, *v)).collect();
    // scaled to the orbit: a contact surface is drawn only where it is near
    // it (within a quarter of the orbit's width), not at the cost of the orbit
    let surfaces: Vec<f64> = in_view(tr.p.iter().copied(), tr.surfaces());
    let (plo, phi) =
        axis::range(tr.p.iter().copied().chain(surfaces.iter().copied())).unwrap_or((-1.0, 1.0));
    let (vlo, vhi) = axis::range(tr.v.iter().copied()).unwrap_or((-1.0, 1.0));
    let inner_h = area.height.saturating_sub(2);
    let x_max = axis::fit_x(
        plo,
        phi,
        area.width.saturating_sub(8),
        (area.width / 6).max(3) as usize,
    );
    let v_ticks_max = axis::fit_y(inner_h.saturating_sub(1), (inner_h * 2 / 3).max(3) as usize);
    let v_ticks = axis::ticks(vlo, vhi, v_ticks_max);
    let (v0, v1) = (v_ticks[0], *v_ticks.last().unwrap_or(&1.0));
    let walls: Vec<[(f64, f64); 2]> = surfaces.iter().map(|&p| [(p, v0), (p, v1)]).collect();
    let block = Block::bordered()
        .border_style(theme.dim)
        .title(Line::styled(" p' vs p ", theme.title));
    let chart = with_walls(&walls, &pts, marker, theme);
    let x = axis::Scale {
        title: units.p,
        lo: plo,
        hi: phi,
        ticks: x_max,
    };
    let y = axis::Scale {
        title: units.v,
        lo: vlo,
        hi: vhi,
        ticks: v_ticks_max,
    };
    axis::render_chart(frame, area, (block, chart), (x, y), marker, theme.axis);
}

/// The surfaces within a quarter of the data's span of it.
pub fn in_view(data: impl Iterator<Item = f64>, surfaces: impl Iterator<Item = f64>) -> Vec<f64> {
    let (lo, hi) = data.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    let margin = 0.25 * (hi - lo).max(1e-9);
    surfaces
        .filter(|s| *s >= lo - margin && *s <= hi + margin)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::in_view;

    #[test]
    fn a_surface_far_from_the_orbit_is_left_out_of_the_phase_portrait() {
        // fig03 at ω = 0.5: p from 1.4 to 1.9, the surfaces at ±1
        let p = [1.4, 1.65, 1.9];
        assert!(in_view(p.into_iter(), [1.0, -1.0].into_iter()).is_empty());
        // an orbit that reaches the drive flank's surface shows it
        let q = [0.9, 1.5, 2.5];
        assert_eq!(in_view(q.into_iter(), [1.0, -1.0].into_iter()), [1.0]);
        // and near it, within a quarter of the orbit's width
        let r = [1.2, 2.8];
        assert_eq!(in_view(r.into_iter(), [1.0, -1.0].into_iter()), [1.0]);
    }
}
