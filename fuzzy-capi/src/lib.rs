//! `fuzzy-capi`: the C API (`fz_*`) of the `fuzzy-dsl` engine, as its own shared
//! library (`libfuzzy_dsl.so`), so that no other library (the FMUs' among them)
//! exports it.
//!
//! The C API (`fz_*`) for embedding the engine in C and C++ programs.
//!
//! The header `include/fuzzy_dsl.h` is generated from this file by cbindgen
//! (a test fails when it is stale; `BLESS=1 cargo test -p fuzzy-capi --test
//! capi_header` rewrites it).
//!
//! Conventions:
//! - Functions that can fail return an `int32_t` status: [`FZ_OK`] (0) or a negative
//!   `FZ_ERR_*` code. The index look-ups return the index (≥ 0) or such a code.
//! - On failure, [`fz_last_error`] describes the most recent error on the calling
//!   thread. Successful calls leave it unchanged.
//! - An [`FzEngine`] holds its own input and output values and the `NC` memory of
//!   its outputs. Calls on one engine must not overlap; different engines may be
//!   used from different threads at the same time.
//! - No Rust panic crosses the boundary: every export catches it and reports
//!   [`FZ_ERR_PANIC`] (or returns NULL).

use fuzzy_dsl::diag::render_all;
use fuzzy_dsl::engine::Engine;
use std::cell::RefCell;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Success.
pub const FZ_OK: i32 = 0;
/// A required pointer argument (engine handle, string, out-pointer) was NULL.
pub const FZ_ERR_NULL: i32 = -1;
/// An input or output index is out of range.
pub const FZ_ERR_INDEX: i32 = -2;
/// No input or output variable has that name.
pub const FZ_ERR_NOT_FOUND: i32 = -3;
/// The FCL text has errors (the message holds every diagnostic).
pub const FZ_ERR_PARSE: i32 = -4;
/// The file could not be read.
pub const FZ_ERR_IO: i32 = -5;
/// A string argument is not valid UTF-8.
pub const FZ_ERR_UTF8: i32 = -6;
/// An internal error (a caught Rust panic); the engine should be freed.
pub const FZ_ERR_PANIC: i32 = -7;

/// An engine compiled from FCL, with its current input and output values.
///
/// Opaque to C: create it with [`fz_engine_from_str`] or [`fz_engine_from_file`],
/// release it with [`fz_engine_free`].
pub struct FzEngine {
    engine: Engine,
    inputs: Vec<f64>,
    outputs: Vec<f64>,
    input_names: Vec<CString>,
    output_names: Vec<CString>,
}

thread_local! {
    static LAST_ERROR: RefCell<CString> = RefCell::new(CString::default());
}

/// A failure: a status code and a message for [`fz_last_error`].
struct Failure(i32, String);

/// Makes a C string, replacing interior NULs so the message is never lost.
fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "\\0")).unwrap_or_default()
}

fn set_last_error(message: &str) {
    // `try_with` fails only while the thread is being torn down; the message is
    // then dropped rather than panicking.
    let _ = LAST_ERROR.try_with(|e| *e.borrow_mut() = c_string(message));
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    let text = payload
        .downcast_ref::<&str>()
        .map(ToString::to_string)
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into());
    format!("internal error (panic): {text}")
}

/// Runs `f`, turning a failure or a panic into a status code and a last error.
fn guard_status(f: impl FnOnce() -> Result<i32, Failure>) -> i32 {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(value)) => value,
        Ok(Err(Failure(code, message))) => {
            set_last_error(&message);
            code
        }
        Err(payload) => {
            set_last_error(&panic_message(payload.as_ref()));
            FZ_ERR_PANIC
        }
    }
}

/// Like [`guard_status`] for functions that return a pointer (NULL on failure).
fn guard_ptr(f: impl FnOnce() -> Result<*const c_char, Failure>) -> *const c_char {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(p)) => p,
        Ok(Err(Failure(_, message))) => {
            set_last_error(&message);
            std::ptr::null()
        }
        Err(payload) => {
            set_last_error(&panic_message(payload.as_ref()));
            std::ptr::null()
        }
    }
}

