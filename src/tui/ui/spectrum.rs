//! The spectrum panel (`F`, in place of the phase portrait): the amplitude
//! of F or p at each order of the mesh frequency, as bars; subharmonics
//! stand between the integer orders. It is the spectrum the cursor's point
//! was captured with in its sweep (its whole period, or its measured
//! window), the very one the waterfall's row at that ω holds.

use super::super::app::{App, kind_text, signal_name};
use super::super::theme::Theme;
use super::axis;
use super::trace::Units;
use hypoid_core::spectrum::Signal;
use hypoid_core::waterfall::TOP_ORDER;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Block, Chart, Dataset, GraphType, Paragraph};

pub fn render(
    frame: &mut Frame,
    area: Rect,
    app: &App,
    (signal, units): (Signal, Units),
    theme: &Theme,
) {
    let (name, axis_name) = (
        signal_name(signal),
        match signal {
            Signal::Force => units.f,
            Signal::Displacement => units.p,
        },
    );
    let block = Block::bordered().border_style(theme.dim);
    let Some((point, s)) = app.cursor_spectrum(signal) else {
        let text = Line::styled("no spectrum: the cursor's point is not solved", theme.dim);
        frame.render_widget(Paragraph::new(text).block(block), area);
        return;
    };
    // in the units the trace panel is in (SI where the chart is)
    let (k, _) = app.amplitude_scale(signal);
    let block = block.title(Line::styled(
        format!(
            " |{name}| by order, mean {:.3}, {} ",
            s.mean * k,
            kind_text(point)
        ),
        theme.title,
    ));
    // a bar is a vertical line from 0 to the amplitude
    let bars: Vec<[(f64, f64); 2]> = s
        .order
        .iter()
        .zip(&s.amplitude)
        .map(|(&o, &a)| [(o, 0.0), (o, a * k)])
        .collect();
    let top = k * s.amplitude.iter().copied().fold(0.0, f64::max);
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
        hi: TOP_ORDER,
        ticks: axis::fit_x(0.0, TOP_ORDER, inner.width.saturating_sub(6), 7),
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
