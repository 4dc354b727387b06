//! Which closed-form family the curved terms of an output belong to.

use super::membership::Mf;
use super::pl::Pt;
use crate::model::Membership;

/// The family of an output whose terms all have closed-form crossings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Family {
    /// Every term is a Gaussian.
    Gaussian,
    /// Every term is a Cosine of this width.
    Cosine { width: f64 },
}

impl Family {
    /// The family of the curved `terms`, if they all belong to one (with
    /// positive, finite heights and parameters); the others must be
    /// piecewise linear (non-empty knots in `pl`). `None` without a curved
    /// term.
    pub(crate) fn of(terms: &[Mf], pl: &[Vec<Pt>]) -> Option<Family> {
        let mut curved = terms
            .iter()
            .zip(pl)
            .filter(|(_, k)| k.is_empty())
            .map(|(t, _)| t);
        let first = curved.next()?;
        let family = match first.shape {
            Membership::Gaussian { .. } => Family::Gaussian,
            Membership::Cosine { width, .. } => Family::Cosine { width },
            _ => return None,
        };
        let fits = |t: &Mf| {
            let h = t.height;
            h > 0.0
                && h.is_finite()
                && match (family, &t.shape) {
                    (Family::Gaussian, &Membership::Gaussian { mean, sigma }) => {
                        mean.is_finite() && sigma.is_finite() && sigma != 0.0
                    }
                    (Family::Cosine { width: w }, &Membership::Cosine { center, width }) => {
                        center.is_finite() && width == w && width > 0.0 && width.is_finite()
                    }
                    _ => false,
                }
        };
        (fits(first) && curved.all(fits)).then_some(family)
    }
}
