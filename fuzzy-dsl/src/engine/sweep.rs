//! The fast exact path for MAX accumulation of PL terms.
//!
//! At compile time every term of the output is tabulated on the sorted union
//! `U` of all the terms' knots (left and right limits at each knot), and each
//! elementary interval of `U` lists the terms that are not zero on it. Between
//! two points of `U` every term is linear, so after activation (MIN clips, PROD
//! scales, BDIF shifts) each activated term has at most one kink per interval.
//! The aggregate on an interval is the upper envelope of those pieces: split at
//! the kinks, then follow the highest line and switch at each crossing. The
//! result is the same exact PL function that pairwise merging builds, in one
//! pass over `U` that only touches the terms present on each interval.

use super::pl::Pt;
use crate::model::Activation;

/// Knot-union tables of an output.
#[derive(Debug, Clone)]
pub(crate) struct Grid {
    /// Sorted distinct knots of every term, including the range ends.
    pub u: Vec<f64>,
    /// Interval `k` (from `u[k]` to `u[k + 1]`) holds the terms that are not
    /// zero on it, `cells[cell_off[k]..cell_off[k + 1]]`.
    cells: Vec<Cell>,
    cell_off: Vec<u32>,
    /// `span[t]`: the intervals `first..end` outside which term `t` is zero.
    span: Vec<(u32, u32)>,
    /// Output points needed in the worst case.
    pub cap: usize,
}

/// A term on one elementary interval: its right limit at the left end and
/// its left limit at the right end (it is linear in between).
#[derive(Debug, Clone, Copy)]
struct Cell {
    term: u32,
    a0: f64,
    a1: f64,
}

impl Grid {
    /// Tabulates the restricted knot lists `pl` (all on the same `[lo, hi]`),
    /// or `None` when the tables would be unreasonably large.
    pub(crate) fn build(pl: &[Vec<Pt>]) -> Option<Grid> {
        let n = pl.len();
        let mut u: Vec<f64> = pl.iter().flat_map(|p| p.iter().map(|q| q.0)).collect();
        u.sort_by(f64::total_cmp);
        u.dedup();
        if u.len() < 2 || u.len().saturating_mul(n) > 1 << 22 {
            return None;
        }
        let mut cells = Vec::new();
        let mut cell_off = vec![0u32];
        let mut span = vec![(u32::MAX, 0u32); n];
        let mut cap = 8usize;
        for k in 0..u.len() - 1 {
            let before = cells.len();
            for (t, p) in pl.iter().enumerate() {
                let a0 = super::membership::knots_right(p, u[k]);
                let a1 = super::membership::knots_left(p, u[k + 1]);
                if a0 != 0.0 || a1 != 0.0 {
                    cells.push(Cell {
                        term: t as u32,
                        a0,
                        a1,
                    });
                    span[t].0 = span[t].0.min(k as u32);
                    span[t].1 = k as u32 + 1;
                }
            }
            let m = 3 * (cells.len() - before) + 2;
            cap = cap.saturating_add(m * m);
            cell_off.push(cells.len() as u32);
        }
        for sp in &mut span {
            if sp.0 == u32::MAX {
                *sp = (0, 0);
            }
        }
        Some(Grid {
            u,
            cells,
            cell_off,
            span,
            cap: cap.min(1 << 22),
        })
    }

    /// The intervals `first..end` outside which every term with a positive
    /// degree in `deg` (indexed `off + term` for each offset) is zero.
    fn active_span(&self, offs: &[usize], deg: &[f64]) -> (usize, usize) {
        let (mut first, mut end) = (usize::MAX, 0);
        for (t, &(a, b)) in self.span.iter().enumerate() {
            if a < b && offs.iter().any(|&off| deg[off + t] > 0.0) {
                first = first.min(a as usize);
                end = end.max(b as usize);
            }
        }
        (first, end)
    }
}

/// One activated term on an elementary interval, in interval fractions
/// `t ∈ [0, 1]`: value `v0` at 0, `vk` at the kink `tk`, `v1` at 1 (no kink:
/// `tk = 1`, `vk = v1`).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Piece {
    v0: f64,
    tk: f64,
    vk: f64,
    v1: f64,
}

