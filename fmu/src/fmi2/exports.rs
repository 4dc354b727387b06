//! The 34 `fmi2*` functions of a co-simulation FMU.
//!
//! Each export is a thin wrapper: check the handle and pointers, convert the C
//! arguments, call the [`Instance`], and return its status. Every body runs
//! under `catch_unwind`: a panic becomes `fmi2Fatal` with a logged reason and
//! never unwinds into the master.

use super::instance::{Fail, Instance, Snapshot, MAGIC};
use super::logger::{Category, Logger};
use super::state::Func;
use super::types::*;
use crate::meta::types::{Value, VarType, Vr};
use crate::model::Context;
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic".to_string()
    }
}

/// Resolves a handle. NULL or a handle that is not a live instance gives `None`.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` and not yet freed.
unsafe fn instance<'a>(c: Fmi2Component) -> Option<&'a mut Instance> {
    if c.is_null() {
        return None;
    }
    // SAFETY: the caller guarantees `c` came from `fmi2Instantiate` (a leaked
    // `Box<Instance>`) and is still alive; the magic check catches the common
    // master bug of passing a freed or foreign pointer before any field is used.
    let inst = unsafe { &mut *(c as *mut Instance) };
    (inst.magic == MAGIC).then_some(inst)
}

/// Runs `body` on the instance behind `c`, catching panics, escalating the
/// state and logging failures.
///
/// # Safety
/// As for [`instance`].
unsafe fn with_instance(
    c: Fmi2Component,
    func: &str,
    body: impl FnOnce(&mut Instance) -> Result<Fmi2Status, Fail>,
) -> Fmi2Status {
    // SAFETY: forwarded from the caller.
    let Some(inst) = (unsafe { instance(c) }) else {
        return Fmi2Status::Error;
    };
    let ptr: *mut Instance = inst;
    match catch_unwind(AssertUnwindSafe(|| body(inst))) {
        Ok(r) => {
            // SAFETY: `ptr` is the live instance borrowed above; that borrow ended
            // with the closure.
            let inst = unsafe { &mut *ptr };
            inst.finish(func, r)
        }
        Err(p) => {
            // SAFETY: as above; the closure's borrow ended when it unwound.
            let inst = unsafe { &mut *ptr };
            inst.mark_fatal(func, &panic_text(p.as_ref()));
            Fmi2Status::Fatal
        }
    }
}

/// A slice from a C array, or an error naming the argument when it is NULL with
/// a non-zero length.
///
/// # Safety
/// If non-NULL, `p` must point to `n` valid elements.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Fail> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(Fail::error(format!("{what} is NULL with {n} elements")));
    }
    // SAFETY: non-NULL and, by the caller's contract, valid for `n` elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable slice from a C array (see [`slice`]).
///
/// # Safety
/// If non-NULL, `p` must point to `n` writable elements.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Fail> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(Fail::error(format!("{what} is NULL with {n} elements")));
    }
    // SAFETY: non-NULL and, by the caller's contract, valid for `n` elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A Rust string from a C string; `None` for NULL or invalid UTF-8.
///
/// # Safety
/// If non-NULL, `s` must be a NUL-terminated string.
unsafe fn text(s: Fmi2String) -> Option<String> {
    if s.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    unsafe { CStr::from_ptr(s) }
        .to_str()
        .ok()
        .map(str::to_string)
}

/// `fmi2GetTypesPlatform`: `"default"`.
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// `c` is an instance handle; `categories` holds `n_categories` C strings.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n_categories: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    // SAFETY: handle and array validity are the caller's contract.
    unsafe {
        with_instance(c, "fmi2SetDebugLogging", |inst| {
            let cats = slice(categories, n_categories, "categories")?;
            let mut names = Vec::with_capacity(cats.len());
            for &p in cats {
                names.push(text(p).ok_or_else(|| Fail::error("a category is NULL or not UTF-8"))?);
            }
            inst.set_debug_logging(logging_on != FMI2_FALSE, &names)
        })
    }
}

