//! Running scenarios: a [`scenario`] file, the run loop ([`sim`]) with the robots it
//! steps ([`fleet`]) and their formation ([`formation`]), the run's [`metrics`] and
//! its [`output`] (SVG figure, CSV time series).

pub mod fleet;
pub mod formation;
pub mod metrics;
pub mod output;
pub mod scenario;
pub mod sim;
