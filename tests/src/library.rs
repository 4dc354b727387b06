//! Loads an FMU's shared library and binds the 34 FMI 2.0 co-simulation functions by name.

use crate::types::*;
use std::ffi::c_void;
use std::path::{Path, PathBuf};

/// The signatures of fmi2FunctionTypes.h, one alias per function.
pub mod sig {
    use super::*;
    /// `fmi2GetTypesPlatform`, `fmi2GetVersion`.
    pub type GetText = unsafe extern "C" fn() -> FmiString;
    /// `fmi2SetDebugLogging`.
    pub type SetDebugLogging =
        unsafe extern "C" fn(Component, Boolean, usize, *const FmiString) -> RawStatus;
    /// `fmi2Instantiate`.
    pub type Instantiate = unsafe extern "C" fn(
        FmiString,
        FmuType,
        FmiString,
        FmiString,
        *const CallbackFunctions,
        Boolean,
        Boolean,
    ) -> Component;
    /// `fmi2FreeInstance`.
    pub type FreeInstance = unsafe extern "C" fn(Component);
    /// `fmi2SetupExperiment`.
    pub type SetupExperiment =
        unsafe extern "C" fn(Component, Boolean, Real, Real, Boolean, Real) -> RawStatus;
    /// Enter/ExitInitializationMode, Terminate, Reset, CancelStep.
    pub type Lifecycle = unsafe extern "C" fn(Component) -> RawStatus;
    /// `fmi2GetReal`.
    pub type GetReal =
        unsafe extern "C" fn(Component, *const ValueReference, usize, *mut Real) -> RawStatus;
    /// `fmi2GetInteger`.
    pub type GetInteger =
        unsafe extern "C" fn(Component, *const ValueReference, usize, *mut Integer) -> RawStatus;
    /// `fmi2GetBoolean`.
    pub type GetBoolean =
        unsafe extern "C" fn(Component, *const ValueReference, usize, *mut Boolean) -> RawStatus;
    /// `fmi2GetString`.
    pub type GetString =
        unsafe extern "C" fn(Component, *const ValueReference, usize, *mut FmiString) -> RawStatus;
    /// `fmi2SetReal`.
    pub type SetReal =
        unsafe extern "C" fn(Component, *const ValueReference, usize, *const Real) -> RawStatus;
    /// `fmi2SetInteger`.
    pub type SetInteger =
        unsafe extern "C" fn(Component, *const ValueReference, usize, *const Integer) -> RawStatus;
    /// `fmi2SetBoolean`.
    pub type SetBoolean =
        unsafe extern "C" fn(Component, *const ValueReference, usize, *const Boolean) -> RawStatus;
    /// `fmi2SetString`.
    pub type SetString = unsafe extern "C" fn(
        Component,
        *const ValueReference,
        usize,
        *const FmiString,
    ) -> RawStatus;
    /// `fmi2GetFMUstate`.
    pub type GetFmuState = unsafe extern "C" fn(Component, *mut FmuStatePtr) -> RawStatus;
    /// `fmi2SetFMUstate`.
    pub type SetFmuState = unsafe extern "C" fn(Component, FmuStatePtr) -> RawStatus;
    /// `fmi2FreeFMUstate`.
    pub type FreeFmuState = unsafe extern "C" fn(Component, *mut FmuStatePtr) -> RawStatus;
    /// `fmi2SerializedFMUstateSize`.
    pub type SerializedSize = unsafe extern "C" fn(Component, FmuStatePtr, *mut usize) -> RawStatus;
    /// `fmi2SerializeFMUstate`.
    pub type Serialize =
        unsafe extern "C" fn(Component, FmuStatePtr, *mut Byte, usize) -> RawStatus;
    /// `fmi2DeSerializeFMUstate`.
    pub type DeSerialize =
        unsafe extern "C" fn(Component, *const Byte, usize, *mut FmuStatePtr) -> RawStatus;
    /// `fmi2GetDirectionalDerivative`.
    pub type GetDirectionalDerivative = unsafe extern "C" fn(
        Component,
        *const ValueReference,
        usize,
        *const ValueReference,
        usize,
        *const Real,
        *mut Real,
    ) -> RawStatus;
    /// `fmi2SetRealInputDerivatives`.
    pub type SetRealInputDerivatives = unsafe extern "C" fn(
        Component,
        *const ValueReference,
        usize,
        *const Integer,
        *const Real,
    ) -> RawStatus;
    /// `fmi2GetRealOutputDerivatives`.
    pub type GetRealOutputDerivatives = unsafe extern "C" fn(
        Component,
        *const ValueReference,
        usize,
        *const Integer,
        *mut Real,
    ) -> RawStatus;
    /// `fmi2DoStep`.
    pub type DoStep = unsafe extern "C" fn(Component, Real, Real, Boolean) -> RawStatus;
    /// `fmi2GetStatus`.
    pub type GetStatus = unsafe extern "C" fn(Component, StatusKind, *mut RawStatus) -> RawStatus;
    /// `fmi2GetRealStatus`.
    pub type GetRealStatus = unsafe extern "C" fn(Component, StatusKind, *mut Real) -> RawStatus;
    /// `fmi2GetIntegerStatus`.
    pub type GetIntegerStatus =
        unsafe extern "C" fn(Component, StatusKind, *mut Integer) -> RawStatus;
    /// `fmi2GetBooleanStatus`.
    pub type GetBooleanStatus =
        unsafe extern "C" fn(Component, StatusKind, *mut Boolean) -> RawStatus;
    /// `fmi2GetStringStatus`.
    pub type GetStringStatus =
        unsafe extern "C" fn(Component, StatusKind, *mut FmiString) -> RawStatus;
}