/// Why `fmi2Instantiate` returns NULL (logged through the master's logger).
#[derive(Debug, thiserror::Error)]
pub enum InstantiateError {
    /// No instance name.
    #[error("instanceName is NULL or empty")]
    NoName,
    /// Model exchange or an unknown type.
    #[error("{0} is not supported: this FMU is co-simulation only")]
    NotCoSimulation(String),
    /// No GUID.
    #[error("fmuGUID is NULL")]
    NoGuid,
    /// No resource location.
    #[error("fmuResourceLocation is NULL")]
    NoLocation,
    /// An unusable resource location.
    #[error(transparent)]
    Location(#[from] super::resource::ResourceError),
    /// No model serves the GUID (with what is wrong with the resources, if anything).
    #[error("{source}{context}")]
    Resolve {
        /// Why.
        source: crate::registry::ResolveError,
        /// ` (resource directory … is missing)` or empty.
        context: String,
    },
    /// The model reads resources and there are none.
    #[error("{model}: resource directory {} does not exist", dir.display())]
    NoResources {
        /// The model.
        model: String,
        /// The directory named.
        dir: std::path::PathBuf,
    },
    /// The model cannot be created.
    #[error(transparent)]
    Model(#[from] crate::models::fuzzy_controller::FclError),
    /// The memory callbacks are missing.
    #[error("allocateMemory and freeMemory must not be NULL")]
    NoMemoryCallbacks,
}

fn instantiate(
    name: Option<String>,
    fmu_type: Fmi2Type,
    guid: Option<String>,
    location: Option<String>,
    logger: Logger,
) -> Result<Box<Instance>, InstantiateError> {
    let Some(name) = name.filter(|n| !n.is_empty()) else {
        return Err(InstantiateError::NoName);
    };
    if fmu_type != FMI2_CO_SIMULATION {
        let what = if fmu_type == FMI2_MODEL_EXCHANGE {
            "fmi2ModelExchange".to_string()
        } else {
            format!("fmuType {fmu_type}")
        };
        return Err(InstantiateError::NotCoSimulation(what));
    }
    let Some(guid) = guid else {
        return Err(InstantiateError::NoGuid);
    };
    let uri = location.ok_or(InstantiateError::NoLocation)?;
    let dir = super::resource::resource_dir(&uri)?;
    let dir_ok = Some(&dir).filter(|d| d.is_dir()).cloned();
    let proto = crate::registry::resolve(&guid, dir_ok.as_deref()).map_err(|source| {
        let context = if dir_ok.is_none() {
            format!(" (resource directory {} is missing)", dir.display())
        } else {
            String::new()
        };
        InstantiateError::Resolve { source, context }
    })?;
    if crate::registry::needs_resources(&proto.info) && dir_ok.is_none() {
        return Err(InstantiateError::NoResources {
            model: proto.info.model_name.clone(),
            dir,
        });
    }
    let ctx = Context {
        resource_dir: dir_ok,
    };
    Ok(Box::new(Instance::new(&name, proto, ctx, logger)?))
}

/// `fmi2Instantiate`: NULL (with the reason logged) for a wrong GUID, model
/// exchange, missing callbacks, an unusable resource location or a corrupt
/// resource.
///
/// # Safety
/// String arguments are NULL or NUL-terminated; `functions` is NULL or valid.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    fmu_guid: Fmi2String,
    fmu_resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-NULL; the master passes a valid callback struct.
    let f = unsafe { *functions };
    if f.logger.is_none() {
        return std::ptr::null_mut();
    }
    // SAFETY: NULL or NUL-terminated strings per the contract.
    let (name, guid, location) = unsafe {
        (
            text(instance_name),
            text(fmu_guid),
            text(fmu_resource_location),
        )
    };
    let shown = name.clone().unwrap_or_default();
    let logger = Logger::new(
        f.logger,
        f.component_environment,
        &shown,
        logging_on != FMI2_FALSE,
    );
    let r = catch_unwind(AssertUnwindSafe(|| {
        if f.allocate_memory.is_none() || f.free_memory.is_none() {
            return Err(InstantiateError::NoMemoryCallbacks);
        }
        instantiate(name, fmu_type, guid, location, logger)
    }));
    let fail_logger = || Logger::new(f.logger, f.component_environment, &shown, true);
    match r {
        Ok(Ok(inst)) => {
            inst.log_instantiated();
            Box::into_raw(inst) as Fmi2Component
        }
        Ok(Err(msg)) => {
            fail_logger().log(
                Fmi2Status::Error,
                Category::Error,
                &format!("fmi2Instantiate: {msg}"),
            );
            std::ptr::null_mut()
        }
        Err(p) => {
            fail_logger().log(
                Fmi2Status::Fatal,
                Category::Fatal,
                &format!(
                    "fmi2Instantiate: internal error: {}",
                    panic_text(p.as_ref())
                ),
            );
            std::ptr::null_mut()
        }
    }
}

/// `fmi2FreeInstance`: frees the instance in any state (logged in `logCalls`);
/// NULL is ignored.
///
/// # Safety
/// `c` is NULL or a live instance handle, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    // SAFETY: handle contract.
    if let Some(inst) = unsafe { instance(c) } {
        inst.magic = 0;
        let _ = catch_unwind(AssertUnwindSafe(|| {
            inst.log_freed();
            // SAFETY: `c` came from `Box::into_raw` in fmi2Instantiate and is freed once.
            drop(unsafe { Box::from_raw(c as *mut Instance) });
        }));
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// `c` is an instance handle.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status {
    let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
    // SAFETY: handle contract.
    unsafe {
        with_instance(c, "fmi2SetupExperiment", |i| {
            i.setup_experiment(start_time, stop)
        })
    }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// `c` is an instance handle.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: handle contract.
    unsafe {
        with_instance(c, "fmi2EnterInitializationMode", |i| {
            i.enter_initialization_mode()
        })
    }
}

/// `fmi2ExitInitializationMode`.
///
/// # Safety
/// `c` is an instance handle.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: handle contract.
    unsafe {
        with_instance(c, "fmi2ExitInitializationMode", |i| {
            i.exit_initialization_mode()
        })
    }
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` is an instance handle.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: handle contract.
    unsafe { with_instance(c, "fmi2Terminate", Instance::terminate) }
}

/// `fmi2Reset`.
///
/// # Safety
/// `c` is an instance handle.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: handle contract.
    unsafe { with_instance(c, "fmi2Reset", Instance::reset) }
}

/// Shared body of the four typed getters.
///
/// # Safety
/// `vr` holds `nvr` references and `out` has room for `nvr` values.
unsafe fn get_values<T>(
    c: Fmi2Component,
    func: &str,
    ty: VarType,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    out: *mut T,
    mut convert: impl FnMut(&Value) -> T,
) -> Fmi2Status {
    // SAFETY: handle and array contracts of the public getters.
    unsafe {
        with_instance(c, func, |inst| {
            let vrs: &[Vr] = slice(vr, nvr, "vr")?;
            let out = slice_mut(out, nvr, "value")?;
            inst.get(func, ty, vrs, |i, v| out[i] = convert(v))
        })
    }
}

/// `fmi2GetReal`.
///
/// # Safety
/// `vr` holds `nvr` references; `value` has room for `nvr` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values(
            c,
            "fmi2GetReal",
            VarType::Real,
            vr,
            nvr,
            value,
            |v| match v {
                Value::Real(x) => *x,
                _ => f64::NAN,
            },
        )
    }
}

/// `fmi2GetInteger`.
///
/// # Safety
/// `vr` holds `nvr` references; `value` has room for `nvr` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values(
            c,
            "fmi2GetInteger",
            VarType::Integer,
            vr,
            nvr,
            value,
            |v| match v {
                Value::Integer(x) => *x,
                _ => 0,
            },
        )
    }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// `vr` holds `nvr` references; `value` has room for `nvr` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values(
            c,
            "fmi2GetBoolean",
            VarType::Boolean,
            vr,
            nvr,
            value,
            |v| match v {
                Value::Boolean(true) => FMI2_TRUE,
                _ => FMI2_FALSE,
            },
        )
    }
}

/// `fmi2GetString`: the returned strings stay valid until the next
/// `fmi2GetString` call on this instance (or until it is freed).
///
/// # Safety
/// `vr` holds `nvr` references; `value` has room for `nvr` pointers.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    // SAFETY: handle and array contracts.
    unsafe {
        with_instance(c, "fmi2GetString", |inst| {
            let vrs: &[Vr] = slice(vr, nvr, "vr")?;
            let out = slice_mut(value, nvr, "value")?;
            let ptrs = inst.get_strings(vrs)?;
            out.copy_from_slice(&ptrs);
            Ok(Fmi2Status::Ok)
        })
    }
}

/// Shared body of the four typed setters.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
unsafe fn set_values<T: Copy>(
    c: Fmi2Component,
    func: &str,
    ty: VarType,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: impl Fn(T) -> Result<Value, Fail>,
) -> Fmi2Status {
    // SAFETY: handle and array contracts of the public setters.
    unsafe {
        with_instance(c, func, |inst| {
            let vrs: &[Vr] = slice(vr, nvr, "vr")?;
            let vals = slice(value, nvr, "value")?;
            let mut converted = Vec::with_capacity(nvr);
            for &v in vals {
                converted.push(convert(v)?);
            }
            inst.set(func, ty, vrs, converted)
        })
    }
}

/// `fmi2SetReal`: NaN, ±inf and values outside a variable's min/max are refused
/// with `fmi2Error` and a logged reason naming the variable; nothing of a
/// refused call is stored.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Real,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values(c, "fmi2SetReal", VarType::Real, vr, nvr, value, |x| {
            Ok(Value::Real(x))
        })
    }
}

/// `fmi2SetInteger`: values outside a variable's min/max are refused.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values(c, "fmi2SetInteger", VarType::Integer, vr, nvr, value, |x| {
            Ok(Value::Integer(x))
        })
    }
}

/// `fmi2SetBoolean`: any non-zero int is true.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values(c, "fmi2SetBoolean", VarType::Boolean, vr, nvr, value, |x| {
            Ok(Value::Boolean(x != FMI2_FALSE))
        })
    }
}

/// `fmi2SetString`: each string must be non-NULL UTF-8, and a variable with a
/// text format (`obstacles`) must parse; bad text is refused at once.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements; each string is NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    // SAFETY: forwarded contract; each element is NULL or NUL-terminated.
    unsafe {
        set_values(c, "fmi2SetString", VarType::String, vr, nvr, value, |p| {
            text(p)
                .map(Value::String)
                .ok_or_else(|| Fail::error("a string value is NULL or not UTF-8"))
        })
    }
}

/// `fmi2GetFMUstate`: a new state, or the existing `*state` overwritten.
///
/// # Safety
/// `state` points to NULL or to a state from this instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    // SAFETY: handle and pointer contracts.
    unsafe {
        with_instance(c, "fmi2GetFMUstate", |inst| {
            if state.is_null() {
                return Err(Fail::error("FMUstate is NULL"));
            }
            let snap = inst.snapshot()?;
            store_state(state, snap);
            Ok(Fmi2Status::Ok)
        })
    }
}

/// Writes `snap` into `*state`, reusing an existing allocation.
///
/// # Safety
/// `state` is non-NULL and `*state` is NULL or a state from `fmi2GetFMUstate`.
unsafe fn store_state(state: *mut Fmi2FmuState, snap: Snapshot) {
    // SAFETY: caller guarantees `state` is valid to read and write.
    let old = unsafe { *state } as *mut Snapshot;
    if old.is_null() {
        // SAFETY: as above.
        unsafe { *state = Box::into_raw(Box::new(snap)) as Fmi2FmuState };
    } else {
        // SAFETY: `old` is a live Box<Snapshot> handed out earlier.
        unsafe { *old = snap };
    }
}

/// A state handle as a reference.
///
/// # Safety
/// `s` is NULL or a live state from this library.
unsafe fn state_ref<'a>(s: Fmi2FmuState) -> Result<&'a Snapshot, Fail> {
    if s.is_null() {
        return Err(Fail::error("FMUstate is NULL"));
    }
    // SAFETY: non-NULL and, by contract, a live Box<Snapshot>.
    Ok(unsafe { &*(s as *const Snapshot) })
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// `state` is a live state from this library.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    // SAFETY: handle and state contracts.
    unsafe {
        with_instance(c, "fmi2SetFMUstate", |inst| {
            let snap = state_ref(state)?;
            inst.restore(snap)
        })
    }
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL; NULL is ignored.
///
/// # Safety
/// `state` is NULL or points to NULL or a live state.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    // SAFETY: handle and state contracts.
    unsafe {
        with_instance(c, "fmi2FreeFMUstate", |inst| {
            inst.check(Func::FmuState, "fmi2FreeFMUstate")?;
            if state.is_null() || (*state).is_null() {
                return Ok(Fmi2Status::Ok);
            }
            drop(Box::from_raw(*state as *mut Snapshot));
            *state = std::ptr::null_mut();
            Ok(Fmi2Status::Ok)
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `state` is a live state; `size` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    // SAFETY: handle and pointer contracts.
    unsafe {
        with_instance(c, "fmi2SerializedFMUstateSize", |inst| {
            inst.check(Func::FmuState, "fmi2SerializedFMUstateSize")?;
            let bytes = state_ref(state)?
                .to_bytes()
                .map_err(|e| Fail::error(e.to_string()))?;
            if size.is_null() {
                return Err(Fail::error("size is NULL"));
            }
            *size = bytes.len();
            Ok(Fmi2Status::Ok)
        })
    }
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// `state` is a live state; `bytes` has room for `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    // SAFETY: handle and buffer contracts.
    unsafe {
        with_instance(c, "fmi2SerializeFMUstate", |inst| {
            inst.check(Func::FmuState, "fmi2SerializeFMUstate")?;
            let data = state_ref(state)?
                .to_bytes()
                .map_err(|e| Fail::error(e.to_string()))?;
            if data.len() > size {
                return Err(Fail::error(format!(
                    "buffer of {size} bytes is too small for {} bytes",
                    data.len()
                )));
            }
            let out = slice_mut(bytes as *mut u8, data.len(), "serializedState")?;
            out.copy_from_slice(&data);
            Ok(Fmi2Status::Ok)
        })
    }
}

