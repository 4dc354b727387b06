//! C1, the formation controller of `rules/formation.fcl`, and the geometry that
//! turns a follower's pose and its slot into the controller's inputs.
//!
//! The FCL variables are `distance` (cm), `angle` (deg), `heading` (deg) and
//! `ref_speed` (cm/s) in, `v_left` and `v_right` (cm/s) out. Any rule file with
//! these names can replace the bundled one.

use super::reference::{reference_point, reference_velocity, Offset};
use crate::blocks::kinematics::{wrap_angle, Pose};
use crate::control::fuzzy::RulesError;

/// The bundled formation rules (`rules/formation.fcl`).
pub const FORMATION_FCL: &str = include_str!("../../../../rules/formation.fcl");

/// Input variable names, in [`C1Input`] order.
pub const INPUT_NAMES: [&str; 4] = ["distance", "angle", "heading", "ref_speed"];
/// Output variable names: left and right wheel speed.
pub const OUTPUT_NAMES: [&str; 2] = ["v_left", "v_right"];

/// Below this slot speed (cm/s) the slot's direction of motion is taken to be the
/// followed robot's heading, because a nearly still slot has no usable direction.
pub const STILL_SLOT_SPEED: f64 = 0.5;

/// The inputs of C1.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct C1Input {
    /// Distance from the follower to its slot, cm.
    pub distance: f64,
    /// Follower heading minus the slot's bearing, wrapped, degrees (> 0: slot on the left).
    pub angle: f64,
    /// Follower heading minus the slot's direction of motion, wrapped, degrees.
    pub heading: f64,
    /// Speed of the slot, cm/s.
    pub ref_speed: f64,
}

/// The slot of a follower as seen from the followed robot's (estimated) state.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Slot {
    /// Position of the reference point, cm.
    pub point: [f64; 2],
    /// Its velocity, cm/s.
    pub velocity: [f64; 2],
    /// The followed robot's heading, rad.
    pub leader_theta: f64,
}

impl Slot {
    /// The slot at `offset` from a robot at `pose` moving at speed `v` (cm/s) and
    /// turn rate `omega` (rad/s).
    pub fn of(pose: [f64; 3], v: f64, omega: f64, offset: Offset) -> Slot {
        Slot {
            point: reference_point(pose[0], pose[1], pose[2], offset),
            velocity: reference_velocity(pose[2], v, omega, offset),
            leader_theta: pose[2],
        }
    }

    /// C1's inputs for a follower at `pose`.
    pub fn c1_input(&self, pose: &Pose) -> C1Input {
        let dx = self.point[0] - pose.x;
        let dy = self.point[1] - pose.y;
        let distance = dx.hypot(dy);
        let bearing = if distance > 0.0 {
            dx.atan2(dy)
        } else {
            pose.theta
        };
        let speed = self.velocity[0].hypot(self.velocity[1]);
        let direction = if speed > STILL_SLOT_SPEED {
            self.velocity[0].atan2(self.velocity[1])
        } else {
            self.leader_theta
        };
        C1Input {
            distance,
            angle: wrap_angle(pose.theta - bearing).to_degrees(),
            heading: wrap_angle(pose.theta - direction).to_degrees(),
            ref_speed: speed,
        }
    }
}

/// The compiled C1 controller.
#[derive(Debug, Clone)]
pub struct FormationController {
    engine: fuzzy_dsl::Engine,
    input_pos: [usize; 4],
    output_pos: [usize; 2],
    inputs: Vec<f64>,
    outputs: Vec<f64>,
}

impl FormationController {
    /// Compiles FCL source (its first function block). Errors carry the rendered
    /// diagnostics, or name the missing variable.
    pub fn from_fcl(src: &str, file_name: &str) -> Result<FormationController, RulesError> {
        let engine = fuzzy_dsl::Engine::from_fcl(src).map_err(|diags| {
            RulesError::Fcl(fuzzy_dsl::diag::render_all(&diags, src, file_name))
        })?;
        let mut input_pos = [0; 4];
        for (slot, name) in input_pos.iter_mut().zip(INPUT_NAMES) {
            *slot = engine
                .input_index(name)
                .ok_or_else(|| RulesError::MissingVariable {
                    context: format!("{file_name}: "),
                    rules: "formation rules",
                    kind: "input",
                    name,
                    need: &INPUT_NAMES,
                })?;
        }
        let mut output_pos = [0; 2];
        for (slot, name) in output_pos.iter_mut().zip(OUTPUT_NAMES) {
            *slot = engine
                .output_index(name)
                .ok_or_else(|| RulesError::MissingVariable {
                    context: format!("{file_name}: "),
                    rules: "formation rules",
                    kind: "output",
                    name,
                    need: &OUTPUT_NAMES,
                })?;
        }
        let inputs = vec![0.0; engine.input_names().len()];
        let outputs = vec![0.0; engine.output_names().len()];
        Ok(FormationController {
            engine,
            input_pos,
            output_pos,
            inputs,
            outputs,
        })
    }

    /// The bundled controller.
    pub fn bundled() -> Result<FormationController, RulesError> {
        FormationController::from_fcl(FORMATION_FCL, "formation.fcl")
    }

