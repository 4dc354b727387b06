//! The layout of the whole workspace, checked on every crate named in the root
//! `Cargo.toml` (`[workspace] members`), reading each crate's `src/` only:
//!
//! - no import circle between the files of a crate;
//! - no function longer than 120 lines outside tests;
//! - at most 3 `Result<…, String>` in the library crates (binaries and the tests crate
//!   may use them at their edges);
//! - `fuzzy-dsl` has no binary target;
//! - every library crate depends on `thiserror` for its typed errors.
//!
//! The scan works on "blanked" source: comments and the contents of string and char
//! literals are replaced by spaces (newlines kept), so doc comments and messages that
//! mention `crate::x` are not imports, and braces in strings do not count.
//!
//! The module tree is built from the `mod x;` declarations, starting at `lib.rs` (or
//! `main.rs`); a declaration is ownership, not a use, so it is not an edge. The edges
//! are the paths a file names: `use` trees (with `{…}` groups, `self`, `as`), and every
//! `crate::`, `$crate::`, `super::`, `self::` path in code. Each path goes to the file of
//! the longest module prefix it names. Inside an inline `mod … { }` (the tests),
//! `super::` first leaves that block, so a test module's `use super::*` is its own file.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Longest function allowed outside tests, in lines from `fn` to its closing brace.
const MAX_FN_LINES: usize = 120;
/// Most `Result<…, String>` allowed in the library crates together.
const MAX_STRING_ERRORS: usize = 3;
/// Crates whose `src/` may use `Result<…, String>`: binaries and the tests crate.
const STRING_ERRORS_ALLOWED_IN: [&str; 3] = ["wmr", "fcl", "tests"];

// ---------------------------------------------------------------------------------
// Source text

