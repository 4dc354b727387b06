//! The wireless link that carries the followed robot's state to a follower.
//!
//! Each step the followed robot broadcasts a [`Broadcast`]: its time-stamped pose,
//! its speed and turn rate, and whether it is avoiding. The link delays every
//! packet by a fixed latency and loses each one independently with a fixed
//! probability, drawn from a seeded generator so runs are reproducible. The default
//! [`LinkConfig::IDEAL`] delivers every packet at once.
//!
//! **What a follower does without fresh data.** It keeps the newest packet it has
//! received and, by default ([`DropPolicy::Extrapolate`]), dead-reckons the
//! sender's pose forward to "now" along the exact unicycle arc given by the
//! packet's speed and turn rate. That also compensates the latency, because every
//! packet is time-stamped. The prediction horizon is capped at
//! [`LinkConfig::max_extrapolation_s`]; beyond it the pose is held at the capped
//! prediction, because extrapolating a turn rate for long invents circles.
//!
//! Why extrapolate rather than hold: the leader moves 0.5 cm per 0.05 s step at
//! 10 cm/s, so holding the last pose makes the slot jump back by that much per lost
//! packet and the follower brakes and surges; the arc prediction is exact while the
//! leader's wheel speeds stay constant, which is most of the time. With no packet
//! ever received the follower has no reference (the estimate is `None`).
//! [`DropPolicy::Hold`] is available for comparison.

use crate::error::ParamError;
use crate::rng::SplitMix64;
use std::collections::VecDeque;

/// What the followed robot broadcasts each step.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Broadcast {
    /// Sender time stamp (s).
    pub t: f64,
    /// Position x (cm).
    pub x: f64,
    /// Position y (cm).
    pub y: f64,
    /// Heading θ (rad, from +y, clockwise positive).
    pub theta: f64,
    /// Forward speed (v_l + v_r)/2 (cm/s).
    pub v: f64,
    /// Turn rate θ̇ = (v_l − v_r)/l (rad/s).
    pub omega: f64,
    /// Whether the sender is avoiding an obstacle (a follower: whether it is in C2).
    pub avoiding: bool,
}

impl Broadcast {
    /// The sender's pose `[x, y, θ]` predicted `tau` seconds after the time stamp,
    /// along the exact arc of constant `v` and `omega`.
    pub fn predict(&self, tau: f64) -> [f64; 3] {
        let th1 = self.theta + self.omega * tau;
        if (self.omega * tau).abs() < 1e-9 {
            // Straight line (with the first-order turn term, exact in the limit).
            let th_mid = self.theta + 0.5 * self.omega * tau;
            [
                self.x + self.v * tau * th_mid.sin(),
                self.y + self.v * tau * th_mid.cos(),
                th1,
            ]
        } else {
            let r = self.v / self.omega;
            [
                self.x + r * (self.theta.cos() - th1.cos()),
                self.y + r * (th1.sin() - self.theta.sin()),
                th1,
            ]
        }
    }
}

/// What a follower does with a stale packet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum DropPolicy {
    /// Dead-reckon the newest packet to now (the default).
    Extrapolate,
    /// Use the newest packet's pose as it is.
    Hold,
}

impl DropPolicy {
    /// Parses `"extrapolate"` or `"hold"`.
    pub fn parse(s: &str) -> Result<DropPolicy, ParamError> {
        match s {
            "extrapolate" => Ok(DropPolicy::Extrapolate),
            "hold" => Ok(DropPolicy::Hold),
            other => Err(ParamError::UnknownWord {
                what: "drop policy",
                got: other.to_string(),
                expected: "\"extrapolate\" or \"hold\"",
            }),
        }
    }
}

/// Link parameters.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LinkConfig {
    /// Delay of every delivered packet (s, ≥ 0).
    pub latency_s: f64,
    /// Probability that a packet is lost, independently per packet, in [0, 1].
    pub drop_probability: f64,
    /// Seed of the drop generator.
    pub seed: u64,
    /// What the receiver does with stale data.
    pub on_drop: DropPolicy,
    /// Longest dead-reckoning horizon (s).
    pub max_extrapolation_s: f64,
}

impl LinkConfig {
    /// No latency, no loss.
    pub const IDEAL: LinkConfig = LinkConfig {
        latency_s: 0.0,
        drop_probability: 0.0,
        seed: 1,
        on_drop: DropPolicy::Extrapolate,
        max_extrapolation_s: 1.0,
    };

    /// Checks the ranges of the parameters.
    pub fn validate(&self) -> Result<(), ParamError> {
        if !(self.latency_s.is_finite() && self.latency_s >= 0.0) {
            return Err(ParamError::out_of_range(
                "latency_s",
                "a finite number >= 0",
                self.latency_s,
            ));
        }
        if !(0.0..=1.0).contains(&self.drop_probability) {
            return Err(ParamError::out_of_range(
                "drop_probability",
                "in [0, 1]",
                self.drop_probability,
            ));
        }
        if !(self.max_extrapolation_s.is_finite() && self.max_extrapolation_s >= 0.0) {
            return Err(ParamError::out_of_range(
                "max_extrapolation_s",
                "a finite number >= 0",
                self.max_extrapolation_s,
            ));
        }
        Ok(())
    }
}

