//! The formation part of the run loop. The simulation owns it:
//! [`super::sim::Simulation`] calls these steps, which work on the robots of
//! [`super::fleet`] with the controllers of [`crate::control::formation`] and never
//! call back into the loop. A scenario without followers runs as without them:
//!
//! 1. [`broadcasts`] at the start of a step: every robot's packet (pose at the
//!    step's start, the speed and turn rate of its last command, its avoidance
//!    flag), so the result does not depend on robot order;
//! 2. [`Follower::receive`] before a follower's sensing, which makes its slot the
//!    target of C2;
//! 3. [`select`] after the navigation controller: C1 or C2;
//! 4. [`observe`] after the move: formation errors and followers' arrival.
//!
//! [`attach`] also ranks the followers of each robot by their slots' along-track
//! lag, so that followers retracing the same track queue up
//! ([`Follower::set_track_rank`]).
//!
//! A robot that follows nobody reports `avoiding` while any of its rays, after the
//! sensor memory, reads less than [`LEADER_AVOID_FRACTION`] of its range; a
//! follower reports it while it is in C2, so avoidance propagates down a column.
//!
//! A follower **arrives** when the leader at the head of its chain has arrived and
//! stopped, and the follower is within [`ARRIVAL_RADIUS`] of its true slot and has
//! stopped too (both wheels below [`STOP_SPEED`]).

use super::fleet::{SimRobot, ARRIVAL_RADIUS};
use super::scenario::Scenario;
use super::SimError;
use crate::control::formation::follower::{broadcast, Follower, STOP_SPEED};
use crate::control::formation::link::Broadcast;
use crate::control::formation::reference::reference_point;
use crate::control::formation::spec::root_of;
use crate::control::formation::stats::{FollowerMetrics, FormationMetrics, SETTLE_S};
use crate::control::formation::switching::Mode;

/// Fraction of the ray range below which a leader's reading counts as avoiding
/// (the followers' default C2 entry threshold uses the same fraction).
pub const LEADER_AVOID_FRACTION: f64 = 0.9;

/// Builds the followers of `scenario` into `robots` (same order).
pub fn attach(scenario: &Scenario, robots: &mut [SimRobot]) -> Result<(), SimError> {
    let followed: Vec<Option<usize>> = scenario
        .robots
        .iter()
        .map(|spec| {
            spec.follower
                .as_ref()
                .and_then(|f| scenario.robots.iter().position(|o| o.name == f.follow))
        })
        .collect();
    for (i, spec) in scenario.robots.iter().enumerate() {
        let Some(f) = &spec.follower else { continue };
        let j = followed[i].ok_or_else(|| SimError::UnknownLeader {
            robot: spec.name.clone(),
            follows: f.follow.clone(),
        })?;
        let root = root_of(&followed, i);
        let radius = scenario.robots[j].config.kinematics.radius;
        let follower =
            Follower::new(f, j, root, spec.config.sensors.reach(), radius).map_err(|source| {
                SimError::Follower {
                    robot: spec.name.clone(),
                    source,
                }
            })?;
        let lead = robots[j].state.pose;
        robots[i].target = reference_point(lead.x, lead.y, lead.theta, f.offset);
        robots[i].follower = Some(follower);
    }
    // Followers of the same robot queue on its track in the order of their slots'
    // along-track lag (ties in scenario order).
    let lag = |k: usize| {
        scenario.robots[k]
            .follower
            .as_ref()
            .map_or(0.0, |f| f.offset.along_track_lag_cm())
    };
    for i in 0..robots.len() {
        let rank = (0..robots.len())
            .filter(|&k| k != i && followed[k].is_some() && followed[k] == followed[i])
            .filter(|&k| lag(k) < lag(i) || (lag(k) == lag(i) && k < i))
            .count();
        if let Some(f) = &mut robots[i].follower {
            f.set_track_rank(rank);
        }
    }
    Ok(())
}

/// Whether the scenario's robots include followers.
pub fn has_followers(robots: &[SimRobot]) -> bool {
    robots.iter().any(|r| r.follower.is_some())
}

/// Fills `out` with every robot's packet at time `t`; `steps` is the number of
/// steps taken so far (before the first step there are no readings yet).
pub fn broadcasts(t: f64, steps: u64, robots: &[SimRobot], out: &mut Vec<Broadcast>) {
    out.clear();
    out.extend(robots.iter().map(|r| {
        let c = r.robot.config();
        let avoiding = match &r.follower {
            Some(f) => f.mode() == Mode::Avoidance,
            None => {
                steps > 0
                    && r.signals
                        .memory
                        .iter()
                        .zip(c.sensors.rays())
                        .any(|(&m, ray)| m < LEADER_AVOID_FRACTION * ray.range)
            }
        };
        broadcast(
            t,
            &r.state.pose,
            r.signals.v_left,
            r.signals.v_right,
            c.kinematics.wheel_base,
            avoiding,
        )
    }));
}

