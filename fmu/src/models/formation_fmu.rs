//! `Formation`: a leader and N followers in fig 19's world, stepped by the same
//! `robot::simulation::sim::Simulation` as `wmr simulate`. Variables are named
//! `leader.x`, `follower[1].x`, `follower[1].mode`, … `follower[N].x`, … (FMI's
//! structured names). With one follower the formation is fig 19's; with more, each
//! follower follows the one ahead of it, alternately right and left
//! ([`formation_scenario`]). `wmr pack
//! --followers N` packs the N-follower model; its layout is the resource
//! [`LAYOUT_FILE`], from which the runtime rebuilds the model and checks its GUID.
//!
//! The controllers run at the fixed `control_period` (see [`super::periodic`]);
//! `target_x`, `target_y` are inputs, read at each period's start. `rules` (the
//! navigation rules of every robot) and `formation_rules` (the followers' C1) are
//! FCL text or file names in `resources/`, as `rules` in Robot.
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
use super::periodic::{advance, check_period};
use super::robot_fmu::{ARRIVAL_TIME_DOC, CONTROL_PERIOD_DOC};
use super::rules::load_rules;
use super::sim_state::{load_sim, save_sim, SimSnap};
use crate::meta::info::{DefaultExperiment, ModelInfo, ModelKind};
use crate::meta::table::{resolve, write_outputs, Start, VarDecl};
use crate::meta::types::{Value, Vr};
use crate::meta::variable::Variable;
use crate::model::{Context, Log, Model, ModelError, StateError};
use crate::values::Values;
use robot::blocks::kinematics::Pose;
use robot::control::formation::controller::FORMATION_FCL;
use robot::control::formation::{reference_point, FollowerSpec, Offset};
use robot::control::fuzzy::NAVIGATION_FCL;
use robot::simulation::scenario::{RobotSpec, Scenario};
use robot::simulation::sim::Simulation;
use robot::vehicle::ControllerSpec;
use std::path::{Path, PathBuf};

/// The formation-wide outputs.
pub struct FormationOut {
    error: f64,
    arrival_time: Option<f64>,
}

/// One robot's outputs.
pub struct RobotOut {
    pose: Pose,
    v_left: f64,
    v_right: f64,
    arrived: bool,
    collisions: i32,
    arrival_time: f64,
    mode: i32,
    error: f64,
}

fn target_x() -> Value {
    Value::Real(fig19().target[0])
}
fn target_y() -> Value {
    Value::Real(fig19().target[1])
}
fn control_period() -> Value {
    Value::Real(fig19().dt)
}
fn obstacles_fig19() -> Value {
    Value::String(obstacles::format(&fig19().obstacles))
}

