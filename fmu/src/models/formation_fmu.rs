//! `Formation`: a leader and its followers (fig 19 by default), stepped by the
//! same `robot::simulation::sim::Simulation` as `wmr simulate`. Variables are named after the
//! scenario's robots: `leader.x`, `follower1.x`, `follower1.mode`, …
//!
//! The variables are declared once: [`VARIABLES`] for the whole formation, and
//! per robot the groups [`START`], [`SLOT`] (followers), [`MOTION`] and
//! [`FOLLOWER`] (followers), laid out in that order for each robot in turn.
//!
//! An FMU state is a snapshot of the simulation ([`super::sim_state`]): the same
//! size at any simulated time, restored into a simulation rebuilt from the
//! parameters without replaying the run.

use super::defaults::{fig19, RULES_FILE};
use super::obstacles;
use super::sim_state::{load_sim, save_sim, SimSnap};
use crate::meta::info::{DefaultExperiment, ModelInfo, ModelKind};
use crate::meta::table::{resolve, write_outputs, Start, VarDecl};
use crate::meta::types::{Value, Vr};
use crate::meta::variable::Variable;
use crate::model::{Context, Log, Model, ModelError, StateError};
use crate::values::Values;
use robot::blocks::kinematics::Pose;
use robot::control::formation::reference_point;
use robot::control::fuzzy::NAVIGATION_FCL;
use robot::simulation::scenario::{RobotSpec, Scenario};
use robot::simulation::sim::Simulation;

/// The formation-wide outputs.
pub struct FormationOut {
    error: f64,
}

/// One robot's outputs.
pub struct RobotOut {
    pose: Pose,
    v_left: f64,
    v_right: f64,
    arrived: bool,
    collisions: i32,
    mode: i32,
    error: f64,
}

fn target_x() -> Value {
    Value::Real(fig19().target[0])
}
fn target_y() -> Value {
    Value::Real(fig19().target[1])
}
fn obstacles_fig19() -> Value {
    Value::String(obstacles::format(&fig19().obstacles))
}

crate::variables! {
    /// The formation-wide variables (value references 0..4).
    pub static VARIABLES: [VarDecl<FormationOut>], vr {
        TARGET_X = parameter("target_x", Start::Computed(target_x)).unit("cm").doc("Target of the leader, x"),
        TARGET_Y = parameter("target_y", Start::Computed(target_y)).unit("cm").doc("Target of the leader, y"),
        OBSTACLES = string_parameter("obstacles", obstacles_fig19).format(crate::meta::TextFormat::Obstacles).doc("Segment obstacles \"x1 y1 x2 y2; ...\" in cm (default: fig 19)"),
        FORMATION_ERROR = real("formation_error", |f| f.error).unit("cm").doc("RMS over the followers of the distance to their slot (eq. 5), now"),
    }
}

/// A per-robot Real parameter: its row, where its default is in the scenario's
/// robot spec, and where its value goes.
pub struct RobotParam {
    /// The row (named `<robot>.<name>`; `{follow}` in the description is the followed robot).
    pub decl: VarDecl<RobotOut>,
    /// The default, read from the scenario's spec.
    pub get: fn(&RobotSpec) -> f64,
    /// Applies the value to the spec.
    pub set: fn(&mut RobotSpec, f64),
}

const fn param(
    name: &'static str,
    unit: &'static str,
    doc: &'static str,
    get: fn(&RobotSpec) -> f64,
    set: fn(&mut RobotSpec, f64),
) -> RobotParam {
    RobotParam {
        decl: VarDecl::parameter(name, Start::None).unit(unit).doc(doc),
        get,
        set,
    }
}

/// Every robot's start pose.
pub static START: [RobotParam; 3] = [
    param("x0", "cm", "Start x", |s| s.start.x, |s, x| s.start.x = x),
    param("y0", "cm", "Start y", |s| s.start.y, |s, y| s.start.y = y),
    param(
        "theta0",
        "rad",
        "Start heading, from +y, clockwise positive",
        |s| s.start.theta,
        |s, t| s.start.theta = t,
    ),
];

