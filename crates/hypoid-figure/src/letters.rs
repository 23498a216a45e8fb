//! The events of continued branches as the paper letters them: a dot at the
//! event, its letter beside it. The same event found twice at one place
//! (two branches meeting there) is lettered once; letters that would touch
//! are moved apart, so that "GG" or a B over a G cannot happen.

use super::error::Painted;
use super::rect::Rect;
use super::style::Style;
use hypoid_core::Event;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The paper's letter of an event; the end of a branch has none.
pub fn letter(e: Event) -> Option<&'static str> {
    match e {
        Event::Fold => Some("F"),
        Event::PeriodDoubling => Some("D"),
        Event::NeimarkSacker => Some("N"),
        Event::Grazing => Some("G"),
        Event::BranchPoint => Some("B"),
        Event::End => None,
    }
}

/// What the legend says of an event.
pub fn meaning(e: Event) -> &'static str {
    match e {
        Event::Fold => "fold",
        Event::PeriodDoubling => "period doubling",
        Event::NeimarkSacker => "Neimark–Sacker",
        Event::Grazing => "grazing",
        Event::BranchPoint => "branch point",
        Event::End => "end of a branch",
    }
}

/// A letter and its place: the event's point and the letter's box, in
/// backend pixels.
#[derive(Clone, Debug)]
pub struct Placed {
    pub letter: &'static str,
    pub at: (i32, i32),
    pub cell: Rect,
}

/// The size of a letter's box.
pub fn cell<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    style: &Style,
) -> Painted<(i32, i32)> {
    let (w, h) = area.estimate_text_size("W", &style.font(1.0).into())?;
    Ok((w as i32, (h as i32 * 4 / 5).max(1)))
}

/// Places each event's letter beside its point, the first of a ring of
/// spots that touches no letter placed before.
pub fn place(events: &[(&'static str, (i32, i32))], (w, h): (i32, i32)) -> Vec<Placed> {
    let mut out: Vec<Placed> = Vec::new();
    let g = 3;
    for &(letter, at) in events {
        let near = |p: &Placed| (p.at.0 - at.0).abs() <= g && (p.at.1 - at.1).abs() <= g;
        if out.iter().any(|p| p.letter == letter && near(p)) {
            continue;
        }
        let spot = |(cx, cy): (i32, i32)| Rect(cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2);
        let ring = (0..6).flat_map(|k| {
            let (dx, dy) = (g + w / 2 + k * w, g + h / 2 + k * h);
            [
                (dx, -dy),
                (-dx, -dy),
                (dx, dy),
                (-dx, dy),
                (0, -dy - h / 2),
                (0, dy + h / 2),
            ]
        });
        let mut chosen = None;
        for (dx, dy) in ring {
            let r = spot((at.0 + dx, at.1 + dy));
            if !out.iter().any(|p| p.cell.overlaps(&r)) {
                chosen = Some(r);
                break;
            }
        }
        let cell = chosen.unwrap_or_else(|| spot((at.0 + g + w / 2, at.1 - g - h / 2)));
        out.push(Placed { letter, at, cell });
    }
    out
}

/// Draws the dots and letters on `area`.
pub fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    placed: &[Placed],
    style: &Style,
) -> Painted {
    let (bx, by) = area.get_base_pixel();
    let font = style
        .font(1.0)
        .color(&BLACK)
        .pos(Pos::new(HPos::Center, VPos::Center));
    for p in placed {
        area.draw(&Circle::new(
            (p.at.0 - bx, p.at.1 - by),
            style.px(2.0),
            BLACK.filled(),
        ))?;
        let c = (
            i32::midpoint(p.cell.0, p.cell.2) - bx,
            i32::midpoint(p.cell.1, p.cell.3) - by,
        );
        area.draw(&Text::new(p.letter, c, font.clone()))?;
    }
    Ok(())
}

/// One letter on its dot, centred at `c` (area pixels): the legend's swatch.
pub fn draw_one<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    letter: &'static str,
    c: (i32, i32),
    style: &Style,
) -> Painted {
    let (w, h) = cell(area, style)?;
    let (bx, by) = area.get_base_pixel();
    let at = (c.0 + bx - w / 2, c.1 + by + h / 2);
    let cell = Rect(
        c.0 + bx - w / 2 + 2,
        c.1 + by - h / 2,
        c.0 + bx + w / 2 + 2,
        c.1 + by + h / 2,
    );
    draw(area, &[Placed { letter, at, cell }], style)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coincident_letters_move_apart_and_a_repeat_is_lettered_once() {
        // two G at one point (two branches graze there), a B and a D on it too
        let at = (100, 100);
        let placed = place(
            &[("G", at), ("G", (101, 100)), ("B", at), ("D", at)],
            (10, 12),
        );
        let letters: Vec<_> = placed.iter().map(|p| p.letter).collect();
        assert_eq!(letters, ["G", "B", "D"]);
        for (i, a) in placed.iter().enumerate() {
            for b in &placed[i + 1..] {
                assert!(!a.cell.overlaps(&b.cell), "{a:?} touches {b:?}");
            }
        }
        // far apart: each beside its own point
        let placed = place(&[("F", (10, 10)), ("F", (200, 10))], (10, 12));
        assert_eq!(placed.len(), 2);
    }
}
