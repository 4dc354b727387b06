//! `Formation`: a leader and its followers (fig 19 by default), stepped by the
//! same `robot::simulation::sim::Simulation` as `wmr simulate`. Variables are named after the
//! scenario's robots: `leader.x`, `follower1.x`, `follower1.mode`, …
//!
//! The followers' internal state (link, switch, controller memory) is not
//! serializable in the robot crate, so an FMU state is the list of steps taken;
//! restoring rebuilds the simulation from the parameters and replays them, which
//! is exact because the simulation is deterministic (the link's drops use a
//! seeded generator).

use super::obstacles;
use crate::meta::{ModelInfo, Value, VarType, Variable, Vr};
use crate::model::{Context, Log, Model, ModelError};
use crate::registry::ModelKind;
use crate::values::Values;
use robot::blocks::kinematics::Pose;
use robot::control::formation::{reference_point, Offset};
use robot::control::fuzzy::NAVIGATION_FCL;
use robot::simulation::scenario::Scenario;
use robot::simulation::sim::Simulation;

/// `scenarios/fig19.toml`, compiled in: the default formation.
pub const FIG19_TOML: &str = include_str!("../../../scenarios/fig19.toml");

/// The fig 19 scenario.
pub fn fig19() -> Scenario {
    Scenario::parse(FIG19_TOML, "scenarios/fig19.toml", None)
        .unwrap_or_else(|e| panic!("the bundled fig19.toml does not parse: {e}"))
}

/// Value references of one robot's variables.
#[derive(Debug, Clone, Copy)]
struct RobotVrs {
    x0: Vr,
    y0: Vr,
    theta0: Vr,
    /// Follower only: slot distance and bearing.
    slot: Option<(Vr, Vr)>,
    x: Vr,
    y: Vr,
    theta: Vr,
    v_left: Vr,
    v_right: Vr,
    arrived: Vr,
    collisions: Vr,
    /// Follower only: mode and slot error.
    follower: Option<(Vr, Vr)>,
}

const TARGET_X: Vr = 0;
const TARGET_Y: Vr = 1;
const OBSTACLES: Vr = 2;
const FORMATION_ERROR: Vr = 3;

/// Lays out the variables for `scenario`'s robots; returns them and the per-robot vrs.
fn layout(scenario: &Scenario) -> (Vec<Variable>, Vec<RobotVrs>) {
    let mut vars = vec![
        Variable::parameter(TARGET_X, "target_x", Value::Real(scenario.target[0]))
            .unit("cm")
            .doc("Target of the leader, x"),
        Variable::parameter(TARGET_Y, "target_y", Value::Real(scenario.target[1]))
            .unit("cm")
            .doc("Target of the leader, y"),
        Variable::parameter(
            OBSTACLES,
            "obstacles",
            Value::String(obstacles::format(&scenario.obstacles)),
        )
        .doc("Segment obstacles \"x1 y1 x2 y2; ...\" in cm (default: fig 19)"),
        Variable::output(FORMATION_ERROR, "formation_error", VarType::Real)
            .unit("cm")
            .doc("RMS over the followers of the distance to their slot (eq. 5), now"),
    ];
    let mut next = vars.len() as Vr;
    let mut take = || {
        let v = next;
        next += 1;
        v
    };
    let mut robots = Vec::new();
    for spec in &scenario.robots {
        let n = &spec.name;
        let p = spec.start;
        let (x0, y0, theta0) = (take(), take(), take());
        vars.push(
            Variable::parameter(x0, &format!("{n}.x0"), Value::Real(p.x))
                .unit("cm")
                .doc("Start x"),
        );
        vars.push(
            Variable::parameter(y0, &format!("{n}.y0"), Value::Real(p.y))
                .unit("cm")
                .doc("Start y"),
        );
        vars.push(
            Variable::parameter(theta0, &format!("{n}.theta0"), Value::Real(p.theta))
                .unit("rad")
                .doc("Start heading, from +y, clockwise positive"),
        );
        let slot = spec.follower.as_ref().map(|f| {
            let (d, b) = (take(), take());
            vars.push(
                Variable::parameter(
                    d,
                    &format!("{n}.distance"),
                    Value::Real(f.offset.distance_cm),
                )
                .unit("cm")
                .doc(&format!("Slot distance d from {} (eq. 5)", f.follow)),
            );
            vars.push(
                Variable::parameter(
                    b,
                    &format!("{n}.bearing"),
                    Value::Real(f.offset.bearing_rad),
                )
                .unit("rad")
                .doc(&format!(
                    "Slot bearing beta from {}'s heading, clockwise positive",
                    f.follow
                )),
            );
            (d, b)
        });
        let out = |vr: Vr, what: &str, unit: &str, doc: &str| {
            Variable::output(vr, &format!("{n}.{what}"), VarType::Real)
                .unit(unit)
                .doc(doc)
        };
        let (x, y, theta, vl, vr_) = (take(), take(), take(), take(), take());
        vars.push(out(x, "x", "cm", "Position x"));
        vars.push(out(y, "y", "cm", "Position y"));
        vars.push(out(
            theta,
            "theta",
            "rad",
            "Heading, from +y, clockwise positive",
        ));
        vars.push(out(
            vl,
            "v_left",
            "cm/s",
            "Left wheel speed during the last step",
        ));
        vars.push(out(
            vr_,
            "v_right",
            "cm/s",
            "Right wheel speed during the last step",
        ));
        let (arrived, collisions) = (take(), take());
        vars.push(
            Variable::output(arrived, &format!("{n}.arrived"), VarType::Boolean)
                .doc("Leader: within 5 cm of the target; follower: within 5 cm of its slot with everyone stopped"),
        );
        vars.push(
            Variable::output(collisions, &format!("{n}.collisions"), VarType::Integer)
                .doc("Collision events so far (obstacles and robots)"),
        );
        let follower = spec.follower.as_ref().map(|_| {
            let (m, e) = (take(), take());
            vars.push(
                Variable::output(m, &format!("{n}.mode"), VarType::Integer)
                    .doc("Active controller: 1 = C1 formation keeping, 2 = C2 avoidance"),
            );
            vars.push(out(e, "error", "cm", "Distance to the slot (eq. 5)"));
            (m, e)
        });
        robots.push(RobotVrs {
            x0,
            y0,
            theta0,
            slot,
            x,
            y,
            theta,
            v_left: vl,
            v_right: vr_,
            arrived,
            collisions,
            follower,
        });
    }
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
        default_experiment: crate::meta::DefaultExperiment {
            start_time: 0.0,
            stop_time: 120.0,
            step_size: scenario.dt,
        },
        resources: vec![(
            super::robot_fmu::RULES_FILE.into(),
            NAVIGATION_FCL.as_bytes().to_vec(),
        )],
        guid_seed: String::new(),
    }
}

