//! `PositionDirection`: distance and bearing error to the target (`robot::blocks::position`),
//! and whether the robot has arrived (latched, as in `wmr simulate`).

use super::defaults::ROBOT_EXPERIMENT;
use crate::meta::info::{ModelInfo, ModelKind};
use crate::meta::table::{resolve, write_outputs, Start, VarDecl};
use crate::model::{Log, Model, ModelError, StateError};
use crate::values::Values;
use robot::blocks::kinematics::Pose;
use robot::blocks::position::{position_direction, Bearing};
use robot::simulation::fleet::ARRIVAL_RADIUS;

/// What the outputs are read from: the bearing now and the arrival latch.
pub struct Reading {
    bearing: Bearing,
    arrived: bool,
}

crate::variables! {
    /// The model's variables, in value-reference order. The target defaults to
    /// fig 16's (300, 200), because fmpy's SSP runner cannot set it (see docs/fmu.md).
    pub static VARIABLES: [VarDecl<Reading>], vr {
        X = input("x", Start::Real(0.0)).unit("cm").doc("Robot x"),
        Y = input("y", Start::Real(0.0)).unit("cm").doc("Robot y"),
        THETA = input("theta", Start::Real(0.0)).unit("rad").doc("Robot heading, from +y, clockwise positive"),
        TARGET_X = input("target_x", Start::Real(300.0)).unit("cm").doc("Target x"),
        TARGET_Y = input("target_y", Start::Real(200.0)).unit("cm").doc("Target y"),
        DELTA_D = real("delta_d", |r| r.bearing.delta_d).unit("cm").doc("Distance to the target").depends(&[X, Y, TARGET_X, TARGET_Y]),
        DELTA_THETA = real("delta_theta", |r| r.bearing.delta_theta).unit("rad").doc("theta - atan2(target_x - x, target_y - y), wrapped to (-pi, pi]").depends(&[X, Y, THETA, TARGET_X, TARGET_Y]),
        ARRIVED = boolean("arrived", |r| r.arrived).doc("Within 5 cm of the target at this or an earlier communication point (latched, as in wmr simulate)").depends(&[X, Y, TARGET_X, TARGET_Y]),
    }
}

/// The model's metadata.
pub fn info() -> ModelInfo {
    ModelInfo {
        model_name: "PositionDirection".into(),
        description: "Distance and heading error from the robot to its target".into(),
        kind: ModelKind::PositionDirection,
        variables: resolve(VARIABLES),
        default_experiment: ROBOT_EXPERIMENT,
        resources: Vec::new(),
        guid_seed: String::new(),
    }
}

/// Outputs follow the inputs directly; the only state is the arrival latch.
#[derive(Debug, Default, Clone, Copy)]
pub struct PositionDirection {
    arrived: bool,
}

impl PositionDirection {
    fn write(&mut self, v: &mut Values) {
        let pose = Pose::new(v.real(vr::X), v.real(vr::Y), v.real(vr::THETA));
        let bearing = position_direction(&pose, v.real(vr::TARGET_X), v.real(vr::TARGET_Y));
        self.arrived |= bearing.delta_d <= ARRIVAL_RADIUS;
        let arrived = self.arrived;
        write_outputs(VARIABLES, 0, &Reading { bearing, arrived }, v);
    }
}

impl Model for PositionDirection {
    fn initialize(&mut self, v: &mut Values, _log: &mut Log) -> Result<(), ModelError> {
        self.arrived = false;
        self.write(v);
        Ok(())
    }

    fn calculate(&mut self, v: &mut Values) -> Result<(), ModelError> {
        self.write(v);
        Ok(())
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        _t: f64,
        _h: f64,
        _log: &mut Log,
    ) -> Result<(), ModelError> {
        self.write(v);
        Ok(())
    }

    fn save_state(&self) -> Result<serde_json::Value, StateError> {
        Ok(serde_json::Value::Bool(self.arrived))
    }

    fn load_state(&mut self, state: serde_json::Value, _: &Values) -> Result<(), StateError> {
        self.arrived = serde_json::from_value(state)?;
        Ok(())
    }
}