/// A follower's slot.
pub static SLOT: [RobotParam; 2] = [
    param(
        "distance",
        "cm",
        "Slot distance d from {follow} (eq. 5)",
        |s| s.follower.as_ref().map_or(0.0, |f| f.offset.distance_cm),
        |s, d| {
            if let Some(f) = s.follower.as_mut() {
                f.offset.distance_cm = d;
            }
        },
    ),
    param(
        "bearing",
        "rad",
        "Slot bearing beta from {follow}'s heading, clockwise positive",
        |s| s.follower.as_ref().map_or(0.0, |f| f.offset.bearing_rad),
        |s, b| {
            if let Some(f) = s.follower.as_mut() {
                f.offset.bearing_rad = b;
            }
        },
    ),
];

crate::variables! {
    /// Every robot's outputs.
    pub static MOTION: [VarDecl<RobotOut>], motion_vr {
        X = real("x", |r| r.pose.x).unit("cm").doc("Position x"),
        Y = real("y", |r| r.pose.y).unit("cm").doc("Position y"),
        THETA = real("theta", |r| r.pose.theta).unit("rad").doc("Heading, from +y, clockwise positive"),
        V_LEFT = real("v_left", |r| r.v_left).unit("cm/s").doc("Left wheel speed during the last step"),
        V_RIGHT = real("v_right", |r| r.v_right).unit("cm/s").doc("Right wheel speed during the last step"),
        ARRIVED = boolean("arrived", |r| r.arrived).doc("Leader: within 5 cm of the target; follower: within 5 cm of its slot with everyone stopped"),
        COLLISIONS = integer("collisions", |r| r.collisions).doc("Collision events so far (obstacles and robots)"),
    }
}

crate::variables! {
    /// A follower's outputs.
    pub static FOLLOWER: [VarDecl<RobotOut>], follower_vr {
        MODE = integer("mode", |r| r.mode).doc("Active controller: 1 = C1 formation keeping, 2 = C2 avoidance"),
        ERROR = real("error", |r| r.error).unit("cm").doc("Distance to the slot (eq. 5)"),
    }
}

/// Where one robot's groups start.
#[derive(Debug, Clone, Copy)]
struct RobotLayout {
    start: Vr,
    slot: Option<Vr>,
    motion: Vr,
    follower: Option<Vr>,
}

/// Appends one robot's variables for `spec` from `next` on; returns its layout.
fn lay_out_robot(spec: &RobotSpec, vars: &mut Vec<Variable>) -> RobotLayout {
    let follow = spec
        .follower
        .as_ref()
        .map(|f| f.follow.as_str())
        .unwrap_or("");
    let mut push = |d: &VarDecl<RobotOut>, start: Option<f64>| {
        let vr = vars.len() as Vr;
        let mut v = d.variable(
            vr,
            format!("{}.{}", spec.name, d.name),
            d.description.replace("{follow}", follow),
        );
        if let Some(x) = start {
            v.start = Some(Value::Real(x));
        }
        vars.push(v);
        vr
    };
    let params = |group: &[RobotParam],
                  push: &mut dyn FnMut(&VarDecl<RobotOut>, Option<f64>) -> Vr| {
        group
            .iter()
            .map(|p| push(&p.decl, Some((p.get)(spec))))
            .min()
            .unwrap_or_default()
    };
    let start = params(&START, &mut push);
    let slot = spec.follower.is_some().then(|| params(&SLOT, &mut push));
    let outs = |group: &[VarDecl<RobotOut>],
                push: &mut dyn FnMut(&VarDecl<RobotOut>, Option<f64>) -> Vr| {
        group
            .iter()
            .map(|d| push(d, None))
            .min()
            .unwrap_or_default()
    };
    let motion = outs(MOTION, &mut push);
    let follower = spec.follower.is_some().then(|| outs(FOLLOWER, &mut push));
    RobotLayout {
        start,
        slot,
        motion,
        follower,
    }
}

/// Lays out the variables for `scenario`'s robots; returns them and the per-robot layouts.
fn layout(scenario: &Scenario) -> (Vec<Variable>, Vec<RobotLayout>) {
    let mut vars = resolve(VARIABLES);
    let robots = scenario
        .robots
        .iter()
        .map(|spec| lay_out_robot(spec, &mut vars))
        .collect();
    (vars, robots)
}

