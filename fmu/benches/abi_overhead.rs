//! Stepping Robot.fmu through the C ABI against the native step.
//!
//! `cargo bench -p fmu --bench abi_overhead` loads `libfmu.so` (the binary of
//! every FMU) with `libloading`, runs fig 15 through `fmi2DoStep` + `fmi2GetReal`
//! of the pose, and runs the same scenario natively with `robot::simulation::sim::Simulation`.
//! Both must end at the same position, bit for bit. It prints ns per step for
//! both and their ratio, and exits 1 when the ratio exceeds 1.2 (the goal).

use fmu::fmi2::types::*;
use std::ffi::{c_char, c_void, CString};
use std::path::Path;
use std::time::Instant;

const STEPS: usize = 2000;
const REPEATS: usize = 7;

type Instantiate = unsafe extern "C" fn(
    Fmi2String,
    Fmi2Type,
    Fmi2String,
    Fmi2String,
    *const Fmi2CallbackFunctions,
    Fmi2Boolean,
    Fmi2Boolean,
) -> Fmi2Component;
type Setup =
    unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, f64, f64, Fmi2Boolean, f64) -> Fmi2Status;
type Lifecycle = unsafe extern "C" fn(Fmi2Component) -> Fmi2Status;
type Free = unsafe extern "C" fn(Fmi2Component);
type SetReal = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const f64) -> Fmi2Status;
type GetReal = unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut f64) -> Fmi2Status;
type SetString =
    unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const Fmi2String) -> Fmi2Status;
type DoStep = unsafe extern "C" fn(Fmi2Component, f64, f64, Fmi2Boolean) -> Fmi2Status;

/// A non-variadic logger: the FMU always calls with the format "%s" and one
/// string argument.
unsafe extern "C" fn print_log(
    _env: *mut c_void,
    _name: *const c_char,
    _status: Fmi2Status,
    _category: *const c_char,
    _fmt: *const c_char,
    msg: *const c_char,
) {
    if !msg.is_null() {
        // SAFETY: the FMU passes a NUL-terminated message.
        eprintln!(
            "fmu: {}",
            unsafe { std::ffi::CStr::from_ptr(msg) }.to_string_lossy()
        );
    }
}

unsafe extern "C" fn alloc(n: usize, size: usize) -> *mut c_void {
    // SAFETY: plain calloc.
    unsafe { libc_calloc(n, size) }
}
unsafe extern "C" fn free(p: *mut c_void) {
    // SAFETY: plain free of a calloc'ed pointer.
    unsafe { libc_free(p) }
}
extern "C" {
    #[link_name = "calloc"]
    fn libc_calloc(n: usize, size: usize) -> *mut c_void;
    #[link_name = "free"]
    fn libc_free(p: *mut c_void);
}

