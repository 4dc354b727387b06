//! Formation statistics of a run.
//!
//! The formation error of a follower is the distance from its centre to its true
//! slot, computed from the followed robot's true pose (not the link's estimate).
//! Samples are taken after every step. Only samples from [`SETTLE_S`] on count for
//! the RMS and maximum errors, kept apart for C1 (formation mode) and C2 (avoidance
//! mode), so the RMS measures how well the formation is kept, not how far the
//! robots were apart at the start or while avoiding.

use super::switching::Mode;
use serde::{Deserialize, Serialize};

/// The settling period excluded from the error statistics, s.
pub const SETTLE_S: f64 = 10.0;

/// A follower counts as regrouped when it is this close to its slot, cm (the
/// arrival tolerance).
pub const REGROUP_CM: f64 = 5.0;

/// Running sums of one follower.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct FollowerStats {
    c1_sum_sq: f64,
    c1_n: u64,
    c1_max: f64,
    c2_sum_sq: f64,
    c2_n: u64,
    c2_max: f64,
    steps: u64,
    c2_steps: u64,
    switches: u32,
    last_mode: Option<Mode>,
    last_exit: Option<f64>,
    regrouped_at: Option<f64>,
    /// The latest formation error, cm.
    pub error: f64,
    /// The smallest centre-to-centre distance to any other robot so far, cm.
    pub min_distance: f64,
}

impl FollowerStats {
    /// Records the state after a step ending at `t`: the formation `error` (cm),
    /// the `mode` used in the step, and the distance to the nearest other robot.
    pub fn observe(&mut self, t: f64, error: f64, mode: Mode, nearest_robot: f64) {
        if self.steps == 0 {
            self.min_distance = f64::INFINITY;
        }
        self.steps += 1;
        self.error = error;
        self.min_distance = self.min_distance.min(nearest_robot);
        if let Some(last) = self.last_mode {
            if last != mode {
                self.switches += 1;
                if mode == Mode::Formation {
                    self.last_exit = Some(t);
                    self.regrouped_at = None;
                }
            }
        }
        self.last_mode = Some(mode);
        match mode {
            Mode::Avoidance => {
                self.c2_steps += 1;
                self.regrouped_at = None;
                if t >= SETTLE_S - 1e-9 {
                    self.c2_sum_sq += error * error;
                    self.c2_n += 1;
                    self.c2_max = self.c2_max.max(error);
                }
            }
            Mode::Formation => {
                if self.last_exit.is_some() && self.regrouped_at.is_none() && error <= REGROUP_CM {
                    self.regrouped_at = Some(t);
                }
                if t >= SETTLE_S - 1e-9 {
                    self.c1_sum_sq += error * error;
                    self.c1_n += 1;
                    self.c1_max = self.c1_max.max(error);
                }
            }
        }
    }

    /// Sum of squared C1 errors after settling and their count.
    pub fn c1_sums(&self) -> (f64, u64) {
        (self.c1_sum_sq, self.c1_n)
    }

    /// RMS error in C1 after settling, cm (`None` without samples).
    pub fn rms_c1(&self) -> Option<f64> {
        (self.c1_n > 0).then(|| (self.c1_sum_sq / self.c1_n as f64).sqrt())
    }

    /// Maximum error in C1 after settling, cm.
    pub fn max_c1(&self) -> Option<f64> {
        (self.c1_n > 0).then_some(self.c1_max)
    }

    /// RMS error in C2 after settling, cm.
    pub fn rms_c2(&self) -> Option<f64> {
        (self.c2_n > 0).then(|| (self.c2_sum_sq / self.c2_n as f64).sqrt())
    }

    /// Maximum error in C2 after settling, cm.
    pub fn max_c2(&self) -> Option<f64> {
        (self.c2_n > 0).then_some(self.c2_max)
    }

    /// Steps observed and steps spent in C2.
    pub fn step_counts(&self) -> (u64, u64) {
        (self.steps, self.c2_steps)
    }

    /// Fraction of the steps spent in C2.
    pub fn c2_fraction(&self) -> f64 {
        if self.steps == 0 {
            0.0
        } else {
            self.c2_steps as f64 / self.steps as f64
        }
    }

    /// Number of C1/C2 switches.
    pub fn switches(&self) -> u32 {
        self.switches
    }

    /// Whether the follower ever used C2.
    pub fn avoided(&self) -> bool {
        self.c2_steps > 0
    }

    /// Whether the follower is in C2 at the end.
    pub fn ends_in_c2(&self) -> bool {
        self.last_mode == Some(Mode::Avoidance)
    }