/// Errors loading an FMU library.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// dlopen failed.
    #[error("cannot load {path}: {source}")]
    Open {
        /// The library.
        path: PathBuf,
        /// The loader's error.
        source: libloading::Error,
    },
    /// Some required symbols are not exported.
    #[error("{path} does not export: {}", missing.join(", "))]
    MissingSymbols {
        /// The library.
        path: PathBuf,
        /// The missing `fmi2*` names.
        missing: Vec<&'static str>,
    },
}

macro_rules! fmi2_api {
    ($($field:ident : $ty:ty = $sym:literal),* $(,)?) => {
        /// All 34 functions a co-simulation master binds, as raw function pointers.
        ///
        /// The pointers stay valid while the [`Library`] that produced them is alive.
        #[derive(Clone, Copy)]
        pub struct Api {
            $(
                #[doc = concat!("`", $sym, "`.")]
                pub $field: $ty,
            )*
        }

        /// The exported names this host binds, in the standard's order.
        pub const SYMBOLS: &[&str] = &[$($sym),*];

        impl Api {
            fn bind(lib: &libloading::Library, path: &Path) -> Result<Api, LoadError> {
                let mut missing = Vec::new();
                $(
                    // SAFETY: the symbol is declared with the exact signature of the FMI 2.0
                    // header; the pointer is copied out and only used while `lib` lives.
                    let $field: Option<$ty> = unsafe {
                        lib.get::<$ty>(concat!($sym, "\0").as_bytes()).ok().map(|s| *s)
                    };
                    if $field.is_none() {
                        missing.push($sym);
                    }
                )*
                if !missing.is_empty() {
                    return Err(LoadError::MissingSymbols { path: path.to_owned(), missing });
                }
                Ok(Api { $($field: $field.expect("checked above")),* })
            }
        }
    };
}

