//! COG of an aggregate that is not a MAX of curved terms (ASUM, ESUM, BSUM, …
//! of curved or mixed activations), one piece between breakpoints at a time.
//!
//! The breakpoints already hold every kink of the activated terms and every
//! point where a clipped term crosses its clipping level, so on each piece
//! an activation `min(μ, w)` is either `w` throughout or `μ` throughout, and
//! a Cosine, SShape, ZShape or PiShape that is zero at the piece's middle is
//! zero throughout (their zero sets are bounded by kinks). The activations
//! that are constant on a piece are folded into one constant first (every
//! S-norm is associative and commutative), so each quadrature node only
//! evaluates the terms that vary there.
//!
//! Two passes: the first evaluates a Gauss–Kronrod 7/15 pair on each piece,
//! and the sum of those areas sets the absolute tolerance; the second
//! accepts each piece's estimate or bisects it until it meets the tolerance
//! (for the smooth S-norms on analytic pieces; the others, and pieces with a
//! Bell whose centre is a power singularity, use the adaptive rule).

use crate::engine::act::{act_tnorm, Act};
use crate::engine::membership::{knots_right, Vars};
use crate::engine::norms::{snorm, tnorm};
use crate::engine::pl::Pt;
use crate::engine::quadrature::{gk15, integrate, integrate_gk_from, Gk15, Quad};
use crate::engine::tables::OutVar;
use crate::model::Activation;
use crate::model::Membership;

/// At most this many activations vary on one piece (more: the caller uses
/// the general path).
pub(crate) const MAX_VARYING: usize = 64;

/// The activations of one piece: the S-norm of the constant ones, and the
/// indices of the others.
struct PieceFn<'a> {
    o: &'a OutVar,
    vars: Vars<'a>,
    acts: &'a [Act],
    arena: &'a [Pt],
    spans: &'a [(usize, usize)],
    constant: f64,
    varying: [u16; MAX_VARYING],
    n: usize,
    /// The distinct curved terms of the varying activations, and for each
    /// varying activation the slot of its term there (`u16::MAX`: PL knots).
    terms: [u32; MAX_VARYING],
    n_terms: usize,
    slot: [u16; MAX_VARYING],
}

impl<'a> PieceFn<'a> {
    /// Sorts the activations of `[a, b]` into constant and varying.
    fn on(&mut self, a: f64, b: f64) {
        let mid = 0.5 * (a + b);
        let agg = self.o.agg;
        self.constant = 0.0;
        self.n = 0;
        self.n_terms = 0;
        for (i, act) in self.acts.iter().enumerate() {
            let (sb, se) = self.spans[i];
            let term = &self.o.terms[act.term as usize];
            if se == sb {
                let mu = term.eval(mid, 0.0, self.vars);
                if act.act == Activation::Min && mu >= act.w {
                    self.constant = snorm(agg, self.constant, act.w);
                    continue;
                }
                let zero_bounded_by_kinks = matches!(
                    term.shape,
                    Membership::Cosine { .. }
                        | Membership::SShape { .. }
                        | Membership::ZShape { .. }
                        | Membership::PiShape { .. }
                );
                if mu == 0.0 && zero_bounded_by_kinks {
                    continue;
                }
            }
            self.varying[self.n] = i as u16;
            self.slot[self.n] = if se > sb {
                u16::MAX
            } else {
                let t = act.term;
                match self.terms[..self.n_terms].iter().position(|&u| u == t) {
                    Some(k) => k as u16,
                    None => {
                        self.terms[self.n_terms] = t;
                        self.n_terms += 1;
                        (self.n_terms - 1) as u16
                    }
                }
            };
            self.n += 1;
        }
    }

    /// The aggregate at `x`: each curved term evaluated once, however many
    /// activations share it.
    fn eval(&self, x: f64) -> f64 {
        let mut mu_of = [0.0f64; MAX_VARYING];
        for (m, &t) in mu_of.iter_mut().zip(&self.terms[..self.n_terms]) {
            *m = self.o.terms[t as usize].eval(x, 0.0, self.vars);
        }
        let agg = self.o.agg;
        let mut mu = self.constant;
        for (&i, &slot) in self.varying[..self.n].iter().zip(&self.slot[..self.n]) {
            let a = &self.acts[i as usize];
            let v = if slot == u16::MAX {
                let (b, e) = self.spans[i as usize];
                knots_right(&self.arena[b..e], x)
            } else {
                tnorm(act_tnorm(a.act), mu_of[slot as usize], a.w)
            };
            mu = snorm(agg, mu, v);
        }
        mu
    }
}

/// COG of `S_i ACT_i(μ_i, w_i)` over the sorted breakpoints `brk`; `None`
/// when there are more activations than [`MAX_VARYING`]. `est` is scratch
/// for the first pass's estimates.
#[allow(clippy::too_many_arguments)]
pub(crate) fn centroid(
    o: &OutVar,
    vars: Vars<'_>,
    acts: &[Act],
    arena: &[Pt],
    spans: &[(usize, usize)],
    brk: &[f64],
    quad: Quad<'_>,
    est: &mut Vec<Gk15>,
) -> Option<f64> {
    if acts.len() > MAX_VARYING {
        return None;
    }
    if matches!(quad, Quad::Fixed(_)) {
        return None;
    }
    let mut p = PieceFn {
        o,
        vars,
        acts,
        arena,
        spans,
        constant: 0.0,
        varying: [0; MAX_VARYING],
        n: 0,
        terms: [0; MAX_VARYING],
        n_terms: 0,
        slot: [0; MAX_VARYING],
    };
    // Pass 1: a Gauss–Kronrod estimate of every piece.
    est.clear();
    let mut scale = 0.0;
    for w in brk.windows(2) {
        p.on(w[0], w[1]);
        let g = if p.n == 0 {
            let c = p.constant;
            Gk15 {
                k: (c * (w[1] - w[0]), c * 0.5 * (w[1] - w[0]) * (w[1] + w[0])),
                d: (0.0, 0.0),
            }
        } else {
            gk15(&mut |x| p.eval(x), w[0], w[1])
        };
        scale += g.k.0.abs();
        est.push(g);
    }
    // Pass 2: each piece to the tolerance.
    let xs = o.lo.abs().max(o.hi.abs()).max(1.0);
    let (mut area, mut moment) = (0.0, 0.0);
    for (w, &first) in brk.windows(2).zip(est.iter()) {
        let (ia, im) = if first.d == (0.0, 0.0) {
            first.k
        } else {
            p.on(w[0], w[1]);
            let analytic = p.varying[..p.n]
                .iter()
                .all(|&i| o.terms[acts[i as usize].term as usize].analytic_between_kinks());
            let mut f = |x: f64| p.eval(x);
            match quad {
                Quad::Smooth(_, lo) if !analytic => {
                    // A power singularity at a Bell's centre: the embedded
                    // pair's error estimate does not hold there.
                    integrate(&mut f, w[0], w[1], Quad::Adaptive(lo), scale, xs)
                }
                Quad::Smooth(..) => integrate_gk_from(&mut f, (w[0], w[1]), first, scale, xs),
                _ => integrate(&mut f, w[0], w[1], quad, scale, xs),
            }
        };
        area += ia;
        moment += im;
    }
    Some(moment / area)
}