fn main() {
    // The library the FMUs ship: the one embedded in wmr and fcl.
    let lib_path = Path::new(env!("CARGO_TARGET_TMPDIR")).join("abi_overhead_libfmu.so");
    std::fs::write(&lib_path, fmu_embed::library().expect("embedded libfmu.so")).unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let scenario =
        robot::simulation::scenario::Scenario::load(&root.join("scenarios/fig15.toml")).unwrap();

    // Native.
    let mut native_best = f64::INFINITY;
    let mut native_final = (0.0, 0.0);
    for _ in 0..REPEATS {
        let mut sim = robot::simulation::sim::Simulation::new(&scenario, false).unwrap();
        let t0 = Instant::now();
        for _ in 0..STEPS {
            sim.step();
        }
        native_best = native_best.min(t0.elapsed().as_secs_f64() / STEPS as f64);
        let p = sim.robots[0].state.pose;
        native_final = (p.x, p.y);
    }

    // Through the C ABI.
    // SAFETY: loading our own cdylib, whose initialisers are Rust's (none).
    let lib = unsafe { libloading::Library::new(&lib_path) }.unwrap();
    // SAFETY: the symbols have these types (checked in C by tests/c_header.rs).
    let (inst, setup, enter, exit, term, free_inst, set_real, get_real, set_string, do_step) = unsafe {
        (
            *lib.get::<Instantiate>(b"fmi2Instantiate").unwrap(),
            *lib.get::<Setup>(b"fmi2SetupExperiment").unwrap(),
            *lib.get::<Lifecycle>(b"fmi2EnterInitializationMode")
                .unwrap(),
            *lib.get::<Lifecycle>(b"fmi2ExitInitializationMode").unwrap(),
            *lib.get::<Lifecycle>(b"fmi2Terminate").unwrap(),
            *lib.get::<Free>(b"fmi2FreeInstance").unwrap(),
            *lib.get::<SetReal>(b"fmi2SetReal").unwrap(),
            *lib.get::<GetReal>(b"fmi2GetReal").unwrap(),
            *lib.get::<SetString>(b"fmi2SetString").unwrap(),
            *lib.get::<DoStep>(b"fmi2DoStep").unwrap(),
        )
    };
    let info = fmu::registry::builtin("Robot").unwrap();
    let res = std::env::temp_dir().join(format!("abi-overhead-{}", std::process::id()));
    std::fs::create_dir_all(&res).unwrap();
    for (name, data) in &info.resources {
        std::fs::write(res.join(name), data).unwrap();
    }
    let uri = CString::new(format!("file://{}", res.display())).unwrap();
    let guid = CString::new(info.guid()).unwrap();
    let name = CString::new("bench").unwrap();
    let callbacks = Fmi2CallbackFunctions {
        // SAFETY: on the C ABIs this runs on, a call through the variadic type
        // with one trailing pointer argument passes it where this six-argument
        // function reads it; the FMU never passes more than one vararg.
        logger: Some(unsafe {
            std::mem::transmute::<
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    Fmi2Status,
                    *const c_char,
                    *const c_char,
                    *const c_char,
                ),
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    Fmi2Status,
                    *const c_char,
                    *const c_char,
                    ...
                ),
            >(print_log)
        }),
        allocate_memory: Some(alloc),
        free_memory: Some(free),
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let vr = |n: &str| info.by_name(n).unwrap().vr;
    let s = &scenario.robots[0].start;
    let reals = [
        (vr("x0"), s.x),
        (vr("y0"), s.y),
        (vr("theta0"), s.theta),
        (vr("target_x"), scenario.target[0]),
        (vr("target_y"), scenario.target[1]),
    ];
    let obstacles = CString::new(fmu::models::obstacles::format(&scenario.obstacles)).unwrap();
    let pose_vrs = [vr("x"), vr("y"), vr("theta")];
    let mut fmu_best = f64::INFINITY;
    let mut fmu_final = (0.0, 0.0);
    for _ in 0..REPEATS {
        // SAFETY: the standard call sequence with valid arguments.
        unsafe {
            let c = inst(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                uri.as_ptr(),
                &callbacks,
                0,
                0,
            );
            assert!(!c.is_null());
            assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::Ok);
            for (r, x) in reals {
                assert_eq!(set_real(c, &r, 1, &x), Fmi2Status::Ok);
            }
            let ob = vr("obstacles");
            assert_eq!(set_string(c, &ob, 1, &obstacles.as_ptr()), Fmi2Status::Ok);
            assert_eq!(enter(c), Fmi2Status::Ok);
            assert_eq!(exit(c), Fmi2Status::Ok);
            let mut pose = [0.0; 3];
            let mut t = 0.0;
            let t0 = Instant::now();
            for _ in 0..STEPS {
                assert_eq!(do_step(c, t, scenario.dt, 1), Fmi2Status::Ok);
                t += scenario.dt;
                assert_eq!(
                    get_real(c, pose_vrs.as_ptr(), 3, pose.as_mut_ptr()),
                    Fmi2Status::Ok
                );
            }
            fmu_best = fmu_best.min(t0.elapsed().as_secs_f64() / STEPS as f64);
            fmu_final = (pose[0], pose[1]);
            term(c);
            free_inst(c);
        }
    }
    let _ = std::fs::remove_dir_all(&res);
    assert_eq!(
        (native_final.0.to_bits(), native_final.1.to_bits()),
        (fmu_final.0.to_bits(), fmu_final.1.to_bits()),
        "the FMU and the native run must end at the same position"
    );
    let ratio = fmu_best / native_best;
    println!(
        "fig15, {STEPS} steps of {} s, best of {REPEATS}: native {:.0} ns/step, Robot.fmu via C ABI {:.0} ns/step (DoStep + GetReal x,y,theta), ratio {ratio:.3} (goal <= 1.2)",
        scenario.dt,
        native_best * 1e9,
        fmu_best * 1e9
    );
    if ratio > 1.2 {
        std::process::exit(1);
    }
}
