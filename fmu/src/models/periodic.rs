//! The fixed control period of the Robot and Formation FMUs: how a
//! communication step of any length `h` maps onto the simulation's steps.
//!
//! The controllers run once per `control_period` (the simulation's `dt`), at
//! times `k · control_period`; between those instants the wheel speeds they
//! chose are held. `fmi2DoStep(h)` completes every period that ends by `t + h`
//! with [`Simulation::step`], exactly as `wmr simulate` does, and when `t + h`
//! falls inside a period it begins that period (sensing and control at its
//! start) and moves the robots along the held arcs up to `t + h`
//! ([`Simulation::advance_within`]); the next `fmi2DoStep` continues the same
//! period without recomputing the control, and completes it from its start
//! pose. So the trajectory at the period instants, the statistics (collisions,
//! clearance, path length, arrival, all updated at the period instants) and
//! `arrival_time` do not depend on the master's step at all, and a step `h`
//! that is a multiple of the period takes exactly the simulation's steps.
//!
//! Time inside the model is counted in whole periods (`steps · dt`, like the
//! simulation) plus the part of the period in progress; whether `h` reaches a
//! period boundary is decided with a relative tolerance of [`SNAP`], so that a
//! master's `h` of 0.1 that is 0.1 plus a few ULPs still counts as two periods.
//!
//! Inputs (the target) are read when a period begins: a target set between
//! communication points applies from the next period start on.
//!
//! When every robot has arrived the simulation is over, as in `wmr simulate`:
//! the robots stop where they are (wheel speeds and rates read 0) and further
//! steps only pass time.

use robot::simulation::sim::Simulation;

/// Relative tolerance (in periods) within which a communication point counts as
/// a period boundary.
pub const SNAP: f64 = 1e-9;

/// Why a control period is unusable.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("control_period must be a finite number of seconds > 0, got {0}")]
pub struct PeriodError(pub f64);

/// Checks a `control_period` value.
pub fn check_period(period: f64) -> Result<f64, PeriodError> {
    if period.is_finite() && period > 0.0 {
        Ok(period)
    } else {
        Err(PeriodError(period))
    }
}

/// What one communication step did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Advance {
    /// Control periods completed.
    pub periods: u64,
    /// Whether the run ended (every robot arrived) during this step.
    pub finished_now: bool,
}

/// Splits `elapsed + h` seconds (`elapsed`: already done of the period in
/// progress) into whole periods of `period` and the rest, `0 <= rest < period`.
pub fn split(elapsed: f64, h: f64, period: f64) -> (u64, f64) {
    let total = elapsed + h;
    let r = total / period;
    let nearest = r.round();
    if (r - nearest).abs() <= SNAP * r.abs().max(1.0) {
        return (nearest.max(0.0) as u64, 0.0);
    }
    let whole = r.floor().max(0.0);
    let rest = (total - whole * period).clamp(0.0, period);
    (whole as u64, rest)
}

/// Advances `sim` by a communication step of `h` seconds in control periods of
/// `sim.dt`, stopping the robots when every robot has arrived.
pub fn advance(sim: &mut Simulation, h: f64) -> Advance {
    let mut out = Advance::default();
    if sim.all_arrived() {
        return out;
    }
    let elapsed = sim.period.as_ref().map_or(0.0, |p| p.elapsed);
    let (whole, rest) = split(elapsed, h, sim.dt);
    for _ in 0..whole {
        sim.step();
        out.periods += 1;
        if sim.all_arrived() {
            stop(sim);
            out.finished_now = true;
            return out;
        }
    }
    if rest > 0.0 {
        sim.begin_period();
        sim.advance_within(rest);
    }
    out
}

/// The robots stand still: the wheel speeds and rates they report are 0.
fn stop(sim: &mut Simulation) {
    for r in &mut sim.robots {
        r.signals.v_left = 0.0;
        r.signals.v_right = 0.0;
        r.signals.rates = Default::default();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multiples_snap_and_the_rest_is_kept() {
        assert_eq!(split(0.0, 0.1, 0.05), (2, 0.0));
        // fmpy's h = 0.30000000000000004 - 0.2 is a multiple within ULPs.
        assert_eq!(split(0.0, 0.30000000000000004 - 0.2, 0.05), (2, 0.0));
        assert_eq!(split(0.0, 1.0, 0.05), (20, 0.0));
        let (n, rest) = split(0.0, 0.03, 0.05);
        assert_eq!(n, 0);
        assert!((rest - 0.03).abs() < 1e-15);
        let (n, rest) = split(0.03, 0.03, 0.05);
        assert_eq!(n, 1);
        assert!((rest - 0.01).abs() < 1e-12, "{rest}");
        assert_eq!(split(0.02, 0.03, 0.05), (1, 0.0));
    }

    #[test]
    fn bad_periods_are_refused() {
        for p in [0.0, -0.05, f64::NAN, f64::INFINITY] {
            assert!(check_period(p).is_err(), "{p}");
        }
        assert_eq!(check_period(0.05), Ok(0.05));
    }
}
