//! Test support: an FMI 2.0 co-simulation host for the exported C ABI, on `libloading`.
//!
//! It unpacks a `.fmu`, reads modelDescription.xml, binds all 34 `fmi2*` functions by
//! name and drives instances through a typed API, recording every logged message so
//! tests can assert the reason an FMU gives for refusing a call.
//!
//! ```no_run
//! use integration_tests::{archive, instance::LoadedFmu};
//! let unpacked = archive::unpack("Robot.fmu".as_ref(), "/tmp/robot".as_ref()).unwrap();
//! let fmu = LoadedFmu::load(unpacked).unwrap();
//! let robot = fmu.instantiate("robot").unwrap();
//! robot.setup(None, 0.0, Some(10.0));
//! robot.init();
//! robot.step(0.0, 0.05);
//! println!("x = {}", robot.get_real("x").unwrap());
//! ```

pub mod archive;
pub mod instance;
pub mod library;
pub mod logging;
pub mod model_description;
pub mod sequences;
pub mod types;
pub mod value;
pub mod workspace;

pub use instance::{Callbacks, FmiError, FmuState, Instance, InstantiateOptions, LoadedFmu};
pub use logging::LogMessage;
pub use types::Status;
pub use value::Value;
