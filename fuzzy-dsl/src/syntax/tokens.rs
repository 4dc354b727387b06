//! The tokens around a position, as error messages and error recovery see them.

/// The token starting at `pos`: a word or number, `:=`, `..`, or one character.
pub(crate) fn token_at(src: &str, pos: usize) -> Option<&str> {
    let rest = src.get(pos..)?;
    let first = rest.chars().next()?;
    let numberish = |c: char| c.is_alphanumeric() || matches!(c, '_' | '.' | '+' | '-');
    let len = if first.is_alphabetic() || first == '_' {
        rest.find(|c: char| !(c.is_alphanumeric() || c == '_'))
            .unwrap_or(rest.len())
    } else if first.is_ascii_digit()
        || (matches!(first, '.' | '+' | '-') && rest[1..].starts_with(|c: char| c.is_ascii_digit()))
    {
        // A number-like run (so that `1.2.3` or `5x` shows whole), but `0..10` stops at `..`.
        let mut end = first.len_utf8();
        let mut last = first;
        for c in rest[end..].chars() {
            if !numberish(c)
                || (c == '.' && rest[end + 1..].starts_with('.'))
                || (matches!(c, '+' | '-') && !matches!(last, 'e' | 'E'))
            {
                break;
            }
            end += c.len_utf8();
            last = c;
        }
        end
    } else if rest.starts_with(":=") || rest.starts_with("..") {
        2
    } else {
        first.len_utf8()
    };
    Some(&rest[..len])
}

/// The token that ends at `end`.
pub(crate) fn token_before(src: &str, end: usize) -> Option<&str> {
    if end == 0 {
        return None;
    }
    let before = &src[..end];
    let word_start = before
        .char_indices()
        .rev()
        .find(|&(_, c)| !(c.is_alphanumeric() || c == '_' || c == '.'))
        .map_or(0, |(i, c)| i + c.len_utf8());
    if word_start < end {
        // `0..10`: the previous token of `)` search stays a number; trim a leading `..`.
        let w = &before[word_start..];
        return Some(w.trim_start_matches('.'));
    }
    if before.ends_with(":=") || before.ends_with("..") {
        return Some(&before[end - 2..]);
    }
    let c = before.chars().next_back()?;
    Some(&before[end - c.len_utf8()..])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens() {
        assert_eq!(token_at("1.2.3 x", 0), Some("1.2.3"));
        assert_eq!(token_at("0..10", 0), Some("0"));
        assert_eq!(token_at(":= 3", 0), Some(":="));
        assert_eq!(token_at("1e-3;", 0), Some("1e-3"));
        assert_eq!(token_at("abc_1;", 0), Some("abc_1"));
        assert_eq!(token_at("", 0), None);
        assert_eq!(token_before("x IS", 4), Some("IS"));
        assert_eq!(token_before("a :=", 4), Some(":="));
    }
}
