//! A box in backend pixels, and the overlap tests the legend and the event
//! letters place themselves by.

/// A box in backend pixels: left, top, right, bottom.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect(pub i32, pub i32, pub i32, pub i32);

impl Rect {
    pub(super) fn contains(&self, (x, y): (i32, i32)) -> bool {
        (self.0..=self.2).contains(&x) && (self.1..=self.3).contains(&y)
    }
    pub fn overlaps(&self, o: &Rect) -> bool {
        self.0 <= o.2 && o.0 <= self.2 && self.1 <= o.3 && o.1 <= self.3
    }
    pub(super) fn grown(&self, by: i32) -> Rect {
        Rect(self.0 - by, self.1 - by, self.2 + by, self.3 + by)
    }
    /// Whether the segment a–b passes through the box.
    pub(super) fn crossed(&self, a: (i32, i32), b: (i32, i32)) -> bool {
        if self.contains(a) || self.contains(b) {
            return true;
        }
        // Liang–Barsky clipping of the segment to the box
        let (x0, y0) = (f64::from(a.0), f64::from(a.1));
        let (dx, dy) = (f64::from(b.0) - x0, f64::from(b.1) - y0);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-dx, x0 - f64::from(self.0)),
            (dx, f64::from(self.2) - x0),
            (-dy, y0 - f64::from(self.1)),
            (dy, f64::from(self.3) - y0),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return false;
                }
            } else {
                let t = q / p;
                if p < 0.0 {
                    t0 = t0.max(t);
                } else {
                    t1 = t1.min(t);
                }
            }
        }
        t0 <= t1
    }
}