/// `fmi2DeSerializeFMUstate`: refuses bytes that are not a complete state of
/// this model (wrong header, truncated, foreign GUID).
///
/// # Safety
/// `bytes` holds `size` bytes; `state` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    // SAFETY: handle and buffer contracts.
    unsafe {
        with_instance(c, "fmi2DeSerializeFMUstate", |inst| {
            inst.check(Func::FmuState, "fmi2DeSerializeFMUstate")?;
            let data = slice(bytes as *const u8, size, "serializedState")?;
            if state.is_null() {
                return Err(Fail::error("FMUstate is NULL"));
            }
            let snap = Snapshot::from_bytes(data).map_err(|e| Fail::error(e.to_string()))?;
            inst.validate(&snap)?;
            store_state(state, snap);
            Ok(Fmi2Status::Ok)
        })
    }
}

fn unsupported(inst: &Instance, func: Func, name: &str, why: &str) -> Result<Fmi2Status, Fail> {
    inst.check(func, name)?;
    Err(Fail::error(format!("{name} is not supported: {why}")))
}

/// `fmi2GetDirectionalDerivative`: not supported (`providesDirectionalDerivative`
/// is false), so always `fmi2Error` with the reason logged.
///
/// # Safety
/// `c` is an instance handle.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _v_unknown_ref: *const Fmi2ValueReference,
    _n_unknown: usize,
    _v_known_ref: *const Fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const Fmi2Real,
    _dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    // SAFETY: handle contract.
    unsafe {
        with_instance(c, "fmi2GetDirectionalDerivative", |i| {
            unsupported(
                i,
                Func::GetDirectionalDerivative,
                "fmi2GetDirectionalDerivative",
                "providesDirectionalDerivative is false",
            )
        })
    }
}