impl Default for LinkConfig {
    fn default() -> LinkConfig {
        LinkConfig::IDEAL
    }
}

/// The sender's state as the receiver estimates it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// Estimated pose `[x, y, θ]` at the query time.
    pub pose: [f64; 3],
    /// Speed from the newest packet (cm/s).
    pub v: f64,
    /// Turn rate from the newest packet (rad/s).
    pub omega: f64,
    /// Avoidance flag from the newest packet.
    pub avoiding: bool,
    /// Age of the newest packet (s).
    pub age_s: f64,
}

/// One directed link from a sender to a receiver.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Link {
    config: LinkConfig,
    rng: SplitMix64,
    in_flight: VecDeque<Broadcast>,
    newest: Option<Broadcast>,
    sent: u64,
    dropped: u64,
}

impl Link {
    /// A link with `config` (validate it first).
    pub fn new(config: LinkConfig) -> Link {
        Link {
            config,
            rng: SplitMix64::new(config.seed),
            in_flight: VecDeque::new(),
            newest: None,
            sent: 0,
            dropped: 0,
        }
    }

    /// The parameters.
    pub fn config(&self) -> &LinkConfig {
        &self.config
    }

    /// Sends a packet; it is lost with the drop probability.
    pub fn send(&mut self, packet: Broadcast) {
        self.sent += 1;
        // Draw for every packet, even at p = 0, so the drop pattern of a seed does
        // not depend on the probability's value being exactly zero.
        let lost = self.rng.next_f64() < self.config.drop_probability;
        if lost {
            self.dropped += 1;
        } else {
            self.in_flight.push_back(packet);
        }
    }

    /// Delivers every packet whose latency has elapsed at `now` (s).
    pub fn deliver(&mut self, now: f64) {
        // A small tolerance so that a latency of k·dt arrives after exactly k steps.
        let tol = 1e-9 * now.abs().max(1.0);
        while let Some(p) = self.in_flight.front() {
            if p.t + self.config.latency_s <= now + tol {
                self.newest = self.in_flight.pop_front();
            } else {
                break;
            }
        }
    }

    /// The newest delivered packet.
    pub fn newest(&self) -> Option<&Broadcast> {
        self.newest.as_ref()
    }

    /// The sender's state at `now`, from the newest delivered packet and the policy.
    pub fn estimate(&self, now: f64) -> Option<Estimate> {
        let p = self.newest?;
        let age_s = (now - p.t).max(0.0);
        let pose = match self.config.on_drop {
            DropPolicy::Hold => [p.x, p.y, p.theta],
            DropPolicy::Extrapolate => p.predict(age_s.min(self.config.max_extrapolation_s)),
        };
        Some(Estimate {
            pose,
            v: p.v,
            omega: p.omega,
            avoiding: p.avoiding,
            age_s,
        })
    }

    /// Packets sent so far.
    pub fn sent(&self) -> u64 {
        self.sent
    }

