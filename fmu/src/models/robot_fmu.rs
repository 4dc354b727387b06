//! `Robot`: the complete WMR (sensors → memory → P&D → fuzzy navigation →
//! kinematics), stepped by the same `robot::simulation::sim::Simulation` that `wmr simulate`
//! runs, so both give the same trajectory.
//!
//! Timing of the outputs at a communication point t: the pose (`x`, `y`,
//! `theta`), `arrived`, `collisions`, `min_clearance` and `path_length` are at t;
//! the signals (`e_*`, `m_*`, `delta_*`, `v_*`, `dx`, `dy`) are those of the step
//! that ended at t, sensed at its start, exactly the row of the `wmr simulate`
//! trace for that step. Before the first step they are sensed at the start pose
//! with the wheels at rest.

use super::distance_sensor::{memory_params, memory_variables};
use super::obstacles;
use crate::meta::{ModelInfo, Value, VarType, Variable};
use crate::model::{Context, Log, Model, ModelError};
use crate::registry::ModelKind;
use crate::values::Values;
use robot::blocks::kinematics::{KinematicsParams, Pose};
use robot::blocks::position::position_direction;
use robot::blocks::sensors::SensorSet;
use robot::control::fuzzy::NAVIGATION_FCL;
use robot::control::reflex::ReflexParams;
use robot::simulation::fleet::RobotStats;
use robot::simulation::scenario::Scenario;
use robot::simulation::sim::Simulation;
use robot::vehicle::{ControllerSpec, RobotConfig, RobotState, Signals};
use std::path::{Path, PathBuf};

/// Value references.
pub mod vr {
    use crate::meta::Vr;
    /// Start x, cm.
    pub const X0: Vr = 0;
    /// Start y, cm.
    pub const Y0: Vr = 1;
    /// Start heading, rad.
    pub const THETA0: Vr = 2;
    /// Target x, cm.
    pub const TARGET_X: Vr = 3;
    /// Target y, cm.
    pub const TARGET_Y: Vr = 4;
    /// Wheel base, cm.
    pub const WHEEL_BASE: Vr = 5;
    /// Body radius, cm.
    pub const RADIUS: Vr = 6;
    /// Ray range, cm.
    pub const SENSOR_RANGE: Vr = 7;
    /// Obstacles string.
    pub const OBSTACLES: Vr = 8;
    /// FCL text or file name.
    pub const RULES: Vr = 9;
    /// Wheel speed limit, cm/s.
    pub const MAX_WHEEL_SPEED: Vr = 10;
    /// Memory side hold, cm.
    pub const SIDE_HOLD: Vr = 11;
    /// Memory front hold, cm.
    pub const FRONT_HOLD: Vr = 12;
    /// Memory release slope.
    pub const RELEASE: Vr = 13;
    /// x, cm.
    pub const X: Vr = 14;
    /// y, cm.
    pub const Y: Vr = 15;
    /// Heading, rad.
    pub const THETA: Vr = 16;
    /// dx/dt, cm/s.
    pub const DX: Vr = 17;
    /// dy/dt, cm/s.
    pub const DY: Vr = 18;
    /// Live left ray, cm.
    pub const E_LEFT: Vr = 19;
    /// Live front ray, cm.
    pub const E_FRONT: Vr = 20;
    /// Live right ray, cm.
    pub const E_RIGHT: Vr = 21;
    /// Remembered left reading, cm.
    pub const M_LEFT: Vr = 22;
    /// Remembered front reading, cm.
    pub const M_FRONT: Vr = 23;
    /// Remembered right reading, cm.
    pub const M_RIGHT: Vr = 24;
    /// Distance to target, cm.
    pub const DELTA_D: Vr = 25;
    /// Heading error, rad.
    pub const DELTA_THETA: Vr = 26;
    /// Left wheel speed, cm/s.
    pub const V_LEFT: Vr = 27;
    /// Right wheel speed, cm/s.
    pub const V_RIGHT: Vr = 28;
    /// Within 5 cm of the target (latched).
    pub const ARRIVED: Vr = 29;
    /// Collision events so far.
    pub const COLLISIONS: Vr = 30;
    /// Minimum clearance so far, cm.
    pub const MIN_CLEARANCE: Vr = 31;
    /// Path length so far, cm.
    pub const PATH_LENGTH: Vr = 32;
}

/// The bundled rule file's name in `resources/`.
pub const RULES_FILE: &str = "navigation.fcl";

