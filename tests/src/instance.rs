//! The typed host API: load an unpacked FMU, instantiate it, and drive one instance.

use crate::archive::UnpackedFmu;
use crate::library::{Api, Library, LoadError};
use crate::logging::{self, LogMessage, LogSink};
use crate::model_description::{ModelDescription, ScalarVariable, VarType};
use crate::types::*;
use crate::value::Value;
use std::ffi::{CStr, CString};
use std::path::Path;
use std::sync::Arc;

/// Errors of the typed API.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FmiError {
    /// The FMU answered with a status other than `fmi2OK`.
    #[error("{function} returned {status}")]
    Call {
        /// The function called.
        function: &'static str,
        /// Its status.
        status: Status,
    },
    /// The model description has no such variable.
    #[error("no variable named {0:?}")]
    UnknownVariable(String),
    /// The variable exists with another type.
    #[error("variable {name:?} is {actual:?}, not {expected:?}")]
    WrongType {
        /// The variable.
        name: String,
        /// Its declared type.
        actual: VarType,
        /// The type asked for.
        expected: VarType,
    },
    /// A string argument holds a NUL byte.
    #[error("string argument contains a NUL byte")]
    Nul,
    /// The FMU returned `fmi2OK` but a NULL pointer where it must give data.
    #[error("{0} returned fmi2OK with a NULL result")]
    NullResult(&'static str),
}

impl FmiError {
    /// The FMU's status, when the error came from a call.
    pub fn status(&self) -> Option<Status> {
        match self {
            FmiError::Call { status, .. } => Some(*status),
            _ => None,
        }
    }
}

fn check(function: &'static str, raw: RawStatus) -> Result<(), FmiError> {
    match Status::from_raw(raw) {
        Status::Ok => Ok(()),
        status => Err(FmiError::Call { function, status }),
    }
}

/// An unpacked FMU whose library is loaded and bound.
#[derive(Debug)]
pub struct LoadedFmu {
    /// Where and what it is.
    pub unpacked: UnpackedFmu,
    /// Its shared library.
    pub library: Library,
}

/// Which callbacks `fmi2Instantiate` gets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Callbacks {
    /// The recording logger, with this instance's sink as component environment.
    Recording,
    /// The recording logger with a NULL component environment, as fmpy passes it.
    /// Messages land in [`logging::orphan_messages`].
    NullEnvironment,
    /// A NULL `functions` pointer (a misuse).
    NullPointer,
}

/// Every argument of `fmi2Instantiate`.
#[derive(Debug, Clone)]
pub struct InstantiateOptions {
    /// `instanceName`.
    pub name: String,
    /// `fmuType`.
    pub fmu_type: FmuType,
    /// `fmuGUID`; `None` uses the one from modelDescription.xml.
    pub guid: Option<String>,
    /// `fmuResourceLocation`; `None` passes a NULL pointer.
    pub resource_uri: Option<String>,
    /// The callback struct.
    pub callbacks: Callbacks,
    /// `visible`.
    pub visible: bool,
    /// `loggingOn`.
    pub logging_on: bool,
}

/// `fmi2Instantiate` returned NULL; `logs` holds what the FMU logged on the way.
#[derive(Debug, Clone, thiserror::Error)]
#[error("fmi2Instantiate returned NULL; log: {logs:?}")]
pub struct InstantiateFailed {
    /// The messages logged during the failed call.
    pub logs: Vec<LogMessage>,
}

impl LoadedFmu {
    /// Loads the library of an unpacked FMU.
    pub fn load(unpacked: UnpackedFmu) -> Result<Arc<LoadedFmu>, LoadError> {
        let library = Library::load(&unpacked.library)?;
        Ok(Arc::new(LoadedFmu { unpacked, library }))
    }

    /// Its model description.
    pub fn description(&self) -> &ModelDescription {
        &self.unpacked.description
    }

    /// The `file:` URI of `resources/`, with or without a trailing slash.
    pub fn resource_uri(&self, trailing_slash: bool) -> String {
        file_uri(&self.unpacked.resources, trailing_slash)
    }

