//! The sensor-memory parameters that the Robot and DistanceSensor tables share
//! (defaults and descriptions), and reading them back into `MemoryParams`.

use crate::meta::types::{Value, Vr};
use crate::model::ModelError;
use crate::values::Values;
use robot::control::memory::MemoryParams;

/// Default of `side_hold` (the robot crate's).
pub fn side_hold() -> Value {
    Value::Real(MemoryParams::default().side_hold)
}

/// Default of `front_hold`.
pub fn front_hold() -> Value {
    Value::Real(MemoryParams::default().front_hold)
}

/// Default of `release`.
pub fn release() -> Value {
    Value::Real(MemoryParams::default().release)
}

/// Description of `side_hold`.
pub const SIDE_HOLD_DOC: &str =
    "Sensor memory: side rays hold their closest reading for this much wheel travel";
/// Description of `front_hold`.
pub const FRONT_HOLD_DOC: &str = "Sensor memory: hold distance of the front ray";
/// Description of `release`.
pub const RELEASE_DOC: &str =
    "Sensor memory: cm of reading regained per cm of travel after the hold";

/// Reads and checks the memory parameters at value references `side`, `front`, `release`.
pub fn memory_params(
    v: &Values,
    side: Vr,
    front: Vr,
    release: Vr,
) -> Result<MemoryParams, ModelError> {
    let p = MemoryParams {
        side_hold: v.real(side),
        front_hold: v.real(front),
        release: v.real(release),
        ..MemoryParams::default()
    };
    p.validate().map_err(|e| ModelError::Error(e.to_string()))?;
    Ok(p)
}