/// The parameters a Robot or Formation robot shares (vr offsets differ).
fn robot_parameters(fig16: &Scenario) -> Vec<Variable> {
    use vr::*;
    let start = fig16.robots.first().map(|r| r.start).unwrap_or_default();
    let k = KinematicsParams::default();
    let s = SensorSet::default();
    let mut v = vec![
        Variable::parameter(X0, "x0", Value::Real(start.x))
            .unit("cm")
            .doc("Start x"),
        Variable::parameter(Y0, "y0", Value::Real(start.y))
            .unit("cm")
            .doc("Start y"),
        Variable::parameter(THETA0, "theta0", Value::Real(start.theta))
            .unit("rad")
            .doc("Start heading, from +y, clockwise positive"),
        Variable::parameter(TARGET_X, "target_x", Value::Real(fig16.target[0]))
            .unit("cm")
            .doc("Target x"),
        Variable::parameter(TARGET_Y, "target_y", Value::Real(fig16.target[1]))
            .unit("cm")
            .doc("Target y"),
        Variable::parameter(WHEEL_BASE, "wheel_base", Value::Real(k.wheel_base))
            .unit("cm")
            .doc("Distance between the wheels, l"),
        Variable::parameter(RADIUS, "radius", Value::Real(k.radius))
            .unit("cm")
            .doc("Body radius (collisions)"),
        Variable::parameter(SENSOR_RANGE, "sensor_range", Value::Real(s.reach()))
            .unit("cm")
            .doc("Ray range"),
        Variable::parameter(
            OBSTACLES,
            "obstacles",
            Value::String(obstacles::format(&fig16.obstacles)),
        )
        .doc("Segment obstacles \"x1 y1 x2 y2; ...\" in cm (default: fig 16)"),
        Variable::parameter(RULES, "rules", Value::String(RULES_FILE.into()))
            .doc("Navigation rules: FCL text, or a file name (relative names are in resources/)"),
        Variable::parameter(
            MAX_WHEEL_SPEED,
            "max_wheel_speed",
            Value::Real(k.max_wheel_speed),
        )
        .unit("cm/s")
        .doc("Wheel speeds are clamped to plus or minus this"),
    ];
    v.extend(memory_variables(SIDE_HOLD, FRONT_HOLD, RELEASE));
    v
}

/// The model's metadata: defaults are fig 16 and the robot crate's defaults.
pub fn info() -> ModelInfo {
    use vr::*;
    let fig16 = super::defaults::fig16();
    let mut variables = robot_parameters(&fig16);
    let real = |vr, name: &str, unit: &str, doc: &str| {
        Variable::output(vr, name, VarType::Real)
            .unit(unit)
            .doc(doc)
    };
    variables.extend([
        real(X, "x", "cm", "Position x"),
        real(Y, "y", "cm", "Position y"),
        real(
            THETA,
            "theta",
            "rad",
            "Heading, from +y, clockwise positive, in (-pi, pi]",
        ),
        real(DX, "dx", "cm/s", "dx/dt during the last step"),
        real(DY, "dy", "cm/s", "dy/dt during the last step"),
        real(
            E_LEFT,
            "e_left",
            "cm",
            "Live left ray (theta - 30 deg) at the last step's start",
        ),
        real(
            E_FRONT,
            "e_front",
            "cm",
            "Live front ray at the last step's start",
        ),
        real(
            E_RIGHT,
            "e_right",
            "cm",
            "Live right ray (theta + 30 deg) at the last step's start",
        ),
        real(
            M_LEFT,
            "m_left",
            "cm",
            "Left reading after the sensor memory (controller input)",
        ),
        real(
            M_FRONT,
            "m_front",
            "cm",
            "Front reading after the sensor memory",
        ),
        real(
            M_RIGHT,
            "m_right",
            "cm",
            "Right reading after the sensor memory",
        ),
        real(
            DELTA_D,
            "delta_d",
            "cm",
            "Distance to the target at the last step's start",
        ),
        real(
            DELTA_THETA,
            "delta_theta",
            "rad",
            "Heading error at the last step's start",
        ),
        real(
            V_LEFT,
            "v_left",
            "cm/s",
            "Left wheel speed applied during the last step",
        ),
        real(
            V_RIGHT,
            "v_right",
            "cm/s",
            "Right wheel speed applied during the last step",
        ),
        Variable::output(ARRIVED, "arrived", VarType::Boolean)
            .doc("The centre has been within 5 cm of the target"),
        Variable::output(COLLISIONS, "collisions", VarType::Integer)
            .doc("Collision events so far (a contact lasting several steps counts once)"),
        real(
            MIN_CLEARANCE,
            "min_clearance",
            "cm",
            "Smallest body-to-obstacle distance so far (+inf without obstacles)",
        ),
        real(
            PATH_LENGTH,
            "path_length",
            "cm",
            "Distance travelled so far",
        ),
    ]);
    ModelInfo {
        model_name: "Robot".into(),
        description:
            "The complete wheeled mobile robot with fuzzy navigation (paper figs 1, 15-17)".into(),
        kind: ModelKind::Robot,
        variables,
        default_experiment: crate::meta::DefaultExperiment {
            start_time: 0.0,
            stop_time: 120.0,
            step_size: fig16.dt,
        },
        resources: vec![(RULES_FILE.into(), NAVIGATION_FCL.as_bytes().to_vec())],
        guid_seed: String::new(),
    }
}

