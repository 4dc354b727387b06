//! Exact piecewise-linear (PL) aggregation and defuzzification.
//!
//! A PL function on `[lo, hi]` is a list of points `(x, μ)` with
//! non-decreasing `x`, starting at `lo` and ending at `hi`; two consecutive
//! points with the same `x` are a jump. Activation (MIN clips, PROD scales) and
//! accumulation by MAX, SUM, BSUM, NSUM, DSUM or NMAX keep a PL function PL, so
//! the aggregate is built exactly: clipping inserts the points where a term
//! crosses the activation degree, MAX inserts the crossings of two terms, BSUM
//! and NSUM the points where the sum reaches 1, NMAX the crossings and the
//! points where the two arguments sum to 1, and DSUM jumps where an argument
//! becomes zero. The integrals of a linear piece are then closed forms, the
//! bisector is the root of a quadratic, and the maxima are read off the points.
//!
//! All functions write into caller-owned buffers (`clear` + `push` within the
//! reserved capacity), so they do not allocate once the buffers are sized.

use crate::model::{Activation, SNorm};

/// A point `(x, μ)`.
pub(crate) type Pt = (f64, f64);

/// Whether `s` accumulates PL functions into a PL function.
pub(crate) fn snorm_keeps_pl(s: SNorm) -> bool {
    matches!(
        s,
        SNorm::Max
            | SNorm::UnboundedSum
            | SNorm::BoundedSum
            | SNorm::NormalizedSum
            | SNorm::DrasticSum
            | SNorm::NilpotentMaximum
    )
}

/// Whether activating a PL term with `act` gives a PL function
/// (MIN clips, PROD scales, BDIF shifts and clips at 0).
pub(crate) fn act_keeps_pl(act: Activation) -> bool {
    matches!(
        act,
        Activation::Min | Activation::Prod | Activation::BoundedDifference
    )
}

#[inline]
fn push(out: &mut Vec<Pt>, x: f64, y: f64) {
    if let Some(&(lx, ly)) = out.last() {
        if lx == x && ly == y {
            return;
        }
    }
    out.push((x, y));
}

/// Activates the PL term `term` with degree `w`: `min(μ, w)`, `μ·w` or
/// `max(0, μ + w − 1)`. Only for operators where [`act_keeps_pl`] holds.
pub(crate) fn activate(term: &[Pt], w: f64, act: Activation, out: &mut Vec<Pt>) {
    out.clear();
    match act {
        Activation::BoundedDifference => {
            // max(0, μ + w − 1): shift down by 1 − w, clip at 0.
            let c = 1.0 - w;
            for i in 0..term.len() {
                let (x0, y0) = term[i];
                push(out, x0, (y0 + w - 1.0).max(0.0));
                if i + 1 < term.len() {
                    let (x1, y1) = term[i + 1];
                    if x1 > x0 && (y0 - c) * (y1 - c) < 0.0 {
                        let t = (c - y0) / (y1 - y0);
                        push(out, x0 + t * (x1 - x0), 0.0);
                    }
                }
            }
        }
        Activation::Prod => {
            for &(x, y) in term {
                push(out, x, y * w);
            }
        }
        Activation::Min => {
            for i in 0..term.len() {
                let (x0, y0) = term[i];
                push(out, x0, y0.min(w));
                if i + 1 < term.len() {
                    let (x1, y1) = term[i + 1];
                    if x1 > x0 && (y0 - w) * (y1 - w) < 0.0 {
                        let t = (w - y0) / (y1 - y0);
                        push(out, x0 + t * (x1 - x0), w);
                    }
                }
            }
        }
        _ => unreachable!("{act:?} does not keep PL terms PL"),
    }
}

/// Emits the points of the line from `(xl, yl)` to `(xr, yr)` clipped at 1.
fn clip_one(out: &mut Vec<Pt>, xl: f64, xr: f64, yl: f64, yr: f64) {
    push(out, xl, yl.min(1.0));
    if (yl - 1.0) * (yr - 1.0) < 0.0 {
        let t = (1.0 - yl) / (yr - yl);
        push(out, xl + t * (xr - xl), 1.0);
    }
    push(out, xr, yr.min(1.0));
}

