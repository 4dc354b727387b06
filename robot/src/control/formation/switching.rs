//! Switching a follower between the formation controller C1 and the avoidance
//! controller C2.
//!
//! The paper's rule ("if Δθ_l ≠ 0 then C2; if Δθ_f = 0 then C1") is garbled: Δθ
//! is the P&D heading correction, which is non-zero almost always. Its intent,
//! stated in section 4.3, is that robots avoid obstacles individually and regroup
//! afterwards. The implemented rule:
//!
//! * **C1 → C2** at once when the follower's own rays see something closer than
//!   [`SwitchConfig::enter_cm`] (obstacles and other robots alike), or when the
//!   robot it follows reports that it is avoiding.
//! * **C2 → C1** only after the situation has been *clear* for
//!   [`SwitchConfig::hold_s`] without interruption. Clear means every own ray
//!   reads at least [`SwitchConfig::exit_cm`], the followed robot is not
//!   avoiding, and the slot lies ahead: within [`SwitchConfig::exit_angle_deg`]
//!   of the follower's heading, or closer than [`SwitchConfig::exit_near_cm`].
//!
//! The last condition is this model's addition. C1 has no obstacle rules, and the
//! three rays are blind beside the body; a follower handed back to C1 with its slot
//! far to the side would swing round toward it and could sweep its flank into the
//! wall it has just passed. In C2 the navigation controller turns the follower
//! toward the slot anyway, so the condition soon holds, and the turn happens under
//! the controller that watches the rays.
//!
//! The hysteresis is two-fold: a distance band (`exit_cm ≥ enter_cm`) and a dwell
//! time, so a ray flickering at the edge of its range, or a leader whose
//! avoidance flag drops for one step, does not make the follower chatter.

use crate::error::ParamError;

/// The controller a follower is driven by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Mode {
    /// C1: the formation controller keeps the slot.
    Formation = 1,
    /// C2: the navigation controller drives toward the slot and avoids obstacles.
    Avoidance = 2,
}

impl Mode {
    /// 1 for C1, 2 for C2, as exposed to the FMU (`follower1.mode`).
    pub fn number(self) -> u8 {
        self as u8
    }
}

/// Thresholds of the switching rule.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SwitchConfig {
    /// Enter C2 when any own ray reads strictly less than this (cm).
    pub enter_cm: f64,
    /// C2 counts as clear only while every own ray reads at least this (cm).
    pub exit_cm: f64,
    /// How long the clear condition must hold before returning to C1 (s).
    pub hold_s: f64,
    /// C2 counts as clear only while the slot is within this angle of the
    /// heading (degrees)…
    pub exit_angle_deg: f64,
    /// …or closer than this (cm).
    pub exit_near_cm: f64,
}

impl SwitchConfig {
    /// Defaults for rays of `range_cm`: enter on anything seen within 90 % of the
    /// range; leave once every ray is saturated (reads the full range) and the slot
    /// is within 45° or 15 cm, for 1 s.
    pub fn for_range(range_cm: f64) -> SwitchConfig {
        SwitchConfig {
            enter_cm: 0.9 * range_cm,
            exit_cm: range_cm,
            hold_s: 1.0,
            exit_angle_deg: 45.0,
            exit_near_cm: 15.0,
        }
    }

    /// Checks that the thresholds make a hysteresis.
    pub fn validate(&self) -> Result<(), ParamError> {
        if !(self.enter_cm.is_finite() && self.enter_cm > 0.0) {
            return Err(ParamError::out_of_range("enter_cm", "> 0", self.enter_cm));
        }
        if !(self.exit_cm.is_finite() && self.exit_cm >= self.enter_cm) {
            return Err(ParamError::Below {
                name: "exit_cm",
                value: self.exit_cm,
                bound_name: "enter_cm",
                bound: self.enter_cm,
            });
        }
        if !(self.hold_s.is_finite() && self.hold_s >= 0.0) {
            return Err(ParamError::out_of_range("hold_s", ">= 0", self.hold_s));
        }
        if !(self.exit_angle_deg >= 0.0 && self.exit_angle_deg <= 180.0) {
            return Err(ParamError::out_of_range(
                "exit_angle_deg",
                "in [0, 180]",
                self.exit_angle_deg,
            ));
        }
        if !(self.exit_near_cm >= 0.0 && self.exit_near_cm.is_finite()) {
            return Err(ParamError::out_of_range(
                "exit_near_cm",
                ">= 0",
                self.exit_near_cm,
            ));
        }
        Ok(())
    }
}

