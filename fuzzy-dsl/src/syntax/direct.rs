//! A direct reader for the common form of a `RULE` statement.
//!
//! Rules are most of a large rule base, and pest spends some forty thousand
//! instructions on each (a rule call, a token and error-tracking bookkeeping per
//! keyword, identifier and skipped blank). This reader takes the plain form —
//! ASCII words, ASCII blanks and comments (found by the trivia scan, which ends
//! them where the grammar does), `RULE label : IF … THEN … [WITH w] ;` or
//! fuzzylite's rule without `;` — and builds exactly the [`Rule`] that the grammar
//! and the lowering would (same tree, names, weights and spans). Anything else,
//! every statement that is not such a rule and every rule the lowering would
//! complain about, it declines (`None`), and the grammar reads that statement as
//! before. Tests in `parse/mod.rs` check that both ways give the same model, spans
//! included, on the example corpora and on random rule text.

use super::stmt::{make_rule, MAX_DEPTH};
use super::trivia::Trivia;
use crate::model::{Antecedent, Conclusion, Hedge, Proposition, Rule, Span};
use crate::names::operators;

/// Words the reader never takes as a variable or term name: the grammar's
/// reserved words, the hedges and `any` (the grammar gives some of them a meaning
/// there, so such rules are left to it).
fn reserved(word: &str) -> bool {
    let b = word.as_bytes();
    if !(2..=18).contains(&b.len()) {
        return false;
    }
    let mut up = [0u8; 18];
    for (u, c) in up.iter_mut().zip(b) {
        *u = c.to_ascii_uppercase();
    }
    matches!(
        &up[..b.len()],
        b"END_FUNCTION_BLOCK"
            | b"FUNCTION_BLOCK"
            | b"END_RULEBLOCK"
            | b"RULEBLOCK"
            | b"END_DEFUZZIFY"
            | b"DEFUZZIFY"
            | b"END_FUZZIFY"
            | b"FUZZIFY"
            | b"VAR_INPUT"
            | b"VAR_OUTPUT"
            | b"END_VAR"
            | b"VAR"
            | b"END_OPTIONS"
            | b"END_OPTION"
            | b"OPTIONS"
            | b"OPTION"
            | b"TERM"
            | b"RANGE"
            | b"METHOD"
            | b"DEFAULT"
            | b"ACCU"
            | b"ACT"
            | b"ENABLED"
            | b"LOCK"
            | b"RULE"
            | b"IF"
            | b"THEN"
            | b"IS"
            | b"AND"
            | b"OR"
            | b"NOT"
            | b"WITH"
            | b"VERY"
            | b"SOMEWHAT"
            | b"EXTREMELY"
            | b"SELDOM"
            | b"ANY"
    )
}

/// Parenthesis nesting the reader follows; deeper conditions go to the grammar.
const MAX_NESTING: usize = 32;

/// The rule statement at `start` (where `RULE` begins) and the byte just after
/// it, or `None` when the grammar must read it.
pub(crate) fn rule(src: &str, trivia: &Trivia, start: usize) -> Option<(Rule, usize)> {
    let mut r = Reader {
        src,
        trivia,
        b: src.as_bytes(),
        pos: start,
        nesting: 0,
    };
    let w = r.word()?;
    if !r.is(w, "RULE") {
        return None;
    }
    r.blank()?;
    let label_start = r.pos;
    while r
        .peek()
        .is_some_and(|c| c.is_ascii_alphanumeric() || c == b'_' || c == b'.')
    {
        r.pos += 1;
    }
    if r.pos == label_start || r.peek().is_some_and(|c| c >= 0x80) {
        return None;
    }
    let label = src[label_start..r.pos].to_string();
    r.blank()?;
    r.byte(b':')?;
    r.blank()?;
    let w = r.word()?;
    if !r.is(w, "IF") {
        return None;
    }
    r.blank()?;
    let (antecedent, depth) = r.condition()?;
    if depth > MAX_DEPTH / 2 {
        return None;
    }
    let w = r.word()?;
    if !r.is(w, "THEN") {
        return None;
    }
    r.blank()?;
    let mut conclusions = Vec::new();
    loop {
        conclusions.push(r.conclusion()?);
        if r.peek() == Some(b',') {
            r.pos += 1;
            r.blank()?;
            continue;
        }
        let save = r.pos;
        if let Some(w) = r.word() {
            if r.is(w, "AND") {
                r.blank()?;
                continue;
            }
        }
        r.pos = save;
        break;
    }
    // `;`, or (fuzzylite) the next rule, the end of the block or of the text; the
    // span then takes in the blanks before it, as the grammar's does.
    let end = if r.peek() == Some(b';') {
        r.pos + 1
    } else if r.pos == src.len() {
        r.pos
    } else {
        let w = r.word()?;
        if !(r.is(w, "RULE") || r.is(w, "END_RULEBLOCK")) {
            return None;
        }
        w.0
    };
    let rule = make_rule(Some(label), Span::new(start, end), antecedent, conclusions);
    Some((rule, end))
}

