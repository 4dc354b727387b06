//! Where each comment goes when a model is printed again.
//!
//! The model knows where its items came from ([`Span`]s) but not where settings
//! such as `METHOD : COG;` were, so placement uses both the spans and, when
//! available, the source text:
//!
//! * A comment with code before it on its line is *trailing*: it stays on the line
//!   of the item written there (a term, a rule, a declaration, a block header or
//!   `END_…` line, a setting line or a `VAR_…` section line).
//! * Any other comment is *leading*: it goes before the item that follows it, or,
//!   when nothing follows inside the enclosing block, before that block's `END_…`
//!   line (a *footer*). After the last block it ends the file.
//!
//! Comments inside an `OPTION` block or a `FUNCTION` expression are part of the
//! verbatim text the model keeps, and are not placed separately.

use crate::model::{FclFile, Span, VarKind};
use crate::span::LineStarts;
use std::collections::BTreeMap;

/// A setting line inside a block; the only items without a span of their own.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Setting {
    /// `RANGE := …`
    Range,
    /// `METHOD : …`
    Method,
    /// `DEFAULT := …`
    Default,
    /// `ACCU : …`
    Accu,
    /// `LOCK : …`
    Lock,
    /// `ENABLED : …`
    Enabled,
    /// `AND : …`
    And,
    /// `OR : …`
    Or,
    /// `ACT : …`
    Act,
}

impl Setting {
    fn from_keyword(word: &str) -> Option<Setting> {
        Some(match word.to_ascii_uppercase().as_str() {
            "RANGE" => Setting::Range,
            "METHOD" => Setting::Method,
            "DEFAULT" => Setting::Default,
            "ACCU" => Setting::Accu,
            "LOCK" => Setting::Lock,
            "ENABLED" => Setting::Enabled,
            "AND" => Setting::And,
            "OR" => Setting::Or,
            "ACT" => Setting::Act,
            _ => return None,
        })
    }
}

/// An item of the printed file that comments can be attached to.
///
/// Indices are positions in the model: function block, then variable / rule block
/// / option, then term / rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Anchor {
    /// A `FUNCTION_BLOCK`.
    Block(usize),
    /// The `VAR_INPUT` / `VAR_OUTPUT` / `VAR` section of a block.
    Section(usize, VarKindKey),
    /// A variable's declaration line.
    VarDecl(usize, usize),
    /// A variable's `FUZZIFY` / `DEFUZZIFY` block.
    VarBlock(usize, usize),
    /// A setting line of a variable's block.
    VarSetting(usize, usize, Setting),
    /// A `TERM`.
    Term(usize, usize, usize),
    /// A `RULEBLOCK`.
    RuleBlock(usize, usize),
    /// A setting line of a rule block.
    RuleSetting(usize, usize, Setting),
    /// A `RULE`.
    Rule(usize, usize, usize),
    /// An `OPTION` block.
    Option(usize, usize),
    /// The end of the file.
    File,
}

/// [`VarKind`] as an ordered key.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum VarKindKey {
    /// `VAR_INPUT`.
    Input,
    /// `VAR_OUTPUT`.
    Output,
    /// `VAR`.
    Local,
}

impl From<VarKind> for VarKindKey {
    fn from(kind: VarKind) -> Self {
        match kind {
            VarKind::Input => VarKindKey::Input,
            VarKind::Output => VarKindKey::Output,
            VarKind::Local => VarKindKey::Local,
        }
    }
}

/// Where, relative to its anchor, a comment is printed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Slot {
    /// On its own lines before the anchor.
    Leading,
    /// At the end of the anchor's (first) line.
    Trailing,
    /// On its own lines before the anchor's `END_…` line.
    Footer,
    /// At the end of the anchor's `END_…` line.
    EndTrailing,
}

/// The comments of a file, sorted into slots; printers take them out as they go.
#[derive(Debug, Default)]
pub struct Placement {
    slots: BTreeMap<(Anchor, Slot), Vec<String>>,
    /// Comment texts in the order they were placed, for [`Placement::take_rest`].
    order: Vec<(Anchor, Slot)>,
}

impl Placement {
    /// Sorts the comments of `file` into slots (see the module docs).
    pub fn new(file: &FclFile, src: Option<&str>) -> Placement {
        let items = Items::collect(file);
        let text = src.map(|s| SourceText::new(s, &file.comments));
        let mut placement = Placement::default();
        for comment in &file.comments {
            if items.options.iter().any(|o| inside(comment.span, *o))
                || in_function_text(file, comment)
            {
                continue;
            }
            let (anchor, slot) = match &text {
                Some(t) => place_with_source(&items, t, comment.span),
                None => place_by_span(&items, comment.span),
            };
            placement.push(anchor, slot, comment.text.clone());
        }
        placement
    }

