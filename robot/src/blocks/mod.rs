//! The paper's signal blocks: the WMR dynamics ([`kinematics`]), the distance
//! sensors ([`sensors`]) and position and direction ([`position`]).

pub mod kinematics;
pub mod position;
pub mod sensors;
