//! The complete robot of the paper's fig. 1: distance sensors → sensor memory (ray
//! and point memory) → position and direction → navigation controller → safety
//! reflex → WMR dynamics.
//!
//! [`Robot`] holds the parameters and the compiled controller; everything that
//! changes over time is in [`RobotState`] (serde-serializable), so one step is
//! `robot.step(&mut state, …)` and saving or restoring a run is copying the state.

use crate::blocks::kinematics::{KinematicsParams, Pose, Rates};
use crate::blocks::position::{position_direction, Bearing};
use crate::blocks::sensors::{SensorSet, CORRIDOR_MARGIN};
use crate::control::fuzzy::{FuzzyNavigator, RulesError, NAVIGATION_FCL};
use crate::control::memory::{MemoryParams, MemoryState};
use crate::control::navigator::Navigator;
use crate::control::reactive::{NavInput, ReactiveParams};
use crate::control::reflex::ReflexParams;
use crate::error::ParamError;
use crate::world::geometry::Disc;
use crate::world::obstacles::ObstacleMap;
use serde::{Deserialize, Serialize};

/// Which controller drives the wheels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ControllerSpec {
    /// The fuzzy controller compiled from FCL source.
    Fuzzy {
        /// The FCL text.
        rules: String,
        /// Where it came from (a file name, or `navigation.fcl` for the bundled one),
        /// used in diagnostics.
        origin: String,
    },
    /// The reactive baseline.
    Reactive(ReactiveParams),
}

impl Default for ControllerSpec {
    fn default() -> Self {
        ControllerSpec::Fuzzy {
            rules: NAVIGATION_FCL.to_string(),
            origin: "navigation.fcl".to_string(),
        }
    }
}

/// Everything that defines a robot except its state.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RobotConfig {
    /// Wheel base, body radius, speed limit, integrator.
    pub kinematics: KinematicsParams,
    /// The distance sensors (rays with their angles and ranges).
    pub sensors: SensorSet,
    /// The sensor memory in front of the controller.
    pub memory: MemoryParams,
    /// The controller.
    pub controller: ControllerSpec,
    /// The safety reflex between the controller and the wheels.
    #[serde(default)]
    pub reflex: ReflexParams,
}

/// The time-varying state of one robot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotState {
    /// Pose.
    pub pose: Pose,
    /// Sensor memory.
    pub memory: MemoryState,
    /// Wheel travel of the previous step, cm (feeds the memory).
    pub travel: f64,
}

/// Every signal of one step, at the step's start time (for logs, FMU outputs, CSV).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Signals {
    /// Live ray readings e1…en, cm.
    pub raw: Vec<f64>,
    /// Readings after the sensor memory, cm.
    pub memory: Vec<f64>,
    /// The controller's input (grouped, remembered readings; Δd; Δθ).
    pub nav: NavInput,
    /// P&D outputs.
    pub bearing: Bearing,
    /// Commanded left wheel speed after the limit, cm/s.
    pub v_left: f64,
    /// Commanded right wheel speed after the limit, cm/s.
    pub v_right: f64,
    /// ẋ, ẏ, θ̇ at the step's start.
    pub rates: Rates,
}

/// Why a robot could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RobotError {
    /// A bad kinematics, sensor, memory or reflex parameter.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The controller's rules did not load.
    #[error(transparent)]
    Rules(#[from] RulesError),
}

/// A robot: parameters plus its compiled controller.
#[derive(Debug)]
pub struct Robot {
    config: RobotConfig,
    navigator: Navigator,
    /// Ray readings against the obstacles alone (what the point memory records).
    seen: Vec<f64>,
}

impl Robot {
    /// Builds a robot, compiling its controller. Errors name the bad parameter or
    /// carry the FCL diagnostics.
    pub fn new(config: RobotConfig) -> Result<Robot, RobotError> {
        validate(&config)?;
        let navigator = match &config.controller {
            ControllerSpec::Fuzzy { rules, origin } => {
                Navigator::Fuzzy(FuzzyNavigator::from_fcl(rules, origin)?)
            }
            ControllerSpec::Reactive(p) => Navigator::Reactive(*p),
        };
        Ok(Robot::assemble(config, navigator))
    }

    fn assemble(config: RobotConfig, navigator: Navigator) -> Robot {
        let seen = vec![0.0; config.sensors.count()];
        Robot {
            config,
            navigator,
            seen,
        }
    }

    /// A robot driven by an already built `navigator` (the controller named in
    /// `config` is not compiled; the other parameters are checked).
    pub fn with_navigator(config: RobotConfig, navigator: Navigator) -> Result<Robot, RobotError> {
        validate(&config)?;
        Ok(Robot::assemble(config, navigator))
    }

    /// The parameters.
    pub fn config(&self) -> &RobotConfig {
        &self.config
    }

    /// The state at the start of a run.
    pub fn initial_state(&self, start: Pose) -> RobotState {
        RobotState {
            pose: start,
            memory: MemoryState::for_sensors(&self.config.sensors),
            travel: 0.0,
        }
    }

    /// A signal buffer sized for this robot.
    pub fn signals(&self) -> Signals {
        let n = self.config.sensors.count();
        Signals {
            raw: vec![0.0; n],
            memory: vec![0.0; n],
            ..Signals::default()
        }
    }

    /// The body as a disc (what other robots' rays see).
    pub fn body(&self, state: &RobotState) -> Disc {
        Disc {
            center: state.pose.position(),
            radius: self.config.kinematics.radius,
        }
    }