/// `text` with comments and the contents of string and char literals replaced by
/// spaces; newlines stay, so offsets and line numbers are those of the original.
fn blank(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out: Vec<char> = Vec::with_capacity(c.len());
    let keep_newlines = |s: &[char]| -> Vec<char> {
        s.iter()
            .map(|&ch| if ch == '\n' { '\n' } else { ' ' })
            .collect()
    };
    let mut i = 0;
    while i < c.len() {
        let at = |k: usize| c.get(i + k).copied().unwrap_or('\0');
        let ident_before = i > 0 && (c[i - 1].is_alphanumeric() || c[i - 1] == '_');
        if at(0) == '/' && at(1) == '/' {
            let end = (i..c.len()).find(|&k| c[k] == '\n').unwrap_or(c.len());
            out.extend(keep_newlines(&c[i..end]));
            i = end;
        } else if at(0) == '/' && at(1) == '*' {
            let (mut depth, mut k) = (0usize, i);
            while k < c.len() {
                if c[k] == '/' && c.get(k + 1) == Some(&'*') {
                    depth += 1;
                    k += 2;
                } else if c[k] == '*' && c.get(k + 1) == Some(&'/') {
                    depth -= 1;
                    k += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    k += 1;
                }
            }
            out.extend(keep_newlines(&c[i..k.min(c.len())]));
            i = k;
        } else if !ident_before && (at(0) == 'r' || (at(0) == 'b' && at(1) == 'r')) && {
            let s = if at(0) == 'b' { 2 } else { 1 };
            let hashes = (i + s..c.len()).take_while(|&k| c[k] == '#').count();
            c.get(i + s + hashes) == Some(&'"')
        } {
            // Raw string: r"…", r#"…"#, br"…".
            let s = if at(0) == 'b' { 2 } else { 1 };
            let hashes = (i + s..c.len()).take_while(|&k| c[k] == '#').count();
            let open = i + s + hashes + 1;
            let mut k = open;
            while k < c.len() {
                if c[k] == '"' && (1..=hashes).all(|h| c.get(k + h) == Some(&'#')) {
                    break;
                }
                k += 1;
            }
            let close = (k + 1 + hashes).min(c.len());
            out.extend(&c[i..open]);
            out.extend(keep_newlines(&c[open..k.min(c.len())]));
            out.extend(&c[k.min(c.len())..close]);
            i = close;
        } else if at(0) == '"' {
            let mut k = i + 1;
            while k < c.len() && c[k] != '"' {
                k += if c[k] == '\\' { 2 } else { 1 };
            }
            out.push('"');
            out.extend(keep_newlines(&c[i + 1..k.min(c.len())]));
            out.push('"');
            i = k + 1;
        } else if at(0) == '\'' && (at(1) == '\\' || (at(2) == '\'' && at(1) != '\'')) {
            // A char literal ('x', '\n', '\u{1F600}'); otherwise it is a lifetime.
            let mut k = i + 1;
            if c[k] == '\\' {
                k += 2;
            }
            while k < c.len() && c[k] != '\'' {
                k += 1;
            }
            out.push('\'');
            out.extend(keep_newlines(&c[i + 1..k.min(c.len())]));
            out.push('\'');
            i = k + 1;
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out.into_iter().collect()
}

fn is_ident(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

/// Byte offsets where the word `word` starts in `text` (not inside another identifier).
fn word_starts(text: &str, word: &str) -> Vec<usize> {
    let b = text.as_bytes();
    text.match_indices(word)
        .map(|(i, _)| i)
        .filter(|&i| i == 0 || !is_ident(b[i - 1]))
        .filter(|&i| b.get(i + word.len()).is_none_or(|&n| !is_ident(n)))
        .collect()
}

/// The offset of the bracket that closes the one at `open` (`{`, `(`, `[`).
fn closing(text: &str, open: usize) -> Option<usize> {
    let b = text.as_bytes();
    let (o, c) = match b[open] {
        b'{' => (b'{', b'}'),
        b'(' => (b'(', b')'),
        _ => (b'[', b']'),
    };
    let mut depth = 0usize;
    for (k, &ch) in b.iter().enumerate().skip(open) {
        if ch == o {
            depth += 1;
        } else if ch == c {
            depth -= 1;
            if depth == 0 {
                return Some(k);
            }
        }
    }
    None
}

fn line_of(text: &str, offset: usize) -> usize {
    text[..offset].bytes().filter(|&b| b == b'\n').count() + 1
}

/// The attributes written just before offset `at` (over visibility and qualifiers
/// like `pub(crate) const unsafe extern ""`), innermost last, without `#[` and `]`.
fn attributes_before(text: &str, at: usize) -> Vec<String> {
    let mut end = at;
    let mut attrs = Vec::new();
    loop {
        let before = text[..end].trim_end();
        let qualifier = [
            "pub", "const", "unsafe", "async", "extern", "default", "\"\"",
        ]
        .iter()
        .find(|q| before.ends_with(*q));
        if let Some(q) = qualifier {
            end = before.len() - q.len();
            continue;
        }
        if before.ends_with(')') {
            // `pub(crate)`, `pub(in crate::x)`.
            let open = before.rfind('(').unwrap_or(0);
            if text[..open].trim_end().ends_with("pub") {
                end = open;
                continue;
            }
        }
        if before.ends_with(']') {
            let b = before.as_bytes();
            let mut depth = 0usize;
            let mut k = before.len();
            while k > 0 {
                k -= 1;
                match b[k] {
                    b']' => depth += 1,
                    b'[' => {
                        depth -= 1;
                        if depth == 0 {
                            break;
                        }
                    }
                    _ => {}
                }
            }
            if k > 0 && b[k - 1] == b'#' {
                attrs.push(before[k + 1..before.len() - 1].split_whitespace().collect());
                end = k - 1;
                continue;
            }
        }
        return attrs;
    }
}

fn is_test_attr(attr: &str) -> bool {
    attr == "test" || attr.ends_with("::test") || attr == "cfg(test)"
}

/// The ranges of inline modules `mod name { … }` in blanked `text`, with whether
/// each is a test module (`#[cfg(test)]`).
fn inline_modules(text: &str) -> Vec<(usize, usize, bool)> {
    let mut out = Vec::new();
    for at in word_starts(text, "mod") {
        let rest = &text[at + 3..];
        let name_len = rest
            .trim_start()
            .bytes()
            .take_while(|&b| is_ident(b))
            .count();
        let after_name = rest.trim_start()[name_len..].trim_start();
        if name_len == 0 || !after_name.starts_with('{') {
            continue;
        }
        let open = text.len() - after_name.len();
        let close = closing(text, open).unwrap_or(text.len());
        let test = attributes_before(text, at).iter().any(|a| is_test_attr(a));
        out.push((open, close, test));
    }
    out
}

// ---------------------------------------------------------------------------------
// Module tree

/// One file of a crate: its module path (`["engine", "plan"]`), its blanked text, and
/// whether it is compiled for tests only (declared under `#[cfg(test)]`).
struct SourceFile {
    module: Vec<String>,
    path: PathBuf,
    text: String,
    test_only: bool,
}

/// The `mod x;` declarations in blanked `text` (outside inline modules' own tests
/// are included too: a `#[cfg(test)] mod tests;` is a file), with their test flag.
fn declared_modules(text: &str) -> Vec<(String, Option<String>, bool)> {
    let mut out = Vec::new();
    for at in word_starts(text, "mod") {
        let rest = text[at + 3..].trim_start();
        let name: String = rest
            .bytes()
            .take_while(|&b| is_ident(b))
            .map(char::from)
            .collect();
        if name.is_empty() || !rest[name.len()..].trim_start().starts_with(';') {
            continue;
        }
        let attrs = attributes_before(text, at);
        let test = attrs.iter().any(|a| is_test_attr(a));
        // `#[path = "…"]` has its string blanked; such a module is left out.
        let custom_path = attrs.iter().find(|a| a.starts_with("path")).cloned();
        out.push((name, custom_path, test));
    }
    out
}

/// Every file of the crate rooted at `root_file`, found by following `mod x;`.
/// `read` gives a file's text (the self-test passes an in-memory tree).
fn module_tree(root_file: &Path, read: &dyn Fn(&Path) -> Option<String>) -> Vec<SourceFile> {
    let mut out = Vec::new();
    let mut todo = vec![(Vec::<String>::new(), root_file.to_path_buf(), false)];
    while let Some((module, path, test_only)) = todo.pop() {
        let Some(raw) = read(&path) else { continue };
        let text = blank(&raw);
        let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        let dir = path.parent().unwrap_or(Path::new("")).to_path_buf();
        // Children of `lib.rs`, `main.rs`, `mod.rs` live next to it, others in `stem/`.
        let child_dir = if matches!(stem, "lib" | "main" | "mod") {
            dir
        } else {
            dir.join(stem)
        };
        for (name, custom, test) in declared_modules(&text) {
            if custom.is_some() {
                continue;
            }
            let flat = child_dir.join(format!("{name}.rs"));
            let nested = child_dir.join(&name).join("mod.rs");
            let file = if read(&flat).is_some() { flat } else { nested };
            let mut child = module.clone();
            child.push(name);
            todo.push((child, file, test_only || test));
        }
        out.push(SourceFile {
            module,
            path,
            text,
            test_only,
        });
    }
    out.sort_by(|a, b| a.module.cmp(&b.module));
    out
}

// ---------------------------------------------------------------------------------
// Import graph

/// Parses one path tree at the start of `s` (`a::b::{c, d::e as f, self}`); returns the
/// leaf paths and the number of bytes consumed.
fn parse_tree(s: &str) -> (Vec<Vec<String>>, usize) {
    let b = s.as_bytes();
    let mut prefix: Vec<String> = Vec::new();
    let mut i = 0;
    loop {
        while i < b.len() && b[i].is_ascii_whitespace() {
            i += 1;
        }
        let start = i;
        if i < b.len() && b[i] == b'$' {
            i += 1;
        }
        while i < b.len() && is_ident(b[i]) {
            i += 1;
        }
        if i > start {
            let seg = s[start..i].trim_start_matches('$');
            if seg != "self" || prefix.is_empty() {
                prefix.push(seg.to_string());
            }
        }
        let mut j = i;
        while j < b.len() && b[j].is_ascii_whitespace() {
            j += 1;
        }
        if !s[j..].starts_with("::") {
            return (vec![prefix], i);
        }
        i = j + 2;
        while i < b.len() && b[i].is_ascii_whitespace() {
            i += 1;
        }
        if i < b.len() && b[i] == b'{' {
            i += 1;
            let mut leaves = Vec::new();
            loop {
                while i < b.len() && (b[i].is_ascii_whitespace() || b[i] == b',') {
                    i += 1;
                }
                if i >= b.len() || b[i] == b'}' {
                    return (leaves, i + 1);
                }
                let (subs, used) = parse_tree(&s[i..]);
                leaves.extend(subs.into_iter().map(|sub| [prefix.clone(), sub].concat()));
                i += used.max(1);
                // Skip a rename (`as x`) up to the next `,` or `}`.
                while i < b.len() && b[i] != b',' && b[i] != b'}' {
                    i += 1;
                }
            }
        }
    }
}

/// The paths named in blanked `text`, each with its offset: `use` trees, and inline
/// `crate::`/`$crate::`/`super::`/`self::` paths.
fn named_paths(text: &str) -> Vec<(usize, Vec<String>, bool)> {
    let mut out = Vec::new();
    for at in word_starts(text, "use") {
        let (paths, _) = parse_tree(&text[at + 3..]);
        out.extend(paths.into_iter().map(|p| (at, p, true)));
    }
    let b = text.as_bytes();
    let mut i = 0;
    while i < b.len() {
        let rest = &text[i..];
        let starts = ["crate::", "super::", "self::"]
            .iter()
            .any(|p| rest.starts_with(p));
        if starts && (i == 0 || !is_ident(b[i - 1]) && b[i - 1] != b':') {
            let (paths, used) = parse_tree(rest);
            out.extend(paths.into_iter().map(|p| (i, p, false)));
            i += used.max(1);
        } else {
            i += 1;
        }
    }
    out
}

/// The module a path refers to, seen from module `here` at inline-module depth
/// `depth`: the longest prefix of the absolute path that is a file of the crate.
/// `None` for another crate (`std::…`) or for a path inside this file's inline module.
fn resolve(
    here: &[String],
    depth: usize,
    path: &[String],
    in_use: bool,
    mods: &BTreeSet<Vec<String>>,
) -> Option<Vec<String>> {
    let first = path.first()?.as_str();
    let mut rest = path;
    let mut abs: Vec<String> = match first {
        "crate" => {
            rest = &rest[1..];
            Vec::new()
        }
        "super" | "self" => {
            let mut module = here.to_vec();
            let mut inline = depth;
            while let Some(seg) = rest.first().map(String::as_str) {
                match seg {
                    "super" if inline > 0 => inline -= 1,
                    "super" => {
                        module.pop();
                    }
                    "self" => {}
                    _ => break,
                }
                rest = &rest[1..];
            }
            if inline > 0 {
                return None;
            }
            module
        }
        // `use child::X` in a module file names its own child module.
        _ if in_use && depth == 0 => {
            let child = [here.to_vec(), vec![first.to_string()]].concat();
            if !mods.contains(&child) {
                return None;
            }
            here.to_vec()
        }
        _ => return None,
    };
    abs.extend(rest.iter().cloned());
    (0..=abs.len())
        .rev()
        .map(|n| abs[..n].to_vec())
        .find(|p| mods.contains(p))
}

/// The file graph of a crate: for each file, the other files it names.
fn import_graph(files: &[SourceFile]) -> BTreeMap<PathBuf, BTreeSet<PathBuf>> {
    let mods: BTreeSet<Vec<String>> = files.iter().map(|f| f.module.clone()).collect();
    let file_of: BTreeMap<&Vec<String>, &PathBuf> =
        files.iter().map(|f| (&f.module, &f.path)).collect();
    let mut graph = BTreeMap::new();
    for f in files {
        let inline = inline_modules(&f.text);
        let mut targets = BTreeSet::new();
        for (at, path, in_use) in named_paths(&f.text) {
            // Visibility `pub(in crate::x)` is not an import.
            if f.text[..at].trim_end().ends_with("in") {
                continue;
            }
            let depth = inline.iter().filter(|(o, c, _)| *o < at && at < *c).count();
            if let Some(m) = resolve(&f.module, depth, &path, in_use, &mods) {
                if m != f.module {
                    targets.insert(file_of[&m].clone());
                }
            }
        }
        graph.insert(f.path.clone(), targets);
    }
    graph
}

/// The strongly connected components with more than one file (Tarjan).
fn circles(graph: &BTreeMap<PathBuf, BTreeSet<PathBuf>>) -> Vec<Vec<PathBuf>> {
    struct Tarjan<'g> {
        graph: &'g BTreeMap<PathBuf, BTreeSet<PathBuf>>,
        index: BTreeMap<&'g PathBuf, (usize, usize)>,
        stack: Vec<&'g PathBuf>,
        on_stack: BTreeSet<&'g PathBuf>,
        out: Vec<Vec<PathBuf>>,
    }
    impl<'g> Tarjan<'g> {
        fn visit(&mut self, v: &'g PathBuf) {
            let n = self.index.len();
            self.index.insert(v, (n, n));
            self.stack.push(v);
            self.on_stack.insert(v);
            for w in self.graph.get(v).into_iter().flatten() {
                let w = self.graph.get_key_value(w).map(|(k, _)| k).unwrap_or(w);
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let low = self.index[v].1.min(self.index[w].1);
                    self.index.get_mut(v).expect("visited").1 = low;
                } else if self.on_stack.contains(w) {
                    let low = self.index[v].1.min(self.index[w].0);
                    self.index.get_mut(v).expect("visited").1 = low;
                }
            }
            if self.index[v].0 == self.index[v].1 {
                let mut scc = Vec::new();
                while let Some(w) = self.stack.pop() {
                    self.on_stack.remove(w);
                    scc.push(w.clone());
                    if w == v {
                        break;
                    }
                }
                if scc.len() > 1 {
                    scc.reverse();
                    self.out.push(scc);
                }
            }
        }
    }
    let mut t = Tarjan {
        graph,
        index: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in graph.keys() {
        if !t.index.contains_key(v) {
            t.visit(v);
        }
    }
    t.out
}

/// One loop through the circle `scc`, starting and ending at its first file.
fn a_loop(graph: &BTreeMap<PathBuf, BTreeSet<PathBuf>>, scc: &[PathBuf]) -> Vec<PathBuf> {
    let start = &scc[0];
    let inside: BTreeSet<&PathBuf> = scc.iter().collect();
    let mut came_from: BTreeMap<&PathBuf, &PathBuf> = BTreeMap::new();
    let mut queue = std::collections::VecDeque::from([start]);
    while let Some(v) = queue.pop_front() {
        for w in graph.get(v).into_iter().flatten() {
            if w == start {
                let mut back = Vec::new();
                let mut at = v;
                while at != start {
                    back.push(at.clone());
                    at = came_from[at];
                }
                let mut path = vec![start.clone()];
                path.extend(back.into_iter().rev());
                path.push(start.clone());
                return path;
            }
            if inside.contains(w) && !came_from.contains_key(w) && w != start {
                came_from.insert(w, v);
                queue.push_back(w);
            }
        }
    }
    scc.to_vec()
}

// ---------------------------------------------------------------------------------
// Function lengths and string errors

/// The functions of blanked `text` outside tests longer than `max` lines, as
/// (line of `fn`, length in lines).
fn long_functions(text: &str, max: usize) -> Vec<(usize, usize)> {
    let tests: Vec<(usize, usize)> = inline_modules(text)
        .into_iter()
        .filter(|m| m.2)
        .map(|(o, c, _)| (o, c))
        .collect();
    let b = text.as_bytes();
    let mut out = Vec::new();
    for at in word_starts(text, "fn") {
        let rest = text[at + 2..].trim_start();
        if !rest
            .bytes()
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == b'_')
        {
            continue; // a `fn(…)` pointer type or a macro's `fn $name`
        }
        if tests.iter().any(|(o, c)| *o < at && at < *c) {
            continue;
        }
        if attributes_before(text, at).iter().any(|a| is_test_attr(a)) {
            continue;
        }
        // The body starts at the first `{` outside brackets; a `;` first means no body.
        let mut depth = 0i32;
        let mut open = None;
        for (k, &ch) in b.iter().enumerate().skip(at) {
            match ch {
                b'(' | b'[' | b'<' => depth += 1,
                b')' | b']' => depth -= 1,
                b'>' if b[k - 1] != b'-' => depth -= 1,
                b'{' if depth <= 0 => {
                    open = Some(k);
                    break;
                }
                b';' if depth <= 0 => break,
                _ => {}
            }
        }
        let Some(open) = open else { continue };
        let Some(close) = closing(text, open) else {
            continue;
        };
        let (first, last) = (line_of(text, at), line_of(text, close));
        if last - first + 1 > max {
            out.push((first, last - first + 1));
        }
    }
    out
}

/// The lines of blanked `text` (outside test modules) that write `Result<…, String>`:
/// a `Result` with two or more arguments whose last one is `String`.
fn string_errors(text: &str) -> Vec<usize> {
    let tests: Vec<(usize, usize)> = inline_modules(text)
        .into_iter()
        .filter(|m| m.2)
        .map(|(o, c, _)| (o, c))
        .collect();
    let b = text.as_bytes();
    let mut out = Vec::new();
    for at in word_starts(text, "Result") {
        let open = at + "Result".len();
        if b.get(open) != Some(&b'<') || tests.iter().any(|(o, c)| *o < at && at < *c) {
            continue;
        }
        let (mut depth, mut k, mut last_arg, mut args) = (0usize, open, open + 1, 1);
        while k < b.len() {
            match b[k] {
                b'<' | b'(' | b'[' => depth += 1,
                b'>' if k > 0 && b[k - 1] == b'-' => {}
                b'>' | b')' | b']' => {
                    depth -= 1;
                    if depth == 0 {
                        break;
                    }
                }
                b',' if depth == 1 => {
                    args += 1;
                    last_arg = k + 1;
                }
                _ => {}
            }
            k += 1;
        }
        let last = text[last_arg..k.min(b.len())].trim();
        if args >= 2
            && matches!(
                last,
                "String" | "std::string::String" | "alloc::string::String"
            )
        {
            out.push(line_of(text, at));
        }
    }
    out
}

// ---------------------------------------------------------------------------------
// The workspace

/// One member crate: its folder name, manifest text and source files.
struct Crate {
    dir: String,
    manifest: String,
    files: Vec<SourceFile>,
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ is inside the workspace")
        .to_path_buf()
}

/// The `members = [ … ]` of the root manifest.
fn members(root_manifest: &str) -> Vec<String> {
    let start = root_manifest
        .find("members")
        .expect("the root Cargo.toml lists members");
    let open = start + root_manifest[start..].find('[').expect("members = [");
    let close = open + root_manifest[open..].find(']').expect("members = [ … ]");
    root_manifest[open + 1..close]
        .split(',')
        .map(|m| m.trim().trim_matches('"').to_string())
        .filter(|m| !m.is_empty())
        .collect()
}

fn read_file(path: &Path) -> Option<String> {
    std::fs::read_to_string(path).ok()
}

fn crates() -> Vec<Crate> {
    let root = workspace_root();
    let manifest = std::fs::read_to_string(root.join("Cargo.toml")).expect("root Cargo.toml");
    let crates: Vec<Crate> = members(&manifest)
        .into_iter()
        .map(|dir| {
            let src = root.join(&dir).join("src");
            let lib = src.join("lib.rs");
            let root_file = if lib.exists() {
                lib
            } else {
                src.join("main.rs")
            };
            Crate {
                manifest: std::fs::read_to_string(root.join(&dir).join("Cargo.toml"))
                    .expect("member Cargo.toml"),
                files: module_tree(&root_file, &read_file),
                dir,
            }
        })
        .collect();
    assert!(crates.len() >= 9, "the workspace has its crates");
    for c in &crates {
        assert!(!c.files.is_empty(), "{} has source files", c.dir);
    }
    crates
}

/// The keys of one `[section]` of a manifest (line based; enough for this workspace).
fn section_keys(manifest: &str, section: &str) -> Vec<String> {
    let mut inside = false;
    let mut keys = Vec::new();
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            inside = line == format!("[{section}]");
            if let Some(key) = line
                .strip_prefix(&format!("[{section}."))
                .and_then(|k| k.strip_suffix(']'))
            {
                keys.push(key.to_string());
            }
            continue;
        }
        if inside {
            if let Some((key, _)) = line.split_once('=') {
                keys.push(key.trim().split('.').next().unwrap_or("").to_string());
            }
        }
    }
    keys
}

