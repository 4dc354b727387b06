//! Numbers written so that they read back to the identical `f64`, and the
//! `WORD p1 p2 … [height]` text of a shape that both writers use.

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

/// A shape written `word p1 p2 …`, followed by its height when that is not 1.
pub fn shape_text(word: &str, params: &[f64], height: f64) -> String {
    let mut text = word.to_string();
    for &p in params {
        text.push(' ');
        text.push_str(&number(p));
    }
    with_height(text, height)
}

/// `text` followed by ` height` when the height is not 1.
pub fn with_height(mut text: String, height: f64) -> String {
    if height != 1.0 {
        text.push(' ');
        text.push_str(&number(height));
    }
    text
}