    /// Runs the sensing and control part at the current pose, filling `sig` and
    /// updating the memory, but does not move: returns the wheel speeds.
    pub fn control(
        &mut self,
        state: &mut RobotState,
        map: &ObstacleMap,
        discs: &[Disc],
        target: [f64; 2],
        sig: &mut Signals,
    ) -> (f64, f64) {
        let c = &self.config;
        c.sensors.measure(map, discs, &state.pose, &mut sig.raw);
        c.memory.step(
            &mut state.memory,
            &c.sensors,
            &sig.raw,
            state.travel,
            &mut sig.memory,
        );
        // The point memory records hits on obstacles only: another robot's body moves,
        // so a remembered point of it would be a phantom obstacle on its track.
        if discs.is_empty() {
            self.seen.copy_from_slice(&sig.raw);
        } else {
            c.sensors.measure(map, &[], &state.pose, &mut self.seen);
            for ((s, r), ray) in self.seen.iter_mut().zip(&sig.raw).zip(c.sensors.rays()) {
                if *s > *r + 1e-9 {
                    *s = ray.range;
                }
            }
        }
        c.memory.remember_points(
            &mut state.memory,
            &state.pose,
            &c.sensors,
            &self.seen,
            state.travel,
        );
        let mut view = c.sensors.controller_view(&sig.memory, c.kinematics.radius);
        c.memory.point_view(
            &state.memory,
            &state.pose,
            c.kinematics.radius,
            c.kinematics.radius + CORRIDOR_MARGIN,
            c.sensors.reach(),
            &mut view,
        );
        let [left, front, right] = view;
        sig.bearing = position_direction(&state.pose, target[0], target[1]);
        sig.nav = NavInput {
            left,
            front,
            right,
            delta_d: sig.bearing.delta_d,
            delta_theta: sig.bearing.delta_theta,
        };
        let command = self
            .navigator
            .command(&sig.nav, c.sensors.reach(), c.kinematics.wheel_base);
        let (vl, vr) = self.reflex(state, &sig.raw, command);
        sig.v_left = c.kinematics.clamp_speed(vl);
        sig.v_right = c.kinematics.clamp_speed(vr);
        sig.rates = c.kinematics.rates(&state.pose, sig.v_left, sig.v_right);
        (sig.v_left, sig.v_right)
    }

    /// The safety reflex ([`crate::control::reflex`]) on the wheel command `command`, with
    /// the obstacle points the robot knows of: the hits of this step's live ray
    /// readings `raw` (obstacles and other robots) and the point memory of `state`.
    pub fn reflex(&self, state: &RobotState, raw: &[f64], command: (f64, f64)) -> (f64, f64) {
        let c = &self.config;
        let pose = &state.pose;
        let live = raw
            .iter()
            .zip(c.sensors.rays())
            .filter(|(d, ray)| **d < ray.range)
            .map(|(d, ray)| {
                let (sin, cos) = (pose.theta + ray.angle_deg.to_radians()).sin_cos();
                [pose.x + d * sin, pose.y + d * cos]
            });
        let remembered = state.memory.points.iter().map(|p| [p[0], p[1]]);
        c.reflex
            .apply(&c.kinematics, pose, command, live.chain(remembered))
    }

    /// One full step of `dt` seconds towards `target`, seeing `map` and the `discs`
    /// of other robots. `sig` receives the signals at the step's start.
    pub fn step(
        &mut self,
        state: &mut RobotState,
        map: &ObstacleMap,
        discs: &[Disc],
        target: [f64; 2],
        dt: f64,
        sig: &mut Signals,
    ) {
        let (vl, vr) = self.control(state, map, discs, target, sig);
        self.advance(state, vl, vr, dt);
    }

    /// Moves the robot for `dt` seconds at wheel speeds `(vl, vr)` (the kinematics
    /// block alone), recording the wheel travel for the memory.
    pub fn advance(&self, state: &mut RobotState, vl: f64, vr: f64, dt: f64) {
        let k = &self.config.kinematics;
        state.pose = k.step(&state.pose, vl, vr, dt);
        state.travel = wheel_travel(k.clamp_speed(vl), k.clamp_speed(vr), dt);
    }
}

/// Checks the kinematics, sensor and memory parameters.
pub fn validate(config: &RobotConfig) -> Result<(), ParamError> {
    let k = &config.kinematics;
    if !(k.wheel_base.is_finite() && k.wheel_base > 0.0) {
        return Err(ParamError::out_of_range(
            "wheel_base",
            "> 0 cm",
            k.wheel_base,
        ));
    }
    if !(k.radius.is_finite() && k.radius >= 0.0) {
        return Err(ParamError::out_of_range("radius", ">= 0 cm", k.radius));
    }
    if k.max_wheel_speed.is_nan() || k.max_wheel_speed <= 0.0 {
        return Err(ParamError::out_of_range(
            "max_wheel_speed",
            "> 0 cm/s",
            k.max_wheel_speed,
        ));
    }
    config.sensors.validate()?;
    config.memory.validate()?;
    config.reflex.validate()?;
    Ok(())
}

/// Wheel travel `(|v_l| + |v_r|)/2 · dt` in cm: what drives the sensor memory.
pub fn wheel_travel(v_left: f64, v_right: f64, dt: f64) -> f64 {
    0.5 * (v_left.abs() + v_right.abs()) * dt
}

/// A robot's default configuration with the reactive baseline controller and a
/// short (5 cm side, 0 cm front) sensor memory.
pub fn reactive_config() -> RobotConfig {
    RobotConfig {
        memory: MemoryParams {
            side_hold: 5.0,
            front_hold: 0.0,
            release: 1.0,
            floor: 0.0,
            point_hold: 0.0,
        },
        controller: ControllerSpec::Reactive(ReactiveParams::default()),
        reflex: ReflexParams::OFF,
        ..RobotConfig::default()
    }
}