struct Reader<'a> {
    src: &'a str,
    trivia: &'a Trivia,
    b: &'a [u8],
    pos: usize,
    nesting: usize,
}

impl Reader<'_> {
    fn peek(&self) -> Option<u8> {
        self.b.get(self.pos).copied()
    }

    /// Skips ASCII blanks and comments; `None` where other white space, a
    /// control or non-ASCII character follows (the grammar knows what to make of
    /// those).
    fn blank(&mut self) -> Option<()> {
        while let Some(c) = self.peek() {
            match c {
                b' ' | b'\t' | b'\n' | b'\r' => self.pos += 1,
                b'#' | b'/' | b'(' => match self.trivia.comment_at(self.pos) {
                    Some(k) if k.span.end > self.pos => self.pos = k.span.end,
                    _ if c == b'(' && self.b.get(self.pos + 1) != Some(&b'*') => return Some(()),
                    _ => return None,
                },
                _ => return (0x20..0x80).contains(&c).then_some(()),
            }
        }
        Some(())
    }

    fn byte(&mut self, c: u8) -> Option<()> {
        (self.peek() == Some(c)).then(|| self.pos += 1)
    }

    /// An ASCII identifier at the cursor (not followed by a non-ASCII character).
    fn word(&mut self) -> Option<(usize, usize)> {
        let start = self.pos;
        let first = self.peek()?;
        if !(first.is_ascii_alphabetic() || first == b'_') {
            return None;
        }
        self.pos += 1;
        while self
            .peek()
            .is_some_and(|c| c.is_ascii_alphanumeric() || c == b'_')
        {
            self.pos += 1;
        }
        if self.peek().is_some_and(|c| c >= 0x80) {
            return None;
        }
        Some((start, self.pos))
    }

    fn is(&self, w: (usize, usize), kw: &str) -> bool {
        self.src[w.0..w.1].eq_ignore_ascii_case(kw)
    }

    /// A variable or term name: a word that is no keyword nor hedge.
    fn name(&mut self) -> Option<(usize, usize)> {
        let w = self.word()?;
        (!reserved(&self.src[w.0..w.1])).then_some(w)
    }

    /// `operand (AND|OR operand)*`, built as the lowering builds it: NOT binds
    /// tightest, then AND, then OR, both left-associative. Returns the tree and
    /// its depth; the cursor ends after the blanks that follow.
    fn condition(&mut self) -> Option<(Antecedent, usize)> {
        let mut ors: Vec<(Antecedent, usize)> = Vec::new();
        let mut and: Option<(Antecedent, usize)> = None;
        let mut op_is_and = false;
        loop {
            let (e, d) = self.operand()?;
            and = Some(match and.take() {
                Some((lhs, ld)) if op_is_and => {
                    (Antecedent::And(Box::new(lhs), Box::new(e)), ld.max(d) + 1)
                }
                Some(prev) => {
                    ors.push(prev);
                    (e, d)
                }
                None => (e, d),
            });
            let save = self.pos;
            match self.word() {
                Some(w) if self.is(w, "AND") => op_is_and = true,
                Some(w) if self.is(w, "OR") => op_is_and = false,
                _ => {
                    self.pos = save;
                    break;
                }
            }
            self.blank()?;
        }
        ors.extend(and);
        let mut it = ors.into_iter();
        let (mut acc, mut depth) = it.next()?;
        for (e, d) in it {
            depth = depth.max(d) + 1;
            acc = Antecedent::Or(Box::new(acc), Box::new(e));
        }
        Some((acc, depth))
    }

    /// `NOT* (proposition | ( condition ))` and the blanks after it.
    fn operand(&mut self) -> Option<(Antecedent, usize)> {
        let mut nots = 0;
        loop {
            if self.peek() == Some(b'(') {
                self.nesting += 1;
                if self.nesting > MAX_NESTING {
                    return None;
                }
                self.pos += 1;
                self.blank()?;
                let (mut e, mut d) = self.condition()?;
                self.byte(b')')?;
                self.nesting -= 1;
                self.blank()?;
                for _ in 0..nots {
                    e = Antecedent::Not(Box::new(e));
                }
                d += nots;
                return Some((e, d));
            }
            let save = self.pos;
            let w = self.word()?;
            if self.is(w, "NOT") {
                nots += 1;
                self.blank()?;
                continue;
            }
            self.pos = save;
            let (var, var_span, negated, hedges, term, term_span) = self.proposition()?;
            let mut e = Antecedent::Is(Proposition {
                var,
                var_span,
                negated,
                hedges,
                term,
                term_span,
            });
            for _ in 0..nots {
                e = Antecedent::Not(Box::new(e));
            }
            return Some((e, 1 + nots));
        }
    }

    /// `var IS [NOT] [hedges…] term` and the blanks after it.
    #[allow(clippy::type_complexity)]
    fn proposition(&mut self) -> Option<(String, Span, bool, Vec<Hedge>, String, Span)> {
        let var = self.name()?;
        self.blank()?;
        let w = self.word()?;
        if !self.is(w, "IS") {
            return None;
        }
        self.blank()?;
        let mut negated = false;
        let mut hedges = Vec::new();
        let mut first = true;
        loop {
            let w = self.word()?;
            let text = &self.src[w.0..w.1];
            let hedge = if first && text.eq_ignore_ascii_case("NOT") {
                negated = true;
                None
            } else {
                match operators::lookup(operators::HEDGES, text) {
                    Some(Hedge::Any) | None => {
                        // The term: a plain name.
                        self.pos = w.0;
                        let t = self.name()?;
                        self.blank()?;
                        return Some((
                            self.src[var.0..var.1].to_string(),
                            Span::new(var.0, var.1),
                            negated,
                            hedges,
                            self.src[t.0..t.1].to_string(),
                            Span::new(t.0, t.1),
                        ));
                    }
                    Some(h) => Some(h),
                }
            };
            first = false;
            self.blank()?;
            // The grammar takes a hedge only before a name (else it is the term).
            if !self
                .peek()
                .is_some_and(|c| c.is_ascii_alphabetic() || c == b'_')
            {
                return None;
            }
            hedges.extend(hedge);
        }
    }

    /// `var IS [hedges…] term [WITH w]` and the blanks after it.
    fn conclusion(&mut self) -> Option<Conclusion> {
        let (var, var_span, negated, hedges, term, term_span) = self.proposition()?;
        if negated {
            // The lowering reports a negated conclusion.
            return None;
        }
        let save = self.pos;
        let mut weight = None;
        match self.word() {
            Some(w) if self.is(w, "WITH") => {
                self.blank()?;
                weight = Some(self.number()?);
                self.blank()?;
            }
            _ => self.pos = save,
        }
        Some(Conclusion {
            var,
            var_span,
            hedges,
            term,
            term_span,
            weight,
        })
    }

    /// A plain decimal number: `[+-]` digits `[. digits]` or `. digits`, then an
    /// optional exponent; `inf`, `nan` and odd forms go to the grammar.
    fn number(&mut self) -> Option<f64> {
        let start = self.pos;
        if matches!(self.peek(), Some(b'+' | b'-')) {
            self.pos += 1;
        }
        let digits = |r: &mut Self| {
            let s = r.pos;
            while r.peek().is_some_and(|c| c.is_ascii_digit()) {
                r.pos += 1;
            }
            r.pos > s
        };
        let int = digits(self);
        if self.peek() == Some(b'.') {
            self.pos += 1;
            if !digits(self) {
                return None;
            }
        } else if !int {
            return None;
        }
        if matches!(self.peek(), Some(b'e' | b'E')) {
            self.pos += 1;
            if matches!(self.peek(), Some(b'+' | b'-')) {
                self.pos += 1;
            }
            if !digits(self) {
                return None;
            }
        }
        if self
            .peek()
            .is_some_and(|c| c.is_ascii_alphanumeric() || c == b'_' || c == b'.' || c >= 0x80)
        {
            return None;
        }
        self.src[start..self.pos].parse().ok()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(src: &str) -> Option<(Rule, usize)> {
        rule(src, &super::super::trivia::scan(src), 0)
    }

    #[test]
    fn reads_plain_rules() {
        let src = "RULE 1 : IF x IS a AND NOT (y IS very b OR z IS NOT c) THEN o IS d, p IS somewhat e WITH 0.5;";
        let (r, end) = read(src).expect("plain rule");
        assert_eq!(end, src.len());
        assert_eq!(r.label.as_deref(), Some("1"));
        assert_eq!(r.span.end, src.len());
        let Antecedent::And(a, b) = &r.antecedent else {
            panic!("{:?}", r.antecedent)
        };
        let Antecedent::Is(a) = a.as_ref() else {
            panic!("{a:?}")
        };
        assert_eq!((a.var.as_str(), a.term.as_str()), ("x", "a"));
        assert_eq!((a.var_span.start, a.term_span.start), (12, 17));
        let Antecedent::Not(b) = b.as_ref() else {
            panic!("{b:?}")
        };
        let Antecedent::Or(l, r2) = b.as_ref() else {
            panic!("{b:?}")
        };
        assert!(matches!(l.as_ref(), Antecedent::Is(p) if p.hedges == [Hedge::Very] && !p.negated));
        assert!(matches!(r2.as_ref(), Antecedent::Is(p) if p.negated && p.term == "c"));
        assert_eq!(r.conclusions.len(), 2);
        assert_eq!(r.conclusions[1].hedges, [Hedge::Somewhat]);
        // A lone WITH at the end weighs the whole rule.
        assert_eq!((r.weight, r.conclusions[1].weight), (Some(0.5), None));
    }

    #[test]
    fn reads_fuzzylite_rules_without_semicolon() {
        let src = "rule 2 : if x is a or x is b and y is c then o is d and p is e\n  RULE 3";
        let (r, end) = read(src).expect("plain rule");
        // The span takes in the blanks before the next rule, as the grammar's does.
        assert_eq!(end, src.len() - "RULE 3".len());
        assert!(
            matches!(&r.antecedent, Antecedent::Or(_, b) if matches!(b.as_ref(), Antecedent::And(..)))
        );
        assert_eq!(r.conclusions.len(), 2);
        assert!(read("rule 2 : if x is a then o is d").is_some());
        assert!(read("rule 2 : if x is a then o is d\nEND_RULEBLOCK").is_some());
    }

    #[test]
    fn reads_comments_as_blanks() {
        let src = "RULE 1 : IF x IS a (* c *) AND/* d */y IS b // e\n THEN o IS d; # f";
        let (r, end) = read(src).expect("rule with comments");
        assert_eq!(
            &src[..end],
            src.split_once(';').unwrap().0.to_string() + ";"
        );
        assert!(matches!(&r.antecedent, Antecedent::And(..)));
        // Without `;` the span runs over the comments up to the next rule.
        let src = "RULE 1 : IF x IS a THEN o IS d # why\n  (* next *)\n  RULE 2";
        let (_, end) = read(src).expect("rule with a trailing comment");
        assert_eq!(end, src.find("RULE 2").unwrap());
    }

    #[test]
    fn declines_what_the_grammar_must_read() {
        for src in [
            "RULE 1 : IF x IS a / THEN o IS d;",
            "RULE 1 : IF x IS a (* c THEN o IS d;",
            "RULE 1 : IF x IS a THEN o IS NOT d;",
            "RULE 1 : IF x IS any THEN o IS d;",
            "RULE 1 : IF x IS very THEN o IS d;",
            "RULE 1 : IF x IS a THEN o IS d WITH nan;",
            "RULE 1 : IF x IS a THEN o IS d WITH 1.;",
            "RULE 1 : IF x\u{e9} IS a THEN o IS d;",
            "RULE 1 : IF x\u{a0}IS a THEN o IS d;",
            "RULE IF x IS a THEN o IS d;",
            "RULE 1 : IF x IS a THEN o IS d ACT : MIN;",
            "RULE 1 : IF x IS a THEN o IS d\nEND_FUNCTION_BLOCK",
            "RULE 1 : IF x IS a AND THEN o IS d;",
            "TERM a := 1;",
        ] {
            assert!(read(src).is_none(), "{src}");
        }
        let deep = format!(
            "RULE 1 : IF {}x IS a{} THEN o IS d;",
            "(".repeat(40),
            ")".repeat(40)
        );
        assert!(read(&deep).is_none());
        let long = format!(
            "RULE 1 : IF x IS a{} THEN o IS d;",
            " AND x IS a".repeat(150)
        );
        assert!(read(&long).is_none());
    }
}
