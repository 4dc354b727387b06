//! The C types of the FMI 2.0 headers (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`).

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the instance handle.
pub type Fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the master's opaque pointer, passed back to its logger.
pub type Fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: a saved FMU state.
pub type Fmi2FmuState = *mut c_void;
/// `fmi2ValueReference`.
pub type Fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type Fmi2Real = f64;
/// `fmi2Integer`.
pub type Fmi2Integer = c_int;
/// `fmi2Boolean`: a C `int`, never Rust `bool`.
pub type Fmi2Boolean = c_int;
/// `fmi2Char`.
pub type Fmi2Char = c_char;
/// `fmi2String`.
pub type Fmi2String = *const c_char;
/// `fmi2Byte`.
pub type Fmi2Byte = c_char;

/// `fmi2True`.
pub const FMI2_TRUE: Fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: Fmi2Boolean = 0;

/// `fmi2Status`, ordered by severity so that escalation is `max`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Fmi2Status {
    /// All well.
    Ok = 0,
    /// Something is off, the result may still be used.
    Warning = 1,
    /// The step was not taken; the instance stays usable.
    Discard = 2,
    /// The instance cannot go on (only Get*, FMU state, Reset and FreeInstance).
    Error = 3,
    /// The instance is unusable.
    Fatal = 4,
    /// An asynchronous step is still running (never returned here).
    Pending = 5,
}

impl Fmi2Status {
    /// The status name as the standard spells it.
    pub fn name(self) -> &'static str {
        match self {
            Fmi2Status::Ok => "fmi2OK",
            Fmi2Status::Warning => "fmi2Warning",
            Fmi2Status::Discard => "fmi2Discard",
            Fmi2Status::Error => "fmi2Error",
            Fmi2Status::Fatal => "fmi2Fatal",
            Fmi2Status::Pending => "fmi2Pending",
        }
    }
}

/// `fmi2Type`, as an int (a C enum may carry any value; it is checked, not trusted).
pub type Fmi2Type = c_int;
/// `fmi2ModelExchange`.
pub const FMI2_MODEL_EXCHANGE: Fmi2Type = 0;
/// `fmi2CoSimulation`.
pub const FMI2_CO_SIMULATION: Fmi2Type = 1;

/// `fmi2StatusKind`, as an int.
pub type Fmi2StatusKind = c_int;
/// `fmi2DoStepStatus`.
pub const FMI2_DO_STEP_STATUS: Fmi2StatusKind = 0;
/// `fmi2PendingStatus`.
pub const FMI2_PENDING_STATUS: Fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: Fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const FMI2_TERMINATED: Fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: variadic, printf-style. The FMU always passes `"%s"` as the
/// format and the message as the one argument, so a `%` in a message is harmless.
pub type Fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        Fmi2ComponentEnvironment,
        Fmi2String,
        Fmi2Status,
        Fmi2String,
        Fmi2String,
        ...
    ),
>;
/// `fmi2CallbackAllocateMemory`.
pub type Fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory`.
pub type Fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// `fmi2StepFinished`.
pub type Fmi2StepFinished = Option<unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2Status)>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct Fmi2CallbackFunctions {
    /// The master's logger (may be NULL).
    pub logger: Fmi2CallbackLogger,
    /// The master's allocator (unused: the FMU allocates with Rust's allocator).
    pub allocate_memory: Fmi2CallbackAllocateMemory,
    /// The master's deallocator (unused, see `allocate_memory`).
    pub free_memory: Fmi2CallbackFreeMemory,
    /// Asynchronous step callback (unused: `canRunAsynchronuously` is false).
    pub step_finished: Fmi2StepFinished,
    /// Passed back as the first logger argument.
    pub component_environment: Fmi2ComponentEnvironment,
}
