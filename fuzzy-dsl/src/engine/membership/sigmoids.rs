//! The sigmoid families, fuzzylite 6's formulas times the height `h`.

/// fuzzylite `Sigmoid::membership`, times `h`.
#[inline]
pub(crate) fn sigmoid(h: f64, (inflection, slope): (f64, f64), x: f64) -> f64 {
    h * 1.0 / (1.0 + (-slope * (x - inflection)).exp())
}

/// fuzzylite `SigmoidDifference::membership`, times `h`.
#[inline]
pub(crate) fn difference(
    h: f64,
    (left, rising, falling, right): (f64, f64, f64, f64),
    x: f64,
) -> f64 {
    let a = 1.0 / (1.0 + (-rising * (x - left)).exp());
    let b = 1.0 / (1.0 + (-falling * (x - right)).exp());
    h * (a - b).abs()
}

/// fuzzylite `SigmoidProduct::membership`, times `h`.
#[inline]
pub(crate) fn product(h: f64, (left, rising, falling, right): (f64, f64, f64, f64), x: f64) -> f64 {
    let a = 1.0 + (-rising * (x - left)).exp();
    let b = 1.0 + (-falling * (x - right)).exp();
    h * 1.0 / (a * b)
}
