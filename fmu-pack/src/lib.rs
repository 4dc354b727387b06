//! Packaging of the FMUs served by the `fmu` runtime.
//!
//! The runtime crate (`fmu`) declares every model's variables once; this crate
//! turns those declarations into files: modelDescription.xml ([`model_description`],
//! written with quick-xml), `documentation/index.html` ([`documentation`]), the
//! `.fmu` zip ([`archive`]) and the SSP system ([`ssp`]). The shared library is
//! passed in as bytes, so the caller decides where it comes from.
//!
//! ```
//! let info = fmu::registry::builtin("Kinematics").unwrap();
//! let xml = fmu_pack::model_description::model_description(&info, "Kinematics");
//! assert!(xml.contains("<CoSimulation modelIdentifier=\"Kinematics\""));
//! assert!(xml.contains(&info.guid()));
//! ```

pub mod archive;
pub mod documentation;
pub mod error;
pub mod escape;
pub mod export;
pub mod model_description;
pub mod packed;
pub mod ssp;
pub mod stamp;
mod xml_writer;

pub use archive::{identifier, write_fmu};
pub use error::PackError;
pub use export::export_fcl;
pub use packed::{
    pack_all, pack_all_with, packed_models, packed_models_with, write_packed_fmus,
    write_packed_fmus_with,
};
