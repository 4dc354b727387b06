//! The C types of the FMI 2.0 standard (fmi2TypesPlatform.h, fmi2FunctionTypes.h),
//! written from the specification, and the host-side `Status` enum.

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the FMU's opaque instance pointer.
pub type Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the master's opaque pointer handed back to callbacks.
pub type ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: an opaque saved state.
pub type FmuStatePtr = *mut c_void;
/// `fmi2ValueReference`.
pub type ValueReference = c_uint;
/// `fmi2Real`.
pub type Real = f64;
/// `fmi2Integer`.
pub type Integer = c_int;
/// `fmi2Boolean`: a C `int`, not a Rust `bool`.
pub type Boolean = c_int;
/// `fmi2String`: a NUL-terminated C string.
pub type FmiString = *const c_char;
/// `fmi2Byte`.
pub type Byte = c_char;

/// `fmi2True`.
pub const FMI2_TRUE: Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: Boolean = 0;

/// `fmi2Type`: `fmi2ModelExchange` = 0, `fmi2CoSimulation` = 1.
pub type FmuType = c_int;
/// `fmi2ModelExchange`.
pub const FMI2_MODEL_EXCHANGE: FmuType = 0;
/// `fmi2CoSimulation`.
pub const FMI2_CO_SIMULATION: FmuType = 1;

/// `fmi2StatusKind`, the selector of the `fmi2Get*Status` functions.
pub type StatusKind = c_int;
/// `fmi2DoStepStatus`.
pub const FMI2_DO_STEP_STATUS: StatusKind = 0;
/// `fmi2PendingStatus`.
pub const FMI2_PENDING_STATUS: StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: StatusKind = 2;
/// `fmi2Terminated`.
pub const FMI2_TERMINATED: StatusKind = 3;

/// `fmi2Status` as it crosses the ABI: a C enum, read as a plain `int` so that an
/// out-of-range value from a faulty FMU is observable instead of undefined behaviour.
pub type RawStatus = c_int;

/// `fmi2Status`, decoded on the host side.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    /// `fmi2OK`.
    Ok,
    /// `fmi2Warning`.
    Warning,
    /// `fmi2Discard`.
    Discard,
    /// `fmi2Error`.
    Error,
    /// `fmi2Fatal`.
    Fatal,
    /// `fmi2Pending`.
    Pending,
    /// A value outside the enum: always a defect of the FMU.
    Invalid(c_int),
}

impl Status {
    /// Decodes the integer an FMU returned.
    pub fn from_raw(raw: RawStatus) -> Status {
        match raw {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            other => Status::Invalid(other),
        }
    }

    /// The integer value of the C enum.
    pub fn to_raw(self) -> RawStatus {
        match self {
            Status::Ok => 0,
            Status::Warning => 1,
            Status::Discard => 2,
            Status::Error => 3,
            Status::Fatal => 4,
            Status::Pending => 5,
            Status::Invalid(other) => other,
        }
    }

    /// True for `fmi2OK` and `fmi2Warning`, the statuses after which a call took effect.
    pub fn is_success(self) -> bool {
        matches!(self, Status::Ok | Status::Warning)
    }
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Status::Ok => f.write_str("fmi2OK"),
            Status::Warning => f.write_str("fmi2Warning"),
            Status::Discard => f.write_str("fmi2Discard"),
            Status::Error => f.write_str("fmi2Error"),
            Status::Fatal => f.write_str("fmi2Fatal"),
            Status::Pending => f.write_str("fmi2Pending"),
            Status::Invalid(v) => write!(f, "invalid fmi2Status {v}"),
        }
    }
}

/// `fmi2CallbackLogger`: C-variadic, printf-style.
pub type CallbackLogger =
    unsafe extern "C" fn(ComponentEnvironment, FmiString, RawStatus, FmiString, FmiString, ...);
/// `fmi2CallbackAllocateMemory`: calloc semantics.
pub type CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
/// `fmi2CallbackFreeMemory`.
pub type CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
/// `fmi2StepFinished`, used only by asynchronous `fmi2DoStep`.
pub type StepFinished = unsafe extern "C" fn(ComponentEnvironment, RawStatus);

/// `fmi2CallbackFunctions`, passed by pointer to `fmi2Instantiate`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct CallbackFunctions {
    /// Receives the FMU's log messages.
    pub logger: Option<CallbackLogger>,
    /// Allocates zeroed memory for the FMU.
    pub allocate_memory: Option<CallbackAllocateMemory>,
    /// Frees memory from `allocate_memory`.
    pub free_memory: Option<CallbackFreeMemory>,
    /// Asynchronous step completion (NULL here: this host never steps asynchronously).
    pub step_finished: Option<StepFinished>,
    /// Handed back as the first argument of `logger`.
    pub component_environment: ComponentEnvironment,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn status_round_trips_through_its_c_value() {
        for raw in -1..=6 {
            assert_eq!(Status::from_raw(raw).to_raw(), raw);
        }
        assert_eq!(Status::from_raw(3), Status::Error);
        assert!(matches!(Status::from_raw(9), Status::Invalid(9)));
        assert!(Status::Warning.is_success() && !Status::Discard.is_success());
    }

    #[test]
    fn callback_struct_has_the_c_layout() {
        // Five pointer-sized fields, in the standard's order.
        assert_eq!(
            size_of::<CallbackFunctions>(),
            5 * size_of::<*const c_void>()
        );
        assert_eq!(
            std::mem::offset_of!(CallbackFunctions, component_environment),
            4 * size_of::<*const c_void>()
        );
    }
}
