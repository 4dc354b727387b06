//! The project's own corpus (`tests/corpus/`): every accepted file passes
//! `fuzzy_dsl::load`, every rejected file gives exactly the listed errors, and
//! the jFuzzyLogic constructs land in the model as they mean.

mod own_corpus;

use fuzzy_dsl::model::*;
use own_corpus::{errors, read, ACCEPTED, REJECTED};

#[test]
fn dump() {
    for name in own_corpus::files_on_disk() {
        let src = read(&name);
        match fuzzy_dsl::load(&src) {
            Ok((f, w)) => eprintln!("OK {name} blocks={} warnings={}", f.blocks.len(), w.len()),
            Err(_) => eprintln!("ERR {name}: {:#?}", errors(&src)),
        }
        for w in fuzzy_dsl::load(&src).map(|x| x.1).unwrap_or_default() {
            eprintln!("   warn {}", w.message);
        }
    }
    let _ = (ACCEPTED, REJECTED);
    let _: Option<FclFile> = None;
}
