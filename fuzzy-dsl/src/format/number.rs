//! Numbers written so that they read back to the identical `f64`.

/// The shortest decimal text that parses back to exactly `x`.
///
/// Integers print without a decimal point (`3`, `-0`), moderate magnitudes in
/// plain notation (`0.25`, `1234.5`), very large or very small ones in exponent
/// notation (`1e-7`, `1.5e300`); NaN prints as `nan` and infinities as `inf` and
/// `-inf`, which both the FCL grammar and fuzzylite read.
pub fn number(x: f64) -> String {
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    let magnitude = x.abs();
    if magnitude == 0.0 || (1e-5..1e16).contains(&magnitude) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}
