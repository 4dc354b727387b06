//! `fmihost-run [--leak-for-selftest] DIR [STEPS] [NAME=VALUE…]`: drive an unpacked FMU through a short but
//! complete life (refused instantiation, start values, initialization, steps, state
//! save/restore and serialization, refused calls, terminate, reset, a second run, free,
//! a refused fmi2SetReal(NaN) with recovery by fmi2Reset and 100 steps, unload) and
//! exit non-zero if any call that must succeed did not.
//!
//! It is small on purpose: the valgrind memcheck test runs it under `valgrind`.

use integration_tests::archive;
use integration_tests::model_description::VarType;
use integration_tests::sequences;
use integration_tests::types::FmuStatePtr;
use integration_tests::{LoadedFmu, Status, Value};
use std::process::ExitCode;

fn parse_value(fmu: &LoadedFmu, assignment: &str) -> Result<(String, Value), String> {
    let (name, text) = assignment
        .split_once('=')
        .ok_or_else(|| format!("{assignment:?} is not NAME=VALUE"))?;
    let var = fmu
        .description()
        .variable(name)
        .ok_or_else(|| format!("no variable {name:?}"))?;
    let bad = |e: &dyn std::fmt::Display| format!("{name}={text:?}: {e}");
    let value = match var.var_type {
        VarType::Real => Value::Real(text.parse().map_err(|e| bad(&e))?),
        VarType::Integer | VarType::Enumeration => {
            Value::Integer(text.parse().map_err(|e| bad(&e))?)
        }
        VarType::Boolean => Value::Boolean(text.parse().map_err(|e| bad(&e))?),
        VarType::String => Value::String(text.to_owned()),
    };
    Ok((name.to_owned(), value))
}

struct Checker {
    failures: Vec<String>,
}

impl Checker {
    fn expect(&mut self, what: &str, ok: bool) {
        if !ok {
            self.failures.push(what.to_owned());
        }
    }
}

fn run(args: &[String]) -> Result<Vec<String>, String> {
    let dir = args
        .first()
        .ok_or("usage: fmihost-run DIR [STEPS] [NAME=VALUE...]")?;
    let steps: usize = match args.get(1) {
        Some(s) if !s.contains('=') => s.parse().map_err(|e| format!("STEPS {s:?}: {e}"))?,
        _ => 20,
    };
    let unpacked = archive::open_dir(dir.as_ref()).map_err(|e| e.to_string())?;
    let fmu = LoadedFmu::load(unpacked).map_err(|e| e.to_string())?;
    let start_values = args
        .iter()
        .skip(1)
        .filter(|a| a.contains('='))
        .map(|a| parse_value(&fmu, a))
        .collect::<Result<Vec<_>, _>>()?;
    let h = fmu
        .description()
        .default_experiment
        .step_size
        .unwrap_or(0.05);
    let mut c = Checker {
        failures: Vec::new(),
    };

    let mut wrong = fmu.options("wrong-guid");
    wrong.guid = Some("{not-the-guid}".into());
    c.expect(
        "Instantiate with a wrong GUID returns NULL",
        fmu.instantiate_with(&wrong).is_err(),
    );

    let inst = fmu.instantiate("valgrind").map_err(|e| e.to_string())?;
    c.expect(
        "SetDebugLogging",
        inst.set_debug_logging(true, &[]) == Status::Ok,
    );
    for (name, value) in &start_values {
        c.expect(&format!("set {name}"), inst.set(name, value).is_ok());
    }
    c.expect("SetupExperiment", inst.setup(None, 0.0, None) == Status::Ok);
    c.expect("initialization", inst.init() == Status::Ok);
    c.expect(
        "first steps",
        sequences::steps(&inst, 0.0, h, steps).is_ok(),
    );
    let t = steps as f64 * h;
    let blob = {
        let state = inst.get_state().map_err(|e| e.to_string())?;
        let blob = inst.serialize(&state).map_err(|e| e.to_string())?;
        let after = sequences::steps(&inst, t, h, steps / 2).map_err(|e| e.to_string())?;
        let restored = inst.deserialize(&blob).map_err(|e| e.to_string())?;
        c.expect("SetFMUstate", inst.set_state(&restored).is_ok());
        let again = sequences::steps(&inst, t, h, steps / 2).map_err(|e| e.to_string())?;
        c.expect("restored run repeats bitwise", after == again);
        let mut null_state: FmuStatePtr = std::ptr::null_mut();
        // SAFETY: FreeFMUstate with a pointer to NULL must be a no-op per the standard.
        let st = unsafe { (inst.api().free_fmu_state)(inst.component(), &mut null_state) };
        c.expect("FreeFMUstate(NULL)", Status::from_raw(st) == Status::Ok);
        blob
    };
    for (_, v) in inst.outputs().map_err(|e| e.to_string())? {
        if let Value::Real(x) = v {
            c.expect("outputs are finite", x.is_finite());
        }
    }
    c.expect("Terminate", inst.terminate() == Status::Ok);
    c.expect("Reset", inst.reset() == Status::Ok);
    for (name, value) in &start_values {
        c.expect(
            &format!("set {name} after reset"),
            inst.set(name, value).is_ok(),
        );
    }
    c.expect(
        "second SetupExperiment",
        inst.setup(None, 0.0, None) == Status::Ok,
    );
    c.expect("second initialization", inst.init() == Status::Ok);
    c.expect(
        "second run",
        sequences::steps(&inst, 0.0, h, steps / 2).is_ok(),
    );
    c.expect("second Terminate", inst.terminate() == Status::Ok);
    inst.free();

    // Refused calls, then recovery through fmi2Reset, then free without terminate.
    let second = fmu.instantiate("second").map_err(|e| e.to_string())?;
    c.expect(
        "DoStep before init refused",
        second.step(0.0, h) == Status::Error,
    );
    c.expect("Reset from error", second.reset() == Status::Ok);
    c.expect(
        "third SetupExperiment",
        second.setup(None, 0.0, None) == Status::Ok,
    );
    c.expect("third initialization", second.init() == Status::Ok);
    c.expect("unknown vr refused", second.get_reals(&[u32::MAX]).is_err());
    c.expect(
        "DeSerialize of garbage fails",
        second.deserialize(b"garbage").is_err(),
    );
    c.expect(
        "DeSerialize of a truncated blob fails",
        second.deserialize(&blob[..blob.len() / 2]).is_err(),
    );
    c.expect("logged the refusals", second.logs().len() >= 2);
    second.free();

    nan_then_reset(&fmu, &start_values, h, &mut c)?;
    drop(fmu);
    Ok(c.failures)
}

