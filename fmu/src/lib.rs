//! FMI 2.0 co-simulation for the wheeled-robot models.
//!
//! One library serves every model: [`fmi2`] is the C ABI (the 34 `fmi2*`
//! exports, the state machine, logging, FMU state), written once; [`models`]
//! holds thin adapters that declare their variables ([`meta`]) and implement
//! [`model::Model`]. The same metadata produces modelDescription.xml
//! ([`xml`]), so the XML cannot drift from the binary.
//!
//! ```
//! let info = fmu::registry::builtin("Kinematics").unwrap();
//! let xml = fmu::xml::model_description(&info, "Kinematics");
//! assert!(xml.contains("<CoSimulation modelIdentifier=\"Kinematics\""));
//! assert!(xml.contains(&info.guid()));
//! ```

pub mod fmi2;
pub mod meta;
pub mod model;
pub mod models;
pub mod package;
pub mod registry;
pub mod ssp;
pub mod values;
pub mod xml;