/// Borrows the engine behind a handle.
///
/// # Safety
/// `engine` must be NULL or a live handle from `fz_engine_from_*` that no other
/// call is using at the same time.
unsafe fn engine_mut<'a>(
    engine: *mut FzEngine,
    function: &str,
) -> Result<&'a mut FzEngine, Failure> {
    // SAFETY: the caller guarantees a NULL or live, unaliased handle; NULL is
    // rejected by `as_mut`.
    unsafe { engine.as_mut() }.ok_or_else(|| {
        Failure(
            FZ_ERR_NULL,
            format!("{function}: the engine handle is NULL"),
        )
    })
}

/// Borrows the engine behind a handle, for reading.
///
/// # Safety
/// `engine` must be NULL or a live handle that no call is mutating at the same time.
unsafe fn engine_ref<'a>(engine: *const FzEngine, function: &str) -> Result<&'a FzEngine, Failure> {
    // SAFETY: the caller guarantees a NULL or live handle; NULL is rejected by `as_ref`.
    unsafe { engine.as_ref() }.ok_or_else(|| {
        Failure(
            FZ_ERR_NULL,
            format!("{function}: the engine handle is NULL"),
        )
    })
}

/// Reads a NUL-terminated UTF-8 argument.
///
/// # Safety
/// `text` must be NULL or point to a NUL-terminated string valid for the call.
unsafe fn utf8_arg<'a>(
    text: *const c_char,
    what: &str,
    function: &str,
) -> Result<&'a str, Failure> {
    if text.is_null() {
        return Err(Failure(FZ_ERR_NULL, format!("{function}: {what} is NULL")));
    }
    // SAFETY: non-NULL and NUL-terminated per the caller's contract.
    unsafe { CStr::from_ptr(text) }
        .to_str()
        .map_err(|e| Failure(FZ_ERR_UTF8, format!("{function}: {what} is not UTF-8: {e}")))
}

fn checked_index(index: i32, len: usize, kind: &str, function: &str) -> Result<usize, Failure> {
    usize::try_from(index)
        .ok()
        .filter(|&i| i < len)
        .ok_or_else(|| {
            Failure(
                FZ_ERR_INDEX,
                format!("{function}: {kind} index {index} is out of range (the engine has {len})"),
            )
        })
}

/// Compiles FCL text; `origin` names it in diagnostics.
fn compile(src: &str, origin: &str) -> Result<FzEngine, Failure> {
    let engine = Engine::from_fcl(src)
        .map_err(|diags| Failure(FZ_ERR_PARSE, render_all(&diags, src, origin)))?;
    let names = |list: &[String]| list.iter().map(|n| c_string(n)).collect();
    Ok(FzEngine {
        inputs: vec![f64::NAN; engine.input_names().len()],
        outputs: vec![f64::NAN; engine.output_names().len()],
        input_names: names(engine.input_names()),
        output_names: names(engine.output_names()),
        engine,
    })
}

/// Shared body of the two constructors: status into `error_out`, never a panic.
///
/// # Safety
/// `error_out` must be NULL or point to writable storage for one pointer.
unsafe fn construct(
    error_out: *mut *mut c_char,
    make: impl FnOnce() -> Result<FzEngine, Failure>,
) -> *mut FzEngine {
    if !error_out.is_null() {
        // SAFETY: non-NULL and writable per the caller's contract.
        unsafe { *error_out = std::ptr::null_mut() };
    }
    let result = match catch_unwind(AssertUnwindSafe(make)) {
        Ok(r) => r,
        Err(payload) => Err(Failure(FZ_ERR_PANIC, panic_message(payload.as_ref()))),
    };
    match result {
        Ok(engine) => Box::into_raw(Box::new(engine)),
        Err(Failure(_, message)) => {
            set_last_error(&message);
            if !error_out.is_null() {
                // SAFETY: as above; ownership of the string passes to the caller,
                // who releases it with `fz_string_free`.
                unsafe { *error_out = c_string(&message).into_raw() };
            }
            std::ptr::null_mut()
        }
    }
}

