//! The `obstacles` String parameter: segments `"x1 y1 x2 y2; x1 y1 x2 y2; …"` in cm.

use crate::meta::types::format_real;
use robot::world::geometry::Segment;

/// A malformed `obstacles` string.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ObstaclesError {
    /// A segment without exactly four numbers.
    #[error(
        "obstacles: segment {segment} (\"{text}\") has {count} {}, expected 4 (x1 y1 x2 y2)",
        if *count == 1 { "number" } else { "numbers" }
    )]
    Count {
        /// 1-based segment number.
        segment: usize,
        /// Its text.
        text: String,
        /// How many numbers it has.
        count: usize,
    },
    /// A word that does not parse as a number, or is not finite.
    #[error("obstacles: segment {segment} (\"{part}\"): \"{text}\" is not a finite number")]
    Number {
        /// 1-based segment number.
        segment: usize,
        /// The segment's text.
        part: String,
        /// The offending word.
        text: String,
    },
}

/// Parses `"x1 y1 x2 y2; …"` (numbers separated by spaces or commas, segments
/// by `;`; an empty string or empty segments mean none). Errors name the segment.
pub fn parse(text: &str) -> Result<Vec<Segment>, ObstaclesError> {
    let mut out = Vec::new();
    for (i, part) in text.split(';').enumerate() {
        let nums: Vec<&str> = part
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|s| !s.is_empty())
            .collect();
        if nums.is_empty() {
            continue;
        }
        let mut v = Vec::with_capacity(4);
        for w in &nums {
            let x = w.parse::<f64>().ok().filter(|x| x.is_finite());
            v.push(x.ok_or_else(|| ObstaclesError::Number {
                segment: i + 1,
                part: part.trim().to_string(),
                text: w.to_string(),
            })?);
        }
        if v.len() != 4 {
            return Err(ObstaclesError::Count {
                segment: i + 1,
                text: part.trim().to_string(),
                count: v.len(),
            });
        }
        out.push(Segment::new(v[0], v[1], v[2], v[3]));
    }
    Ok(out)
}

/// Formats segments in the form [`parse`] reads.
pub fn format(segments: &[Segment]) -> String {
    segments
        .iter()
        .map(|s| {
            format!(
                "{} {} {} {}",
                format_real(s.a.x),
                format_real(s.a.y),
                format_real(s.b.x),
                format_real(s.b.y)
            )
        })
        .collect::<Vec<_>>()
        .join("; ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_and_reports_bad_segments() {
        let segs = parse(" 60 10 70 150; 190,40,180,250 ;").unwrap();
        assert_eq!(segs.len(), 2);
        assert_eq!(segs[1].b.y, 250.0);
        assert_eq!(parse(&format(&segs)).unwrap(), segs);
        assert!(parse("").unwrap().is_empty());
        let e = parse("1 2 3 4; 1 2 3").unwrap_err().to_string();
        assert!(e.contains("segment 2") && e.contains("3 numbers"), "{e}");
        let e = parse("1 2 x 4").unwrap_err().to_string();
        assert!(e.contains("\"x\"") && e.contains("segment 1"), "{e}");
        let e = parse("0 0 1 1; abuse").unwrap_err().to_string();
        assert_eq!(
            e,
            "obstacles: segment 2 (\"abuse\"): \"abuse\" is not a finite number"
        );
        let e = parse("7").unwrap_err().to_string();
        assert!(e.contains("has 1 number,"), "{e}");
        assert!(parse("1 2 3 inf").is_err());
        assert!(parse("1 2 3 NaN").is_err());
    }
}
