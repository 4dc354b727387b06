//! The files of `robot/src` must not import each other in a circle.
//!
//! Each file is a node; a path `crate::a::b::…` or `super::…` in it (in a `use`, a
//! group `use crate::{a, b::c}`, or inline in code) is an edge to the file of the
//! longest module prefix of that path. Paths inside an inline `mod … {` block (the
//! tests) resolve `super` against that block, so `use super::*` in a test module
//! points at its own file. The graph must be acyclic.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Module path (e.g. `["blocks", "sensors"]`) of every `.rs` file under `src`.
fn modules(src: &Path) -> BTreeMap<Vec<String>, PathBuf> {
    let mut out = BTreeMap::new();
    let mut stack = vec![src.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).expect("read src") {
            let path = entry.expect("entry").path();
            if path.is_dir() {
                stack.push(path);
                continue;
            }
            if path.extension().and_then(|e| e.to_str()) != Some("rs") {
                continue;
            }
            let rel = path.strip_prefix(src).expect("under src");
            let mut parts: Vec<String> = rel
                .iter()
                .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
                .collect();
            if matches!(
                parts.last().map(String::as_str),
                Some("mod" | "lib" | "main")
            ) {
                parts.pop();
            }
            out.insert(parts, path);
        }
    }
    out
}

/// Strips `//` comments (doc comments mention paths that are not imports).
fn code_of(line: &str) -> &str {
    match line.find("//") {
        Some(i) => &line[..i],
        None => line,
    }
}

/// The paths starting at `crate::` or `super::` in `text`, expanded over `{…}` groups.
fn paths_in(text: &str) -> Vec<Vec<String>> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        if !text.is_char_boundary(i) {
            i += 1;
            continue;
        }
        let rest = &text[i..];
        let starts = rest.starts_with("crate::") || rest.starts_with("super::");
        let boundary = i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
        if starts && boundary {
            let (paths, used) = parse_tree(rest);
            out.extend(paths);
            i += used.max(1);
        } else {
            i += 1;
        }
    }
    out
}

/// Parses one path tree at the start of `s`: `a::b::{c, d::e}`; returns the leaf
/// paths and the number of bytes consumed.
fn parse_tree(s: &str) -> (Vec<Vec<String>>, usize) {
    let b = s.as_bytes();
    let mut prefix = Vec::new();
    let mut i = 0;
    loop {
        let start = i;
        while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
            i += 1;
        }
        if i > start {
            prefix.push(s[start..i].to_string());
        }
        if s[i..].starts_with("::") {
            i += 2;
            if s[i..].starts_with('{') {
                i += 1;
                let mut leaves = Vec::new();
                loop {
                    while i < b.len() && (b[i] == b' ' || b[i] == b',' || b[i] == b'\n') {
                        i += 1;
                    }
                    if i >= b.len() || b[i] == b'}' {
                        i += 1;
                        break;
                    }
                    let (subs, used) = parse_tree(&s[i..]);
                    for sub in subs {
                        leaves.push([prefix.clone(), sub].concat());
                    }
                    i += used.max(1);
                }
                return (leaves, i);
            }
            continue;
        }
        return (vec![prefix], i);
    }
}

/// The file that module path `path` (as written in the file of module `here`, at
/// inline module depth `depth`) refers to.
fn resolve(
    here: &[String],
    depth: usize,
    path: &[String],
    mods: &BTreeMap<Vec<String>, PathBuf>,
) -> Option<Vec<String>> {
    let mut abs: Vec<String> = Vec::new();
    let mut rest = path;
    if rest.first().map(String::as_str) == Some("crate") {
        rest = &rest[1..];
    } else {
        // `super` climbs from the innermost module: first out of inline modules.
        let mut module: Vec<String> = here.to_vec();
        let mut inline = depth;
        while rest.first().map(String::as_str) == Some("super") {
            if inline > 0 {
                inline -= 1;
            } else {
                module.pop();
            }
            rest = &rest[1..];
        }
        if inline > 0 {
            return None; // still inside the file's own inline module
        }
        abs = module;
    }
    abs.extend(rest.iter().cloned());
    (0..=abs.len())
        .rev()
        .map(|n| abs[..n].to_vec())
        .find(|p| mods.contains_key(p))
}

