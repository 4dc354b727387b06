//! A small layer over `quick_xml::Writer` that lays the document out by hand
//! (one element per line, two-space indents), so that the generated files keep
//! their exact bytes. Attribute values go through [`crate::escape::escape`].

use crate::escape::escape;
use quick_xml::events::attributes::Attribute;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::name::QName;
use std::borrow::Cow;

/// An XML document being written into memory.
pub struct XmlOut {
    w: quick_xml::Writer<Vec<u8>>,
}

impl XmlOut {
    /// A document starting with the `<?xml version="1.0" encoding="UTF-8"?>` line.
    pub fn new() -> Self {
        let mut out = XmlOut {
            w: quick_xml::Writer::new(Vec::new()),
        };
        out.event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
        out.newline(0);
        out
    }

    fn event(&mut self, e: Event<'_>) {
        // Writing into a Vec<u8> cannot fail.
        let _ = self.w.write_event(e);
    }

    fn tag<'a>(name: &'a str, attrs: &[(&str, &str)]) -> BytesStart<'a> {
        let mut s = BytesStart::new(name);
        for (k, v) in attrs {
            let value = escape(v).into_bytes();
            s.push_attribute(Attribute {
                key: QName(k.as_bytes()),
                value: Cow::Owned(value),
            });
        }
        s
    }

    /// A line break followed by `indent` levels of two spaces.
    pub fn newline(&mut self, indent: usize) {
        let ws = format!("\n{}", "  ".repeat(indent));
        self.event(Event::Text(BytesText::from_escaped(ws)));
    }

    /// `<name a="v" …>`.
    pub fn start(&mut self, name: &str, attrs: &[(&str, &str)]) {
        self.event(Event::Start(Self::tag(name, attrs)));
    }

    /// `</name>`.
    pub fn end(&mut self, name: &str) {
        self.event(Event::End(BytesEnd::new(name)));
    }

    /// `<name a="v" …/>`.
    pub fn empty(&mut self, name: &str, attrs: &[(&str, &str)]) {
        self.event(Event::Empty(Self::tag(name, attrs)));
    }

    /// `<!--text-->` (`text` must not contain `--`).
    pub fn comment(&mut self, text: &str) {
        self.event(Event::Comment(BytesText::from_escaped(text)));
    }

    /// The document text.
    pub fn finish(self) -> String {
        String::from_utf8(self.w.into_inner()).unwrap_or_default()
    }
}