/// `fmi2SetReal(NaN)` returns fmi2Error; then `fmi2Reset`, set-up, initialization
/// and 100 steps work.
fn nan_then_reset(
    fmu: &std::sync::Arc<LoadedFmu>,
    start_values: &[(String, Value)],
    h: f64,
    c: &mut Checker,
) -> Result<(), String> {
    let vars = &fmu.description().variables;
    let real = ["input", "parameter"]
        .iter()
        .find_map(|k| {
            vars.iter()
                .find(|v| v.causality == *k && v.var_type == VarType::Real)
        })
        .map(|v| v.name.clone())
        .ok_or("no settable Real")?;
    let inst = fmu.instantiate("nan-reset").map_err(|e| e.to_string())?;
    let refused = inst
        .set_real(&real, f64::NAN)
        .err()
        .and_then(|e| e.status());
    c.expect(
        "SetReal(NaN) returns fmi2Error",
        refused == Some(Status::Error),
    );
    c.expect("Reset after the refused NaN", inst.reset() == Status::Ok);
    for (name, value) in start_values {
        c.expect(
            &format!("set {name} after the NaN"),
            inst.set(name, value).is_ok(),
        );
    }
    c.expect(
        "SetupExperiment after the NaN",
        inst.setup(None, 0.0, None) == Status::Ok,
    );
    c.expect(
        "EnterInitializationMode after the NaN",
        inst.enter_init() == Status::Ok,
    );
    c.expect(
        "ExitInitializationMode after the NaN",
        inst.exit_init() == Status::Ok,
    );
    let run = sequences::steps(&inst, 0.0, h, 100);
    c.expect(
        "100 steps after the NaN",
        run.as_ref().is_ok_and(|r| r.len() == 100),
    );
    c.expect("Terminate after the NaN", inst.terminate() == Status::Ok);
    inst.free();
    println!(
        "fmihost-run: SetReal({real} = NaN) refused, then Reset, initialization and 100 steps"
    );
    Ok(())
}

/// Loses one heap block on purpose, so the valgrind test can prove that memcheck as
/// it is invoked really reports leaks.
#[inline(never)]
fn leak_for_selftest() {
    let block = std::hint::black_box(vec![0x5au8; 4096]);
    std::mem::forget(block);
}

fn main() -> ExitCode {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    if let Some(i) = args.iter().position(|a| a == "--leak-for-selftest") {
        args.remove(i);
        leak_for_selftest();
    }
    match run(&args) {
        Ok(failures) if failures.is_empty() => {
            println!("fmihost-run: all checks passed");
            ExitCode::SUCCESS
        }
        Ok(failures) => {
            for f in failures {
                eprintln!("fmihost-run: FAILED: {f}");
            }
            ExitCode::from(1)
        }
        Err(e) => {
            eprintln!("fmihost-run: {e}");
            ExitCode::from(2)
        }
    }
}
