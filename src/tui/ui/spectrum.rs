//! The spectrum panel (`F`, in place of the phase portrait): the amplitude
//! of F or p at each order of the mesh frequency over the traced periods,
//! as bars; subharmonics stand between the integer orders.

use super::super::app::TRACE_SAMPLES;
use super::super::theme::Theme;
use super::axis;
use super::trace::Units;
use hypoid_core::Trace;
use hypoid_core::spectrum::{Signal, spectrum};
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Block, Chart, Dataset, GraphType, Paragraph};

/// The highest mesh order shown.
const MAX_ORDER: f64 = 6.0;

pub fn render(
    frame: &mut Frame,
    area: Rect,
    tr: &Trace,
    (signal, units): (Signal, Units),
    theme: &Theme,
) {
    let (name, axis_name) = match signal {
        Signal::Force => ("F", units.f),
        Signal::Displacement => ("p", units.p),
    };
    let block = Block::bordered().border_style(theme.dim);
    let Some(s) = spectrum(tr, signal, TRACE_SAMPLES, MAX_ORDER) else {
        let text = Line::styled("too few samples for a spectrum", theme.dim);
        frame.render_widget(Paragraph::new(text).block(block), area);
        return;
    };
    let block = block.title(Line::styled(
        format!(" |{name}| by order, mean {:.3} ", s.mean),
        theme.title,
    ));
    // a bar is a vertical line from 0 to the amplitude
    let bars: Vec<[(f64, f64); 2]> = s
        .order
        .iter()
        .zip(&s.amplitude)
        .map(|(&o, &a)| [(o, 0.0), (o, a)])
        .collect();
    let top = s.amplitude.iter().copied().fold(0.0, f64::max);
    let sets: Vec<Dataset> = bars
        .iter()
        .map(|b| {
            Dataset::default()
                .data(b)
                .graph_type(GraphType::Line)
                .marker(ratatui::symbols::Marker::Braille)
                .style(theme.trace)
        })
        .collect();
    let inner = block.inner(area);
    let x = axis::Scale {
        title: "order",
        lo: 0.0,
        hi: MAX_ORDER,
        ticks: axis::fit_x(0.0, MAX_ORDER, inner.width.saturating_sub(6), 7),
    };
    let y = axis::Scale {
        title: axis_name,
        lo: 0.0,
        hi: if top > 0.0 { top } else { 1.0 },
        ticks: axis::fit_y(inner.height.saturating_sub(2), 4),
    };
    let chart = Chart::new(sets).legend_position(None);
    axis::render_chart(
        frame,
        area,
        (block, chart),
        (x, y),
        ratatui::symbols::Marker::Braille,
        theme.axis,
    );
}
