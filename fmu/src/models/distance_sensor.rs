//! `DistanceSensor`: three rays (−30°, 0, +30°) against segment obstacles, plus
//! the sensor memory the robot puts in front of its controller, and a count of
//! the robot body's collisions with the obstacles.

use super::defaults::{fig16, ROBOT_EXPERIMENT};
use super::memory_vars::{self, memory_params, FRONT_HOLD_DOC, RELEASE_DOC, SIDE_HOLD_DOC};
use super::obstacles;
use crate::meta::info::{ModelInfo, ModelKind};
use crate::meta::table::{resolve, write_outputs, Start, VarDecl};
use crate::meta::types::Value;
use crate::model::{Log, Model, ModelError, StateError};
use crate::values::Values;
use robot::blocks::kinematics::{KinematicsParams, Pose};
use robot::blocks::sensors::SensorSet;
use robot::control::memory::{MemoryParams, MemoryState};
use robot::vehicle::wheel_travel;
use robot::world::obstacles::ObstacleMap;

/// What the outputs are read from: the live rays and the controller's view.
pub struct Readings {
    raw: [f64; 3],
    view: [f64; 3],
    collisions: i32,
}

fn fig16_obstacles() -> Value {
    Value::String(obstacles::format(&fig16().obstacles))
}

fn default_range() -> Value {
    Value::Real(SensorSet::default().reach())
}

crate::variables! {
    /// The model's variables, in value-reference order. Obstacles default to fig 16's.
    pub static VARIABLES: [VarDecl<Readings>], vr {
        OBSTACLES = string_parameter("obstacles", fig16_obstacles).format(crate::meta::TextFormat::Obstacles).doc("Segment obstacles \"x1 y1 x2 y2; ...\" in cm (default: fig 16)"),
        SENSOR_RANGE = parameter("sensor_range", Start::Computed(default_range)).unit("cm").doc("Ray range; a ray that hits nothing reads this"),
        SIDE_HOLD = parameter("side_hold", Start::Computed(memory_vars::side_hold)).unit("cm").doc(SIDE_HOLD_DOC),
        FRONT_HOLD = parameter("front_hold", Start::Computed(memory_vars::front_hold)).unit("cm").doc(FRONT_HOLD_DOC),
        RELEASE = parameter("release", Start::Computed(memory_vars::release)).doc(RELEASE_DOC),
        X = input("x", Start::Real(0.0)).unit("cm").doc("Robot x"),
        Y = input("y", Start::Real(0.0)).unit("cm").doc("Robot y"),
        THETA = input("theta", Start::Real(0.0)).unit("rad").doc("Robot heading, from +y, clockwise positive"),
        V_LEFT = input("v_left", Start::Real(0.0)).unit("cm/s").doc("Left wheel speed over the coming step (wheel travel drives the memory)"),
        V_RIGHT = input("v_right", Start::Real(0.0)).unit("cm/s").doc("Right wheel speed over the coming step"),
        E_LEFT = real("e_left", |r| r.raw[0]).unit("cm").doc("Live distance along the left ray (theta - 30 deg)").depends(&[X, Y, THETA]),
        E_FRONT = real("e_front", |r| r.raw[1]).unit("cm").doc("Live distance along the front ray").depends(&[X, Y, THETA]),
        E_RIGHT = real("e_right", |r| r.raw[2]).unit("cm").doc("Live distance along the right ray (theta + 30 deg)").depends(&[X, Y, THETA]),
        M_LEFT = real("m_left", |r| r.view[0]).unit("cm").doc("Left reading after the sensor memory (the controller's input)").depends(&[X, Y, THETA]),
        M_FRONT = real("m_front", |r| r.view[1]).unit("cm").doc("Front reading after the sensor memory, lowered to the distance ahead of a side point in the body's swept corridor (the controller's input)").depends(&[X, Y, THETA]),
        M_RIGHT = real("m_right", |r| r.view[2]).unit("cm").doc("Right reading after the sensor memory").depends(&[X, Y, THETA]),
        COLLISIONS = integer("collisions", |r| r.collisions).doc("Collision events so far: communication points at which the body (default radius) touches an obstacle after not touching one").depends(&[X, Y]),
    }
}

/// The model's metadata.
pub fn info() -> ModelInfo {
    ModelInfo {
        model_name: "DistanceSensor".into(),
        description: "Three distance rays against segment obstacles, with the sensor memory".into(),
        kind: ModelKind::DistanceSensor,
        variables: resolve(VARIABLES),
        default_experiment: ROBOT_EXPERIMENT,
        resources: Vec::new(),
        guid_seed: String::new(),
    }
}

/// What the sensor keeps between steps.
#[derive(Debug, Default, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
struct SensorState {
    memory: MemoryState,
    travel: f64,
    /// Collision events so far.
    #[serde(default)]
    collisions: i32,
    /// Whether the body touched an obstacle at the last communication point.
    #[serde(default)]
    in_contact: bool,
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
    /// The map, sensor and memory parameters the values describe.
    fn build(v: &Values) -> Result<(ObstacleMap, SensorSet, MemoryParams), ModelError> {
        let segs = obstacles::parse(v.string(vr::OBSTACLES))
            .map_err(|e| ModelError::Error(e.to_string()))?;
        let sensors = SensorSet::paper(v.real(vr::SENSOR_RANGE));
        sensors
            .validate()
            .map_err(|e| ModelError::Error(e.to_string()))?;
        let memory = memory_params(v, vr::SIDE_HOLD, vr::FRONT_HOLD, vr::RELEASE)?;
        Ok((ObstacleMap::new(segs), sensors, memory))
    }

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
        let view = [view[0], view[1], view[2]];
        let touching = map.nearest_distance(pose.position()) - radius <= 0.0;
        if touching && !self.state.in_contact {
            self.state.collisions += 1;
        }
        self.state.in_contact = touching;
        let collisions = self.state.collisions;
        write_outputs(
            VARIABLES,
            0,
            &Readings {
                raw,
                view,
                collisions,
            },
            v,
        );
    }
}

impl Model for DistanceSensor {
    fn initialize(&mut self, v: &mut Values, _log: &mut Log) -> Result<(), ModelError> {
        let (map, sensors, memory) = Self::build(v)?;
        // The memory starts from the first reading, as the robot's does.
        self.state = SensorState {
            memory: MemoryState::for_sensors(&sensors),
            ..SensorState::default()
        };
        self.sensors = sensors;
        self.memory = memory;
        self.map = Some(map);
        self.measure(v, true);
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

    fn save_state(&self) -> Result<serde_json::Value, StateError> {
        Ok(serde_json::to_value(&self.state)?)
    }

    fn load_state(&mut self, state: serde_json::Value, values: &Values) -> Result<(), StateError> {
        self.state = serde_json::from_value(state)?;
        // The map and the sensor parameters derive from the restored values, which may
        // differ from this instance's (a state from another instance, or saved before
        // a change): rebuild them as initialization does, keeping the restored memory.
        // Values that never passed initialization leave the sensor unbuilt.
        match Self::build(values) {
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