/// A library crate: it has `src/lib.rs`, is not the tests crate, and builds a Rust
/// library (not only a C `cdylib`/`staticlib`, whose errors are C codes).
fn is_rust_library(c: &Crate) -> bool {
    let has_lib = c
        .files
        .iter()
        .any(|f| f.module.is_empty() && f.path.ends_with("lib.rs"));
    let c_only = c.manifest.contains("crate-type")
        && !c.manifest.contains("\"rlib\"")
        && !c.manifest.contains("\"lib\"");
    has_lib && c.dir != "tests" && !c_only
}

fn show(root: &Path, p: &Path) -> String {
    p.strip_prefix(root).unwrap_or(p).display().to_string()
}

// ---------------------------------------------------------------------------------
// The checks

#[test]
fn no_import_circles_between_files_of_any_crate() {
    let root = workspace_root();
    let mut found = Vec::new();
    let mut edges = 0;
    for c in crates() {
        let graph = import_graph(&c.files);
        edges += graph.values().map(BTreeSet::len).sum::<usize>();
        for scc in circles(&graph) {
            let names: Vec<String> = a_loop(&graph, &scc)
                .iter()
                .map(|p| show(&root, p))
                .collect();
            found.push(format!("{}: {}", c.dir, names.join(" -> ")));
        }
    }
    assert!(edges > 100, "the scan resolved only {edges} imports");
    assert!(found.is_empty(), "import circles:\n{}", found.join("\n"));
}

