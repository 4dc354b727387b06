//! No import circles among the files of `fmu` and `fmu-pack`: every `use` (and
//! every `crate::`/`super::` path in code) is resolved to the file of the module
//! it names, and the resulting file graph must have no cycle. (`mod x;`
//! declarations are not uses; a re-export `pub use x::Y` in a parent is.)

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A module path (`["meta", "types"]`) and its file.
type Modules = BTreeMap<Vec<String>, PathBuf>;

fn collect(dir: &Path, prefix: &[String], out: &mut Modules) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        let stem = p.file_stem().unwrap().to_string_lossy().into_owned();
        if p.is_dir() {
            let mut m = prefix.to_vec();
            m.push(stem);
            collect(&p, &m, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            let mut m = prefix.to_vec();
            if !(stem == "mod" || (prefix.is_empty() && stem == "lib")) {
                m.push(stem);
            }
            // `src/bin` and build scripts are not modules of the library.
            out.insert(m, p);
        }
    }
}

/// Expands `a::{b, c::{d, e}}` into `a::b`, `a::c::d`, `a::c::e`.
fn expand(tree: &str) -> Vec<String> {
    let tree = tree.trim();
    let Some(open) = tree.find('{') else {
        return vec![tree.split(" as ").next().unwrap().trim().to_string()];
    };
    let head = &tree[..open];
    let body = &tree[open + 1..tree.rfind('}').unwrap()];
    let (mut parts, mut depth, mut last) = (Vec::new(), 0, 0);
    for (i, ch) in body.char_indices() {
        match ch {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(&body[last..i]);
                last = i + 1;
            }
            _ => {}
        }
    }
    parts.push(&body[last..]);
    parts
        .into_iter()
        .filter(|p| !p.trim().is_empty())
        .flat_map(|p| expand(p).into_iter().map(move |e| format!("{head}{e}")))
        .collect()
}

/// The paths a file names: its `use` trees, and `crate::`/`super::` paths in code.
/// A trailing `#[cfg(test)] mod tests` is left out (its `super` is the file itself).
fn paths(text: &str) -> Vec<String> {
    let text = text.split("#[cfg(test)]").next().unwrap_or("");
    let code: String = text
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n");
    let mut out = Vec::new();
    for stmt in code.split(';') {
        let s = stmt.trim();
        let s = s
            .rsplit('\n')
            .find(|l| {
                l.trim_start().starts_with("use ")
                    || l.trim_start().starts_with("pub use ")
                    || l.trim_start().starts_with("pub(crate) use ")
            })
            .map(|l| {
                let i = s.find(l).unwrap();
                &s[i..]
            });
        if let Some(u) = s {
            let tree = u
                .trim_start()
                .trim_start_matches("pub(crate) ")
                .trim_start_matches("pub ");
            out.extend(expand(&tree["use ".len()..].replace('\n', " ")));
        }
    }
    for (i, _) in code
        .match_indices("crate::")
        .chain(code.match_indices("super::"))
    {
        let rest = &code[i..];
        let end = rest
            .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
            .unwrap_or(rest.len());
        out.push(rest[..end].trim_end_matches(':').to_string());
    }
    out
}

/// The module file a path names, seen from module `here`.
fn resolve(path: &str, here: &[String], mods: &Modules) -> Option<PathBuf> {
    let segs: Vec<&str> = path
        .split("::")
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    let (mut base, rest): (Vec<String>, &[&str]) = match segs.first()? {
        &"crate" | &"$crate" => (Vec::new(), &segs[1..]),
        &"self" => (here.to_vec(), &segs[1..]),
        &"super" => {
            let mut b = here.to_vec();
            let mut n = 0;
            while segs.get(n) == Some(&"super") {
                b.pop();
                n += 1;
            }
            (b, &segs[n..])
        }
        first => {
            let mut child = here.to_vec();
            child.push(first.to_string());
            if !mods.contains_key(&child) {
                return None; // another crate (std, serde, fmu from fmu-pack, …)
            }
            (here.to_vec(), &segs[..])
        }
    };
    for s in rest {
        base.push(s.to_string());
        if !mods.contains_key(&base) {
            base.pop();
            break;
        }
    }
    mods.get(&base).cloned()
}

fn cycle(graph: &BTreeMap<PathBuf, BTreeSet<PathBuf>>) -> Option<Vec<PathBuf>> {
    fn visit(
        n: &PathBuf,
        g: &BTreeMap<PathBuf, BTreeSet<PathBuf>>,
        stack: &mut Vec<PathBuf>,
        done: &mut BTreeSet<PathBuf>,
    ) -> Option<Vec<PathBuf>> {
        if let Some(i) = stack.iter().position(|s| s == n) {
            return Some(stack[i..].to_vec());
        }
        if !done.insert(n.clone()) {
            return None;
        }
        stack.push(n.clone());
        for m in g.get(n).into_iter().flatten() {
            if let Some(c) = visit(m, g, stack, done) {
                return Some(c);
            }
        }
        stack.pop();
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|n| visit(n, graph, &mut Vec::new(), &mut done))
}

fn check_crate(src: &Path) -> usize {
    let mut mods = Modules::new();
    collect(src, &[], &mut mods);
    mods.retain(|m, _| m.first().map(String::as_str) != Some("bin"));
    let mut graph: BTreeMap<PathBuf, BTreeSet<PathBuf>> = BTreeMap::new();
    for (m, file) in &mods {
        let text = std::fs::read_to_string(file).unwrap();
        let edges = graph.entry(file.clone()).or_default();
        for p in paths(&text) {
            if let Some(t) = resolve(&p, m, &mods) {
                if &t != file {
                    edges.insert(t);
                }
            }
        }
    }
    if let Some(c) = cycle(&graph) {
        panic!("import circle in {}: {c:#?}", src.display());
    }
    graph.values().map(BTreeSet::len).sum()
}

#[test]
fn no_import_circles_in_fmu_and_fmu_pack() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let edges = check_crate(&root.join("fmu/src")) + check_crate(&root.join("fmu-pack/src"));
    assert!(
        edges > 20,
        "the check resolved only {edges} imports: it is not reading the files"
    );
}

#[test]
fn the_check_finds_a_circle() {
    let mut g = BTreeMap::new();
    let (a, b) = (PathBuf::from("a.rs"), PathBuf::from("b.rs"));
    g.insert(a.clone(), BTreeSet::from([b.clone()]));
    g.insert(b.clone(), BTreeSet::from([a.clone()]));
    assert!(cycle(&g).is_some());
    let paths =
        paths("use super::{x::Y, z};\nuse crate::meta::types::Vr;\nfn f() { crate::a::b(); }");
    assert!(paths.contains(&"super::x::Y".to_string()), "{paths:?}");
    assert!(paths.contains(&"super::z".to_string()), "{paths:?}");
    assert!(
        paths.contains(&"crate::meta::types::Vr".to_string()),
        "{paths:?}"
    );
    assert!(paths.contains(&"crate::a::b".to_string()), "{paths:?}");
}