/// Compiles the first function block of the FCL text `source`.
///
/// Returns a new engine, or NULL on failure. If `error_out` is not NULL, it is
/// set to NULL on success and, on failure, to a newly allocated message (every
/// diagnostic, one per line, with `<string>:line:col`) that the caller owns and
/// must release with [`fz_string_free`]. The message is also available from
/// [`fz_last_error`].
///
/// # Safety
/// `source` must be NULL or a NUL-terminated string; `error_out` must be NULL or
/// point to writable storage for one pointer.
#[no_mangle]
pub unsafe extern "C" fn fz_engine_from_str(
    source: *const c_char,
    error_out: *mut *mut c_char,
) -> *mut FzEngine {
    // SAFETY: both pointers are forwarded under the caller's contract above.
    unsafe {
        construct(error_out, || {
            let src = utf8_arg(source, "source", "fz_engine_from_str")?;
            compile(src, "<string>")
        })
    }
}

/// Reads and compiles the first function block of the FCL file at `path`.
///
/// Same ownership rules as [`fz_engine_from_str`]; diagnostics name the path.
///
/// # Safety
/// `path` must be NULL or a NUL-terminated string; `error_out` must be NULL or
/// point to writable storage for one pointer.
#[no_mangle]
pub unsafe extern "C" fn fz_engine_from_file(
    path: *const c_char,
    error_out: *mut *mut c_char,
) -> *mut FzEngine {
    // SAFETY: both pointers are forwarded under the caller's contract above.
    unsafe {
        construct(error_out, || {
            let path = utf8_arg(path, "path", "fz_engine_from_file")?;
            let src = std::fs::read_to_string(path)
                .map_err(|e| Failure(FZ_ERR_IO, format!("{path}: cannot read file: {e}")))?;
            compile(&src, path)
        })
    }
}

/// Releases a message returned through `error_out`. NULL is ignored.
///
/// # Safety
/// `message` must be NULL or a pointer from `error_out` not yet released.
#[no_mangle]
pub unsafe extern "C" fn fz_string_free(message: *mut c_char) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if !message.is_null() {
            // SAFETY: the pointer came from `CString::into_raw` in `construct`
            // and, per the contract, is released only once.
            drop(unsafe { CString::from_raw(message) });
        }
    }));
}

/// Releases an engine. NULL is ignored.
///
/// # Safety
/// `engine` must be NULL or a live handle not used again afterwards.
#[no_mangle]
pub unsafe extern "C" fn fz_engine_free(engine: *mut FzEngine) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if !engine.is_null() {
            // SAFETY: the handle came from `Box::into_raw` in `construct` and,
            // per the contract, is released only once.
            drop(unsafe { Box::from_raw(engine) });
        }
    }));
}

/// Number of input variables, or [`FZ_ERR_NULL`].
///
/// # Safety
/// `engine` must be NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn fz_input_count(engine: *const FzEngine) -> i32 {
    guard_status(|| {
        // SAFETY: NULL or live per the contract; only read here.
        let e = unsafe { engine_ref(engine, "fz_input_count") }?;
        Ok(e.inputs.len() as i32)
    })
}

/// Number of output variables, or [`FZ_ERR_NULL`].
///
/// # Safety
/// `engine` must be NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn fz_output_count(engine: *const FzEngine) -> i32 {
    guard_status(|| {
        // SAFETY: NULL or live per the contract; only read here.
        let e = unsafe { engine_ref(engine, "fz_output_count") }?;
        Ok(e.outputs.len() as i32)
    })
}

/// Index of the input variable `name` (≥ 0), or [`FZ_ERR_NULL`],
/// [`FZ_ERR_UTF8`] or [`FZ_ERR_NOT_FOUND`]. Look indices up once, then use them.
///
/// # Safety
/// `engine` must be NULL or a live handle; `name` NULL or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fz_input_index(engine: *const FzEngine, name: *const c_char) -> i32 {
    guard_status(|| {
        const F: &str = "fz_input_index";
        // SAFETY: NULL or live per the contract; only read here.
        let e = unsafe { engine_ref(engine, F) }?;
        // SAFETY: NULL or NUL-terminated per the contract.
        let name = unsafe { utf8_arg(name, "name", F) }?;
        e.engine.input_index(name).map(|i| i as i32).ok_or_else(|| {
            Failure(
                FZ_ERR_NOT_FOUND,
                format!(
                    "{F}: no input variable `{name}` (inputs: {})",
                    e.engine.input_names().join(", ")
                ),
            )
        })
    })
}

