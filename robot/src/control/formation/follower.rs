//! One follower: its link to the followed robot, its C1/C2 switch, the C1
//! controller, and its formation statistics.
//!
//! Each step the simulation calls [`Follower::receive`] with the followed robot's
//! broadcast (which yields the slot that C2 steers for), runs the robot's sensing
//! and navigation controller (C2) toward that slot, and then calls
//! [`Follower::command`], which updates the switch from the follower's own
//! (remembered) sensor readings and the followed robot's avoidance flag, and
//! returns C1's or C2's wheel speeds.

use super::controller::{C1Input, FormationController, Slot, FORMATION_FCL};
use super::link::{Broadcast, Link, LinkConfig};
use super::reference::Offset;
use super::stats::FollowerStats;
use super::switching::{Mode, Switch, SwitchConfig};
use super::trail::Trail;
use crate::blocks::kinematics::Pose;
use crate::control::fuzzy::RulesError;
use crate::error::ParamError;

/// Why a follower could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FollowerError {
    /// A bad link parameter.
    #[error("link: {0}")]
    Link(ParamError),
    /// A bad switching threshold.
    #[error("switching: {0}")]
    Switching(ParamError),
    /// The formation rules (C1) did not load.
    #[error(transparent)]
    Rules(#[from] RulesError),
}

/// Wheel speeds below this (cm/s) count as stopped.
pub const STOP_SPEED: f64 = 0.5;

/// With [`C2Target::Track`], a follower in C2 leaves the track for its slot once
/// the situation has been calm (own rays clear, the followed robot not avoiding)
/// for this many hold times ([`SwitchConfig::hold_s`]): then the navigation
/// controller turns it toward the slot, the slot comes ahead, and after one more
/// hold time the switch returns to C1. On the track behind the leader the slot is
/// usually beside or behind the follower, so without this step the "slot ahead"
/// exit condition would keep it in C2.
pub const TRACK_CALM_HOLDS: f64 = 2.0;

/// What C2 steers for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum C2Target {
    /// Always the follower's slot (reference point), as the issue words it.
    Slot,
    /// The default: a point on the followed robot's recorded track while that
    /// robot moves (see [`Trail`]), so the follower retraces a way that a robot of
    /// its size got through, at most up to [`Follower::track_gap_cm`] behind it;
    /// the slot once the robot stops, or once the situation has been calm for
    /// [`TRACK_CALM_HOLDS`] hold times. The slot, 25 cm beside the leader's path
    /// in the paper's formation, often lies across the obstacle that the leader
    /// is going round.
    #[default]
    Track,
}

impl C2Target {
    /// Parses `"slot"` or `"track"`.
    pub fn parse(s: &str) -> Result<C2Target, ParamError> {
        match s {
            "slot" => Ok(C2Target::Slot),
            "track" => Ok(C2Target::Track),
            other => Err(ParamError::UnknownWord {
                what: "C2 target",
                got: other.to_string(),
                expected: "\"slot\" or \"track\"",
            }),
        }
    }
}

/// What a scenario says about a follower.
#[derive(Debug, Clone, PartialEq)]
pub struct FollowerSpec {
    /// Name of the robot it follows (the leader or another follower).
    pub follow: String,
    /// Its slot relative to that robot.
    pub offset: Offset,
    /// The link carrying that robot's state.
    pub link: LinkConfig,
    /// Switching thresholds; `None`: [`SwitchConfig::for_range`] of its sensor range.
    pub switching: Option<SwitchConfig>,
    /// What C2 steers for.
    pub c2_target: C2Target,
    /// C1's FCL source.
    pub rules: String,
    /// Where the rules came from, for diagnostics.
    pub origin: String,
}

impl FollowerSpec {
    /// A follower of `follow` at `offset` with an ideal link, the default switch and
    /// the bundled C1 rules.
    pub fn new(follow: impl Into<String>, offset: Offset) -> FollowerSpec {
        FollowerSpec {
            follow: follow.into(),
            offset,
            link: LinkConfig::IDEAL,
            switching: None,
            c2_target: C2Target::default(),
            rules: FORMATION_FCL.to_string(),
            origin: "formation.fcl".to_string(),
        }
    }
}