/// Resolves the `rules` parameter: FCL text if it contains `FUNCTION_BLOCK`,
/// else a file name (relative names are looked up in `resources/`).
/// Returns the text and its origin for diagnostics.
pub fn load_rules(param: &str, resource_dir: Option<&Path>) -> Result<(String, String), String> {
    if param.to_ascii_uppercase().contains("FUNCTION_BLOCK") {
        return Ok((param.to_string(), "rules".to_string()));
    }
    let name = param.trim();
    if name.is_empty() {
        return Err("rules is empty: give FCL text or a file name".into());
    }
    let path = if Path::new(name).is_absolute() {
        PathBuf::from(name)
    } else {
        match resource_dir {
            Some(d) => d.join(name),
            None => return Err(format!("rules file {name:?}: no resource directory")),
        }
    };
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("rules file {}: {e}", path.display()))?;
    Ok((text, name.to_string()))
}

/// `RobotStats`, serializable (for FMU states).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StatsState {
    obstacle_collisions: u32,
    robot_collisions: u32,
    in_contact: bool,
    min_clearance: f64,
    path_length: f64,
    arrived_at: Option<f64>,
}

impl StatsState {
    /// Copies the simulation's statistics.
    pub fn from_stats(s: &RobotStats) -> Self {
        StatsState {
            obstacle_collisions: s.obstacle_collisions,
            robot_collisions: s.robot_collisions,
            in_contact: s.in_contact,
            min_clearance: s.min_clearance,
            path_length: s.path_length,
            arrived_at: s.arrived_at,
        }
    }

    /// Back into the simulation's type.
    pub fn to_stats(&self) -> RobotStats {
        RobotStats {
            obstacle_collisions: self.obstacle_collisions,
            robot_collisions: self.robot_collisions,
            in_contact: self.in_contact,
            min_clearance: self.min_clearance,
            path_length: self.path_length,
            arrived_at: self.arrived_at,
        }
    }
}

/// One robot's saved state.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RobotSnap {
    state: RobotState,
    stats: StatsState,
    signals: Signals,
}

/// The simulation's saved state.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SimSnap {
    t: f64,
    steps: u64,
    robots: Vec<RobotSnap>,
}

/// Saves what changes over time in `sim`.
pub fn save_sim(sim: &Simulation) -> SimSnap {
    SimSnap {
        t: sim.t,
        steps: sim.steps,
        robots: sim
            .robots
            .iter()
            .map(|r| RobotSnap {
                state: r.state.clone(),
                stats: StatsState::from_stats(&r.stats),
                signals: r.signals.clone(),
            })
            .collect(),
    }
}

/// Restores a [`save_sim`] snapshot into a simulation of the same scenario.
pub fn load_sim(sim: &mut Simulation, snap: SimSnap) -> Result<(), String> {
    if snap.robots.len() != sim.robots.len() {
        return Err(format!(
            "state has {} robots, the model {}",
            snap.robots.len(),
            sim.robots.len()
        ));
    }
    sim.t = snap.t;
    sim.steps = snap.steps;
    for (r, s) in sim.robots.iter_mut().zip(snap.robots) {
        r.state = s.state;
        r.stats = s.stats.to_stats();
        r.signals = s.signals;
    }
    Ok(())
}

/// The Robot model.
pub struct RobotModel {
    resource_dir: Option<PathBuf>,
    sim: Option<Simulation>,
}

impl RobotModel {
    /// A model reading relative rule files from `ctx`'s resource directory.
    pub fn new(ctx: &Context) -> Self {
        RobotModel {
            resource_dir: ctx.resource_dir.clone(),
            sim: None,
        }
    }

    fn scenario(&self, v: &Values) -> Result<Scenario, ModelError> {
        use vr::*;
        let segs = obstacles::parse(v.string(OBSTACLES)).map_err(ModelError::Error)?;
        let (rules, origin) =
            load_rules(v.string(RULES), self.resource_dir.as_deref()).map_err(ModelError::Error)?;
        let config = RobotConfig {
            kinematics: KinematicsParams {
                wheel_base: v.real(WHEEL_BASE),
                radius: v.real(RADIUS),
                max_wheel_speed: v.real(MAX_WHEEL_SPEED),
                ..KinematicsParams::default()
            },
            sensors: SensorSet::paper(v.real(SENSOR_RANGE)),
            memory: memory_params(v, SIDE_HOLD, FRONT_HOLD, RELEASE)?,
            controller: ControllerSpec::Fuzzy { rules, origin },
            reflex: ReflexParams::default(),
        };
        // Start from the bundled single-robot scenario, so that fields the robot
        // crate adds to its scenario types keep their defaults, then set all of ours.
        let mut scenario = super::defaults::fig16();
        scenario.name = "Robot".into();
        scenario.t_max = f64::INFINITY;
        scenario.target = [v.real(TARGET_X), v.real(TARGET_Y)];
        scenario.obstacles = segs;
        scenario.robots.truncate(1);
        let spec = scenario
            .robots
            .first_mut()
            .ok_or_else(|| ModelError::Error("fig16.toml has no robot".into()))?;
        spec.name = "robot".into();
        spec.start = Pose::new(v.real(X0), v.real(Y0), v.real(THETA0));
        spec.config = config;
        Ok(scenario)
    }