/// `fmi2SetRealInputDerivatives`: not supported (`canInterpolateInputs` is false).
///
/// # Safety
/// `c` is an instance handle.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *const Fmi2Real,
) -> Fmi2Status {
    // SAFETY: handle contract.
    unsafe {
        with_instance(c, "fmi2SetRealInputDerivatives", |i| {
            unsupported(
                i,
                Func::SetRealInputDerivatives,
                "fmi2SetRealInputDerivatives",
                "canInterpolateInputs is false",
            )
        })
    }
}

/// `fmi2GetRealOutputDerivatives`: not supported (`maxOutputDerivativeOrder` is 0).
///
/// # Safety
/// `c` is an instance handle.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Fmi2Status {
    // SAFETY: handle contract.
    unsafe {
        with_instance(c, "fmi2GetRealOutputDerivatives", |i| {
            unsupported(
                i,
                Func::GetRealOutputDerivatives,
                "fmi2GetRealOutputDerivatives",
                "maxOutputDerivativeOrder is 0",
            )
        })
    }
}

/// `fmi2DoStep`: `fmi2Error` for a step size ≤ 0, a communication point that is
/// not the FMU's time, or a step past stopTime; `fmi2Discard` for non-finite inputs.
///
/// # Safety
/// `c` is an instance handle.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: handle contract.
    unsafe {
        with_instance(c, "fmi2DoStep", |i| {
            i.do_step(current_communication_point, communication_step_size)
        })
    }
}