    /// Packets lost so far.
    pub fn dropped(&self) -> u64 {
        self.dropped
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn packet(t: f64, v: f64, omega: f64) -> Broadcast {
        // A robot that started at the origin facing +y at t = 0 and has moved with
        // constant (v, omega) since: its exact pose at t.
        let p0 = Broadcast {
            t: 0.0,
            x: 0.0,
            y: 0.0,
            theta: 0.0,
            v,
            omega,
            avoiding: false,
        };
        let [x, y, theta] = p0.predict(t);
        Broadcast {
            t,
            x,
            y,
            theta,
            ..p0
        }
    }

    #[test]
    fn ideal_link_delivers_the_current_packet() {
        let mut link = Link::new(LinkConfig::IDEAL);
        assert!(link.estimate(0.0).is_none(), "nothing received yet");
        for k in 0..100 {
            let t = k as f64 * 0.05;
            let p = packet(t, 10.0, 0.2);
            link.send(p);
            link.deliver(t);
            let e = link.estimate(t).unwrap();
            assert_eq!(e.pose, [p.x, p.y, p.theta]);
            assert_eq!(e.age_s, 0.0);
        }
        assert_eq!(link.dropped(), 0);
    }

    #[test]
    fn latency_delays_by_whole_steps() {
        let cfg = LinkConfig {
            latency_s: 0.15,
            on_drop: DropPolicy::Hold,
            ..LinkConfig::IDEAL
        };
        let mut link = Link::new(cfg);
        for k in 0..10 {
            let t = k as f64 * 0.05;
            link.send(packet(t, 10.0, 0.0));
            link.deliver(t);
            let newest = link.newest().map(|p| p.t);
            if k < 3 {
                assert!(newest.is_none(), "step {k}");
            } else {
                let expected = (k - 3) as f64 * 0.05;
                assert!((newest.unwrap() - expected).abs() < 1e-12, "step {k}");
            }
        }
    }

    #[test]
    fn extrapolation_compensates_latency_exactly_on_an_arc() {
        let cfg = LinkConfig {
            latency_s: 0.3,
            ..LinkConfig::IDEAL
        };
        let mut link = Link::new(cfg);
        for k in 0..60 {
            let t = k as f64 * 0.05;
            link.send(packet(t, 12.0, -0.4));
            link.deliver(t);
            if let Some(e) = link.estimate(t) {
                let truth = packet(t, 12.0, -0.4);
                assert!((e.pose[0] - truth.x).abs() < 1e-9);
                assert!((e.pose[1] - truth.y).abs() < 1e-9);
                assert!((e.pose[2] - truth.theta).abs() < 1e-12);
                assert!((e.age_s - 0.3).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn drop_rate_matches_the_probability_and_the_seed_reproduces() {
        let cfg = LinkConfig {
            drop_probability: 0.1,
            seed: 99,
            ..LinkConfig::IDEAL
        };
        let run = |cfg: LinkConfig| {
            let mut link = Link::new(cfg);
            let mut pattern = Vec::new();
            for k in 0..20_000 {
                let t = k as f64 * 0.05;
                link.send(packet(t, 10.0, 0.0));
                link.deliver(t);
                pattern.push(link.newest().unwrap_or(&packet(-1.0, 0.0, 0.0)).t == t);
            }
            (link.dropped(), pattern)
        };
        let (dropped, a) = run(cfg);
        let frac = dropped as f64 / 20_000.0;
        assert!((frac - 0.1).abs() < 0.01, "{frac}");
        let (_, b) = run(cfg);
        assert_eq!(a, b, "same seed, same drops");
        let (_, c) = run(LinkConfig { seed: 100, ..cfg });
        assert_ne!(a, c, "another seed, other drops");
        assert_eq!(
            run(LinkConfig {
                drop_probability: 1.0,
                ..cfg
            })
            .0,
            20_000
        );
    }

    #[test]
    fn on_drop_hold_keeps_the_last_pose_and_extrapolate_predicts() {
        let mut hold = Link::new(LinkConfig {
            on_drop: DropPolicy::Hold,
            ..LinkConfig::IDEAL
        });
        let mut extra = Link::new(LinkConfig::IDEAL);
        let p = packet(1.0, 10.0, 0.0);
        hold.send(p);
        extra.send(p);
        hold.deliver(1.0);
        extra.deliver(1.0);
        // No packet at t = 1.05 and 1.10 (lost): the estimates diverge.
        let h = hold.estimate(1.1).unwrap();
        let e = extra.estimate(1.1).unwrap();
        assert_eq!(h.pose, [p.x, p.y, p.theta]);
        assert!((e.pose[1] - (p.y + 1.0)).abs() < 1e-9, "{:?}", e.pose);
        assert!((e.age_s - 0.1).abs() < 1e-12);
    }

    #[test]
    fn extrapolation_is_capped() {
        let mut link = Link::new(LinkConfig {
            max_extrapolation_s: 0.5,
            ..LinkConfig::IDEAL
        });
        let p = packet(0.0, 10.0, 0.0);
        link.send(p);
        link.deliver(0.0);
        let at_cap = link.estimate(0.5).unwrap();
        let later = link.estimate(30.0).unwrap();
        assert_eq!(at_cap.pose, later.pose);
        assert!((later.pose[1] - 5.0).abs() < 1e-12);
        assert!((later.age_s - 30.0).abs() < 1e-12);
    }

    #[test]
    fn predict_matches_fine_euler() {
        let p = Broadcast {
            t: 0.0,
            x: 3.0,
            y: -2.0,
            theta: 0.7,
            v: 9.0,
            omega: 0.9,
            avoiding: true,
        };
        let (mut x, mut y, mut th) = (p.x, p.y, p.theta);
        let n = 200_000;
        let h = 2.0 / n as f64;
        for _ in 0..n {
            let tm = th + 0.5 * p.omega * h;
            x += p.v * h * tm.sin();
            y += p.v * h * tm.cos();
            th += p.omega * h;
        }
        let q = p.predict(2.0);
        assert!(
            (q[0] - x).abs() < 1e-6 && (q[1] - y).abs() < 1e-6 && (q[2] - th).abs() < 1e-9,
            "{q:?} vs {:?}",
            [x, y, th]
        );
    }

    #[test]
    fn config_validation_and_policy_parsing() {
        assert!(LinkConfig::IDEAL.validate().is_ok());
        assert!(LinkConfig {
            latency_s: -0.1,
            ..LinkConfig::IDEAL
        }
        .validate()
        .is_err());
        assert!(LinkConfig {
            drop_probability: 1.5,
            ..LinkConfig::IDEAL
        }
        .validate()
        .is_err());
        assert!(LinkConfig {
            drop_probability: f64::NAN,
            ..LinkConfig::IDEAL
        }
        .validate()
        .is_err());
        assert_eq!(DropPolicy::parse("hold"), Ok(DropPolicy::Hold));
        assert_eq!(
            DropPolicy::parse("extrapolate"),
            Ok(DropPolicy::Extrapolate)
        );
        assert!(DropPolicy::parse("guess")
            .unwrap_err()
            .to_string()
            .contains("guess"));
    }
}
