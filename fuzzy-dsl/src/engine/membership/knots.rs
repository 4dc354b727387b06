//! Polylines as knots `(x, μ)` with flat extension beyond both ends (two
//! knots with the same `x` are a jump): evaluation and restriction.

/// Evaluates knots (flat extension) at `x`, taking the right limit at a jump.
#[inline]
pub(crate) fn knots_right(k: &[(f64, f64)], x: f64) -> f64 {
    // Last index with k.x <= x.
    let n = k.partition_point(|p| p.0 <= x);
    if n == 0 {
        return k[0].1;
    }
    let i = n - 1;
    if i + 1 >= k.len() {
        return k[i].1;
    }
    interp(k[i], k[i + 1], x)
}

/// Evaluates knots (flat extension) at `x`, taking the left limit at a jump.
#[inline]
pub(crate) fn knots_left(k: &[(f64, f64)], x: f64) -> f64 {
    // First index with k.x >= x.
    let j = k.partition_point(|p| p.0 < x);
    if j >= k.len() {
        return k[k.len() - 1].1;
    }
    if j == 0 {
        return k[0].1;
    }
    interp(k[j - 1], k[j], x)
}

/// Linear interpolation on a segment, exact at its ends.
#[inline]
pub(crate) fn interp(p0: (f64, f64), p1: (f64, f64), x: f64) -> f64 {
    if x == p0.0 {
        p0.1
    } else if x == p1.0 {
        p1.1
    } else {
        p0.1 + (p1.1 - p0.1) * ((x - p0.0) / (p1.0 - p0.0))
    }
}

/// Restricts knots to `[lo, hi]` (`lo < hi`): the result starts at `lo` with
/// the right limit there and ends at `hi` with the left limit.
#[inline]
pub(crate) fn restrict(k: &[(f64, f64)], lo: f64, hi: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(k.len() + 2);
    out.push((lo, knots_right(k, lo)));
    for &p in k {
        if p.0 > lo && p.0 < hi {
            out.push(p);
        }
    }
    out.push((hi, knots_left(k, hi)));
    out
}
