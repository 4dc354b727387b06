//! `DistanceSensor`: three rays (−30°, 0, +30°) against segment obstacles, plus
//! the sensor memory the robot puts in front of its controller.

use super::obstacles;
use crate::meta::{ModelInfo, Value, VarType, Variable};
use crate::model::{Log, Model, ModelError};
use crate::registry::ModelKind;
use crate::values::Values;
use robot::blocks::kinematics::{KinematicsParams, Pose};
use robot::blocks::sensors::SensorSet;
use robot::control::memory::{MemoryParams, MemoryState};
use robot::vehicle::wheel_travel;
use robot::world::obstacles::ObstacleMap;

/// Value references.
pub mod vr {
    use crate::meta::Vr;
    /// Obstacles, `"x1 y1 x2 y2; …"`.
    pub const OBSTACLES: Vr = 0;
    /// Ray range, cm.
    pub const SENSOR_RANGE: Vr = 1;
    /// Memory hold for the side rays, cm of wheel travel.
    pub const SIDE_HOLD: Vr = 2;
    /// Memory hold for the front ray, cm of wheel travel.
    pub const FRONT_HOLD: Vr = 3;
    /// Memory release slope.
    pub const RELEASE: Vr = 4;
    /// x, cm.
    pub const X: Vr = 5;
    /// y, cm.
    pub const Y: Vr = 6;
    /// Heading, rad.
    pub const THETA: Vr = 7;
    /// Left wheel speed (drives the memory), cm/s.
    pub const V_LEFT: Vr = 8;
    /// Right wheel speed (drives the memory), cm/s.
    pub const V_RIGHT: Vr = 9;
    /// Live left ray, cm.
    pub const E_LEFT: Vr = 10;
    /// Live front ray, cm.
    pub const E_FRONT: Vr = 11;
    /// Live right ray, cm.
    pub const E_RIGHT: Vr = 12;
    /// Remembered left reading, cm.
    pub const M_LEFT: Vr = 13;
    /// Remembered front reading, cm.
    pub const M_FRONT: Vr = 14;
    /// Remembered right reading, cm.
    pub const M_RIGHT: Vr = 15;
}

/// The memory parameters as FMU parameters (shared with the Robot model).
pub fn memory_variables(side: u32, front: u32, release: u32) -> [Variable; 3] {
    let d = MemoryParams::default();
    [
        Variable::parameter(side, "side_hold", Value::Real(d.side_hold))
            .unit("cm")
            .doc("Sensor memory: side rays hold their closest reading for this much wheel travel"),
        Variable::parameter(front, "front_hold", Value::Real(d.front_hold))
            .unit("cm")
            .doc("Sensor memory: hold distance of the front ray"),
        Variable::parameter(release, "release", Value::Real(d.release))
            .doc("Sensor memory: cm of reading regained per cm of travel after the hold"),
    ]
}

/// The model's metadata. Obstacles default to fig 16's.
pub fn info() -> ModelInfo {
    use vr::*;
    let pose = [X, Y, THETA];
    let fig16 = super::defaults::fig16();
    let range = SensorSet::default().reach();
    let mut variables = vec![
        Variable::parameter(
            OBSTACLES,
            "obstacles",
            Value::String(obstacles::format(&fig16.obstacles)),
        )
        .doc("Segment obstacles \"x1 y1 x2 y2; ...\" in cm (default: fig 16)"),
        Variable::parameter(SENSOR_RANGE, "sensor_range", Value::Real(range))
            .unit("cm")
            .doc("Ray range; a ray that hits nothing reads this"),
    ];
    variables.extend(memory_variables(SIDE_HOLD, FRONT_HOLD, RELEASE));
    variables.extend([
        Variable::input(X, "x", Value::Real(0.0))
            .unit("cm")
            .doc("Robot x"),
        Variable::input(Y, "y", Value::Real(0.0))
            .unit("cm")
            .doc("Robot y"),
        Variable::input(THETA, "theta", Value::Real(0.0))
            .unit("rad")
            .doc("Robot heading, from +y, clockwise positive"),
        Variable::input(V_LEFT, "v_left", Value::Real(0.0))
            .unit("cm/s")
            .doc("Left wheel speed over the coming step (wheel travel drives the memory)"),
        Variable::input(V_RIGHT, "v_right", Value::Real(0.0))
            .unit("cm/s")
            .doc("Right wheel speed over the coming step"),
        Variable::output(E_LEFT, "e_left", VarType::Real)
            .unit("cm")
            .doc("Live distance along the left ray (theta - 30 deg)")
            .depends(&pose),
        Variable::output(E_FRONT, "e_front", VarType::Real)
            .unit("cm")
            .doc("Live distance along the front ray")
            .depends(&pose),
        Variable::output(E_RIGHT, "e_right", VarType::Real)
            .unit("cm")
            .doc("Live distance along the right ray (theta + 30 deg)")
            .depends(&pose),
        Variable::output(M_LEFT, "m_left", VarType::Real)
            .unit("cm")
            .doc("Left reading after the sensor memory (the controller's input)")
            .depends(&pose),
        Variable::output(M_FRONT, "m_front", VarType::Real)
            .unit("cm")
            .doc("Front reading after the sensor memory, lowered to the distance ahead of a side point in the body's swept corridor (the controller's input)")
            .depends(&pose),
        Variable::output(M_RIGHT, "m_right", VarType::Real)
            .unit("cm")
            .doc("Right reading after the sensor memory")
            .depends(&pose),
    ]);
    ModelInfo {
        model_name: "DistanceSensor".into(),
        description: "Three distance rays against segment obstacles, with the sensor memory".into(),
        kind: ModelKind::DistanceSensor,
        variables,
        default_experiment: super::ROBOT_EXPERIMENT,
        resources: Vec::new(),
        guid_seed: String::new(),
    }
}