/// Index of the output variable `name` (≥ 0), or [`FZ_ERR_NULL`],
/// [`FZ_ERR_UTF8`] or [`FZ_ERR_NOT_FOUND`].
///
/// # Safety
/// `engine` must be NULL or a live handle; `name` NULL or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fz_output_index(engine: *const FzEngine, name: *const c_char) -> i32 {
    guard_status(|| {
        const F: &str = "fz_output_index";
        // SAFETY: NULL or live per the contract; only read here.
        let e = unsafe { engine_ref(engine, F) }?;
        // SAFETY: NULL or NUL-terminated per the contract.
        let name = unsafe { utf8_arg(name, "name", F) }?;
        e.engine
            .output_index(name)
            .map(|i| i as i32)
            .ok_or_else(|| {
                Failure(
                    FZ_ERR_NOT_FOUND,
                    format!(
                        "{F}: no output variable `{name}` (outputs: {})",
                        e.engine.output_names().join(", ")
                    ),
                )
            })
    })
}

/// Looks up a name by index; NULL (with a last error) when out of range.
fn name_at(
    names: &[CString],
    index: i32,
    kind: &str,
    function: &str,
) -> Result<*const c_char, Failure> {
    let i = checked_index(index, names.len(), kind, function)?;
    Ok(names[i].as_ptr())
}

/// The name of input `index`, or NULL for a NULL handle or a bad index.
///
/// The string belongs to the engine and lives as long as it does.
///
/// # Safety
/// `engine` must be NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn fz_input_name(engine: *const FzEngine, index: i32) -> *const c_char {
    guard_ptr(|| {
        // SAFETY: NULL or live per the contract; only read here.
        let e = unsafe { engine_ref(engine, "fz_input_name") }?;
        name_at(&e.input_names, index, "input", "fz_input_name")
    })
}

/// The name of output `index`, or NULL for a NULL handle or a bad index.
///
/// The string belongs to the engine and lives as long as it does.
///
/// # Safety
/// `engine` must be NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn fz_output_name(engine: *const FzEngine, index: i32) -> *const c_char {
    guard_ptr(|| {
        // SAFETY: NULL or live per the contract; only read here.
        let e = unsafe { engine_ref(engine, "fz_output_name") }?;
        name_at(&e.output_names, index, "output", "fz_output_name")
    })
}

/// Sets input `index` to `value` for the next [`fz_evaluate`]. Inputs start as NaN.
/// Returns [`FZ_OK`], [`FZ_ERR_NULL`] or [`FZ_ERR_INDEX`].
///
/// # Safety
/// `engine` must be NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn fz_set_input(engine: *mut FzEngine, index: i32, value: f64) -> i32 {
    guard_status(|| {
        // SAFETY: NULL or live and unaliased per the contract.
        let e = unsafe { engine_mut(engine, "fz_set_input") }?;
        let i = checked_index(index, e.inputs.len(), "input", "fz_set_input")?;
        e.inputs[i] = value;
        Ok(FZ_OK)
    })
}

/// Evaluates the engine on its current inputs; the results are read with
/// [`fz_get_output`]. Outputs whose rules do not fire take their DEFAULT, or
/// keep their previous value with `NC`. Returns [`FZ_OK`] or [`FZ_ERR_NULL`].
///
/// # Safety
/// `engine` must be NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn fz_evaluate(engine: *mut FzEngine) -> i32 {
    guard_status(|| {
        // SAFETY: NULL or live and unaliased per the contract.
        let e = unsafe { engine_mut(engine, "fz_evaluate") }?;
        e.engine.evaluate(&e.inputs, &mut e.outputs);
        Ok(FZ_OK)
    })
}