#[test]
fn no_function_over_120_lines_outside_tests() {
    let root = workspace_root();
    let mut found = Vec::new();
    let mut longest = 0;
    for c in crates() {
        for f in c.files.iter().filter(|f| !f.test_only) {
            for (line, len) in long_functions(&f.text, MAX_FN_LINES) {
                found.push(format!("{}:{line}: {len} lines", show(&root, &f.path)));
            }
            longest = longest.max(long_functions(&f.text, 40).len());
        }
    }
    assert!(
        longest > 0,
        "the scan found no function over 40 lines at all"
    );
    assert!(
        found.is_empty(),
        "functions over {MAX_FN_LINES} lines:\n{}",
        found.join("\n")
    );
}

#[test]
fn at_most_three_string_errors_in_library_crates() {
    let root = workspace_root();
    let mut found = Vec::new();
    for c in crates() {
        if STRING_ERRORS_ALLOWED_IN.contains(&c.dir.as_str()) {
            continue;
        }
        for f in c.files.iter().filter(|f| !f.test_only) {
            for line in string_errors(&f.text) {
                found.push(format!("{}:{line}", show(&root, &f.path)));
            }
        }
    }
    println!("Result<…, String> in library crates ({}):", found.len());
    for f in &found {
        println!("  {f}");
    }
    assert!(
        found.len() <= MAX_STRING_ERRORS,
        "{} Result<…, String> in library crates (at most {MAX_STRING_ERRORS}):\n{}",
        found.len(),
        found.join("\n")
    );
}