/// Emits `op(a, b)` on one interval where both `a` and `b` are linear.
#[allow(clippy::too_many_arguments)]
fn emit(op: SNorm, out: &mut Vec<Pt>, xl: f64, xr: f64, al: f64, ar: f64, bl: f64, br: f64) {
    match op {
        SNorm::Max => {
            push(out, xl, al.max(bl));
            let (dl, dr) = (al - bl, ar - br);
            if dl * dr < 0.0 {
                let t = dl / (dl - dr);
                push(out, xl + t * (xr - xl), al + t * (ar - al));
            }
            push(out, xr, ar.max(br));
        }
        SNorm::UnboundedSum => {
            push(out, xl, al + bl);
            push(out, xr, ar + br);
        }
        SNorm::BoundedSum | SNorm::NormalizedSum => clip_one(out, xl, xr, al + bl, ar + br),
        SNorm::DrasticSum => {
            let (ap, bp) = (al + ar > 0.0, bl + br > 0.0);
            let (yl, yr) = match (ap, bp) {
                (true, true) => (1.0, 1.0),
                (true, false) => (al, ar),
                (false, true) => (bl, br),
                (false, false) => (0.0, 0.0),
            };
            push(out, xl, yl);
            push(out, xr, yr);
        }
        SNorm::NilpotentMaximum => {
            // Sub-interval ends as fractions of [xl, xr]: crossings a = b and a + b = 1.
            let mut ts = [0.0, 1.0, 1.0, 1.0];
            let mut n = 1;
            let (dl, dr) = (al - bl, ar - br);
            if dl * dr < 0.0 {
                ts[n] = dl / (dl - dr);
                n += 1;
            }
            let (sl, sr) = (al + bl - 1.0, ar + br - 1.0);
            if sl * sr < 0.0 {
                ts[n] = sl / (sl - sr);
                n += 1;
            }
            ts[n] = 1.0;
            n += 1;
            ts[..n].sort_unstable_by(f64::total_cmp);
            for k in 0..n - 1 {
                let (u, v) = (ts[k], ts[k + 1]);
                if v <= u {
                    continue;
                }
                let m = 0.5 * (u + v);
                let (am, bm) = (al + m * (ar - al), bl + m * (br - bl));
                let line = |t: f64| -> f64 {
                    if am + bm < 1.0 {
                        if am >= bm {
                            al + t * (ar - al)
                        } else {
                            bl + t * (br - bl)
                        }
                    } else {
                        1.0
                    }
                };
                push(out, xl + u * (xr - xl), line(u));
                push(out, xl + v * (xr - xl), line(v));
            }
        }
        SNorm::ProbabilisticSum | SNorm::EinsteinSum | SNorm::HamacherSum => {
            unreachable!("{op:?} does not keep PL functions PL")
        }
    }
}

/// The current linear piece of a PL function during a left-to-right walk.
struct Cursor<'a> {
    p: &'a [Pt],
    i: usize,
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
    slope: f64,
}

impl<'a> Cursor<'a> {
    fn new(p: &'a [Pt]) -> Self {
        let mut c = Cursor {
            p,
            i: usize::MAX,
            x0: 0.0,
            y0: 0.0,
            x1: 0.0,
            y1: 0.0,
            slope: 0.0,
        };
        c.load(0);
        c
    }

    fn load(&mut self, i: usize) {
        if i == self.i || i + 1 >= self.p.len() {
            self.i = i;
            return;
        }
        self.i = i;
        let ((x0, y0), (x1, y1)) = (self.p[i], self.p[i + 1]);
        self.x0 = x0;
        self.y0 = y0;
        self.x1 = x1;
        self.y1 = y1;
        self.slope = if x1 > x0 { (y1 - y0) / (x1 - x0) } else { 0.0 };
    }

    /// Moves to the piece `[x0, x1)` holding `x` (the right limit at a jump);
    /// false past the end.
    #[inline]
    fn seek(&mut self, x: f64) -> bool {
        let mut i = self.i;
        while i + 1 < self.p.len() && self.p[i + 1].0 <= x {
            i += 1;
        }
        if i + 1 >= self.p.len() {
            return false;
        }
        self.load(i);
        true
    }

    #[inline]
    fn at(&self, x: f64) -> f64 {
        if x == self.x0 {
            self.y0
        } else if x == self.x1 {
            self.y1
        } else {
            self.y0 + self.slope * (x - self.x0)
        }
    }
}

/// `op(a, b)` pointwise for PL functions on the same domain.
pub(crate) fn merge(a: &[Pt], b: &[Pt], op: SNorm, out: &mut Vec<Pt>) {
    out.clear();
    let mut ca = Cursor::new(a);
    let mut cb = Cursor::new(b);
    let mut x = a[0].0;
    while ca.seek(x) && cb.seek(x) {
        let xr = ca.x1.min(cb.x1);
        let (al, ar) = (ca.at(x), ca.at(xr));
        let (bl, br) = (cb.at(x), cb.at(xr));
        emit(op, out, x, xr, al, ar, bl, br);
        x = xr;
    }
}