fmi2_api! {
    get_types_platform: sig::GetText = "fmi2GetTypesPlatform",
    get_version: sig::GetText = "fmi2GetVersion",
    set_debug_logging: sig::SetDebugLogging = "fmi2SetDebugLogging",
    instantiate: sig::Instantiate = "fmi2Instantiate",
    free_instance: sig::FreeInstance = "fmi2FreeInstance",
    setup_experiment: sig::SetupExperiment = "fmi2SetupExperiment",
    enter_initialization_mode: sig::Lifecycle = "fmi2EnterInitializationMode",
    exit_initialization_mode: sig::Lifecycle = "fmi2ExitInitializationMode",
    terminate: sig::Lifecycle = "fmi2Terminate",
    reset: sig::Lifecycle = "fmi2Reset",
    get_real: sig::GetReal = "fmi2GetReal",
    get_integer: sig::GetInteger = "fmi2GetInteger",
    get_boolean: sig::GetBoolean = "fmi2GetBoolean",
    get_string: sig::GetString = "fmi2GetString",
    set_real: sig::SetReal = "fmi2SetReal",
    set_integer: sig::SetInteger = "fmi2SetInteger",
    set_boolean: sig::SetBoolean = "fmi2SetBoolean",
    set_string: sig::SetString = "fmi2SetString",
    get_fmu_state: sig::GetFmuState = "fmi2GetFMUstate",
    set_fmu_state: sig::SetFmuState = "fmi2SetFMUstate",
    free_fmu_state: sig::FreeFmuState = "fmi2FreeFMUstate",
    serialized_fmu_state_size: sig::SerializedSize = "fmi2SerializedFMUstateSize",
    serialize_fmu_state: sig::Serialize = "fmi2SerializeFMUstate",
    de_serialize_fmu_state: sig::DeSerialize = "fmi2DeSerializeFMUstate",
    get_directional_derivative: sig::GetDirectionalDerivative = "fmi2GetDirectionalDerivative",
    set_real_input_derivatives: sig::SetRealInputDerivatives = "fmi2SetRealInputDerivatives",
    get_real_output_derivatives: sig::GetRealOutputDerivatives = "fmi2GetRealOutputDerivatives",
    do_step: sig::DoStep = "fmi2DoStep",
    cancel_step: sig::Lifecycle = "fmi2CancelStep",
    get_status: sig::GetStatus = "fmi2GetStatus",
    get_real_status: sig::GetRealStatus = "fmi2GetRealStatus",
    get_integer_status: sig::GetIntegerStatus = "fmi2GetIntegerStatus",
    get_boolean_status: sig::GetBooleanStatus = "fmi2GetBooleanStatus",
    get_string_status: sig::GetStringStatus = "fmi2GetStringStatus",
}

/// A loaded FMU library with its bound functions.
pub struct Library {
    api: Api,
    path: PathBuf,
    // Dropped last: unloading invalidates every pointer in `api`.
    _lib: libloading::Library,
}

impl std::fmt::Debug for Library {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Library").field("path", &self.path).finish()
    }
}

impl Library {
    /// Loads `path` and binds all 34 functions, naming every missing one on failure.
    pub fn load(path: &Path) -> Result<Library, LoadError> {
        // SAFETY: loading runs the library's initialisers. An FMU is trusted code in the
        // master's process by the FMI design; this is exactly what every master does.
        let lib = unsafe { libloading::Library::new(path) }.map_err(|source| LoadError::Open {
            path: path.to_owned(),
            source,
        })?;
        let api = Api::bind(&lib, path)?;
        Ok(Library {
            api,
            path: path.to_owned(),
            _lib: lib,
        })
    }

    /// The bound functions. Calling them is up to the caller's `unsafe`.
    pub fn api(&self) -> &Api {
        &self.api
    }

    /// The file that was loaded.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// `fmi2GetVersion()`, copied out.
    pub fn version(&self) -> Option<String> {
        // SAFETY: takes no arguments; returns NULL or a static NUL-terminated string.
        let ptr = unsafe { (self.api.get_version)() };
        static_text(ptr)
    }

    /// `fmi2GetTypesPlatform()`, copied out.
    pub fn types_platform(&self) -> Option<String> {
        // SAFETY: takes no arguments; returns NULL or a static NUL-terminated string.
        let ptr = unsafe { (self.api.get_types_platform)() };
        static_text(ptr)
    }
}

fn static_text(ptr: FmiString) -> Option<String> {
    if ptr.is_null() {
        return None;
    }
    // SAFETY: the standard requires a static NUL-terminated string here.
    Some(
        unsafe { std::ffi::CStr::from_ptr(ptr) }
            .to_string_lossy()
            .into_owned(),
    )
}

/// A NULL pointer of the component type, for misuse tests.
pub fn null_component() -> Component {
    std::ptr::null_mut::<c_void>()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn binds_thirty_four_distinct_symbols() {
        assert_eq!(SYMBOLS.len(), 34);
        let mut sorted = SYMBOLS.to_vec();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), 34);
        assert!(SYMBOLS.iter().all(|s| s.starts_with("fmi2")));
    }

    #[test]
    fn loading_a_library_without_fmi_symbols_names_them_all() {
        // libm is a real shared library that exports none of the fmi2 functions.
        let err = Library::load(Path::new("libm.so.6")).unwrap_err();
        match err {
            LoadError::MissingSymbols { missing, .. } => assert_eq!(missing.len(), 34),
            other => panic!("unexpected {other}"),
        }
        assert!(matches!(
            Library::load(Path::new("/nonexistent/x.so")),
            Err(LoadError::Open { .. })
        ));
    }
}