/// Stores output `index` of the last [`fz_evaluate`] (NaN before the first) in
/// `*value_out`. Returns [`FZ_OK`], [`FZ_ERR_NULL`] or [`FZ_ERR_INDEX`].
///
/// # Safety
/// `engine` must be NULL or a live handle; `value_out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fz_get_output(
    engine: *const FzEngine,
    index: i32,
    value_out: *mut f64,
) -> i32 {
    guard_status(|| {
        const F: &str = "fz_get_output";
        // SAFETY: NULL or live per the contract; only read here.
        let e = unsafe { engine_ref(engine, F) }?;
        let i = checked_index(index, e.outputs.len(), "output", F)?;
        // SAFETY: NULL or writable per the contract; NULL is rejected.
        let out = unsafe { value_out.as_mut() }
            .ok_or_else(|| Failure(FZ_ERR_NULL, format!("{F}: value_out is NULL")))?;
        *out = e.outputs[i];
        Ok(FZ_OK)
    })
}

/// Forgets the `NC` memory (as a new engine) and sets the inputs and outputs
/// back to NaN. Returns [`FZ_OK`] or [`FZ_ERR_NULL`].
///
/// # Safety
/// `engine` must be NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn fz_reset(engine: *mut FzEngine) -> i32 {
    guard_status(|| {
        // SAFETY: NULL or live and unaliased per the contract.
        let e = unsafe { engine_mut(engine, "fz_reset") }?;
        e.engine.reset();
        e.inputs.fill(f64::NAN);
        e.outputs.fill(f64::NAN);
        Ok(FZ_OK)
    })
}