/// The index range `[i, j]` of `p` outside which `p` is zero (one zero point
/// kept on each side), or `None` when `p` is zero everywhere.
pub(crate) fn support(p: &[Pt]) -> Option<(usize, usize)> {
    let first = p.iter().position(|q| q.1 != 0.0)?;
    let last = p.iter().rposition(|q| q.1 != 0.0)?;
    Some((first.saturating_sub(1), (last + 1).min(p.len() - 1)))
}

/// `op(a, b)` where `b` lives on a sub-interval of `a`'s domain and is zero
/// outside it, for an `op` with `op(a, 0) = a` (MAX, SUM): `a` is copied
/// outside `b`'s span and merged inside it.
pub(crate) fn merge_support(a: &[Pt], b: &[Pt], op: SNorm, out: &mut Vec<Pt>) {
    out.clear();
    let s = b[0].0;
    let e = b[b.len() - 1].0;
    // a strictly left of s, then a's left limit at s.
    let mut i = 0;
    while i < a.len() && a[i].0 < s {
        out.push(a[i]);
        i += 1;
    }
    if i == a.len() {
        // b starts at a's right end: nothing to merge.
        return;
    }
    let left = if i == 0 || a[i].0 == s {
        a[i].1
    } else {
        let (p0, p1) = (a[i - 1], a[i]);
        p0.1 + (p1.1 - p0.1) * ((s - p0.0) / (p1.0 - p0.0))
    };
    push(out, s, left);
    // Merge on [s, e].
    let mut ca = Cursor::new(a);
    ca.load(i.saturating_sub(1));
    let mut cb = Cursor::new(b);
    let mut x = s;
    while x < e && ca.seek(x) && cb.seek(x) {
        let xr = ca.x1.min(cb.x1);
        let (al, ar) = (ca.at(x), ca.at(xr));
        let (bl, br) = (cb.at(x), cb.at(xr));
        emit(op, out, x, xr, al, ar, bl, br);
        x = xr;
    }
    // a's right limit at e, then a strictly right of e.
    if ca.seek(e) {
        push(out, e, ca.at(e));
        // a[ca.i].x <= e < a[ca.i + 1].x
        for &q in &a[ca.i + 1..] {
            push(out, q.0, q.1);
        }
    }
    // Otherwise e is a's right end and the merge above ended there.
}

/// `(∫μ dx, ∫xμ dx)` over the whole domain.
pub(crate) fn area_moment(p: &[Pt]) -> (f64, f64) {
    let mut area = 0.0;
    let mut moment = 0.0;
    for w in p.windows(2) {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        let h = x1 - x0;
        if h > 0.0 {
            area += 0.5 * h * (y0 + y1);
            moment += h / 6.0 * (x0 * (2.0 * y0 + y1) + x1 * (y0 + 2.0 * y1));
        }
    }
    (area, moment)
}

/// Centre of gravity ∫xμ / ∫μ (NaN when the area is zero, as in fuzzylite).
pub(crate) fn centroid(p: &[Pt]) -> f64 {
    let (a, m) = area_moment(p);
    m / a
}

/// Length `t` into a linear piece of width `h` from `y0` to `y1` where the area
/// reaches `r` (`0 ≤ r ≤` the piece's area).
fn solve_area(h: f64, y0: f64, y1: f64, r: f64) -> f64 {
    // h·(y0·s + (y1 − y0)·s²/2) = r for s ∈ [0, 1]; stable root form.
    let q = r / h;
    let slope = y1 - y0;
    let disc = (y0 * y0 + 2.0 * slope * q).max(0.0);
    let den = y0 + disc.sqrt();
    let s = if den > 0.0 { 2.0 * q / den } else { 0.0 };
    s.clamp(0.0, 1.0) * h
}