    fn write(&self, v: &mut Values) {
        use vr::*;
        let Some(sim) = &self.sim else { return };
        let r = &sim.robots[0];
        let p = r.state.pose;
        v.set_real(X, p.x);
        v.set_real(Y, p.y);
        v.set_real(THETA, p.theta);
        let s = &r.signals;
        v.set_real(DX, s.rates.dx);
        v.set_real(DY, s.rates.dy);
        let raw = r.robot.config().sensors.group(&s.raw);
        let mem = r.robot.config().sensors.group(&s.memory);
        for (i, out) in [E_LEFT, E_FRONT, E_RIGHT].into_iter().enumerate() {
            v.set_real(out, raw[i]);
        }
        for (i, out) in [M_LEFT, M_FRONT, M_RIGHT].into_iter().enumerate() {
            v.set_real(out, mem[i]);
        }
        v.set_real(DELTA_D, s.bearing.delta_d);
        v.set_real(DELTA_THETA, s.bearing.delta_theta);
        v.set_real(V_LEFT, s.v_left);
        v.set_real(V_RIGHT, s.v_right);
        v.set_boolean(ARRIVED, r.stats.arrived_at.is_some());
        v.set_integer(COLLISIONS, r.stats.collisions() as i32);
        // +inf while there is nothing to clear (no obstacles), as in the simulation.
        v.set_real(MIN_CLEARANCE, r.stats.min_clearance);
        v.set_real(PATH_LENGTH, r.stats.path_length);
    }
}

/// The signals at the start pose with the wheels at rest (pure: no memory update).
pub fn resting_signals(sim: &mut Simulation) {
    let map = &sim.map;
    for r in &mut sim.robots {
        let c = r.robot.config();
        let mut raw = vec![0.0; c.sensors.count()];
        c.sensors.measure(map, &[], &r.state.pose, &mut raw);
        r.signals.memory = raw.clone();
        r.signals.raw = raw;
        r.signals.bearing = position_direction(&r.state.pose, r.target[0], r.target[1]);
        r.signals.v_left = 0.0;
        r.signals.v_right = 0.0;
        r.signals.rates = Default::default();
    }
}

impl Model for RobotModel {
    fn initialize(&mut self, v: &mut Values, _log: &mut Log) -> Result<(), ModelError> {
        let scenario = self.scenario(v)?;
        let mut sim =
            Simulation::new(&scenario, false).map_err(|e| ModelError::Error(e.to_string()))?;
        resting_signals(&mut sim);
        self.sim = Some(sim);
        self.write(v);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, log: &mut Log) -> Result<(), ModelError> {
        let Some(sim) = &mut self.sim else {
            return Err(ModelError::Error("not initialized".into()));
        };
        let before = (
            sim.robots[0].stats.collisions(),
            sim.robots[0].stats.arrived_at,
        );
        sim.dt = h;
        sim.step();
        let r = &sim.robots[0];
        if r.stats.collisions() > before.0 {
            log.event(format!(
                "collision at t = {:.3} s, ({:.2}, {:.2})",
                t + h,
                r.state.pose.x,
                r.state.pose.y
            ));
        }
        if before.1.is_none() && r.stats.arrived_at.is_some() {
            log.event(format!("arrived at t = {:.3} s", t + h));
        }
        self.write(v);
        Ok(())
    }

    fn save_state(&self) -> Result<serde_json::Value, String> {
        match &self.sim {
            Some(sim) => serde_json::to_value(save_sim(sim)).map_err(|e| e.to_string()),
            None => Ok(serde_json::Value::Null),
        }
    }

    fn load_state(&mut self, state: serde_json::Value, values: &Values) -> Result<(), String> {
        if state.is_null() {
            self.sim = None;
            return Ok(());
        }
        let snap: SimSnap = serde_json::from_value(state).map_err(|e| e.to_string())?;
        let scenario = self.scenario(values).map_err(|e| e.message().to_string())?;
        let mut sim = Simulation::new(&scenario, false).map_err(|e| e.to_string())?;
        load_sim(&mut sim, snap)?;
        self.sim = Some(sim);
        Ok(())
    }
}