#[test]
fn fuzzy_dsl_has_no_binary_target() {
    let dir = workspace_root().join("fuzzy-dsl");
    let manifest = std::fs::read_to_string(dir.join("Cargo.toml")).expect("fuzzy-dsl manifest");
    assert!(
        !manifest.lines().any(|l| l.trim() == "[[bin]]"),
        "fuzzy-dsl/Cargo.toml declares a [[bin]]"
    );
    assert!(
        !dir.join("src/main.rs").exists(),
        "fuzzy-dsl has src/main.rs"
    );
    assert!(!dir.join("src/bin").exists(), "fuzzy-dsl has src/bin/");
}

#[test]
fn every_library_crate_depends_on_thiserror() {
    let libs: Vec<Crate> = crates().into_iter().filter(is_rust_library).collect();
    let names: Vec<&str> = libs.iter().map(|c| c.dir.as_str()).collect();
    for expected in ["fuzzy-dsl", "robot", "fmu", "fmu-pack", "fmu-embed"] {
        assert!(
            names.contains(&expected),
            "{expected} is seen as a library: {names:?}"
        );
    }
    let missing: Vec<&str> = libs
        .iter()
        .filter(|c| {
            !section_keys(&c.manifest, "dependencies")
                .iter()
                .any(|k| k == "thiserror")
        })
        .map(|c| c.dir.as_str())
        .collect();
    assert!(
        missing.is_empty(),
        "library crates without thiserror: {missing:?}"
    );
}