/// A follower in a running simulation.
#[derive(Debug, Clone)]
pub struct Follower {
    followed: usize,
    root: usize,
    offset: Offset,
    link: Link,
    switch: Switch,
    c1: FormationController,
    slot: Option<Slot>,
    input: C1Input,
    c2_target: C2Target,
    trail: Trail,
    track_gap_cm: f64,
    queue_spacing_cm: f64,

    /// Statistics of the run so far.
    pub stats: FollowerStats,
}

/// What a follower carries from step to step: everything but its compiled C1
/// controller and its configuration, so that a run can be saved and restored
/// into a follower built from the same spec.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct FollowerMemory {
    link: Link,
    switch: Switch,
    slot: Option<Slot>,
    input: C1Input,
    trail: Trail,
    track_gap_cm: f64,
    stats: FollowerStats,
}

impl Follower {
    /// Builds a follower of robot index `followed`, whose chain of followed robots
    /// ends at robot index `root` (the leader), with rays of `sensor_range` cm;
    /// `followed_radius_cm` is the body radius of the followed robot.
    pub fn new(
        spec: &FollowerSpec,
        followed: usize,
        root: usize,
        sensor_range: f64,
        followed_radius_cm: f64,
    ) -> Result<Follower, FollowerError> {
        spec.link.validate().map_err(FollowerError::Link)?;
        let switching = spec
            .switching
            .unwrap_or_else(|| SwitchConfig::for_range(sensor_range));
        switching.validate().map_err(FollowerError::Switching)?;
        let c1 = FormationController::from_fcl(&spec.rules, &spec.origin)?;
        Ok(Follower {
            followed,
            root,
            offset: spec.offset,
            link: Link::new(spec.link),
            switch: Switch::new(switching),
            c1,
            slot: None,
            input: C1Input::default(),
            c2_target: spec.c2_target,
            trail: Trail::default(),
            track_gap_cm: sensor_range + followed_radius_cm,
            queue_spacing_cm: sensor_range + followed_radius_cm,

            stats: FollowerStats::default(),
        })
    }

    /// A copy of the state that changes during a run.
    pub fn memory(&self) -> FollowerMemory {
        FollowerMemory {
            link: self.link.clone(),
            switch: self.switch.clone(),
            slot: self.slot,
            input: self.input,
            trail: self.trail.clone(),
            track_gap_cm: self.track_gap_cm,
            stats: self.stats.clone(),
        }
    }

    /// Restores a [`Follower::memory`] copy taken from a follower of the same spec.
    pub fn restore_memory(&mut self, m: FollowerMemory) {
        self.link = m.link;
        self.switch = m.switch;
        self.slot = m.slot;
        self.input = m.input;
        self.trail = m.trail;
        self.track_gap_cm = m.track_gap_cm;
        self.stats = m.stats;
    }

    /// Index of the followed robot.
    pub fn followed(&self) -> usize {
        self.followed
    }

    /// Index of the leader at the head of the chain.
    pub fn root(&self) -> usize {
        self.root
    }

    /// The slot offset.
    pub fn offset(&self) -> Offset {
        self.offset
    }

    /// The active controller.
    pub fn mode(&self) -> Mode {
        self.switch.mode()
    }

    /// How far behind the followed robot, along its track, a follower in C2 with
    /// [`C2Target::Track`] stays (cm): [`Follower::queue_spacing_cm`] times its
    /// place in the queue plus one (see [`Follower::set_track_rank`]).
    pub fn track_gap_cm(&self) -> f64 {
        self.track_gap_cm
    }

    /// The spacing of followers queued on a track (cm): the follower's ray range
    /// plus the followed robot's radius (35 cm by default), so that a follower
    /// trailing at that distance does not see the robot ahead as an obstacle.
    /// It is shorter than the along-track lag of the paper's slot (43.3 cm), so a
    /// follower in its slot when the leader starts avoiding pursues the track at
    /// once rather than counting as caught up.
    pub fn queue_spacing_cm(&self) -> f64 {
        self.queue_spacing_cm
    }

