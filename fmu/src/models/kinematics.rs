//! `Kinematics`: the WMRD block (equations 1-3 of the paper), integrated exactly
//! along the arc over each communication step by `robot::blocks::kinematics`.

use super::defaults::ROBOT_EXPERIMENT;
use crate::meta::info::{ModelInfo, ModelKind};
use crate::meta::table::{resolve, write_outputs, Start, VarDecl};
use crate::model::{Log, Model, ModelError, StateError};
use crate::values::Values;
use robot::blocks::kinematics::{KinematicsParams, Pose, Rates};

/// What the outputs are read from: the pose and its rates at the current inputs.
pub struct KinView {
    pose: Pose,
    rates: Rates,
}

crate::variables! {
    /// The model's variables, in value-reference order.
    pub static VARIABLES: [VarDecl<KinView>], vr {
        X0 = parameter("x0", Start::Real(0.0)).unit("cm").doc("Start x"),
        Y0 = parameter("y0", Start::Real(0.0)).unit("cm").doc("Start y"),
        THETA0 = parameter("theta0", Start::Real(0.0)).unit("rad").doc("Start heading, from +y, clockwise positive"),
        WHEEL_BASE = parameter("wheel_base", Start::Real(10.0)).unit("cm").doc("Distance between the wheels, l"),
        MAX_WHEEL_SPEED = parameter("max_wheel_speed", Start::Real(20.0)).unit("cm/s").doc("Wheel speeds are clamped to plus or minus this"),
        V_LEFT = input("v_left", Start::Real(0.0)).unit("cm/s").doc("Left wheel speed"),
        V_RIGHT = input("v_right", Start::Real(0.0)).unit("cm/s").doc("Right wheel speed"),
        X = real("x", |k| k.pose.x).unit("cm").doc("Position x"),
        Y = real("y", |k| k.pose.y).unit("cm").doc("Position y"),
        THETA = real("theta", |k| k.pose.theta).unit("rad").doc("Heading, from +y, clockwise positive, wrapped to (-pi, pi]"),
        DX = real("dx", |k| k.rates.dx).unit("cm/s").doc("dx/dt = v sin(theta), v = (v_left + v_right)/2 after clamping").depends(&[V_LEFT, V_RIGHT]),
        DY = real("dy", |k| k.rates.dy).unit("cm/s").doc("dy/dt = v cos(theta)").depends(&[V_LEFT, V_RIGHT]),
        DTHETA = real("dtheta", |k| k.rates.dtheta).unit("rad/s").doc("dtheta/dt = (v_left - v_right)/wheel_base after clamping").depends(&[V_LEFT, V_RIGHT]),
    }
}

/// The model's metadata.
pub fn info() -> ModelInfo {
    ModelInfo {
        model_name: "Kinematics".into(),
        description: "Differential-drive kinematics (WMRD block): wheel speeds in, pose out".into(),
        kind: ModelKind::Kinematics,
        variables: resolve(VARIABLES),
        default_experiment: ROBOT_EXPERIMENT,
        resources: Vec::new(),
        guid_seed: String::new(),
    }
}

/// The pose and the kinematics parameters read at initialization.
#[derive(Debug, Default, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Kinematics {
    pose: Pose,
    params: KinematicsParams,
}

impl Kinematics {
    fn write(&self, v: &mut Values) {
        let view = KinView {
            pose: self.pose,
            rates: self
                .params
                .rates(&self.pose, v.real(vr::V_LEFT), v.real(vr::V_RIGHT)),
        };
        write_outputs(VARIABLES, 0, &view, v);
    }
}

impl Model for Kinematics {
    fn initialize(&mut self, v: &mut Values, _log: &mut Log) -> Result<(), ModelError> {
        let l = v.real(vr::WHEEL_BASE);
        if l <= 0.0 {
            return Err(ModelError::Error(format!("wheel_base {l} must be > 0")));
        }
        let vmax = v.real(vr::MAX_WHEEL_SPEED);
        if vmax <= 0.0 {
            return Err(ModelError::Error(format!(
                "max_wheel_speed {vmax} must be > 0"
            )));
        }
        *self = Kinematics {
            pose: Pose::new(v.real(vr::X0), v.real(vr::Y0), v.real(vr::THETA0)),
            params: KinematicsParams {
                wheel_base: l,
                max_wheel_speed: vmax,
                ..KinematicsParams::default()
            },
        };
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
        h: f64,
        _log: &mut Log,
    ) -> Result<(), ModelError> {
        let (vl, vr_) = (v.real(vr::V_LEFT), v.real(vr::V_RIGHT));
        self.pose = self.params.step(&self.pose, vl, vr_, h);
        self.write(v);
        Ok(())
    }

    fn save_state(&self) -> Result<serde_json::Value, StateError> {
        Ok(serde_json::to_value(self)?)
    }

    fn load_state(&mut self, state: serde_json::Value, _: &Values) -> Result<(), StateError> {
        *self = serde_json::from_value(state)?;
        Ok(())
    }
}