/// Centre of area (bisector): the x that splits the area in two halves.
///
/// When a zero-membership gap makes every x of an interval a bisector, the
/// midpoint of that interval is returned. NaN when the area is zero.
pub(crate) fn bisector(p: &[Pt]) -> f64 {
    let (total, _) = area_moment(p);
    if total.is_nan() || total <= 0.0 {
        return f64::NAN;
    }
    let half = 0.5 * total;
    // Smallest x with F(x) >= half.
    let mut left = p[p.len() - 1].0;
    let mut acc = 0.0;
    for w in p.windows(2) {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        let h = x1 - x0;
        if h <= 0.0 {
            continue;
        }
        let a = 0.5 * h * (y0 + y1);
        if acc + a >= half {
            left = x0 + solve_area(h, y0, y1, half - acc);
            break;
        }
        acc += a;
    }
    // Largest x with the area to its right >= half.
    let mut right = p[0].0;
    let mut acc = 0.0;
    for w in p.windows(2).rev() {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        let h = x1 - x0;
        if h <= 0.0 {
            continue;
        }
        let a = 0.5 * h * (y0 + y1);
        if acc + a >= half {
            right = x1 - solve_area(h, y1, y0, half - acc);
            break;
        }
        acc += a;
    }
    if right < left {
        // Rounding: both are the same point up to an ulp or two.
        return 0.5 * (left + right);
    }
    0.5 * (left + right)
}

/// Relative tolerance below the maximum that still counts as maximal for PL
/// aggregates: a few ulps, so that exact plateaus are recognised despite
/// rounding while sloped pieces are not.
pub(crate) const PL_PLATEAU_REL_TOL: f64 = 1e-15;

/// The same for curved aggregates, whose maxima are found numerically.
pub(crate) const PLATEAU_REL_TOL: f64 = 1e-10;

/// Collects the maximal set as intervals given left to right, merging those
/// that touch, and reports LM, RM and the mean of the first plateau.
pub(crate) struct Plateaus {
    lm: f64,
    rm: f64,
    first_end: f64,
    cur_end: f64,
    first_done: bool,
    gap_tol: f64,
}

impl Plateaus {
    /// An empty set; intervals closer than `gap_tol` are one plateau.
    pub(crate) fn new(gap_tol: f64) -> Self {
        Plateaus {
            lm: f64::NAN,
            rm: f64::NAN,
            first_end: f64::NAN,
            cur_end: f64::NAN,
            first_done: false,
            gap_tol,
        }
    }

    /// Adds the maximal interval `[u, v]` (`u` not left of earlier intervals).
    pub(crate) fn add(&mut self, u: f64, v: f64) {
        if self.lm.is_nan() {
            self.lm = u;
            self.cur_end = v;
        } else if u - self.cur_end <= self.gap_tol {
            self.cur_end = self.cur_end.max(v);
        } else {
            if !self.first_done {
                self.first_end = self.cur_end;
                self.first_done = true;
            }
            self.cur_end = v;
        }
        self.rm = if self.rm.is_nan() { v } else { self.rm.max(v) };
    }

    /// `(LM, RM, MM)`, or `None` when nothing was added.
    pub(crate) fn finish(&self) -> Option<(f64, f64, f64)> {
        if self.lm.is_nan() {
            return None;
        }
        let first_end = if self.first_done {
            self.first_end
        } else {
            self.cur_end
        };
        Some((self.lm, self.rm, 0.5 * (self.lm + first_end)))
    }
}