    /// Places this follower `rank` places back in the queue of followers of the
    /// same robot (0 = first): its track gap is `(rank + 1)` times
    /// [`Follower::queue_spacing_cm`], so followers that retrace the same track
    /// line up instead of converging on one point.
    pub fn set_track_rank(&mut self, rank: usize) {
        self.track_gap_cm = (rank + 1) as f64 * self.queue_spacing_cm;
    }

    /// The link (for its packet counters).
    pub fn link(&self) -> &Link {
        &self.link
    }

    /// The slot estimated from the link this step (`None` before the first packet).
    pub fn slot(&self) -> Option<&Slot> {
        self.slot.as_ref()
    }

    /// C1's inputs of this step.
    pub fn c1_input(&self) -> &C1Input {
        &self.input
    }

    /// Whether the followed robot reports (in its newest packet) that it is avoiding.
    pub fn followed_avoiding(&self) -> bool {
        self.link.newest().is_some_and(|p| p.avoiding)
    }

    /// Sends the followed robot's `packet` over the link, takes delivery of what
    /// has arrived by `t`, and returns the target for C2: the estimated slot (or,
    /// with [`C2Target::Track`] while in C2, the followed robot moves and the
    /// situation has not yet been calm for [`TRACK_CALM_HOLDS`] hold times, the
    /// pursuit point on its track), or the follower's own position while nothing
    /// has been received.
    pub fn receive(&mut self, t: f64, packet: Broadcast, own: &Pose) -> [f64; 2] {
        self.link.send(packet);
        self.link.deliver(t);
        let estimate = self.link.estimate(t);
        self.slot = estimate.map(|e| Slot::of(e.pose, e.v, e.omega, self.offset));
        let Some(e) = estimate else {
            return [own.x, own.y];
        };
        if self.c2_target == C2Target::Track {
            self.trail.record([e.pose[0], e.pose[1]]);
            // Keep the follower's place on the track current in C1 too.
            self.trail.locate([own.x, own.y]);
            let moving = e.v.abs() > STOP_SPEED;
            let calm_s = TRACK_CALM_HOLDS * self.switch.config().hold_s;
            let calm = self.switch.calm_for_s() >= calm_s - 1e-9;
            if moving && self.mode() == Mode::Avoidance && !calm {
                if let Some(p) = self.trail.pursuit([own.x, own.y], self.track_gap_cm) {
                    return p;
                }
            }
        }
        self.slot.map_or([own.x, own.y], |s| s.point)
    }

    /// Picks the controller for this step and returns its wheel speeds.
    ///
    /// `readings` are the follower's ray readings after the sensor memory, `c2`
    /// the navigation controller's command toward the slot, `dt` the step.
    pub fn command(
        &mut self,
        pose: &Pose,
        readings: &[f64],
        c2: (f64, f64),
        dt: f64,
    ) -> (f64, f64) {
        let own_min = readings.iter().copied().fold(f64::INFINITY, f64::min);
        let followed_avoiding = self.followed_avoiding();
        let input = self.slot.map(|s| s.c1_input(pose));
        let ahead = input.is_none_or(|i| self.switch.slot_ahead(i.distance, i.angle));
        let mode = self.switch.update(own_min, followed_avoiding, ahead, dt);
        self.input = input.unwrap_or_default();
        match (input, mode) {
            (Some(i), Mode::Formation) => self.c1.command(&i),
            // No reference yet: hold still rather than guess.
            (None, Mode::Formation) => (0.0, 0.0),
            (_, Mode::Avoidance) => c2,
        }
    }
}

/// The packet a robot broadcasts at time `t`: its pose, the speed and turn rate of
/// its last wheel command, and whether it is avoiding.
pub fn broadcast(
    t: f64,
    pose: &Pose,
    v_left: f64,
    v_right: f64,
    wheel_base: f64,
    avoiding: bool,
) -> Broadcast {
    Broadcast {
        t,
        x: pose.x,
        y: pose.y,
        theta: pose.theta,
        v: 0.5 * (v_left + v_right),
        omega: (v_left - v_right) / wheel_base,
        avoiding,
    }
}