    /// Options for a co-simulation instance as fmpy makes it: own GUID, resource URI
    /// without trailing slash, not visible, logging on, recording logger.
    pub fn options(&self, name: &str) -> InstantiateOptions {
        InstantiateOptions {
            name: name.to_owned(),
            fmu_type: FMI2_CO_SIMULATION,
            guid: None,
            resource_uri: Some(self.resource_uri(false)),
            callbacks: Callbacks::Recording,
            visible: false,
            logging_on: true,
        }
    }

    /// Instantiates with [`LoadedFmu::options`].
    pub fn instantiate(self: &Arc<Self>, name: &str) -> Result<Instance, InstantiateFailed> {
        self.instantiate_with(&self.options(name))
    }

    /// Calls `fmi2Instantiate` with exactly these arguments.
    pub fn instantiate_with(
        self: &Arc<Self>,
        opts: &InstantiateOptions,
    ) -> Result<Instance, InstantiateFailed> {
        let sink = LogSink::new();
        let callbacks = Box::new(logging::callbacks(match opts.callbacks {
            Callbacks::Recording => Some(&sink),
            _ => None,
        }));
        let name = CString::new(opts.name.as_str()).expect("instance name without NUL");
        let guid = CString::new(opts.guid.as_deref().unwrap_or(&self.description().guid))
            .expect("GUID without NUL");
        let resources = opts
            .resource_uri
            .as_deref()
            .map(|u| CString::new(u).expect("URI without NUL"));
        let functions: *const CallbackFunctions = match opts.callbacks {
            Callbacks::NullPointer => std::ptr::null(),
            _ => &*callbacks,
        };
        // SAFETY: all strings are NUL-terminated and outlive the call; `functions` is NULL
        // or points to a boxed struct kept alive (with its sink) inside the `Instance`.
        let component = unsafe {
            (self.library.api().instantiate)(
                name.as_ptr(),
                opts.fmu_type,
                guid.as_ptr(),
                resources.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                functions,
                opts.visible as Boolean,
                opts.logging_on as Boolean,
            )
        };
        if component.is_null() {
            return Err(InstantiateFailed { logs: sink.take() });
        }
        Ok(Instance {
            fmu: Arc::clone(self),
            component,
            _callbacks: callbacks,
            sink,
            _name: name,
            freed: false,
        })
    }
}

/// A `file:` URI for a directory, the form masters pass as `fmuResourceLocation`.
pub fn file_uri(dir: &Path, trailing_slash: bool) -> String {
    let absolute = std::path::absolute(dir).unwrap_or_else(|_| dir.to_owned());
    let url = if trailing_slash {
        url::Url::from_directory_path(&absolute)
    } else {
        url::Url::from_file_path(&absolute)
    };
    let mut text = url
        .map(String::from)
        .unwrap_or_else(|()| format!("file://{}", absolute.display()));
    if !trailing_slash {
        while text.ends_with('/') && !text.ends_with(":///") {
            text.pop();
        }
    }
    text
}

/// One live FMU instance (`fmi2Component`), freed on drop.
pub struct Instance {
    fmu: Arc<LoadedFmu>,
    component: Component,
    // The FMU may keep pointers to these until fmi2FreeInstance returns.
    _callbacks: Box<CallbackFunctions>,
    sink: Arc<LogSink>,
    _name: CString,
    freed: bool,
}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("model", &self.fmu.description().model_name)
            .field("component", &self.component)
            .finish()
    }
}

/// An `fmi2FMUstate` owned by the instance that made it; freed on drop.
pub struct FmuState<'a> {
    instance: &'a Instance,
    ptr: FmuStatePtr,
}

impl FmuState<'_> {
    /// The raw pointer (for misuse tests).
    pub fn as_ptr(&self) -> FmuStatePtr {
        self.ptr
    }
}

impl Drop for FmuState<'_> {
    fn drop(&mut self) {
        if !self.ptr.is_null() {
            // SAFETY: `ptr` came from this instance's GetFMUstate/DeSerializeFMUstate and has
            // not been freed; the instance is alive because of the borrow.
            unsafe { (self.instance.api().free_fmu_state)(self.instance.component, &mut self.ptr) };
        }
    }
}

impl Instance {
    /// The bound functions of this instance's library.
    pub fn api(&self) -> &Api {
        self.fmu.library.api()
    }