/// The model's metadata (fig 19's robots, defaults and obstacles).
pub fn info() -> ModelInfo {
    let scenario = fig19();
    let (variables, _) = layout(&scenario);
    ModelInfo {
        model_name: "Formation".into(),
        description: "Leader-follower formation (paper section 4.3, fig 19)".into(),
        kind: ModelKind::Formation,
        variables,
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 120.0,
            step_size: scenario.dt,
        },
        resources: vec![(RULES_FILE.into(), NAVIGATION_FCL.as_bytes().to_vec())],
        guid_seed: String::new(),
    }
}

/// The Formation model.
pub struct FormationModel {
    robots: Vec<RobotLayout>,
    sim: Option<Simulation>,
}

impl FormationModel {
    /// A new, uninitialized model.
    pub fn new(_ctx: &Context) -> Self {
        let (_, robots) = layout(&fig19());
        FormationModel { robots, sim: None }
    }

    fn build(&self, v: &Values) -> Result<Simulation, ModelError> {
        let mut scenario = fig19();
        scenario.target = [v.real(vr::TARGET_X), v.real(vr::TARGET_Y)];
        scenario.obstacles = obstacles::parse(v.string(vr::OBSTACLES))
            .map_err(|e| ModelError::Error(e.to_string()))?;
        for (spec, r) in scenario.robots.iter_mut().zip(&self.robots) {
            for (i, p) in START.iter().enumerate() {
                (p.set)(spec, v.real(r.start + i as Vr));
            }
            spec.start = Pose::new(spec.start.x, spec.start.y, spec.start.theta);
            if let Some(base) = r.slot {
                for (i, p) in SLOT.iter().enumerate() {
                    (p.set)(spec, v.real(base + i as Vr));
                }
            }
        }
        Simulation::new(&scenario, false).map_err(|e| ModelError::Error(e.to_string()))
    }

    fn write(&self, v: &mut Values) {
        let Some(sim) = &self.sim else { return };
        let mut sum = 0.0;
        let mut n = 0;
        for (r, layout) in sim.robots.iter().zip(&self.robots) {
            let p = r.state.pose;
            let mut out = RobotOut {
                pose: p,
                v_left: r.signals.v_left,
                v_right: r.signals.v_right,
                arrived: r.stats.arrived_at.is_some(),
                collisions: r.stats.collisions() as i32,
                mode: 0,
                error: 0.0,
            };
            if let Some(f) = &r.follower {
                let lead = sim.robots[f.followed()].state.pose;
                let slot = reference_point(lead.x, lead.y, lead.theta, f.offset());
                out.error = (slot[0] - p.x).hypot(slot[1] - p.y);
                out.mode = f.mode() as i32;
                sum += out.error * out.error;
                n += 1;
            }
            write_outputs(MOTION, layout.motion, &out, v);
            if let Some(base) = layout.follower {
                write_outputs(FOLLOWER, base, &out, v);
            }
        }
        let error = if n > 0 { (sum / n as f64).sqrt() } else { 0.0 };
        write_outputs(VARIABLES, 0, &FormationOut { error }, v);
    }
}

impl Model for FormationModel {
    fn initialize(&mut self, v: &mut Values, _log: &mut Log) -> Result<(), ModelError> {
        self.sim = Some(self.build(v)?);
        self.write(v);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, _: f64, h: f64, _: &mut Log) -> Result<(), ModelError> {
        let Some(sim) = &mut self.sim else {
            return Err(ModelError::Error("not initialized".into()));
        };
        sim.dt = h;
        sim.step();
        self.write(v);
        Ok(())
    }

    fn save_state(&self) -> Result<serde_json::Value, StateError> {
        match &self.sim {
            Some(sim) => Ok(serde_json::to_value(save_sim(sim))?),
            None => Ok(serde_json::Value::Null),
        }
    }

    fn load_state(&mut self, state: serde_json::Value, values: &Values) -> Result<(), StateError> {
        if state.is_null() {
            self.sim = None;
            return Ok(());
        }
        let snap: SimSnap = serde_json::from_value(state)?;
        let mut sim = self
            .build(values)
            .map_err(|e| StateError::Rebuild(e.message().to_string()))?;
        load_sim(&mut sim, snap)?;
        self.sim = Some(sim);
        Ok(())
    }
}