/// The Formation model.
pub struct FormationModel {
    robots: Vec<RobotVrs>,
    sim: Option<Simulation>,
    steps: Vec<u64>,
}

impl FormationModel {
    /// A new, uninitialized model.
    pub fn new(_ctx: &Context) -> Self {
        let (_, robots) = layout(&fig19());
        FormationModel {
            robots,
            sim: None,
            steps: Vec::new(),
        }
    }

    fn build(&self, v: &Values) -> Result<Simulation, ModelError> {
        let mut scenario = fig19();
        scenario.target = [v.real(TARGET_X), v.real(TARGET_Y)];
        scenario.obstacles = obstacles::parse(v.string(OBSTACLES)).map_err(ModelError::Error)?;
        for (spec, r) in scenario.robots.iter_mut().zip(&self.robots) {
            spec.start = Pose::new(v.real(r.x0), v.real(r.y0), v.real(r.theta0));
            if let (Some(f), Some((d, b))) = (spec.follower.as_mut(), r.slot) {
                f.offset = Offset {
                    distance_cm: v.real(d),
                    bearing_rad: v.real(b),
                };
            }
        }
        Simulation::new(&scenario, false).map_err(|e| ModelError::Error(e.to_string()))
    }

    fn write(&self, v: &mut Values) {
        let Some(sim) = &self.sim else { return };
        let mut sum = 0.0;
        let mut n = 0;
        for (r, vrs) in sim.robots.iter().zip(&self.robots) {
            let p = r.state.pose;
            v.set_real(vrs.x, p.x);
            v.set_real(vrs.y, p.y);
            v.set_real(vrs.theta, p.theta);
            v.set_real(vrs.v_left, r.signals.v_left);
            v.set_real(vrs.v_right, r.signals.v_right);
            v.set_boolean(vrs.arrived, r.stats.arrived_at.is_some());
            v.set_integer(vrs.collisions, r.stats.collisions() as i32);
            if let (Some(f), Some((mode, err))) = (&r.follower, vrs.follower) {
                let lead = sim.robots[f.followed()].state.pose;
                let slot = reference_point(lead.x, lead.y, lead.theta, f.offset());
                let e = (slot[0] - p.x).hypot(slot[1] - p.y);
                v.set_integer(mode, f.mode() as i32);
                v.set_real(err, e);
                sum += e * e;
                n += 1;
            }
        }
        v.set_real(
            FORMATION_ERROR,
            if n > 0 { (sum / n as f64).sqrt() } else { 0.0 },
        );
    }
}

impl Model for FormationModel {
    fn initialize(&mut self, v: &mut Values, _log: &mut Log) -> Result<(), ModelError> {
        self.sim = Some(self.build(v)?);
        self.steps.clear();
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
        let Some(sim) = &mut self.sim else {
            return Err(ModelError::Error("not initialized".into()));
        };
        sim.dt = h;
        sim.step();
        self.steps.push(h.to_bits());
        self.write(v);
        Ok(())
    }

    fn save_state(&self) -> Result<serde_json::Value, String> {
        if self.sim.is_none() {
            return Ok(serde_json::Value::Null);
        }
        serde_json::to_value(&self.steps).map_err(|e| e.to_string())
    }

    fn load_state(&mut self, state: serde_json::Value, values: &Values) -> Result<(), String> {
        if state.is_null() {
            self.sim = None;
            self.steps.clear();
            return Ok(());
        }
        let steps: Vec<u64> = serde_json::from_value(state).map_err(|e| e.to_string())?;
        let mut sim = self.build(values).map_err(|e| e.message().to_string())?;
        for &h in &steps {
            sim.dt = f64::from_bits(h);
            sim.step();
        }
        self.sim = Some(sim);
        self.steps = steps;
        Ok(())
    }
}