crate::variables! {
    /// The formation-wide variables (value references from 0).
    pub static VARIABLES: [VarDecl<FormationOut>], vr {
        TARGET_X = input("target_x", Start::Computed(target_x)).unit("cm").doc("Target of the leader, x (read at each control period's start, so a master can move it)"),
        TARGET_Y = input("target_y", Start::Computed(target_y)).unit("cm").doc("Target of the leader, y (read at each control period's start)"),
        OBSTACLES = string_parameter("obstacles", obstacles_fig19).format(crate::meta::TextFormat::Obstacles).doc("Segment obstacles \"x1 y1 x2 y2; ...\" in cm (default: fig 19)"),
        CONTROL_PERIOD = parameter("control_period", Start::Computed(control_period)).unit("s").doc(CONTROL_PERIOD_DOC),
        RULES = parameter("rules", Start::String(RULES_FILE)).doc("Navigation rules of every robot: FCL text, or a file name (relative names are in resources/)"),
        FORMATION_RULES = parameter("formation_rules", Start::String(FORMATION_RULES_FILE)).doc("The followers' formation-keeping rules (C1): FCL text, or a file name (relative names are in resources/)"),
        FORMATION_ERROR = real("formation_error", |f| f.error).unit("cm").doc("RMS over the followers of the distance to their slot (eq. 5), now"),
        ALL_ARRIVED = boolean("arrived", |f| f.arrival_time.is_some()).doc("Every robot has arrived (latches; the formation then stops)"),
        ARRIVAL_TIME = real("arrival_time", |f| f.arrival_time.unwrap_or(-1.0)).unit("s").doc("Simulated time at which the last robot arrived, a multiple of control_period whatever the communication step; -1 until arrived is true"),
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
        "offset.distance",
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
        "offset.bearing",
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
        ARRIVAL_TIME = real("arrival_time", |r| r.arrival_time).unit("s").doc(ARRIVAL_TIME_DOC),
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

/// The bundled C1 rule file's name in `resources/`.
pub const FORMATION_RULES_FILE: &str = "formation.fcl";

/// The resource holding the formation's layout (`{"followers": N}`).
pub const LAYOUT_FILE: &str = "formation.json";

/// The largest number of followers a Formation model takes.
pub const MAX_FOLLOWERS: usize = 100;

/// The formation's layout, as stored in [`LAYOUT_FILE`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Layout {
    /// Number of followers, 1 ..= [`MAX_FOLLOWERS`].
    pub followers: usize,
}

/// Why a formation layout is unusable.
#[derive(Debug, thiserror::Error)]
pub enum LayoutError {
    /// The follower count is out of range.
    #[error("a formation has 1 to {MAX_FOLLOWERS} followers, not {0}")]
    Followers(usize),
    /// The layout file cannot be read.
    #[error("{}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The layout file is not a layout.
    #[error("{}: {source}", path.display())]
    Json {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: serde_json::Error,
    },
}

/// The slot of follower `k` (from 1): 50 cm from the robot ahead of it in the
/// chain, alternately right (odd `k`, fig 19's follower at 150 deg) and left
/// (even `k`, at -150 deg). The result is a staggered column that stays within
/// 25 cm of the leader's track however many followers there are (a V widens by
/// 25 cm per pair); see docs/deviations.md, 11.
pub fn chain_slot(k: usize) -> Offset {
    let side = if k % 2 == 1 { 1.0 } else { -1.0 };
    Offset {
        distance_cm: Offset::PAPER.distance_cm,
        bearing_rad: side * Offset::PAPER.bearing_rad,
    }
}

/// The formation with `followers` followers: fig 19's world, leader and
/// follower (renamed `follower[1]`); follower `k` >= 2 is a copy of fig 19's
/// follower that follows `follower[k-1]` in the slot [`chain_slot`], starting in
/// that slot of its predecessor's start pose.
pub fn formation_scenario(followers: usize) -> Scenario {
    let mut s = fig19();
    let Some(leader) = s.robots.first().cloned() else {
        return s;
    };
    let first = s.robots.get(1).cloned().unwrap_or_else(|| RobotSpec {
        name: String::new(),
        start: leader.start,
        config: leader.config.clone(),
        follower: Some(FollowerSpec::new(leader.name.clone(), Offset::PAPER)),
    });
    s.robots.truncate(1);
    for k in 1..=followers {
        let mut spec = first.clone();
        spec.name = format!("follower[{k}]");
        if let (Some(ahead), Some(f)) = (s.robots.last(), spec.follower.as_mut()) {
            if k > 1 {
                let offset = chain_slot(k);
                f.follow = ahead.name.clone();
                f.offset = offset;
                let a = ahead.start;
                let [x, y] = reference_point(a.x, a.y, a.theta, offset);
                spec.start = Pose::new(x, y, a.theta);
            }
        }
        s.robots.push(spec);
    }
    s
}

/// The model's metadata: fig 19 (one follower).
pub fn info() -> ModelInfo {
    info_with(1)
}

/// The metadata of the formation with `followers` followers (see [`formation_scenario`]).
pub fn info_with(followers: usize) -> ModelInfo {
    let scenario = formation_scenario(followers);
    let (variables, _) = layout(&scenario);
    let layout_json = serde_json::to_vec(&Layout { followers }).unwrap_or_default();
    let description = if followers == 1 {
        "Leader-follower formation (paper section 4.3, fig 19)".to_string()
    } else {
        format!("Leader and {followers} followers in a staggered column (fig 19's world, paper section 4.3)")
    };
    ModelInfo {
        model_name: "Formation".into(),
        description,
        kind: ModelKind::Formation,
        variables,
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 120.0,
            step_size: scenario.dt,
        },
        resources: vec![
            (RULES_FILE.into(), NAVIGATION_FCL.as_bytes().to_vec()),
            (
                FORMATION_RULES_FILE.into(),
                FORMATION_FCL.as_bytes().to_vec(),
            ),
            (LAYOUT_FILE.into(), layout_json),
        ],
        guid_seed: String::new(),
    }
}