impl Piece {
    fn new(a0: f64, a1: f64, w: f64, act: Activation) -> Piece {
        let kinked = |c: f64, v0: f64, v1: f64, vk: f64| {
            if (a0 - c) * (a1 - c) < 0.0 {
                Piece {
                    v0,
                    tk: (c - a0) / (a1 - a0),
                    vk,
                    v1,
                }
            } else {
                Piece {
                    v0,
                    tk: 1.0,
                    vk: v1,
                    v1,
                }
            }
        };
        match act {
            Activation::Prod => Piece {
                v0: a0 * w,
                tk: 1.0,
                vk: a1 * w,
                v1: a1 * w,
            },
            Activation::BoundedDifference => kinked(
                1.0 - w,
                (a0 + w - 1.0).max(0.0),
                (a1 + w - 1.0).max(0.0),
                0.0,
            ),
            _ => kinked(w, a0.min(w), a1.min(w), w),
        }
    }

    #[inline]
    fn at(&self, t: f64) -> f64 {
        if t <= self.tk {
            if t == self.tk {
                self.vk
            } else {
                self.v0 + (self.vk - self.v0) * (t / self.tk)
            }
        } else if t == 1.0 {
            self.v1
        } else {
            self.vk + (self.v1 - self.vk) * ((t - self.tk) / (1.0 - self.tk))
        }
    }
}

/// Where the envelope's points go, left to right.
pub(crate) trait Sink {
    /// Starts a new aggregate.
    fn clear(&mut self);
    /// The aggregate passes through `(x, y)`.
    fn point(&mut self, x: f64, y: f64);
    /// The aggregate is zero on `[x0, x1]`.
    fn zero(&mut self, x0: f64, x1: f64) {
        self.point(x0, 0.0);
        self.point(x1, 0.0);
    }
}

/// The aggregate as a point list (repeated points are dropped).
impl Sink for Vec<Pt> {
    fn clear(&mut self) {
        Vec::clear(self);
    }

    #[inline]
    fn point(&mut self, x: f64, y: f64) {
        if let Some(&(lx, ly)) = self.last() {
            if lx == x && ly == y {
                return;
            }
        }
        self.push((x, y));
    }
}

/// The area `∫μ` and moment `∫x·μ` of the aggregate, summed segment by
/// segment as it is swept: the same sums, in the same order, as
/// [`super::pl::area_moment`] of the point list, without building it.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct AreaMoment {
    last: Option<Pt>,
    /// `∫μ` so far.
    pub area: f64,
    /// `∫x·μ` so far.
    pub moment: f64,
}

impl Sink for AreaMoment {
    fn clear(&mut self) {
        *self = AreaMoment::default();
    }

    #[inline]
    fn point(&mut self, x1: f64, y1: f64) {
        if let Some((x0, y0)) = self.last {
            let h = x1 - x0;
            if h > 0.0 {
                self.area += 0.5 * h * (y0 + y1);
                self.moment += h / 6.0 * (x0 * (2.0 * y0 + y1) + x1 * (y0 + 2.0 * y1));
            }
        }
        self.last = Some((x1, y1));
    }

    #[inline]
    fn zero(&mut self, x0: f64, x1: f64) {
        // A zero stretch adds nothing; only a jump down to it at x0 matters
        // for the next segment, which starts at (x1, 0).
        self.point(x0, 0.0);
        self.last = Some((x1, 0.0));
    }
}