/// `fmi2CancelStep`: steps are synchronous, so there is never a step to cancel.
///
/// # Safety
/// `c` is an instance handle.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: handle contract.
    unsafe {
        with_instance(c, "fmi2CancelStep", |i| {
            unsupported(
                i,
                Func::CancelStep,
                "fmi2CancelStep",
                "steps are never asynchronous",
            )
        })
    }
}

/// `fmi2GetStatus`: `fmi2DoStepStatus` and `fmi2PendingStatus` only exist for
/// asynchronous steps, which this FMU never has, so both are `fmi2Error`.
///
/// # Safety
/// `c` is an instance handle.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    _kind: Fmi2StatusKind,
    _value: *mut Fmi2Status,
) -> Fmi2Status {
    // SAFETY: handle contract.
    unsafe {
        with_instance(c, "fmi2GetStatus", |i| {
            unsupported(
                i,
                Func::GetStatus,
                "fmi2GetStatus",
                "no asynchronous step is pending",
            )
        })
    }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is supported.
///
/// # Safety
/// `c` is an instance handle; `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    // SAFETY: handle and pointer contracts.
    unsafe {
        with_instance(c, "fmi2GetRealStatus", |i| {
            if kind != FMI2_LAST_SUCCESSFUL_TIME {
                return unsupported(
                    i,
                    Func::GetStatus,
                    "fmi2GetRealStatus",
                    &format!("status kind {kind} has no Real value (only fmi2LastSuccessfulTime)"),
                );
            }
            let t = i.last_successful_time()?;
            if value.is_null() {
                return Err(Fail::error("value is NULL"));
            }
            *value = t;
            Ok(Fmi2Status::Ok)
        })
    }
}