/// The wheel speeds robot `r` applies this step: the navigation controller's
/// `(v_left, v_right)` for a robot that follows nobody, or the follower's choice
/// between C1 (through the safety reflex) and that command (C2). The signals are
/// updated to match.
pub fn select(r: &mut SimRobot, v_left: f64, v_right: f64, dt: f64) -> (f64, f64) {
    let Some(f) = &mut r.follower else {
        return (v_left, v_right);
    };
    let (mut vl, mut vr) = f.command(&r.state.pose, &r.signals.memory, (v_left, v_right), dt);
    if f.mode() == Mode::Formation {
        // C1 is blind by design; the safety reflex still guards its command (C2's
        // has passed the reflex in `Robot::control` already).
        (vl, vr) = r.robot.reflex(&r.state, &r.signals.raw, (vl, vr));
    }
    let k = &r.robot.config().kinematics;
    let (vl, vr) = (k.clamp_speed(vl), k.clamp_speed(vr));
    r.signals.v_left = vl;
    r.signals.v_right = vr;
    r.signals.rates = k.rates(&r.state.pose, vl, vr);
    (vl, vr)
}

/// Records formation errors and followers' arrival after a step ending at `t`.
pub fn observe(t: f64, robots: &mut [SimRobot]) {
    for i in 0..robots.len() {
        let Some(f) = &robots[i].follower else {
            continue;
        };
        let (j, root, offset, mode) = (f.followed(), f.root(), f.offset(), f.mode());
        let lead = robots[j].state.pose;
        let slot = reference_point(lead.x, lead.y, lead.theta, offset);
        let p = robots[i].state.pose;
        let error = (slot[0] - p.x).hypot(slot[1] - p.y);
        let nearest = robots
            .iter()
            .enumerate()
            .filter(|(k, _)| *k != i)
            .map(|(_, o)| (o.state.pose.x - p.x).hypot(o.state.pose.y - p.y))
            .fold(f64::INFINITY, f64::min);
        let stopped = |r: &SimRobot| {
            r.signals.v_left.abs() < STOP_SPEED && r.signals.v_right.abs() < STOP_SPEED
        };
        let root_done = robots[root].stats.arrived_at.is_some() && stopped(&robots[root]);
        let arrived_now = root_done && error <= ARRIVAL_RADIUS && stopped(&robots[i]);
        let r = &mut robots[i];
        if let Some(f) = &mut r.follower {
            f.stats.observe(t, error, mode, nearest);
        }
        if r.stats.arrived_at.is_none() && arrived_now {
            r.stats.arrived_at = Some(t);
        }
    }
}

/// The formation metrics of a run (`None` without followers).
pub fn metrics(robots: &[SimRobot]) -> Option<FormationMetrics> {
    if !has_followers(robots) {
        return None;
    }
    let mut followers = Vec::new();
    let (mut sum_sq, mut n) = (0.0, 0u64);
    let (mut steps, mut c2_steps) = (0u64, 0u64);
    let mut max_c1: Option<f64> = None;
    let mut max_c2: Option<f64> = None;
    let mut regroup: Option<Option<f64>> = None;
    let mut min_distance = f64::INFINITY;
    for r in robots {
        let Some(f) = &r.follower else { continue };
        let s = &f.stats;
        let (ss, nn) = s.c1_sums();
        sum_sq += ss;
        n += nn;
        let (st, c2) = s.step_counts();
        steps += st;
        c2_steps += c2;
        max_c1 = max_opt(max_c1, s.max_c1());
        max_c2 = max_opt(max_c2, s.max_c2());
        if s.avoided() {
            // The formation has regrouped when every follower that avoided has.
            regroup = Some(match (regroup.unwrap_or(Some(0.0)), s.regroup_time()) {
                (Some(a), Some(b)) => Some(a.max(b)),
                _ => None,
            });
        }
        min_distance = min_distance.min(s.min_distance);
        followers.push(FollowerMetrics {
            name: r.name.clone(),
            follows: robots[f.followed()].name.clone(),
            offset: [f.offset().distance_cm, f.offset().bearing_deg()],
            rms_cm: s.rms_c1(),
            max_error_cm: s.max_c1(),
            rms_c2_cm: s.rms_c2(),
            max_error_c2_cm: s.max_c2(),
            c2_fraction: s.c2_fraction(),
            switches: s.switches(),
            regroup_time_s: s.regroup_time(),
            final_error_cm: s.error,
            final_mode: f.mode().number(),
            packets_sent: f.link().sent(),
            packets_dropped: f.link().dropped(),
        });
    }
    Some(FormationMetrics {
        rms_cm: (n > 0).then(|| (sum_sq / n as f64).sqrt()),
        max_error_cm: max_c1,
        max_error_c2_cm: max_c2,
        c2_fraction: if steps == 0 {
            0.0
        } else {
            c2_steps as f64 / steps as f64
        },
        regroup_time_s: regroup.flatten(),
        min_inter_robot_distance_cm: min_distance.is_finite().then_some(min_distance),
        settle_s: SETTLE_S,
        followers,
    })
}

fn max_opt(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(a), Some(b)) => Some(a.max(b)),
        (a, b) => a.or(b),
    }
}