    /// Wheel speeds `(v_left, v_right)` in cm/s for `input`.
    pub fn command(&mut self, input: &C1Input) -> (f64, f64) {
        let values = [input.distance, input.angle, input.heading, input.ref_speed];
        for (pos, v) in self.input_pos.iter().zip(values) {
            self.inputs[*pos] = v;
        }
        self.engine.evaluate(&self.inputs, &mut self.outputs);
        (
            self.outputs[self.output_pos[0]],
            self.outputs[self.output_pos[1]],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c1() -> FormationController {
        FormationController::bundled().expect("bundled formation.fcl compiles")
    }

    #[test]
    fn in_the_slot_it_copies_the_slot_speed() {
        let mut c = c1();
        for v in [0.0, 5.0, 10.0, 15.0] {
            let (l, r) = c.command(&C1Input {
                distance: 0.0,
                angle: 0.0,
                heading: 0.0,
                ref_speed: v,
            });
            assert!((l - v).abs() < 1e-9 && (r - v).abs() < 1e-9, "{v}: {l} {r}");
        }
    }

    #[test]
    fn speeds_up_when_the_slot_is_ahead_and_slows_when_behind() {
        let mut c = c1();
        let at = |c: &mut FormationController, angle: f64| {
            c.command(&C1Input {
                distance: 8.0,
                angle,
                heading: 0.0,
                ref_speed: 10.0,
            })
        };
        let (l, r) = at(&mut c, 0.0);
        assert!(l > 12.0 && (l - r).abs() < 1e-9, "{l} {r}");
        let (l, r) = at(&mut c, 180.0);
        assert!(l < 8.0 && (l - r).abs() < 1e-9, "{l} {r}");
    }

    #[test]
    fn turns_toward_the_slot_and_toward_its_direction() {
        let mut c = c1();
        // Slot on the left (angle > 0): the right wheel is faster (turn left).
        let (l, r) = c.command(&C1Input {
            distance: 8.0,
            angle: 60.0,
            heading: 0.0,
            ref_speed: 10.0,
        });
        assert!(r > l + 2.0, "{l} {r}");
        let (l2, r2) = c.command(&C1Input {
            distance: 8.0,
            angle: -60.0,
            heading: 0.0,
            ref_speed: 10.0,
        });
        assert!(
            (l2 - r).abs() < 1e-9 && (r2 - l).abs() < 1e-9,
            "mirror symmetric"
        );
        // In the slot but pointing right of the slot's motion: turn left.
        let (l, r) = c.command(&C1Input {
            distance: 0.0,
            angle: 0.0,
            heading: 20.0,
            ref_speed: 10.0,
        });
        assert!(r > l + 2.0, "{l} {r}");
    }

    #[test]
    fn stops_in_a_still_slot() {
        let mut c = c1();
        let (l, r) = c.command(&C1Input {
            distance: 0.0,
            angle: 90.0,
            heading: 0.0,
            ref_speed: 0.0,
        });
        assert_eq!((l, r), (0.0, 0.0));
    }

    #[test]
    fn slot_geometry() {
        // Leader at the origin facing +y at 10 cm/s, not turning: the slot is at
        // (25, -43.3) and moves along +y at 10 cm/s.
        let s = Slot::of([0.0, 0.0, 0.0], 10.0, 0.0, Offset::PAPER);
        assert!((s.point[0] - 25.0).abs() < 1e-9);
        assert!((s.velocity[0]).abs() < 1e-9 && (s.velocity[1] - 10.0).abs() < 1e-9);
        // A follower 10 cm left of the slot, facing +y: the slot is on its right.
        let i = s.c1_input(&Pose::new(15.0, s.point[1], 0.0));
        assert!((i.distance - 10.0).abs() < 1e-9);
        assert!((i.angle + 90.0).abs() < 1e-9, "{}", i.angle);
        assert!(i.heading.abs() < 1e-9);
        assert!((i.ref_speed - 10.0).abs() < 1e-9);
        // A still slot: direction falls back to the leader's heading.
        let still = Slot::of([0.0, 0.0, 1.0], 0.0, 0.0, Offset::PAPER);
        let i = still.c1_input(&Pose::new(0.0, 0.0, 0.5));
        assert!((i.heading - (-0.5f64).to_degrees()).abs() < 1e-9);
        assert_eq!(i.ref_speed, 0.0);
        // Exactly in the slot: the distance is 0 and the angle 0.
        let i = s.c1_input(&Pose::new(s.point[0], s.point[1], 0.3));
        assert_eq!((i.distance, i.angle), (0.0, 0.0));
    }

    #[test]
    fn wrong_rules_are_clear_errors() {
        let err = FormationController::from_fcl("FUNCTION_BLOCK x", "bad.fcl").unwrap_err();
        assert!(err.to_string().contains("bad.fcl"), "{err}");
        let nav_like = "FUNCTION_BLOCK t
VAR_INPUT distance : REAL; END_VAR
VAR_OUTPUT v_left : REAL; END_VAR
FUZZIFY distance TERM z := (0, 1) (10, 0); END_FUZZIFY
DEFUZZIFY v_left TERM z := (0, 1) (10, 0); METHOD : COG; DEFAULT := 0; RANGE := (0 .. 10); END_DEFUZZIFY
RULEBLOCK r AND : MIN; ACT : MIN; ACCU : MAX; RULE 1 : IF distance IS z THEN v_left IS z; END_RULEBLOCK
END_FUNCTION_BLOCK";
        let err = FormationController::from_fcl(nav_like, "nav.fcl").unwrap_err();
        assert!(err.to_string().contains("`angle`"), "{err}");
    }
}
