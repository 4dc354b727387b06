//! `Kinematics`: the WMRD block (equations 1-3 of the paper), integrated exactly
//! along the arc over each communication step by `robot::blocks::kinematics`.

use crate::meta::{ModelInfo, Value, VarType, Variable};
use crate::model::{Log, Model, ModelError};
use crate::registry::ModelKind;
use crate::values::Values;
use robot::blocks::kinematics::{KinematicsParams, Pose};

/// Value references.
pub mod vr {
    use crate::meta::Vr;
    /// Start x, cm.
    pub const X0: Vr = 0;
    /// Start y, cm.
    pub const Y0: Vr = 1;
    /// Start heading, rad.
    pub const THETA0: Vr = 2;
    /// Wheel base, cm.
    pub const WHEEL_BASE: Vr = 3;
    /// Wheel speed limit, cm/s.
    pub const MAX_WHEEL_SPEED: Vr = 4;
    /// Left wheel speed, cm/s.
    pub const V_LEFT: Vr = 5;
    /// Right wheel speed, cm/s.
    pub const V_RIGHT: Vr = 6;
    /// x, cm.
    pub const X: Vr = 7;
    /// y, cm.
    pub const Y: Vr = 8;
    /// Heading, rad.
    pub const THETA: Vr = 9;
    /// dx/dt, cm/s.
    pub const DX: Vr = 10;
    /// dy/dt, cm/s.
    pub const DY: Vr = 11;
}

/// The model's metadata.
pub fn info() -> ModelInfo {
    use vr::*;
    let wheels = [V_LEFT, V_RIGHT];
    ModelInfo {
        model_name: "Kinematics".into(),
        description: "Differential-drive kinematics (WMRD block): wheel speeds in, pose out".into(),
        kind: ModelKind::Kinematics,
        variables: vec![
            Variable::parameter(X0, "x0", Value::Real(0.0))
                .unit("cm")
                .doc("Start x"),
            Variable::parameter(Y0, "y0", Value::Real(0.0))
                .unit("cm")
                .doc("Start y"),
            Variable::parameter(THETA0, "theta0", Value::Real(0.0))
                .unit("rad")
                .doc("Start heading, from +y, clockwise positive"),
            Variable::parameter(WHEEL_BASE, "wheel_base", Value::Real(10.0))
                .unit("cm")
                .doc("Distance between the wheels, l"),
            Variable::parameter(MAX_WHEEL_SPEED, "max_wheel_speed", Value::Real(20.0))
                .unit("cm/s")
                .doc("Wheel speeds are clamped to plus or minus this"),
            Variable::input(V_LEFT, "v_left", Value::Real(0.0))
                .unit("cm/s")
                .doc("Left wheel speed"),
            Variable::input(V_RIGHT, "v_right", Value::Real(0.0))
                .unit("cm/s")
                .doc("Right wheel speed"),
            Variable::output(X, "x", VarType::Real)
                .unit("cm")
                .doc("Position x"),
            Variable::output(Y, "y", VarType::Real)
                .unit("cm")
                .doc("Position y"),
            Variable::output(THETA, "theta", VarType::Real)
                .unit("rad")
                .doc("Heading, from +y, clockwise positive, wrapped to (-pi, pi]"),
            Variable::output(DX, "dx", VarType::Real)
                .unit("cm/s")
                .doc("dx/dt = v sin(theta), v = (v_left + v_right)/2 after clamping")
                .depends(&wheels),
            Variable::output(DY, "dy", VarType::Real)
                .unit("cm/s")
                .doc("dy/dt = v cos(theta)")
                .depends(&wheels),
        ],
        default_experiment: super::ROBOT_EXPERIMENT,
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
        let r = self
            .params
            .rates(&self.pose, v.real(vr::V_LEFT), v.real(vr::V_RIGHT));
        v.set_real(vr::X, self.pose.x);
        v.set_real(vr::Y, self.pose.y);
        v.set_real(vr::THETA, self.pose.theta);
        v.set_real(vr::DX, r.dx);
        v.set_real(vr::DY, r.dy);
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

    fn save_state(&self) -> Result<serde_json::Value, String> {
        serde_json::to_value(self).map_err(|e| e.to_string())
    }

    fn load_state(&mut self, state: serde_json::Value, _values: &Values) -> Result<(), String> {
        *self = serde_json::from_value(state).map_err(|e| e.to_string())?;
        Ok(())
    }
}
