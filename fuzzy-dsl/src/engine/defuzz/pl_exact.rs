//! Exact defuzzification of piecewise-linear aggregates: the integrals of a
//! PL function ([`integral_of`]), the MAX envelope by one sweep over the
//! knot union ([`sweep`]), and the aggregate folded activation by
//! activation for the other PL-preserving S-norms ([`fold`]).

use super::merge::Merged;
use crate::engine::pl::{self, Pt};
use crate::engine::sweep::{self, Piece};
use crate::engine::tables::{IntegralKind, OutVar, ScratchCaps};
use crate::model::SNorm;

/// Scratch of [`sweep`].
#[derive(Debug, Clone)]
pub(crate) struct SweepScratch {
    merged: Merged,
    pieces: Vec<Piece>,
    ts: Vec<f64>,
    envelope: Vec<Pt>,
}

impl SweepScratch {
    pub(crate) fn new(caps: &ScratchCaps) -> SweepScratch {
        let n = crate::engine::act::N_ACT * caps.terms;
        SweepScratch {
            merged: Merged::new(caps),
            pieces: Vec::with_capacity(n),
            ts: Vec::with_capacity(n + 2),
            envelope: Vec::with_capacity(caps.pl),
        }
    }
}

/// The integral `kind` of the MAX aggregate of `o`'s PL activations over
/// the knot grid `g`: the centroid's two sums are taken while sweeping, the
/// other methods integrate the envelope.
pub(crate) fn sweep(o: &OutVar, kind: IntegralKind, s: &mut SweepScratch) -> f64 {
    let Some(g) = &o.grid else {
        return fold_free_nan();
    };
    let first = o.acts[0].act;
    // Under ACCU MAX with one activation operator, the per-term degrees
    // that rule firing accumulated are the merged degrees.
    let ops;
    let (kinds, offs, deg) = if o.accu == Some(SNorm::Max) && o.acts.iter().all(|a| a.act == first)
    {
        (&[first][..], &[0usize][..], &o.deg[..])
    } else {
        ops = s.merged.degrees(o);
        (
            &ops.kinds[..ops.n],
            &ops.offs[..ops.n],
            &s.merged.deg_by[..],
        )
    };
    if kind == IntegralKind::Cog {
        let mut am = sweep::AreaMoment::default();
        sweep::envelope(g, kinds, offs, deg, &mut s.pieces, &mut s.ts, &mut am);
        return am.moment / am.area;
    }
    sweep::envelope(
        g,
        kinds,
        offs,
        deg,
        &mut s.pieces,
        &mut s.ts,
        &mut s.envelope,
    );
    integral_of(&s.envelope, kind)
}

/// Scratch of [`fold`].
#[derive(Debug, Clone)]
pub(crate) struct FoldScratch {
    merged: Merged,
    /// One activation, the aggregate so far, and the next aggregate.
    act: Vec<Pt>,
    agg: Vec<Pt>,
    next: Vec<Pt>,
}

impl FoldScratch {
    pub(crate) fn new(caps: &ScratchCaps) -> FoldScratch {
        FoldScratch {
            merged: Merged::new(caps),
            act: Vec::with_capacity(caps.pl),
            agg: Vec::with_capacity(caps.pl),
            next: Vec::with_capacity(caps.pl),
        }
    }
}

/// The integral `kind` of `o`'s aggregate, built as an exact PL function by
/// folding the activations from the zero function (merged first under MAX).
pub(crate) fn fold(o: &OutVar, kind: IntegralKind, s: &mut FoldScratch) -> f64 {
    if o.agg == SNorm::Max {
        s.merged.merge_max(o);
    } else {
        s.merged.copy(o);
    }
    s.agg.clear();
    s.agg.push((o.lo, 0.0));
    s.agg.push((o.hi, 0.0));
    // MAX(E, 0) = SUM(E, 0) = E: only the support of each activation needs
    // merging, the rest of E is copied.
    let support_only = matches!(o.agg, SNorm::Max | SNorm::UnboundedSum);
    for (n, a) in s.merged.acts.iter().enumerate() {
        let term = &o.pl[a.term as usize];
        if n == 0 && support_only {
            pl::activate(term, a.w, a.act, &mut s.agg);
            continue;
        }
        pl::activate(term, a.w, a.act, &mut s.act);
        if support_only {
            let Some((i, j)) = pl::support(&s.act) else {
                continue;
            };
            pl::merge_support(&s.agg, &s.act[i..=j], o.agg, &mut s.next);
        } else {
            pl::merge(&s.agg, &s.act, o.agg, &mut s.next);
        }
        std::mem::swap(&mut s.agg, &mut s.next);
    }
    integral_of(&s.agg, kind)
}

/// What a sweep without a knot grid gives: never reached, since the plan
/// chooses [`sweep`] only for outputs with a grid.
fn fold_free_nan() -> f64 {
    f64::NAN
}

/// The integral method `kind` of the PL function `p`.
pub(crate) fn integral_of(p: &[Pt], kind: IntegralKind) -> f64 {
    match kind {
        IntegralKind::Cog => pl::centroid(p),
        IntegralKind::Coa => pl::bisector(p),
        IntegralKind::Lm => pl::maxima(p).0,
        IntegralKind::Rm => pl::maxima(p).1,
        IntegralKind::Mm => pl::maxima(p).2,
    }
}