    /// Time from the end of the last avoidance (the last C2 → C1 switch) to the
    /// first moment within [`REGROUP_CM`] of the slot after it, s. `None` when the
    /// follower never avoided, ends in C2, or has not regrouped.
    pub fn regroup_time(&self) -> Option<f64> {
        match (self.last_exit, self.regrouped_at) {
            (Some(exit), Some(back)) if !self.ends_in_c2() => Some(back - exit),
            _ => None,
        }
    }
}

/// Formation metrics of a run, in the `formation` object of `wmr simulate --json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FormationMetrics {
    /// RMS formation error over all followers while in C1 after the settling
    /// period, cm (also the top-level `formation_rms_cm`).
    pub rms_cm: Option<f64>,
    /// Maximum formation error while in C1 after the settling period, cm.
    pub max_error_cm: Option<f64>,
    /// Maximum formation error while in C2 after the settling period, cm.
    pub max_error_c2_cm: Option<f64>,
    /// Fraction of follower steps spent in C2.
    pub c2_fraction: f64,
    /// Time from the end of the last avoidance until every follower that avoided
    /// was back within 5 cm of its slot, s (null without avoidance, or if some
    /// follower did not regroup).
    pub regroup_time_s: Option<f64>,
    /// Smallest centre-to-centre distance between any two robots, cm.
    pub min_inter_robot_distance_cm: Option<f64>,
    /// Settling period excluded from the error statistics, s.
    pub settle_s: f64,
    /// Per follower, in scenario order.
    pub followers: Vec<FollowerMetrics>,
}

/// Formation metrics of one follower.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FollowerMetrics {
    /// Robot name.
    pub name: String,
    /// Name of the followed robot.
    pub follows: String,
    /// `[distance_cm, bearing_deg]`.
    pub offset: [f64; 2],
    /// RMS error in C1 after settling, cm.
    pub rms_cm: Option<f64>,
    /// Maximum error in C1 after settling, cm.
    pub max_error_cm: Option<f64>,
    /// RMS error in C2 after settling, cm.
    pub rms_c2_cm: Option<f64>,
    /// Maximum error in C2 after settling, cm.
    pub max_error_c2_cm: Option<f64>,
    /// Fraction of steps in C2.
    pub c2_fraction: f64,
    /// Number of C1/C2 switches.
    pub switches: u32,
    /// Regroup time after its last avoidance, s.
    pub regroup_time_s: Option<f64>,
    /// Distance to the slot at the end, cm.
    pub final_error_cm: f64,
    /// The controller at the end: 1 = C1, 2 = C2.
    pub final_mode: u8,
    /// Packets sent over its link.
    pub packets_sent: u64,
    /// Packets lost on its link.
    pub packets_dropped: u64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rms_counts_only_c1_after_settling() {
        let mut s = FollowerStats::default();
        // 0..10 s: large errors, ignored.
        for k in 0..200 {
            s.observe(k as f64 * 0.05, 40.0, Mode::Formation, 100.0);
        }
        // 10..20 s: 3 cm in C1, 30 cm in C2 alternating by second.
        for k in 200..400 {
            let t = k as f64 * 0.05;
            let c2 = (k / 20) % 2 == 1;
            if c2 {
                s.observe(t, 30.0, Mode::Avoidance, 100.0);
            } else {
                s.observe(t, 3.0, Mode::Formation, 100.0);
            }
        }
        assert!((s.rms_c1().unwrap() - 3.0).abs() < 1e-12);
        assert_eq!(s.max_c1(), Some(3.0));
        assert_eq!(s.max_c2(), Some(30.0));
        assert!((s.c2_fraction() - 0.25).abs() < 1e-12);
        assert_eq!(s.switches(), 9, "C2 blocks 11, 13, …, 19: nine edges");
    }

    #[test]
    fn regroup_time_after_the_last_avoidance() {
        let mut s = FollowerStats::default();
        s.observe(1.0, 2.0, Mode::Formation, 50.0);
        assert_eq!(s.regroup_time(), None, "never avoided");
        s.observe(2.0, 20.0, Mode::Avoidance, 50.0);
        s.observe(3.0, 20.0, Mode::Formation, 50.0); // leaves C2 at 3 s
        s.observe(4.0, 8.0, Mode::Formation, 50.0);
        assert_eq!(s.regroup_time(), None, "not back yet");
        s.observe(5.5, 4.0, Mode::Formation, 50.0);
        s.observe(6.0, 9.0, Mode::Formation, 50.0);
        assert_eq!(s.regroup_time(), Some(2.5));
        // A new avoidance replaces the old one.
        s.observe(7.0, 9.0, Mode::Avoidance, 50.0);
        assert_eq!(s.regroup_time(), None, "ends in C2");
        s.observe(8.0, 1.0, Mode::Formation, 50.0);
        assert_eq!(s.regroup_time(), Some(0.0));
        assert_eq!(s.min_distance, 50.0);
    }
}