    /// The raw `fmi2Component`, for calls the typed API does not offer.
    pub fn component(&self) -> Component {
        self.component
    }

    /// The FMU this instance belongs to.
    pub fn fmu(&self) -> &Arc<LoadedFmu> {
        &self.fmu
    }

    /// Every message logged to this instance's sink so far.
    pub fn logs(&self) -> Vec<LogMessage> {
        self.sink.messages()
    }

    /// Removes and returns the messages logged so far.
    pub fn take_logs(&self) -> Vec<LogMessage> {
        self.sink.take()
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, FmiError> {
        self.fmu
            .description()
            .variable(name)
            .ok_or_else(|| FmiError::UnknownVariable(name.to_owned()))
    }

    fn typed_vr(&self, name: &str, expected: VarType) -> Result<ValueReference, FmiError> {
        let var = self.variable(name)?;
        let compatible = var.var_type == expected
            || (expected == VarType::Integer && var.var_type == VarType::Enumeration);
        if !compatible {
            return Err(FmiError::WrongType {
                name: name.to_owned(),
                actual: var.var_type,
                expected,
            });
        }
        Ok(var.value_reference)
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Status {
        let owned: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c).expect("category without NUL"))
            .collect();
        let ptrs: Vec<FmiString> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: `ptrs` holds `ptrs.len()` valid C strings that outlive the call.
        Status::from_raw(unsafe {
            (self.api().set_debug_logging)(self.component, on as Boolean, ptrs.len(), ptrs.as_ptr())
        })
    }