    fn push(&mut self, anchor: Anchor, slot: Slot, text: String) {
        if slot == Slot::Trailing || slot == Slot::EndTrailing {
            // A trailing slot holds block comments and at most one line comment, last;
            // anything else would merge with it on re-reading.
            let full = self
                .slots
                .get(&(anchor, slot))
                .is_some_and(|v| v.last().is_some_and(|t| is_line_comment(t)));
            if full {
                let fallback = if slot == Slot::Trailing {
                    Slot::Leading
                } else {
                    Slot::Footer
                };
                self.insert(anchor, fallback, text);
                return;
            }
        }
        self.insert(anchor, slot, text);
    }

    fn insert(&mut self, anchor: Anchor, slot: Slot, text: String) {
        self.slots.entry((anchor, slot)).or_default().push(text);
        self.order.push((anchor, slot));
    }

    /// Removes and returns the comments in `slot` of `anchor`, in source order.
    pub fn take(&mut self, anchor: Anchor, slot: Slot) -> Vec<String> {
        self.slots.remove(&(anchor, slot)).unwrap_or_default()
    }

    /// Removes and returns every comment not taken yet (their anchor was not
    /// printed), in source order; printers put them at the end of the file.
    pub fn take_rest(&mut self) -> Vec<String> {
        let mut rest = Vec::new();
        for key in std::mem::take(&mut self.order) {
            if let Some(texts) = self.slots.remove(&key) {
                rest.extend(texts);
            }
        }
        rest
    }
}

/// Whether `text` is a `//` or `#` comment (which runs to the end of its line).
pub fn is_line_comment(text: &str) -> bool {
    text.starts_with("//") || text.starts_with('#')
}

/// Whether `comment` sits inside the expression of a `FUNCTION` term, whose text
/// the model keeps verbatim (comments included).
fn in_function_text(file: &FclFile, comment: &crate::model::Comment) -> bool {
    file.blocks
        .iter()
        .flat_map(|b| &b.variables)
        .flat_map(|v| &v.terms)
        .any(|t| match &t.mf {
            crate::model::Membership::Function { text, .. } => {
                inside(comment.span, t.span) && text.contains(comment.text.as_str())
            }
            _ => false,
        })
}

fn inside(inner: Span, outer: Span) -> bool {
    outer.start <= inner.start && inner.end <= outer.end && outer.start < outer.end
}

/// Whether the anchor is a block with an `END_…` line.
fn is_block(anchor: Anchor) -> bool {
    matches!(
        anchor,
        Anchor::Block(_) | Anchor::VarBlock(..) | Anchor::RuleBlock(..)
    )
}

/// The spanned items of a file.
struct Items {
    /// Every anchor with its span, blocks and leaves alike.
    anchors: Vec<(Span, Anchor)>,
    /// Spans of `OPTION` blocks (their bodies are verbatim).
    options: Vec<Span>,
}

impl Items {
    fn collect(file: &FclFile) -> Items {
        let mut anchors = Vec::new();
        let mut options = Vec::new();
        for (b, block) in file.blocks.iter().enumerate() {
            anchors.push((block.span, Anchor::Block(b)));
            for (v, var) in block.variables.iter().enumerate() {
                anchors.push((var.span, Anchor::VarDecl(b, v)));
                if let Some(span) = var.block_span {
                    anchors.push((span, Anchor::VarBlock(b, v)));
                }
                for (t, term) in var.terms.iter().enumerate() {
                    anchors.push((term.span, Anchor::Term(b, v, t)));
                }
            }
            for (r, rb) in block.rule_blocks.iter().enumerate() {
                anchors.push((rb.span, Anchor::RuleBlock(b, r)));
                for (k, rule) in rb.rules.iter().enumerate() {
                    anchors.push((rule.span, Anchor::Rule(b, r, k)));
                }
            }
            for (o, option) in block.options.iter().enumerate() {
                anchors.push((option.span, Anchor::Option(b, o)));
                options.push(option.span);
            }
        }
        Items { anchors, options }
    }

    /// The innermost block whose span strictly contains `pos`.
    fn enclosing_block(&self, pos: usize) -> Option<(Span, Anchor)> {
        self.anchors
            .iter()
            .filter(|(s, a)| is_block(*a) && s.start < pos && pos < s.end)
            .max_by_key(|(s, _)| s.start)
            .copied()
    }