/// The switch state of one follower.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Switch {
    config: SwitchConfig,
    mode: Mode,
    clear_for_s: f64,
    calm_for_s: f64,
}

impl Switch {
    /// A switch starting in C1.
    pub fn new(config: SwitchConfig) -> Switch {
        Switch {
            config,
            mode: Mode::Formation,
            clear_for_s: 0.0,
            calm_for_s: 0.0,
        }
    }

    /// The active controller.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The thresholds.
    pub fn config(&self) -> &SwitchConfig {
        &self.config
    }

    /// How long the clear condition has held so far while in C2 (s).
    pub fn clear_for_s(&self) -> f64 {
        self.clear_for_s
    }

    /// How long, in C2, every own ray has read at least [`SwitchConfig::exit_cm`]
    /// and the followed robot has not been avoiding, whatever the slot's bearing
    /// (s). It is 0 in C1.
    pub fn calm_for_s(&self) -> f64 {
        self.calm_for_s
    }

    /// Whether a slot at `distance_cm` and `angle_deg` (follower heading minus the
    /// slot's bearing) counts as ahead for leaving C2.
    pub fn slot_ahead(&self, distance_cm: f64, angle_deg: f64) -> bool {
        distance_cm < self.config.exit_near_cm || angle_deg.abs() <= self.config.exit_angle_deg
    }

