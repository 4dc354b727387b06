//! The host's callbacks: a logger that records every message for assertions, and
//! calloc/free for `allocateMemory`/`freeMemory`.
//!
//! The logger the FMU sees is `fmihost_logger` from `csrc/logger_shim.c`, a true C
//! variadic function that formats with `vsnprintf` and forwards the text to
//! `record_message`. The component environment is a pointer to the instance's
//! [`LogSink`]; messages that arrive with a NULL environment (as fmpy passes) go to
//! [`orphan_messages`].

use crate::types::{
    CallbackFunctions, CallbackLogger, ComponentEnvironment, FmiString, RawStatus, Status,
};
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::{Arc, Mutex, MutexGuard, Once};

/// One message the FMU logged.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LogMessage {
    /// The `instanceName` argument.
    pub instance: String,
    /// The status the FMU attached.
    pub status: Status,
    /// The log category.
    pub category: String,
    /// The formatted message text.
    pub message: String,
}

impl std::fmt::Display for LogMessage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "[{}] {} ({}): {}",
            self.status, self.instance, self.category, self.message
        )
    }
}

/// The messages logged for one instance (or for several, when shared).
#[derive(Debug, Default)]
pub struct LogSink {
    messages: Mutex<Vec<LogMessage>>,
}

impl LogSink {
    /// A new empty sink.
    pub fn new() -> Arc<LogSink> {
        Arc::new(LogSink::default())
    }

    fn lock(&self) -> MutexGuard<'_, Vec<LogMessage>> {
        self.messages
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    /// Everything recorded so far.
    pub fn messages(&self) -> Vec<LogMessage> {
        self.lock().clone()
    }

    /// Removes and returns everything recorded so far.
    pub fn take(&self) -> Vec<LogMessage> {
        std::mem::take(&mut *self.lock())
    }

    fn push(&self, message: LogMessage) {
        self.lock().push(message);
    }
}

static ORPHANS: Mutex<Vec<LogMessage>> = Mutex::new(Vec::new());

/// Messages logged with a NULL component environment, across all instances.
pub fn orphan_messages() -> Vec<LogMessage> {
    ORPHANS
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
        .clone()
}

/// Removes and returns the messages logged with a NULL component environment.
pub fn take_orphan_messages() -> Vec<LogMessage> {
    std::mem::take(
        &mut *ORPHANS
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner),
    )
}

type Recorder = extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

extern "C" {
    fn fmihost_install_recorder(recorder: Recorder);
    fn fmihost_logger(
        env: ComponentEnvironment,
        instance: FmiString,
        status: RawStatus,
        category: FmiString,
        format: FmiString,
        ...
    );
    fn calloc(count: usize, size: usize) -> *mut c_void;
    fn free(ptr: *mut c_void);
}

fn text(ptr: *const c_char) -> String {
    if ptr.is_null() {
        return "<NULL>".to_owned();
    }
    // SAFETY: the shim passes either NULL (handled above) or a NUL-terminated string
    // that stays valid for the duration of this call.
    unsafe { CStr::from_ptr(ptr) }
        .to_string_lossy()
        .into_owned()
}

/// Called by the C shim with the formatted message. Never unwinds into C.
extern "C" fn record_message(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        let entry = LogMessage {
            instance: text(instance),
            status: Status::from_raw(status),
            category: text(category),
            message: text(message),
        };
        if env.is_null() {
            ORPHANS
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .push(entry);
        } else {
            // SAFETY: a non-NULL environment is always the `Arc<LogSink>` pointer this host
            // put into the callback struct; the owning `Instance` keeps that Arc alive
            // until after `fmi2FreeInstance` has returned.
            let sink = unsafe { &*(env as *const LogSink) };
            sink.push(entry);
        }
    });
}

/// `allocateMemory`: calloc.
unsafe extern "C" fn allocate_memory(count: usize, size: usize) -> *mut c_void {
    // SAFETY: calloc accepts any sizes and returns NULL when it cannot allocate.
    unsafe { calloc(count, size) }
}

/// `freeMemory`: free.
unsafe extern "C" fn free_memory(ptr: *mut c_void) {
    // SAFETY: the FMU passes NULL or a pointer it got from `allocate_memory` (calloc).
    unsafe { free(ptr) }
}

fn install_recorder() {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        // SAFETY: stores a function pointer in the shim's global; `record_message` has
        // exactly the recorder signature the shim declares.
        unsafe { fmihost_install_recorder(record_message) }
    });
}

/// The variadic logger callback (the C shim).
pub fn logger() -> CallbackLogger {
    install_recorder();
    fmihost_logger
}

/// A complete callback struct whose environment is `sink` (or NULL when `None`).
///
/// The caller must keep `sink` alive as long as the FMU may log through it.
pub fn callbacks(sink: Option<&Arc<LogSink>>) -> CallbackFunctions {
    CallbackFunctions {
        logger: Some(logger()),
        allocate_memory: Some(allocate_memory),
        free_memory: Some(free_memory),
        step_finished: None,
        component_environment: sink.map_or(std::ptr::null_mut(), |s| Arc::as_ptr(s) as *mut c_void),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CString;

    #[test]
    fn variadic_logger_formats_and_records() {
        let sink = LogSink::new();
        let cb = callbacks(Some(&sink));
        let log = cb.logger.expect("logger set");
        let name = CString::new("inst").unwrap();
        let cat = CString::new("logStatusError").unwrap();
        let fmt = CString::new("value %d of %s is %.2f").unwrap();
        let arg = CString::new("x").unwrap();
        // SAFETY: every pointer is a valid NUL-terminated string and the variadic
        // arguments match the format.
        unsafe {
            log(
                cb.component_environment,
                name.as_ptr(),
                3,
                cat.as_ptr(),
                fmt.as_ptr(),
                7 as c_int,
                arg.as_ptr(),
                1.5f64,
            );
        };
        let got = sink.messages();
        assert_eq!(got.len(), 1);
        assert_eq!(got[0].message, "value 7 of x is 1.50");
        assert_eq!(got[0].status, Status::Error);
        assert_eq!(got[0].instance, "inst");
        assert_eq!(got[0].category, "logStatusError");
    }

    #[test]
    fn long_messages_are_not_truncated() {
        let sink = LogSink::new();
        let cb = callbacks(Some(&sink));
        let long = "y".repeat(5000);
        let arg = CString::new(long.clone()).unwrap();
        let fmt = CString::new("%s!").unwrap();
        // SAFETY: valid strings; one `%s` argument for one `%s`.
        unsafe {
            (cb.logger.unwrap())(
                cb.component_environment,
                std::ptr::null(),
                0,
                std::ptr::null(),
                fmt.as_ptr(),
                arg.as_ptr(),
            );
        };
        let got = sink.take();
        assert_eq!(got[0].message, format!("{long}!"));
        assert_eq!(got[0].instance, "<NULL>");
        assert!(sink.messages().is_empty());
    }

    #[test]
    fn allocator_callbacks_zero_memory() {
        let cb = callbacks(None);
        // SAFETY: calloc/free pairs on a fresh block of 16 bytes.
        unsafe {
            let p = (cb.allocate_memory.unwrap())(4, 4) as *mut u8;
            assert!(!p.is_null());
            assert!((0..16).all(|i| *p.add(i) == 0));
            (cb.free_memory.unwrap())(p as *mut c_void);
        }
    }
}
