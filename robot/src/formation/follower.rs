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
use crate::kinematics::Pose;

/// What C2 steers for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum C2Target {
    /// The follower's slot (reference point), as the issue specifies.
    #[default]
    Slot,
    /// A point on the followed robot's recorded track while that robot moves
    /// (see [`Trail`]); the slot once the follower has caught up or the robot stops.
    Track,
}

impl C2Target {
    /// Parses `"slot"` or `"track"`.
    pub fn parse(s: &str) -> Result<C2Target, String> {
        match s {
            "slot" => Ok(C2Target::Slot),
            "track" => Ok(C2Target::Track),
            other => Err(format!(
                "unknown C2 target \"{other}\" (expected \"slot\" or \"track\")"
            )),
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
            c2_target: C2Target::Slot,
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

    /// Statistics of the run so far.
    pub stats: FollowerStats,
}

impl Follower {
    /// Builds a follower of robot index `followed`, whose chain of followed robots
    /// ends at robot index `root` (the leader), with rays of `sensor_range` cm.
    pub fn new(
        spec: &FollowerSpec,
        followed: usize,
        root: usize,
        sensor_range: f64,
    ) -> Result<Follower, String> {
        spec.link.validate().map_err(|e| format!("link: {e}"))?;
        let switching = spec
            .switching
            .unwrap_or_else(|| SwitchConfig::for_range(sensor_range));
        switching
            .validate()
            .map_err(|e| format!("switching: {e}"))?;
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

            stats: FollowerStats::default(),
        })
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
    /// with [`C2Target::Track`] while in C2 and the followed robot moves, the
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
            let moving = e.v.abs() > super::run::STOP_SPEED;
            if moving && self.mode() == Mode::Avoidance {
                if let Some(p) = self.trail.pursuit([own.x, own.y], self.offset.distance_cm) {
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
