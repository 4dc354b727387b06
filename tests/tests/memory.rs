//! Resource use: instantiate/free cycles must not grow the process.
//!
//! One test function on purpose: RSS is process-wide, so nothing else may run in this
//! binary at the same time.

mod common;
use common::*;
use std::ffi::{c_int, c_long};

extern "C" {
    fn sysconf(name: c_int) -> c_long;
}
const SC_PAGESIZE: c_int = 30; // _SC_PAGESIZE on Linux

/// Resident set size in bytes, from /proc/self/statm.
fn rss_bytes() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: u64 = statm
        .split_whitespace()
        .nth(1)
        .and_then(|f| f.parse().ok())
        .expect("statm resident field");
    // SAFETY: sysconf takes an integer selector and has no other effect.
    let page = unsafe { sysconf(SC_PAGESIZE) };
    pages * page as u64
}

const CYCLES: usize = 10_000;
const LIFECYCLES: usize = 1_000;
const LIMIT: u64 = 1 << 20;

/// Runs `n` cycles after `n / 10` warm-up cycles (allocator pools, lazy statics,
/// page-ins); returns the RSS growth in bytes and the mean time per cycle.
fn growth(mut cycle: impl FnMut(usize), n: usize) -> (u64, std::time::Duration) {
    for i in 0..n / 10 {
        cycle(i);
    }
    let before = rss_bytes();
    let started = std::time::Instant::now();
    for i in 0..n {
        cycle(i);
    }
    let per_cycle = started.elapsed() / n as u32;
    (rss_bytes().saturating_sub(before), per_cycle)
}

#[test]
fn instantiate_free_cycles_do_not_grow_memory() {
    let mut report = Vec::new();
    for model in MODELS {
        let fmu = loaded(model);
        let (grown, took) = growth(
            |i| {
                let inst = fmu
                    .instantiate("cycle")
                    .unwrap_or_else(|e| panic!("{model} cycle {i}: {e}"));
                inst.free();
            },
            CYCLES,
        );
        report.push(format!(
            "{model}: {CYCLES} instantiate/free cycles grew RSS by {grown} B, {took:?} each"
        ));
        assert!(grown < LIMIT, "{}", report.join("\n"));

        // Whole lives: initialize, step, save/serialize/restore state, terminate, free.
        let h = step_size(&fmu);
        let start = user_start_values(model);
        let (grown, took) = growth(
            |_| {
                let inst = ready_with(&fmu, "life", &start);
                sequences::steps(&inst, 0.0, h, 5).unwrap();
                let state = inst.get_state().unwrap();
                let blob = inst.serialize(&state).unwrap();
                let back = inst.deserialize(&blob).unwrap();
                inst.set_state(&back).unwrap();
                drop((state, back));
                let _ = inst.get_strings(&[]);
                assert_eq!(inst.terminate(), Status::Ok);
                inst.free();
            },
            LIFECYCLES,
        );
        report.push(format!(
            "{model}: {LIFECYCLES} full lifecycles grew RSS by {grown} B, {took:?} each"
        ));
        assert!(grown < LIMIT, "{}", report.join("\n"));
    }
    println!("{}", report.join("\n"));
}