    /// Advances by one step of `dt` seconds and returns the controller to use now.
    ///
    /// `own_min_cm` is the smallest reading of the follower's own rays;
    /// `followed_avoiding` tells whether the followed robot reports avoidance;
    /// `slot_ahead` is [`Switch::slot_ahead`] for the current slot.
    pub fn update(
        &mut self,
        own_min_cm: f64,
        followed_avoiding: bool,
        slot_ahead: bool,
        dt: f64,
    ) -> Mode {
        match self.mode {
            Mode::Formation => {
                if own_min_cm < self.config.enter_cm || followed_avoiding {
                    self.mode = Mode::Avoidance;
                    self.clear_for_s = 0.0;
                }
            }
            Mode::Avoidance => {
                let calm = own_min_cm >= self.config.exit_cm && !followed_avoiding;
                self.calm_for_s = if calm { self.calm_for_s + dt } else { 0.0 };
                if calm && slot_ahead {
                    self.clear_for_s += dt;
                    if self.clear_for_s >= self.config.hold_s - 1e-9 {
                        self.mode = Mode::Formation;
                        self.clear_for_s = 0.0;
                        self.calm_for_s = 0.0;
                    }
                } else {
                    self.clear_for_s = 0.0;
                }
            }
        }
        self.mode
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DT: f64 = 0.05;

    fn cfg() -> SwitchConfig {
        SwitchConfig {
            enter_cm: 27.0,
            exit_cm: 30.0,
            hold_s: 1.0,
            exit_angle_deg: 45.0,
            exit_near_cm: 15.0,
        }
    }

    #[test]
    fn starts_in_c1_and_numbers_match_the_fmu() {
        let s = Switch::new(cfg());
        assert_eq!(s.mode(), Mode::Formation);
        assert_eq!(Mode::Formation.number(), 1);
        assert_eq!(Mode::Avoidance.number(), 2);
    }

    #[test]
    fn own_obstacle_enters_c2_at_once() {
        let mut s = Switch::new(cfg());
        assert_eq!(s.update(30.0, false, true, DT), Mode::Formation);
        assert_eq!(
            s.update(27.5, false, true, DT),
            Mode::Formation,
            "inside the band"
        );
        assert_eq!(s.update(26.9, false, true, DT), Mode::Avoidance);
    }

    #[test]
    fn leader_avoidance_enters_c2_at_once() {
        let mut s = Switch::new(cfg());
        assert_eq!(s.update(30.0, true, true, DT), Mode::Avoidance);
    }

    #[test]
    fn returns_to_c1_only_after_the_hold_time() {
        let mut s = Switch::new(cfg());
        s.update(10.0, false, true, DT);
        // 19 clear steps = 0.95 s: still C2; the 20th makes 1.0 s.
        for _ in 0..19 {
            assert_eq!(s.update(30.0, false, true, DT), Mode::Avoidance);
        }
        assert_eq!(s.update(30.0, false, true, DT), Mode::Formation);
    }

    #[test]
    fn band_keeps_c2_while_a_ray_still_sees_something() {
        let mut s = Switch::new(cfg());
        s.update(10.0, false, true, DT);
        // 28 cm is above enter but below exit: not clear, for any length of time.
        for _ in 0..200 {
            assert_eq!(s.update(28.0, false, true, DT), Mode::Avoidance);
        }
    }

    #[test]
    fn any_interruption_restarts_the_hold() {
        let mut s = Switch::new(cfg());
        s.update(10.0, false, true, DT);
        for _ in 0..15 {
            s.update(30.0, false, true, DT);
        }
        // One step with the leader still avoiding resets the dwell.
        assert_eq!(s.update(30.0, true, true, DT), Mode::Avoidance);
        assert_eq!(s.clear_for_s(), 0.0);
        for _ in 0..19 {
            assert_eq!(s.update(30.0, false, true, DT), Mode::Avoidance);
        }
        assert_eq!(s.update(30.0, false, true, DT), Mode::Formation);
    }

    #[test]
    fn flickering_signal_does_not_chatter() {
        // A ray alternating between 26 and 30 cm every step: with hysteresis the
        // follower switches once and stays in C2; a memoryless rule would switch
        // on every step.
        let mut s = Switch::new(cfg());
        let mut switches = 0;
        let mut last = s.mode();
        for k in 0..400 {
            let reading = if k % 2 == 0 { 26.0 } else { 30.0 };
            let m = s.update(reading, false, true, DT);
            if m != last {
                switches += 1;
                last = m;
            }
        }
        assert_eq!(switches, 1);
        // A leader flag toggling with a period shorter than the hold: same.
        let mut s = Switch::new(cfg());
        let mut switches = 0;
        let mut last = s.mode();
        for k in 0..400 {
            let m = s.update(30.0, (k / 10) % 2 == 0, true, DT);
            if m != last {
                switches += 1;
                last = m;
            }
        }
        assert_eq!(switches, 1);
    }

    #[test]
    fn zero_hold_returns_on_the_first_clear_step() {
        let mut s = Switch::new(SwitchConfig {
            hold_s: 0.0,
            ..cfg()
        });
        assert_eq!(s.update(5.0, false, true, DT), Mode::Avoidance);
        assert_eq!(s.update(30.0, false, true, DT), Mode::Formation);
    }

    #[test]
    fn stays_in_c2_while_the_slot_is_off_to_the_side() {
        let mut s = Switch::new(cfg());
        s.update(10.0, false, true, DT);
        assert!(!s.slot_ahead(40.0, 90.0));
        assert!(s.slot_ahead(40.0, -45.0));
        assert!(
            s.slot_ahead(10.0, 180.0),
            "a near slot counts whatever its angle"
        );
        for _ in 0..100 {
            let ahead = s.slot_ahead(40.0, 90.0);
            assert_eq!(s.update(30.0, false, ahead, DT), Mode::Avoidance);
        }
        // Turned toward it: the hold starts now.
        for _ in 0..19 {
            assert_eq!(s.update(30.0, false, true, DT), Mode::Avoidance);
        }
        assert_eq!(s.update(30.0, false, true, DT), Mode::Formation);
        // Once in C1, a slot swinging to the side does not switch by itself.
        assert_eq!(s.update(30.0, false, false, DT), Mode::Formation);
    }

    #[test]
    fn calm_time_ignores_the_slot_bearing_and_restarts() {
        let mut s = Switch::new(cfg());
        s.update(30.0, false, false, DT);
        assert_eq!(s.calm_for_s(), 0.0, "C1 has no calm time");
        s.update(10.0, false, false, DT);
        for _ in 0..30 {
            assert_eq!(s.update(30.0, false, false, DT), Mode::Avoidance);
        }
        assert!((s.calm_for_s() - 1.5).abs() < 1e-9, "{}", s.calm_for_s());
        assert_eq!(s.clear_for_s(), 0.0, "the slot is not ahead");
        s.update(28.0, false, false, DT);
        assert_eq!(s.calm_for_s(), 0.0, "a ray in the band breaks the calm");
        s.update(30.0, true, false, DT);
        assert_eq!(s.calm_for_s(), 0.0, "so does the leader avoiding");
    }

    #[test]
    fn config_validation() {
        assert!(cfg().validate().is_ok());
        assert!(SwitchConfig::for_range(30.0).validate().is_ok());
        assert!(SwitchConfig {
            exit_cm: 20.0,
            ..cfg()
        }
        .validate()
        .is_err());
        assert!(SwitchConfig {
            enter_cm: 0.0,
            ..cfg()
        }
        .validate()
        .is_err());
        assert!(SwitchConfig {
            hold_s: -1.0,
            ..cfg()
        }
        .validate()
        .is_err());
        assert!(SwitchConfig {
            hold_s: f64::NAN,
            ..cfg()
        }
        .validate()
        .is_err());
    }
}
