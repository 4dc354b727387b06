//! FMI 2.0 co-simulation for the wheeled-robot models: the runtime.
//!
//! One library serves every model: [`fmi2`] is the C ABI (the 34 `fmi2*`
//! exports, the state machine, logging, FMU state), written once; [`models`]
//! holds thin adapters that declare their variables in one table each
//! ([`meta::table`]) and implement [`model::Model`]. The packaging (XML, zip,
//! SSP) is the `fmu-pack` crate, which reads the same metadata, so the XML
//! cannot drift from the binary.
//!
//! ```
//! let info = fmu::registry::builtin("Kinematics").unwrap();
//! assert_eq!(info.by_name("x").unwrap().vr, fmu::models::kinematics::vr::X);
//! assert!(info.guid().starts_with('{'));
//! ```

pub mod fmi2;
pub mod meta;
pub mod model;
pub mod models;
pub mod registry;
pub mod values;