/// Reads the memory parameters.
pub fn memory_params(
    v: &Values,
    side: u32,
    front: u32,
    release: u32,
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

/// What the sensor keeps between steps.
#[derive(Debug, Default, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
struct SensorState {
    memory: MemoryState,
    travel: f64,
}

/// The sensor: parameters read at initialization plus the memory state.
#[derive(Debug, Default)]
pub struct DistanceSensor {
    map: Option<ObstacleMap>,
    sensors: SensorSet,
    memory: MemoryParams,
    state: SensorState,
}

impl DistanceSensor {
    fn measure(&mut self, v: &mut Values, update_memory: bool) {
        let Some(map) = &self.map else { return };
        let pose = Pose::new(v.real(vr::X), v.real(vr::Y), v.real(vr::THETA));
        let mut raw = [0.0; 3];
        self.sensors.measure(map, &[], &pose, &mut raw);
        let mut mem = raw;
        if update_memory {
            self.memory.step(
                &mut self.state.memory,
                &self.sensors,
                &raw,
                self.state.travel,
                &mut mem,
            );
            self.memory.remember_points(
                &mut self.state.memory,
                &pose,
                &self.sensors,
                &raw,
                self.state.travel,
            );
        }
        for (i, out) in [vr::E_LEFT, vr::E_FRONT, vr::E_RIGHT]
            .into_iter()
            .enumerate()
        {
            v.set_real(out, raw[i]);
        }
        // The controller's view: the front also shows side points in the body's
        // swept corridor (the default body radius), live or remembered by the point
        // memory, as in `robot::Robot::control`.
        let radius = KinematicsParams::default().radius;
        let mut view = self.sensors.controller_view(&mem, radius);
        self.memory.point_view(
            &self.state.memory,
            &pose,
            radius,
            radius + robot::blocks::sensors::CORRIDOR_MARGIN,
            self.sensors.reach(),
            &mut view,
        );
        for (i, out) in [vr::M_LEFT, vr::M_FRONT, vr::M_RIGHT]
            .into_iter()
            .enumerate()
        {
            v.set_real(out, view[i]);
        }
    }
}

impl Model for DistanceSensor {
    fn initialize(&mut self, v: &mut Values, _log: &mut Log) -> Result<(), ModelError> {
        let segs = obstacles::parse(v.string(vr::OBSTACLES)).map_err(ModelError::Error)?;
        let sensors = SensorSet::paper(v.real(vr::SENSOR_RANGE));
        sensors
            .validate()
            .map_err(|e| ModelError::Error(e.to_string()))?;
        self.memory = memory_params(v, vr::SIDE_HOLD, vr::FRONT_HOLD, vr::RELEASE)?;
        self.state = SensorState {
            memory: MemoryState::for_sensors(&sensors),
            travel: 0.0,
        };
        self.sensors = sensors;
        self.map = Some(ObstacleMap::new(segs));
        self.measure(v, true);
        // The memory starts from the first reading, as the robot's does.
        Ok(())
    }

    fn calculate(&mut self, v: &mut Values) -> Result<(), ModelError> {
        // Inputs changed between steps: show the live rays at the new pose; the
        // memory only advances in fmi2DoStep.
        let held = self.state.clone();
        self.measure(v, true);
        self.state = held;
        Ok(())
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        _t: f64,
        h: f64,
        _log: &mut Log,
    ) -> Result<(), ModelError> {
        self.state.travel = wheel_travel(v.real(vr::V_LEFT), v.real(vr::V_RIGHT), h);
        self.measure(v, true);
        Ok(())
    }

    fn save_state(&self) -> Result<serde_json::Value, String> {
        serde_json::to_value(&self.state).map_err(|e| e.to_string())
    }

    fn load_state(&mut self, state: serde_json::Value, values: &Values) -> Result<(), String> {
        self.state = serde_json::from_value(state).map_err(|e| e.to_string())?;
        // The map and the sensor parameters derive from the restored values, which may
        // differ from this instance's (a state from another instance, or saved before
        // a change): rebuild them as initialization does, keeping the restored memory.
        // Values that never passed initialization leave the sensor unbuilt.
        let built = (|| -> Result<_, String> {
            let segs = obstacles::parse(values.string(vr::OBSTACLES))?;
            let sensors = SensorSet::paper(values.real(vr::SENSOR_RANGE));
            sensors.validate().map_err(|e| e.to_string())?;
            let memory = memory_params(values, vr::SIDE_HOLD, vr::FRONT_HOLD, vr::RELEASE)
                .map_err(|e| e.message().to_string())?;
            Ok((ObstacleMap::new(segs), sensors, memory))
        })();
        match built {
            Ok((map, sensors, memory)) => {
                self.map = Some(map);
                self.sensors = sensors;
                self.memory = memory;
            }
            Err(_) => self.map = None,
        }
        Ok(())
    }
}