    /// `fmi2SetupExperiment`.
    pub fn setup(&self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        // SAFETY: plain values on a live component.
        Status::from_raw(unsafe {
            (self.api().setup_experiment)(
                self.component,
                tolerance.is_some() as Boolean,
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as Boolean,
                stop.unwrap_or(0.0),
            )
        })
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_init(&self) -> Status {
        // SAFETY: live component.
        Status::from_raw(unsafe { (self.api().enter_initialization_mode)(self.component) })
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_init(&self) -> Status {
        // SAFETY: live component.
        Status::from_raw(unsafe { (self.api().exit_initialization_mode)(self.component) })
    }

    /// Enter and then exit initialization mode; stops at the first non-OK status.
    pub fn init(&self) -> Status {
        match self.enter_init() {
            Status::Ok => self.exit_init(),
            other => other,
        }
    }

    /// `fmi2DoStep` with `noSetFMUStatePriorToCurrentPoint = true`, as fmpy calls it.
    pub fn step(&self, t: f64, h: f64) -> Status {
        self.step_with(t, h, true)
    }

    /// `fmi2DoStep`.
    pub fn step_with(&self, t: f64, h: f64, no_set_prior: bool) -> Status {
        // SAFETY: plain values on a live component.
        Status::from_raw(unsafe {
            (self.api().do_step)(self.component, t, h, no_set_prior as Boolean)
        })
    }

    /// `fmi2CancelStep`.
    pub fn cancel_step(&self) -> Status {
        // SAFETY: live component.
        Status::from_raw(unsafe { (self.api().cancel_step)(self.component) })
    }

    /// `fmi2Terminate`.
    pub fn terminate(&self) -> Status {
        // SAFETY: live component.
        Status::from_raw(unsafe { (self.api().terminate)(self.component) })
    }

    /// `fmi2Reset`.
    pub fn reset(&self) -> Status {
        // SAFETY: live component.
        Status::from_raw(unsafe { (self.api().reset)(self.component) })
    }

    /// `fmi2GetReal` by value references.
    pub fn get_reals(&self, vrs: &[ValueReference]) -> Result<Vec<f64>, FmiError> {
        let mut out = vec![0.0; vrs.len()];
        // SAFETY: `vrs` and `out` both hold `vrs.len()` elements.
        let raw = unsafe {
            (self.api().get_real)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        check("fmi2GetReal", raw).map(|()| out)
    }

    /// `fmi2GetInteger` by value references.
    pub fn get_integers(&self, vrs: &[ValueReference]) -> Result<Vec<i32>, FmiError> {
        let mut out = vec![0; vrs.len()];
        // SAFETY: `vrs` and `out` both hold `vrs.len()` elements.
        let raw = unsafe {
            (self.api().get_integer)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        check("fmi2GetInteger", raw).map(|()| out)
    }

    /// `fmi2GetBoolean` by value references (any non-zero `fmi2Boolean` is true).
    pub fn get_booleans(&self, vrs: &[ValueReference]) -> Result<Vec<bool>, FmiError> {
        let mut out: Vec<Boolean> = vec![0; vrs.len()];
        // SAFETY: `vrs` and `out` both hold `vrs.len()` elements.
        let raw = unsafe {
            (self.api().get_boolean)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        check("fmi2GetBoolean", raw).map(|()| out.into_iter().map(|b| b != 0).collect())
    }

    /// `fmi2GetString` by value references, copied out at once (the FMU's buffers are
    /// only valid until its next call).
    pub fn get_strings(&self, vrs: &[ValueReference]) -> Result<Vec<String>, FmiError> {
        let mut out: Vec<FmiString> = vec![std::ptr::null(); vrs.len()];
        // SAFETY: `vrs` and `out` both hold `vrs.len()` elements.
        let raw = unsafe {
            (self.api().get_string)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        check("fmi2GetString", raw)?;
        out.into_iter()
            .map(|p| {
                if p.is_null() {
                    return Err(FmiError::NullResult("fmi2GetString"));
                }
                // SAFETY: after fmi2OK each pointer is a NUL-terminated string valid until
                // the next call on this instance; it is copied before returning.
                Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
            })
            .collect()
    }

    /// `fmi2SetReal` by value references.
    pub fn set_reals(&self, vrs: &[ValueReference], values: &[f64]) -> Result<(), FmiError> {
        assert_eq!(vrs.len(), values.len(), "one value per reference");
        // SAFETY: both arrays hold `vrs.len()` elements.
        check("fmi2SetReal", unsafe {
            (self.api().set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    /// `fmi2SetInteger` by value references.
    pub fn set_integers(&self, vrs: &[ValueReference], values: &[i32]) -> Result<(), FmiError> {
        assert_eq!(vrs.len(), values.len(), "one value per reference");
        // SAFETY: both arrays hold `vrs.len()` elements.
        check("fmi2SetInteger", unsafe {
            (self.api().set_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    /// `fmi2SetBoolean` by value references.
    pub fn set_booleans(&self, vrs: &[ValueReference], values: &[bool]) -> Result<(), FmiError> {
        assert_eq!(vrs.len(), values.len(), "one value per reference");
        let raw: Vec<Boolean> = values.iter().map(|&b| b as Boolean).collect();
        // SAFETY: both arrays hold `vrs.len()` elements.
        check("fmi2SetBoolean", unsafe {
            (self.api().set_boolean)(self.component, vrs.as_ptr(), vrs.len(), raw.as_ptr())
        })
    }

    /// `fmi2SetString` by value references.
    pub fn set_strings(&self, vrs: &[ValueReference], values: &[&str]) -> Result<(), FmiError> {
        assert_eq!(vrs.len(), values.len(), "one value per reference");
        let owned = values
            .iter()
            .map(|s| CString::new(*s).map_err(|_| FmiError::Nul))
            .collect::<Result<Vec<_>, _>>()?;
        let ptrs: Vec<FmiString> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: both arrays hold `vrs.len()` elements; the strings outlive the call.
        check("fmi2SetString", unsafe {
            (self.api().set_string)(self.component, vrs.as_ptr(), vrs.len(), ptrs.as_ptr())
        })
    }

    /// The Real called `name`.
    pub fn get_real(&self, name: &str) -> Result<f64, FmiError> {
        let vr = self.typed_vr(name, VarType::Real)?;
        Ok(self.get_reals(&[vr])?[0])
    }

    /// The Integer (or Enumeration) called `name`.
    pub fn get_integer(&self, name: &str) -> Result<i32, FmiError> {
        let vr = self.typed_vr(name, VarType::Integer)?;
        Ok(self.get_integers(&[vr])?[0])
    }

    /// The Boolean called `name`.
    pub fn get_boolean(&self, name: &str) -> Result<bool, FmiError> {
        let vr = self.typed_vr(name, VarType::Boolean)?;
        Ok(self.get_booleans(&[vr])?[0])
    }

    /// The String called `name`.
    pub fn get_string(&self, name: &str) -> Result<String, FmiError> {
        let vr = self.typed_vr(name, VarType::String)?;
        Ok(self.get_strings(&[vr])?.remove(0))
    }

    /// Sets the Real called `name`.
    pub fn set_real(&self, name: &str, value: f64) -> Result<(), FmiError> {
        let vr = self.typed_vr(name, VarType::Real)?;
        self.set_reals(&[vr], &[value])
    }

    /// Sets the Integer called `name`.
    pub fn set_integer(&self, name: &str, value: i32) -> Result<(), FmiError> {
        let vr = self.typed_vr(name, VarType::Integer)?;
        self.set_integers(&[vr], &[value])
    }

    /// Sets the Boolean called `name`.
    pub fn set_boolean(&self, name: &str, value: bool) -> Result<(), FmiError> {
        let vr = self.typed_vr(name, VarType::Boolean)?;
        self.set_booleans(&[vr], &[value])
    }

    /// Sets the String called `name`.
    pub fn set_string(&self, name: &str, value: &str) -> Result<(), FmiError> {
        let vr = self.typed_vr(name, VarType::String)?;
        self.set_strings(&[vr], &[value])
    }

    /// Reads `name` with the getter of its declared type.
    pub fn get(&self, name: &str) -> Result<Value, FmiError> {
        let var = self.variable(name)?;
        let vr = var.value_reference;
        Ok(match var.var_type {
            VarType::Real => Value::Real(self.get_reals(&[vr])?[0]),
            VarType::Integer | VarType::Enumeration => Value::Integer(self.get_integers(&[vr])?[0]),
            VarType::Boolean => Value::Boolean(self.get_booleans(&[vr])?[0]),
            VarType::String => Value::String(self.get_strings(&[vr])?.remove(0)),
        })
    }

    /// Writes `value` to `name` with the setter of the value's type.
    pub fn set(&self, name: &str, value: &Value) -> Result<(), FmiError> {
        match value {
            Value::Real(v) => self.set_real(name, *v),
            Value::Integer(v) => self.set_integer(name, *v),
            Value::Boolean(v) => self.set_boolean(name, *v),
            Value::String(v) => self.set_string(name, v),
        }
    }

    /// Every output variable, in declaration order.
    pub fn outputs(&self) -> Result<Vec<(String, Value)>, FmiError> {
        let names: Vec<String> = self
            .fmu
            .description()
            .with_causality("output")
            .map(|v| v.name.clone())
            .collect();
        names
            .into_iter()
            .map(|n| self.get(&n).map(|v| (n, v)))
            .collect()
    }

    /// `fmi2GetFMUstate`.
    pub fn get_state(&self) -> Result<FmuState<'_>, FmiError> {
        let mut ptr: FmuStatePtr = std::ptr::null_mut();
        // SAFETY: `ptr` is a valid out-pointer; NULL asks the FMU for a new state.
        check("fmi2GetFMUstate", unsafe {
            (self.api().get_fmu_state)(self.component, &mut ptr)
        })?;
        if ptr.is_null() {
            return Err(FmiError::NullResult("fmi2GetFMUstate"));
        }
        Ok(FmuState {
            instance: self,
            ptr,
        })
    }

    /// `fmi2GetFMUstate` into an existing state (the FMU overwrites it in place).
    pub fn update_state(&self, state: &mut FmuState<'_>) -> Result<(), FmiError> {
        // SAFETY: `state.ptr` is a live state of this instance.
        check("fmi2GetFMUstate", unsafe {
            (self.api().get_fmu_state)(self.component, &mut state.ptr)
        })
    }

    /// `fmi2SetFMUstate`.
    pub fn set_state(&self, state: &FmuState<'_>) -> Result<(), FmiError> {
        // SAFETY: `state.ptr` is a live state made by this FMU.
        check("fmi2SetFMUstate", unsafe {
            (self.api().set_fmu_state)(self.component, state.ptr)
        })
    }

    /// `fmi2SerializedFMUstateSize` then `fmi2SerializeFMUstate`.
    pub fn serialize(&self, state: &FmuState<'_>) -> Result<Vec<u8>, FmiError> {
        let mut size = 0usize;
        // SAFETY: `state.ptr` is live and `size` is a valid out-pointer.
        check("fmi2SerializedFMUstateSize", unsafe {
            (self.api().serialized_fmu_state_size)(self.component, state.ptr, &mut size)
        })?;
        let mut bytes = vec![0u8; size];
        // SAFETY: `bytes` has exactly the `size` bytes the FMU asked for.
        check("fmi2SerializeFMUstate", unsafe {
            (self.api().serialize_fmu_state)(
                self.component,
                state.ptr,
                bytes.as_mut_ptr() as *mut Byte,
                size,
            )
        })?;
        Ok(bytes)
    }

    /// `fmi2DeSerializeFMUstate` into a new state.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<FmuState<'_>, FmiError> {
        let mut ptr: FmuStatePtr = std::ptr::null_mut();
        // SAFETY: `bytes` is readable for its length; `ptr` is a valid out-pointer.
        let raw = unsafe {
            (self.api().de_serialize_fmu_state)(
                self.component,
                bytes.as_ptr() as *const Byte,
                bytes.len(),
                &mut ptr,
            )
        };
        let state = FmuState {
            instance: self,
            ptr,
        };
        check("fmi2DeSerializeFMUstate", raw)?;
        if state.ptr.is_null() {
            return Err(FmiError::NullResult("fmi2DeSerializeFMUstate"));
        }
        Ok(state)
    }

    /// `fmi2GetStatus`.
    pub fn get_status(&self, kind: StatusKind) -> Result<Status, FmiError> {
        let mut value: RawStatus = -1;
        // SAFETY: valid out-pointer.
        check("fmi2GetStatus", unsafe {
            (self.api().get_status)(self.component, kind, &mut value)
        })?;
        Ok(Status::from_raw(value))
    }

    /// `fmi2GetRealStatus`.
    pub fn get_real_status(&self, kind: StatusKind) -> Result<f64, FmiError> {
        let mut value = f64::NAN;
        // SAFETY: valid out-pointer.
        check("fmi2GetRealStatus", unsafe {
            (self.api().get_real_status)(self.component, kind, &mut value)
        })?;
        Ok(value)
    }

    /// `fmi2GetIntegerStatus`.
    pub fn get_integer_status(&self, kind: StatusKind) -> Result<i32, FmiError> {
        let mut value = -1;
        // SAFETY: valid out-pointer.
        check("fmi2GetIntegerStatus", unsafe {
            (self.api().get_integer_status)(self.component, kind, &mut value)
        })?;
        Ok(value)
    }

    /// `fmi2GetBooleanStatus`.
    pub fn get_boolean_status(&self, kind: StatusKind) -> Result<bool, FmiError> {
        let mut value: Boolean = -1;
        // SAFETY: valid out-pointer.
        check("fmi2GetBooleanStatus", unsafe {
            (self.api().get_boolean_status)(self.component, kind, &mut value)
        })?;
        Ok(value != 0)
    }

    /// `fmi2GetStringStatus`.
    pub fn get_string_status(&self, kind: StatusKind) -> Result<String, FmiError> {
        let mut value: FmiString = std::ptr::null();
        // SAFETY: valid out-pointer.
        check("fmi2GetStringStatus", unsafe {
            (self.api().get_string_status)(self.component, kind, &mut value)
        })?;
        if value.is_null() {
            return Err(FmiError::NullResult("fmi2GetStringStatus"));
        }
        // SAFETY: after fmi2OK a NUL-terminated string valid until the next call.
        Ok(unsafe { CStr::from_ptr(value) }
            .to_string_lossy()
            .into_owned())
    }

    /// `fmi2FreeInstance`, consuming the instance.
    pub fn free(mut self) {
        self.free_now();
    }

    fn free_now(&mut self) {
        if !self.freed {
            self.freed = true;
            // SAFETY: the component is live and freed exactly once; the callbacks and sink
            // it may use stay alive until this call has returned.
            unsafe { (self.api().free_instance)(self.component) };
        }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        self.free_now();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris_with_and_without_trailing_slash() {
        let dir = Path::new("/tmp/some dir/resources");
        assert_eq!(file_uri(dir, false), "file:///tmp/some%20dir/resources");
        assert_eq!(file_uri(dir, true), "file:///tmp/some%20dir/resources/");
    }
}