/// Checks a follower count.
pub fn check_followers(followers: usize) -> Result<usize, LayoutError> {
    if (1..=MAX_FOLLOWERS).contains(&followers) {
        Ok(followers)
    } else {
        Err(LayoutError::Followers(followers))
    }
}

/// The metadata of the formation whose [`LAYOUT_FILE`] is in `dir`.
pub fn from_resources(dir: &Path) -> Result<ModelInfo, LayoutError> {
    let path = dir.join(LAYOUT_FILE);
    let text = std::fs::read(&path).map_err(|source| LayoutError::Read {
        path: path.clone(),
        source,
    })?;
    let layout: Layout =
        serde_json::from_slice(&text).map_err(|source| LayoutError::Json { path, source })?;
    Ok(info_with(check_followers(layout.followers)?))
}

/// The number of followers of a Formation's metadata (its `follower[k].x` outputs).
fn followers_in(info: &ModelInfo) -> usize {
    info.variables
        .iter()
        .filter(|v| v.name.starts_with("follower[") && v.name.ends_with("].x"))
        .count()
}

/// The Formation model.
pub struct FormationModel {
    resource_dir: Option<PathBuf>,
    followers: usize,
    robots: Vec<RobotLayout>,
    sim: Option<Simulation>,
}

impl FormationModel {
    /// A new, uninitialized model of `info` (made by [`info_with`]), reading
    /// relative rule files from `ctx`'s resource directory.
    pub fn new(ctx: &Context, info: &ModelInfo) -> Self {
        let followers = followers_in(info);
        let (_, robots) = layout(&formation_scenario(followers));
        FormationModel {
            resource_dir: ctx.resource_dir.clone(),
            followers,
            robots,
            sim: None,
        }
    }

    fn build(&self, v: &Values) -> Result<Simulation, ModelError> {
        let err = |e: &dyn std::fmt::Display| ModelError::Error(e.to_string());
        let dir = self.resource_dir.as_deref();
        let (rules, origin) = load_rules(v.string(vr::RULES), dir).map_err(|e| err(&e))?;
        let (c1, c1_origin) =
            load_rules(v.string(vr::FORMATION_RULES), dir).map_err(|e| err(&e))?;
        let mut scenario = formation_scenario(self.followers);
        scenario.target = [v.real(vr::TARGET_X), v.real(vr::TARGET_Y)];
        scenario.t_max = f64::INFINITY;
        scenario.dt = check_period(v.real(vr::CONTROL_PERIOD)).map_err(|e| err(&e))?;
        scenario.obstacles = obstacles::parse(v.string(vr::OBSTACLES)).map_err(|e| err(&e))?;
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
            spec.config.controller = ControllerSpec::Fuzzy {
                rules: rules.clone(),
                origin: origin.clone(),
            };
            if let Some(f) = spec.follower.as_mut() {
                f.rules = c1.clone();
                f.origin = c1_origin.clone();
            }
        }
        Simulation::new(&scenario, false).map_err(|e| err(&e))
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
                arrival_time: r.stats.arrived_at.unwrap_or(-1.0),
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
        let arrival_time = sim.all_arrived().then(|| {
            sim.robots
                .iter()
                .filter_map(|r| r.stats.arrived_at)
                .fold(0.0, f64::max)
        });
        write_outputs(
            VARIABLES,
            0,
            &FormationOut {
                error,
                arrival_time,
            },
            v,
        );
    }
}

impl Model for FormationModel {
    fn initialize(&mut self, v: &mut Values, _log: &mut Log) -> Result<(), ModelError> {
        self.sim = Some(self.build(v)?);
        self.write(v);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, log: &mut Log) -> Result<(), ModelError> {
        let Some(sim) = &mut self.sim else {
            return Err(ModelError::Error("not initialized".into()));
        };
        let target = [v.real(vr::TARGET_X), v.real(vr::TARGET_Y)];
        for r in sim.robots.iter_mut().filter(|r| r.follower.is_none()) {
            r.target = target;
        }
        if advance(sim, h).finished_now {
            log.event(format!(
                "every robot arrived at t = {:.3} s (communication point {:.3} s); the formation stops",
                sim.t,
                t + h
            ));
        }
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
