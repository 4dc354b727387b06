//! `Engine::evaluate` does not allocate: a counting global allocator (in its own
//! test binary, so that it does not affect other tests) counts the allocations
//! made by this thread while evaluating many rows on several rule files that
//! exercise every defuzzification path.

use fuzzy_dsl::{Engine, EngineOptions};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: forwards every call to the system allocator unchanged; the counter is
// a const-initialised thread-local `Cell` without a destructor, so touching it
// cannot allocate or re-enter the allocator.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCS.with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCS.with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCS.with(Cell::get)
}

/// Deterministic pseudo-random numbers in [0, 1).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn system(accu: &str, act: &str, method: &str, shape: &str) -> String {
    let terms = match shape {
        "pl" => {
            "TERM lo := (0, 1) (4, 1) (6, 0); TERM mid := TRIAN 2 5 8; TERM hi := TRAPE 5 7 9 10;"
        }
        // One family: the closed forms (Gaussians; Cosines of one width).
        "gauss" => "TERM lo := GAUSS 2 1.5; TERM mid := GAUSS 5 0.8; TERM hi := GAUSS 8 2;",
        "cosine" => "TERM lo := COSINE 2 2; TERM mid := COSINE 2 5; TERM hi := COSINE 2 8;",
        // One family with PL terms: the closed form with root searches.
        "mixed" => "TERM lo := TRAPE 0 0 2 4; TERM mid := GAUSS 5 0.8; TERM hi := TRAPE 6 8 10 10;",
        _ => "TERM lo := GAUSS 2 1.5; TERM mid := GBELL 2 3 5; TERM hi := SIGM 3 7;",
    };
    format!(
        "FUNCTION_BLOCK t
VAR_INPUT a : REAL; b : REAL; END_VAR
VAR_OUTPUT y : REAL; z : REAL; END_VAR
FUZZIFY a RANGE := (0 .. 10); TERM lo := (0, 1) (5, 0); TERM hi := (3, 0) (10, 1); END_FUZZIFY
FUZZIFY b RANGE := (0 .. 10); TERM lo := (0, 1) (6, 0); TERM hi := (4, 0) (10, 1); END_FUZZIFY
DEFUZZIFY y RANGE := (0 .. 10); {terms} METHOD : {method}; DEFAULT := 0 | NC; END_DEFUZZIFY
DEFUZZIFY z RANGE := (0 .. 1); TERM p := 0.2; TERM q := 0.9; METHOD : COGS; DEFAULT := 0; END_DEFUZZIFY
RULEBLOCK r AND : MIN; OR : MAX; ACT : {act}; ACCU : {accu};
  RULE 1 : IF a IS lo AND b IS lo THEN y IS lo;
  RULE 2 : IF a IS hi OR b IS lo THEN y IS mid;
  RULE 3 : IF a IS hi AND b IS hi THEN y IS hi, z IS q;
  RULE 4 : IF a IS lo THEN y IS hi WITH 0.4;
  RULE 5 : IF y IS mid THEN z IS p;
END_RULEBLOCK
END_FUNCTION_BLOCK"
    )
}

fn check(name: &str, engine: &mut Engine, rows: usize) {
    let n_in = engine.input_names().len();
    let n_out = engine.output_names().len();
    let mut rng = Lcg(7);
    let mut inputs = vec![0.0; n_in];
    let mut outputs = vec![0.0; n_out];
    // No warm-up: the scratch is sized when the engine is built, so even
    // the first evaluation must not allocate.
    let before = allocations();
    for _ in 0..rows {
        for x in &mut inputs {
            *x = rng.next() * 12.0 - 1.0;
        }
        engine.evaluate(&inputs, &mut outputs);
    }
    let after = allocations();
    assert_eq!(
        after - before,
        0,
        "{name}: evaluate allocated {} times",
        after - before
    );
}

#[test]
fn evaluate_does_not_allocate() {
    // The counter works.
    let before = allocations();
    let v = vec![1u8; 10];
    assert!(allocations() > before, "the counting allocator must count");
    drop(v);

    let nav = include_str!("../../rules/navigation.fcl");
    for opts in [
        EngineOptions::default(),
        EngineOptions {
            resolution: Some(100),
            ..Default::default()
        },
    ] {
        let mut e = Engine::from_fcl_with(nav, &opts).expect("navigation.fcl compiles");
        check("navigation.fcl", &mut e, 2000);
    }
    for accu in [
        "MAX", "BSUM", "NSUM", "SUM", "ASUM", "DSUM", "NMAX", "ESUM", "HSUM",
    ] {
        for act in ["MIN", "PROD"] {
            for method in ["COG", "COA", "LM", "RM", "MM"] {
                for shape in ["pl", "curved", "gauss", "cosine", "mixed"] {
                    let src = system(accu, act, method, shape);
                    let mut e = Engine::from_fcl(&src)
                        .unwrap_or_else(|d| panic!("{accu}/{act}/{method}/{shape}: {d:?}"));
                    let rows = if shape == "pl" { 200 } else { 20 };
                    check(&format!("{accu}/{act}/{method}/{shape}"), &mut e, rows);
                }
            }
        }
    }
}
