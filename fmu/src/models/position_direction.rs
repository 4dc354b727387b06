//! `PositionDirection`: distance and bearing error to the target (`robot::blocks::position`).

use crate::meta::{ModelInfo, Value, VarType, Variable};
use crate::model::{Log, Model, ModelError};
use crate::registry::ModelKind;
use crate::values::Values;
use robot::blocks::kinematics::Pose;
use robot::blocks::position::position_direction;

/// Value references.
pub mod vr {
    use crate::meta::Vr;
    /// x, cm.
    pub const X: Vr = 0;
    /// y, cm.
    pub const Y: Vr = 1;
    /// Heading, rad.
    pub const THETA: Vr = 2;
    /// Target x, cm.
    pub const TARGET_X: Vr = 3;
    /// Target y, cm.
    pub const TARGET_Y: Vr = 4;
    /// Distance to the target, cm.
    pub const DELTA_D: Vr = 5;
    /// Heading error, rad.
    pub const DELTA_THETA: Vr = 6;
}

/// The model's metadata. The target defaults to fig 16's (300, 200), because
/// fmpy's SSP runner cannot set it (see docs/fmu.md).
pub fn info() -> ModelInfo {
    use vr::*;
    ModelInfo {
        model_name: "PositionDirection".into(),
        description: "Distance and heading error from the robot to its target".into(),
        kind: ModelKind::PositionDirection,
        variables: vec![
            Variable::input(X, "x", Value::Real(0.0))
                .unit("cm")
                .doc("Robot x"),
            Variable::input(Y, "y", Value::Real(0.0))
                .unit("cm")
                .doc("Robot y"),
            Variable::input(THETA, "theta", Value::Real(0.0))
                .unit("rad")
                .doc("Robot heading, from +y, clockwise positive"),
            Variable::input(TARGET_X, "target_x", Value::Real(300.0))
                .unit("cm")
                .doc("Target x"),
            Variable::input(TARGET_Y, "target_y", Value::Real(200.0))
                .unit("cm")
                .doc("Target y"),
            Variable::output(DELTA_D, "delta_d", VarType::Real)
                .unit("cm")
                .doc("Distance to the target")
                .depends(&[X, Y, TARGET_X, TARGET_Y]),
            Variable::output(DELTA_THETA, "delta_theta", VarType::Real)
                .unit("rad")
                .doc("theta - atan2(target_x - x, target_y - y), wrapped to (-pi, pi]")
                .depends(&[X, Y, THETA, TARGET_X, TARGET_Y]),
        ],
        default_experiment: super::ROBOT_EXPERIMENT,
        resources: Vec::new(),
        guid_seed: String::new(),
    }
}

/// Stateless: outputs follow the inputs directly.
#[derive(Debug, Default, Clone, Copy)]
pub struct PositionDirection;

impl PositionDirection {
    fn write(v: &mut Values) {
        let pose = Pose::new(v.real(vr::X), v.real(vr::Y), v.real(vr::THETA));
        let b = position_direction(&pose, v.real(vr::TARGET_X), v.real(vr::TARGET_Y));
        v.set_real(vr::DELTA_D, b.delta_d);
        v.set_real(vr::DELTA_THETA, b.delta_theta);
    }
}

impl Model for PositionDirection {
    fn initialize(&mut self, v: &mut Values, _log: &mut Log) -> Result<(), ModelError> {
        Self::write(v);
        Ok(())
    }

    fn calculate(&mut self, v: &mut Values) -> Result<(), ModelError> {
        Self::write(v);
        Ok(())
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        _t: f64,
        _h: f64,
        _log: &mut Log,
    ) -> Result<(), ModelError> {
        Self::write(v);
        Ok(())
    }

    fn save_state(&self) -> Result<serde_json::Value, String> {
        Ok(serde_json::Value::Null)
    }

    fn load_state(&mut self, _state: serde_json::Value, _values: &Values) -> Result<(), String> {
        Ok(())
    }
}