fn edges(mods: &BTreeMap<Vec<String>, PathBuf>) -> BTreeMap<Vec<String>, Vec<Vec<String>>> {
    let mut graph = BTreeMap::new();
    for (module, file) in mods {
        let text = std::fs::read_to_string(file).expect("read file");
        let mut depth = 0;
        let mut targets: Vec<Vec<String>> = Vec::new();
        for line in text.lines() {
            let code = code_of(line);
            for path in paths_in(code) {
                if let Some(t) = resolve(module, depth, &path, mods) {
                    if &t != module && !targets.contains(&t) {
                        targets.push(t);
                    }
                }
            }
            let trimmed = code.trim_start();
            // `use child::X` (a re-export in a `mod.rs`) is relative to this module.
            let after_use = ["use ", "pub use ", "pub(crate) use "]
                .iter()
                .find_map(|p| trimmed.strip_prefix(p));
            if let Some(rest) = after_use.filter(|_| depth == 0) {
                for path in parse_tree(rest).0 {
                    let child = [module.clone(), path[..1].to_vec()].concat();
                    if mods.contains_key(&child) && !targets.contains(&child) {
                        targets.push(child);
                    }
                }
            }
            let is_inline_mod = (trimmed.starts_with("mod ") || trimmed.starts_with("pub mod "))
                && trimmed.trim_end().ends_with('{');
            if is_inline_mod {
                depth += 1;
            }
        }
        graph.insert(module.clone(), targets);
    }
    graph
}

/// A circle in `graph`, as the list of modules on it, if there is one.
fn find_cycle(graph: &BTreeMap<Vec<String>, Vec<Vec<String>>>) -> Option<Vec<Vec<String>>> {
    // 0 = unvisited, 1 = on the stack, 2 = done.
    let mut state: BTreeMap<&Vec<String>, u8> = graph.keys().map(|k| (k, 0)).collect();
    fn visit<'a>(
        node: &'a Vec<String>,
        graph: &'a BTreeMap<Vec<String>, Vec<Vec<String>>>,
        state: &mut BTreeMap<&'a Vec<String>, u8>,
        stack: &mut Vec<&'a Vec<String>>,
    ) -> Option<Vec<Vec<String>>> {
        state.insert(node, 1);
        stack.push(node);
        for next in &graph[node] {
            match state[next] {
                1 => {
                    let from = stack.iter().position(|n| *n == next).expect("on stack");
                    return Some(stack[from..].iter().map(|n| (*n).clone()).collect());
                }
                0 => {
                    if let Some(c) = visit(next, graph, state, stack) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        stack.pop();
        state.insert(node, 2);
        None
    }
    for node in graph.keys() {
        if state[node] == 0 {
            if let Some(c) = visit(node, graph, &mut state, &mut Vec::new()) {
                return Some(c);
            }
        }
    }
    None
}

fn show(m: &[String]) -> String {
    if m.is_empty() {
        "lib".into()
    } else {
        m.join("::")
    }
}

#[test]
fn no_import_circles_between_files() {
    // IMPORT_GRAPH_SRC checks another tree (e.g. an older checkout's `src`).
    let src = std::env::var_os("IMPORT_GRAPH_SRC")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("src"));
    let mods = modules(&src);
    let graph = edges(&mods);
    let n_edges: usize = graph.values().map(Vec::len).sum();
    assert!(mods.len() > 10 && n_edges > 10, "the scan found the files");
    if let Some(cycle) = find_cycle(&graph) {
        let names: Vec<String> = cycle.iter().map(|m| show(m)).collect();
        panic!("import circle: {} -> {}", names.join(" -> "), names[0]);
    }
}

#[test]
fn the_checker_finds_a_circle_and_resolves_groups() {
    let v = |s: &str| -> Vec<String> { s.split("::").map(String::from).collect() };
    assert_eq!(
        paths_in("use crate::a::{b::C, d};"),
        vec![v("crate::a::b::C"), v("crate::a::d")]
    );
    let mods: BTreeMap<Vec<String>, PathBuf> = [vec![], v("a"), v("a::b"), v("c")]
        .into_iter()
        .map(|m| (m, PathBuf::new()))
        .collect();
    assert_eq!(resolve(&v("a::b"), 0, &v("super::X"), &mods), Some(v("a")));
    // In the file's test module, `super` is the file itself.
    assert_eq!(
        resolve(&v("a::b"), 1, &v("super::X"), &mods),
        Some(v("a::b"))
    );
    assert_eq!(resolve(&v("a::b"), 2, &v("super::X"), &mods), None);
    assert_eq!(
        resolve(&v("c"), 0, &v("crate::a::b::f"), &mods),
        Some(v("a::b"))
    );
    let mut graph: BTreeMap<Vec<String>, Vec<Vec<String>>> = BTreeMap::new();
    graph.insert(v("a"), vec![v("c")]);
    graph.insert(v("c"), vec![v("a::b")]);
    graph.insert(v("a::b"), vec![]);
    assert_eq!(find_cycle(&graph), None);
    graph.insert(v("a::b"), vec![v("a")]);
    assert_eq!(find_cycle(&graph).map(|c| c.len()), Some(3));
}