/// `fmi2GetIntegerStatus`: the standard defines no Integer status, so `fmi2Error`.
///
/// # Safety
/// `c` is an instance handle.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    _value: *mut Fmi2Integer,
) -> Fmi2Status {
    // SAFETY: handle contract.
    unsafe {
        with_instance(c, "fmi2GetIntegerStatus", |i| {
            unsupported(
                i,
                Func::GetStatus,
                "fmi2GetIntegerStatus",
                &format!("status kind {kind} has no Integer value"),
            )
        })
    }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is supported (always false).
///
/// # Safety
/// `c` is an instance handle; `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: handle and pointer contracts.
    unsafe {
        with_instance(c, "fmi2GetBooleanStatus", |i| {
            if kind != FMI2_TERMINATED {
                return unsupported(
                    i,
                    Func::GetStatus,
                    "fmi2GetBooleanStatus",
                    &format!("status kind {kind} has no Boolean value (only fmi2Terminated)"),
                );
            }
            let t = i.terminated_status()?;
            if value.is_null() {
                return Err(Fail::error("value is NULL"));
            }
            *value = if t { FMI2_TRUE } else { FMI2_FALSE };
            Ok(Fmi2Status::Ok)
        })
    }
}

/// `fmi2GetStringStatus`: `fmi2PendingStatus` only exists for asynchronous
/// steps, so `fmi2Error`.
///
/// # Safety
/// `c` is an instance handle.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    // SAFETY: handle contract.
    unsafe {
        with_instance(c, "fmi2GetStringStatus", |i| {
            unsupported(
                i,
                Func::GetStatus,
                "fmi2GetStringStatus",
                &format!("status kind {kind}: no asynchronous step is pending"),
            )
        })
    }
}