/// The message of the most recent failure on the calling thread, or "" if none.
///
/// The string belongs to the library: do not free it. It stays valid until the
/// next failing `fz_*` call on the same thread.
#[no_mangle]
pub extern "C" fn fz_last_error() -> *const c_char {
    static EMPTY: &CStr = c"";
    catch_unwind(|| {
        LAST_ERROR
            .try_with(|e| e.borrow().as_ptr())
            .unwrap_or(EMPTY.as_ptr())
    })
    .unwrap_or(EMPTY.as_ptr())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ptr::{null, null_mut};

    const SRC: &str = "FUNCTION_BLOCK t
VAR_INPUT x : REAL; END_VAR
VAR_OUTPUT y : REAL; END_VAR
FUZZIFY x TERM lo := (0, 1) (10, 0); TERM hi := (0, 0) (10, 1); END_FUZZIFY
DEFUZZIFY y TERM lo := (0, 1) (10, 0); TERM hi := (0, 0) (10, 1);
  METHOD : COG; DEFAULT := 0; RANGE := (0 .. 10); END_DEFUZZIFY
RULEBLOCK r AND : MIN; ACT : MIN; ACCU : MAX;
  RULE 1 : IF x IS lo THEN y IS lo;
  RULE 2 : IF x IS hi THEN y IS hi;
END_RULEBLOCK
END_FUNCTION_BLOCK\0";

    fn last_error() -> String {
        // SAFETY: fz_last_error always returns a valid NUL-terminated string.
        unsafe { CStr::from_ptr(fz_last_error()) }
            .to_string_lossy()
            .into_owned()
    }

    #[test]
    fn evaluates_like_the_rust_engine() {
        let mut err = null_mut();
        // SAFETY: valid NUL-terminated source and a writable out-pointer.
        let h = unsafe { fz_engine_from_str(SRC.as_ptr().cast(), &mut err) };
        assert!(!h.is_null(), "{}", last_error());
        assert!(err.is_null());
        let mut rust = Engine::from_fcl(SRC.trim_end_matches('\0')).expect("compiles");
        // SAFETY: h is live; names are NUL-terminated literals.
        unsafe {
            let xi = fz_input_index(h, c"x".as_ptr());
            let yi = fz_output_index(h, c"y".as_ptr());
            assert_eq!((xi, yi), (0, 0));
            assert_eq!((fz_input_count(h), fz_output_count(h)), (1, 1));
            assert_eq!(CStr::from_ptr(fz_input_name(h, 0)), c"x");
            assert_eq!(CStr::from_ptr(fz_output_name(h, 0)), c"y");
            assert!(fz_output_name(h, 1).is_null());
            assert!(fz_input_name(null(), 0).is_null());
            for x in [0.0, 2.5, 7.0, 10.0] {
                assert_eq!(fz_set_input(h, xi, x), FZ_OK);
                assert_eq!(fz_evaluate(h), FZ_OK);
                let mut y = f64::NAN;
                assert_eq!(fz_get_output(h, yi, &mut y), FZ_OK);
                let mut want = [0.0];
                rust.evaluate(&[x], &mut want);
                assert_eq!(y.to_bits(), want[0].to_bits(), "x = {x}");
            }
            fz_engine_free(h);
        }
    }

    #[test]
    fn null_handles_and_bad_indices_are_error_codes() {
        let mut y = 0.0;
        // SAFETY: every pointer is NULL or valid; the handle is live until freed.
        unsafe {
            assert_eq!(fz_evaluate(null_mut()), FZ_ERR_NULL);
            assert!(last_error().contains("NULL"), "{}", last_error());
            assert_eq!(fz_set_input(null_mut(), 0, 1.0), FZ_ERR_NULL);
            assert_eq!(fz_get_output(null(), 0, &mut y), FZ_ERR_NULL);
            assert_eq!(fz_input_index(null(), c"x".as_ptr()), FZ_ERR_NULL);
            assert_eq!(fz_output_count(null()), FZ_ERR_NULL);
            assert_eq!(fz_reset(null_mut()), FZ_ERR_NULL);
            fz_engine_free(null_mut());
            fz_string_free(null_mut());

            let h = fz_engine_from_str(SRC.as_ptr().cast(), null_mut());
            assert!(!h.is_null());
            assert_eq!(fz_set_input(h, 1, 1.0), FZ_ERR_INDEX);
            assert!(last_error().contains("index 1"), "{}", last_error());
            assert_eq!(fz_set_input(h, -1, 1.0), FZ_ERR_INDEX);
            assert_eq!(fz_get_output(h, 5, &mut y), FZ_ERR_INDEX);
            assert_eq!(fz_get_output(h, 0, null_mut()), FZ_ERR_NULL);
            assert_eq!(fz_input_index(h, c"nope".as_ptr()), FZ_ERR_NOT_FOUND);
            assert_eq!(fz_output_index(h, null()), FZ_ERR_NULL);
            let bad = [0xffu8, 0];
            assert_eq!(fz_input_index(h, bad.as_ptr().cast()), FZ_ERR_UTF8);
            // Before any evaluation the outputs are NaN.
            assert_eq!(fz_get_output(h, 0, &mut y), FZ_OK);
            assert!(y.is_nan());
            fz_engine_free(h);
        }
    }

    #[test]
    fn errors_come_back_through_error_out() {
        let mut err = null_mut();
        // SAFETY: valid NUL-terminated strings and a writable out-pointer; the
        // message is released once.
        unsafe {
            let h = fz_engine_from_str(c"FUNCTION_BLOCK broken".as_ptr(), &mut err);
            assert!(h.is_null());
            assert!(!err.is_null());
            let msg = CStr::from_ptr(err).to_string_lossy().into_owned();
            assert!(msg.contains("<string>:"), "{msg}");
            assert_eq!(msg, last_error());
            fz_string_free(err);

            let h = fz_engine_from_file(c"/nonexistent/x.fcl".as_ptr(), &mut err);
            assert!(h.is_null());
            let msg = CStr::from_ptr(err).to_string_lossy().into_owned();
            assert!(
                msg.contains("/nonexistent/x.fcl: cannot read file"),
                "{msg}"
            );
            fz_string_free(err);

            assert!(fz_engine_from_str(null(), &mut err).is_null());
            assert!(CStr::from_ptr(err).to_string_lossy().contains("NULL"));
            fz_string_free(err);
        }
    }
}