// ---------------------------------------------------------------------------------
// The checkers can fail

/// A small crate in memory: `lib.rs` declares `a` and `b` (a folder with `c`).
fn synthetic(files: &[(&str, &str)]) -> Vec<SourceFile> {
    let map: BTreeMap<PathBuf, String> = files
        .iter()
        .map(|(p, t)| (PathBuf::from(p), t.to_string()))
        .collect();
    module_tree(Path::new("src/lib.rs"), &|p: &Path| map.get(p).cloned())
}

#[test]
fn the_import_checker_finds_a_circle_and_only_a_real_one() {
    let lib = "mod a;\npub mod b;\npub use b::Other;\n#[cfg(test)]\nmod tests;\n";
    let a = "use crate::b::{c::Thing, Other as O};\n/// crate::lib is only a comment\n";
    let c_ok = "//! c\npub struct Thing;\n#[cfg(test)]\nmod tests {\n    use super::*;\n    use super::super::Other;\n}\n";
    let b = "pub mod c;\npub struct Other;\nfn f() -> &'static str { \"crate::a\" }\n";
    let tests = "use super::*;\n";
    let ok = synthetic(&[
        ("src/lib.rs", lib),
        ("src/a.rs", a),
        ("src/b/mod.rs", b),
        ("src/b/c.rs", c_ok),
        ("src/tests.rs", tests),
    ]);
    let modules: Vec<String> = ok.iter().map(|f| f.module.join("::")).collect();
    assert_eq!(modules, ["", "a", "b", "b::c", "tests"]);
    assert!(ok.iter().any(|f| f.test_only && f.module == ["tests"]));
    let graph = import_graph(&ok);
    let to = |f: &str| {
        graph[&PathBuf::from(f)]
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
    };
    assert_eq!(to("src/a.rs"), ["src/b/c.rs", "src/b/mod.rs"]);
    assert!(to("src/b/mod.rs").is_empty(), "a `mod c;` is not a use");
    assert_eq!(to("src/lib.rs"), ["src/b/mod.rs"], "a re-export is a use");
    // The test module's `super::super::Other` is `b`: the file's own `c` is left.
    assert_eq!(to("src/b/c.rs"), ["src/b/mod.rs"]);
    assert!(circles(&graph).is_empty(), "{:?}", circles(&graph));

    // `c` now names `a` inline in code: a -> c -> a.
    let c_bad = "pub struct Thing;\nfn g() { crate::a::h(); }\n";
    let bad = synthetic(&[
        ("src/lib.rs", lib),
        ("src/a.rs", a),
        ("src/b/mod.rs", b),
        ("src/b/c.rs", c_bad),
    ]);
    let graph = import_graph(&bad);
    let found = circles(&graph);
    assert_eq!(found.len(), 1, "{found:?}");
    let names: Vec<String> = a_loop(&graph, &found[0])
        .iter()
        .map(|p| p.display().to_string())
        .collect();
    assert_eq!(names.first(), names.last(), "a loop closes: {names:?}");
    assert!(names.contains(&"src/a.rs".to_string()) && names.contains(&"src/b/c.rs".to_string()));
}

#[test]
fn the_length_and_error_checkers_find_offenders() {
    let body = "    let x = 1;\n".repeat(125);
    let text = format!(
        "/// {{ not code\nfn long() -> Result<u8, String> {{\n{body}    let s = \"}}\";\n}}\n\
         fn short(x: [u8; 2]) -> std::io::Result<String> {{ todo!() }}\n\
         type E = Result<Box<dyn Fn() -> u8>, String>;\n\
         #[test]\nfn long_test() {{\n{body}}}\n\
         #[cfg(test)]\nmod tests {{\n    fn helper() -> Result<(), String> {{\n{body}    }}\n}}\n"
    );
    let text = blank(&text);
    assert_eq!(long_functions(&text, MAX_FN_LINES), [(2, 128)]);
    assert_eq!(string_errors(&text), [2, 131]);
    assert!(long_functions(&text, 200).is_empty());
}