/// `(LM, RM, MM)`: the smallest and largest maximiser, and the mean of the
/// first (leftmost) maximal plateau.
///
/// The maximal set is `{x : μ(x) ≥ h·(1 − 1e-15)}` with `h = sup μ`; a plateau
/// is a connected component of it. A single maximal point is a plateau of
/// width zero.
pub(crate) fn maxima(p: &[Pt]) -> (f64, f64, f64) {
    let h = p.iter().fold(f64::NEG_INFINITY, |m, q| m.max(q.1));
    let thr = h - PL_PLATEAU_REL_TOL * h.abs();
    let span = p[p.len() - 1].0 - p[0].0;
    let mut set = Plateaus::new(1e-12 * span);
    if p.len() == 1 {
        set.add(p[0].0, p[0].0);
    }
    for w in p.windows(2) {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        if x1 <= x0 {
            // A jump: the point itself only matters through its neighbours.
            continue;
        }
        match (y0 >= thr, y1 >= thr) {
            (true, true) => set.add(x0, x1),
            (true, false) => {
                let t = (thr - y0) / (y1 - y0);
                set.add(x0, x0 + t * (x1 - x0));
            }
            (false, true) => {
                let t = (thr - y0) / (y1 - y0);
                set.add(x0 + t * (x1 - x0), x1);
            }
            (false, false) => {}
        }
    }
    let lo = p[0].0;
    let hi = p[p.len() - 1].0;
    set.finish().unwrap_or((lo, hi, 0.5 * (lo + hi)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn clip_and_scale() {
        let tri = [(0.0, 0.0), (1.0, 1.0), (2.0, 0.0)];
        let mut out = Vec::new();
        activate(&tri, 0.5, Activation::Min, &mut out);
        assert_eq!(
            out,
            vec![(0.0, 0.0), (0.5, 0.5), (1.0, 0.5), (1.5, 0.5), (2.0, 0.0)]
        );
        activate(&tri, 0.5, Activation::Prod, &mut out);
        assert_eq!(out, vec![(0.0, 0.0), (1.0, 0.5), (2.0, 0.0)]);
    }

    #[test]
    fn centroid_of_triangle_and_trapezoid() {
        // Triangle 0,1,3 on [0,4]: area 1.5, centroid (0+1+3)/3.
        let t = [(0.0, 0.0), (1.0, 1.0), (3.0, 0.0), (4.0, 0.0)];
        let (a, _) = area_moment(&t);
        assert!(close(a, 1.5));
        assert!(close(centroid(&t), 4.0 / 3.0));
        // Symmetric trapezoid: centroid in the middle.
        let z = [(0.0, 0.0), (1.0, 1.0), (3.0, 1.0), (4.0, 0.0)];
        assert!(close(centroid(&z), 2.0));
        assert!(close(bisector(&z), 2.0));
        let (lm, rm, mm) = maxima(&z);
        assert!(close(lm, 1.0) && close(rm, 3.0) && close(mm, 2.0));
    }

    #[test]
    fn bisector_of_ramp() {
        // μ = x on [0,1]: F(x) = x²/2, half area at x = √0.5.
        let r = [(0.0, 0.0), (1.0, 1.0)];
        assert!(close(bisector(&r), 0.5f64.sqrt()));
        // Decreasing ramp: 1 − √0.5.
        let r = [(0.0, 1.0), (1.0, 0.0)];
        assert!(close(bisector(&r), 1.0 - 0.5f64.sqrt()));
    }

    #[test]
    fn bisector_in_a_gap_takes_the_midpoint() {
        // Two unit rectangles [0,1] and [3,4]: every x in [1,3] bisects.
        let p = [
            (0.0, 1.0),
            (1.0, 1.0),
            (1.0, 0.0),
            (3.0, 0.0),
            (3.0, 1.0),
            (4.0, 1.0),
        ];
        assert!(close(bisector(&p), 2.0));
    }

    #[test]
    fn max_merges_with_crossings() {
        let a = [(0.0, 1.0), (2.0, 0.0)];
        let b = [(0.0, 0.0), (2.0, 1.0)];
        let mut out = Vec::new();
        merge(&a, &b, SNorm::Max, &mut out);
        assert_eq!(out, vec![(0.0, 1.0), (1.0, 0.5), (2.0, 1.0)]);
        merge(&a, &b, SNorm::UnboundedSum, &mut out);
        assert_eq!(out, vec![(0.0, 1.0), (2.0, 1.0)]);
    }

    #[test]
    fn plateaus_first_plateau_for_mm() {
        // Two plateaus at 0.8: [1,2] and [5,7].
        let p = [
            (0.0, 0.0),
            (1.0, 0.8),
            (2.0, 0.8),
            (3.0, 0.2),
            (4.0, 0.2),
            (5.0, 0.8),
            (7.0, 0.8),
            (8.0, 0.0),
        ];
        let (lm, rm, mm) = maxima(&p);
        assert!(close(lm, 1.0));
        assert!(close(rm, 7.0));
        assert!(close(mm, 1.5));
    }

    #[test]
    fn drastic_and_nilpotent_merges() {
        let a = [(0.0, 0.5), (1.0, 0.5), (1.0, 0.0), (2.0, 0.0)];
        let b = [(0.0, 0.25), (2.0, 0.25)];
        let mut out = Vec::new();
        merge(&a, &b, SNorm::DrasticSum, &mut out);
        assert_eq!(out, vec![(0.0, 1.0), (1.0, 1.0), (1.0, 0.25), (2.0, 0.25)]);
        // NMAX: a+b = 0.75 < 1 → max; then b alone.
        merge(&a, &b, SNorm::NilpotentMaximum, &mut out);
        assert_eq!(out, vec![(0.0, 0.5), (1.0, 0.5), (1.0, 0.25), (2.0, 0.25)]);
        let c = [(0.0, 0.0), (2.0, 1.0)];
        let d = [(0.0, 1.0), (2.0, 0.0)];
        merge(&c, &d, SNorm::BoundedSum, &mut out);
        assert_eq!(out, vec![(0.0, 1.0), (2.0, 1.0)]);
    }
}