    /// The first item that starts at or after `pos` within `within`.
    fn next_item(&self, pos: usize, within: Option<Span>) -> Option<Anchor> {
        self.anchors
            .iter()
            .filter(|(s, _)| s.start >= pos && within.is_none_or(|w| s.start < w.end))
            // Among items starting at the same place, the outermost (longest) first.
            .min_by_key(|(s, _)| (s.start, std::cmp::Reverse(s.end)))
            .map(|(_, a)| *a)
    }
}

/// Leading placement from spans alone.
fn place_by_span(items: &Items, span: Span) -> (Anchor, Slot) {
    let block = items.enclosing_block(span.start);
    match items.next_item(span.end, block.map(|b| b.0)) {
        Some(anchor) => (anchor, Slot::Leading),
        None => match block {
            Some((_, anchor)) => (anchor, Slot::Footer),
            None => (Anchor::File, Slot::Leading),
        },
    }
}

/// The source text with comments blanked out, and line starts.
struct SourceText<'s> {
    src: &'s str,
    /// Byte ranges of all comments.
    comments: Vec<Span>,
    lines: LineStarts,
}

impl<'s> SourceText<'s> {
    fn new(src: &'s str, comments: &[crate::model::Comment]) -> SourceText<'s> {
        let mut spans: Vec<Span> = comments.iter().map(|c| c.span).collect();
        spans.sort_by_key(|s| s.start);
        SourceText {
            src,
            comments: spans,
            lines: LineStarts::new(src),
        }
    }

    fn line_of(&self, pos: usize) -> usize {
        self.lines.line_of(pos)
    }

    fn line_start(&self, line: usize) -> usize {
        self.lines.start(line)
    }

    fn in_comment(&self, pos: usize) -> bool {
        // Comments are in file order and do not overlap.
        let after = self.comments.partition_point(|c| c.start <= pos);
        after > 0 && pos < self.comments[after - 1].end
    }

    /// Code words (runs of identifier characters outside comments) in `from..to`,
    /// with their start offsets.
    fn words(&self, from: usize, to: usize) -> Vec<(usize, &'s str)> {
        let bytes = self.src.as_bytes();
        let to = to.min(bytes.len());
        let mut words = Vec::new();
        let mut i = from.min(to);
        while i < to {
            if is_word_byte(bytes[i]) && !self.in_comment(i) {
                let start = i;
                while i < to && is_word_byte(bytes[i]) && !self.in_comment(i) {
                    i += 1;
                }
                if start == 0 || !is_word_byte(bytes[start - 1]) || self.in_comment(start - 1) {
                    words.push((start, &self.src[start..i]));
                }
            } else {
                i += 1;
            }
        }
        words
    }

    /// Whether `from..to` holds anything but whitespace and comments.
    fn has_code(&self, from: usize, to: usize) -> bool {
        let bytes = self.src.as_bytes();
        (from..to.min(bytes.len())).any(|i| !bytes[i].is_ascii_whitespace() && !self.in_comment(i))
    }

    /// The first code word after `pos`, anywhere in the rest of the file.
    fn next_word(&self, pos: usize) -> Option<(usize, &'s str)> {
        let bytes = self.src.as_bytes();
        let mut i = pos.min(bytes.len());
        while i < bytes.len() {
            if self.in_comment(i) || bytes[i].is_ascii_whitespace() {
                i += 1;
                continue;
            }
            if !is_word_byte(bytes[i]) {
                return None;
            }
            let start = i;
            while i < bytes.len() && is_word_byte(bytes[i]) {
                i += 1;
            }
            return Some((start, &self.src[start..i]));
        }
        None
    }

    /// The last `VAR_INPUT` / `VAR_OUTPUT` / `VAR` keyword before `pos`.
    fn section_before(&self, pos: usize) -> Option<VarKindKey> {
        self.words(0, pos)
            .into_iter()
            .rev()
            .find_map(|(_, w)| section_keyword(w))
    }
}

fn is_word_byte(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

fn section_keyword(word: &str) -> Option<VarKindKey> {
    match word.to_ascii_uppercase().as_str() {
        "VAR_INPUT" => Some(VarKindKey::Input),
        "VAR_OUTPUT" => Some(VarKindKey::Output),
        "VAR" => Some(VarKindKey::Local),
        _ => None,
    }
}

/// The anchor for a setting keyword inside `block`, if the block has settings.
fn setting_anchor(block: Option<(Span, Anchor)>, word: &str) -> Option<Anchor> {
    let setting = Setting::from_keyword(word)?;
    match block?.1 {
        Anchor::VarBlock(b, v) => Some(Anchor::VarSetting(b, v, setting)),
        Anchor::RuleBlock(b, r) => Some(Anchor::RuleSetting(b, r, setting)),
        _ => None,
    }
}

fn block_of_section(items: &Items, pos: usize) -> Option<usize> {
    match items
        .anchors
        .iter()
        .filter(|(s, a)| matches!(a, Anchor::Block(_)) && s.start <= pos && pos <= s.end)
        .max_by_key(|(s, _)| s.start)
    {
        Some((_, Anchor::Block(b))) => Some(*b),
        _ => None,
    }
}

fn place_with_source(items: &Items, text: &SourceText, span: Span) -> (Anchor, Slot) {
    let line = text.line_of(span.start.min(text.src.len()));
    let line_start = text.line_start(line);
    if text.has_code(line_start, span.start) {
        if let Some(placed) = place_trailing(items, text, line, span) {
            return placed;
        }
    }
    place_leading(items, text, span)
}

fn place_trailing(
    items: &Items,
    text: &SourceText,
    line: usize,
    span: Span,
) -> Option<(Anchor, Slot)> {
    // 1. A leaf item (declaration, term, rule) that starts before the comment and
    //    ends on its line or around it.
    let leaf = items
        .anchors
        .iter()
        .filter(|(s, a)| {
            !is_block(*a)
                && !matches!(a, Anchor::Option(..))
                && s.start < span.start
                && (s.end > span.start
                    || text.line_of(s.end.saturating_sub(1).max(s.start)) == line)
        })
        .max_by_key(|(s, _)| s.start);
    if let Some((_, anchor)) = leaf {
        return Some((*anchor, Slot::Trailing));
    }
    // 2. The code on the line starts with a keyword we know.
    let words = text.words(text.line_start(line), span.start);
    let block = items.enclosing_block(span.start);
    if let Some(&(_, first)) = words.first() {
        let upper = first.to_ascii_uppercase();
        if let Some(kind) = section_keyword(first) {
            let b = block_of_section(items, span.start)?;
            return Some((Anchor::Section(b, kind), Slot::Trailing));
        }
        if upper == "END_VAR" {
            let b = block_of_section(items, span.start)?;
            let kind = text.section_before(span.start)?;
            return Some((Anchor::Section(b, kind), Slot::EndTrailing));
        }
        if upper.starts_with("END_") {
            // The innermost block that ends on this line, before the comment.
            let ended = items
                .anchors
                .iter()
                .filter(|(s, a)| {
                    is_block(*a)
                        && s.end <= span.start
                        && s.end > s.start
                        && text.line_of(s.end - 1) == line
                })
                .max_by_key(|(s, _)| s.start);
            if let Some((_, anchor)) = ended {
                return Some((*anchor, Slot::EndTrailing));
            }
        }
        if let Some(anchor) = setting_anchor(block, first) {
            return Some((anchor, Slot::Trailing));
        }
    }
    // 3. A block whose header is on this line.
    let header = items
        .anchors
        .iter()
        .filter(|(s, a)| is_block(*a) && s.start < span.start && text.line_of(s.start) == line)
        .max_by_key(|(s, _)| s.start);
    header.map(|(_, anchor)| (*anchor, Slot::Trailing))
}

fn place_leading(items: &Items, text: &SourceText, span: Span) -> (Anchor, Slot) {
    let block = items.enclosing_block(span.start);
    if let Some((pos, word)) = text.next_word(span.end) {
        // An item starting exactly at the next word.
        if let Some((_, anchor)) = items
            .anchors
            .iter()
            .filter(|(s, _)| s.start == pos)
            .max_by_key(|(s, _)| s.end)
        {
            return (*anchor, Slot::Leading);
        }
        if let Some(kind) = section_keyword(word) {
            if let Some(b) = block_of_section(items, span.start) {
                return (Anchor::Section(b, kind), Slot::Leading);
            }
        }
        if word.eq_ignore_ascii_case("END_VAR") {
            if let (Some(b), Some(kind)) = (
                block_of_section(items, span.start),
                text.section_before(span.start),
            ) {
                return (Anchor::Section(b, kind), Slot::Footer);
            }
        }
        if let Some(anchor) = setting_anchor(block, word) {
            return (anchor, Slot::Leading);
        }
    }
    place_by_span(items, span)
}