/// Builds the aggregate `max_i ACT_i(μ_{t_i}, w_i)` into `out`, sweeping
/// only the intervals where some activated term is not zero.
///
/// `deg[kind_off + t]` is the merged degree of term `t` under the operator
/// `kinds[i]` at offset `offs[i]` (0 when that term did not fire with it).
#[allow(clippy::too_many_arguments)]
pub(crate) fn envelope(
    g: &Grid,
    kinds: &[Activation],
    offs: &[usize],
    deg: &[f64],
    pieces: &mut Vec<Piece>,
    ts: &mut Vec<f64>,
    out: &mut impl Sink,
) {
    out.clear();
    let last = g.u.len() - 1;
    let (first, end) = g.active_span(offs, deg);
    if first >= end {
        out.zero(g.u[0], g.u[last]);
        return;
    }
    if first > 0 {
        out.zero(g.u[0], g.u[first]);
    }
    for k in first..end {
        let (x0, x1) = (g.u[k], g.u[k + 1]);
        let dx = x1 - x0;
        pieces.clear();
        for c in &g.cells[g.cell_off[k] as usize..g.cell_off[k + 1] as usize] {
            for (&kind, &off) in kinds.iter().zip(offs) {
                let w = deg[off + c.term as usize];
                if w > 0.0 {
                    pieces.push(Piece::new(c.a0, c.a1, w, kind));
                }
            }
        }
        match pieces.len() {
            0 => {
                out.zero(x0, x1);
            }
            1 => {
                let p = pieces[0];
                out.point(x0, p.v0);
                if p.tk < 1.0 {
                    out.point(x0 + p.tk * dx, p.vk);
                }
                out.point(x1, p.v1);
            }
            2 => {
                let (p, q) = (pieces[0], pieces[1]);
                let (a, b) = if p.tk <= q.tk {
                    (p.tk, q.tk)
                } else {
                    (q.tk, p.tk)
                };
                let mut tu = 0.0;
                for tv in [a, b, 1.0] {
                    if tv > tu {
                        pair_envelope(&p, &q, tu, tv, x0, dx, out);
                        tu = tv;
                    }
                }
            }
            _ => {
                ts.clear();
                ts.push(0.0);
                for p in pieces.iter() {
                    if p.tk < 1.0 {
                        ts.push(p.tk);
                    }
                }
                ts.push(1.0);
                ts.sort_unstable_by(f64::total_cmp);
                for s in 0..ts.len() - 1 {
                    let (tu, tv) = (ts[s], ts[s + 1]);
                    if tv <= tu {
                        continue;
                    }
                    upper_envelope(pieces, tu, tv, x0, dx, out);
                }
            }
        }
    }
    if end < last {
        out.zero(g.u[end], g.u[last]);
    }
}

/// The upper envelope of two pieces that are linear on `[tu, tv]`.
#[inline]
fn pair_envelope(p: &Piece, q: &Piece, tu: f64, tv: f64, x0: f64, dx: f64, out: &mut impl Sink) {
    let (pl, pr) = (p.at(tu), p.at(tv));
    let (ql, qr) = (q.at(tu), q.at(tv));
    out.point(x0 + tu * dx, pl.max(ql));
    let (dl, dr) = (pl - ql, pr - qr);
    if dl * dr < 0.0 {
        let s = dl / (dl - dr);
        out.point(x0 + (tu + (tv - tu) * s) * dx, pl + (pr - pl) * s);
    }
    out.point(x0 + tv * dx, pr.max(qr));
}

/// The upper envelope of the (linear on `[tu, tv]`) pieces, pushed as points.
fn upper_envelope(pieces: &[Piece], tu: f64, tv: f64, x0: f64, dx: f64, out: &mut impl Sink) {
    let ends = |p: &Piece| (p.at(tu), p.at(tv));
    // Start on the highest line at tu (ties: the one that ends higher).
    let mut cur = 0;
    let (mut cl, mut cr) = ends(&pieces[0]);
    for (j, p) in pieces.iter().enumerate().skip(1) {
        let (l, r) = ends(p);
        if l > cl || (l == cl && r > cr) {
            cur = j;
            cl = l;
            cr = r;
        }
    }
    out.point(x0 + tu * dx, cl);
    // s: position in [0, 1] along [tu, tv] reached so far.
    let mut s = 0.0;
    loop {
        let mut best = 1.0;
        let mut next = usize::MAX;
        for (j, p) in pieces.iter().enumerate() {
            if j == cur {
                continue;
            }
            let (l, r) = ends(p);
            // Line j minus the current line: d(s) = (l − cl) + ((r − cr) − (l − cl))·s.
            let (dl, dr) = (l - cl, r - cr);
            if dr > 0.0 && dl < dr {
                let sc = -dl / (dr - dl);
                if sc > s && sc < best {
                    best = sc;
                    next = j;
                }
            }
        }
        if next == usize::MAX {
            break;
        }
        let y = cl + (cr - cl) * best;
        out.point(x0 + (tu + (tv - tu) * best) * dx, y);
        s = best;
        cur = next;
        let (l, r) = ends(&pieces[cur]);
        cl = l;
        cr = r;
    }
    out.point(x0 + tv * dx, cr);
}
