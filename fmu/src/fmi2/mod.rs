//! The FMI 2.0 co-simulation C ABI, written once for every model: C types,
//! state machine, logger, resource URIs, the instance and the 34 exports.

pub mod exports;
pub mod instance;
pub mod logger;
pub mod resource;
pub mod state;
pub mod types;
