//! The time series of a run as CSV.
//!
//! Columns: `t, x, y, theta_rad, e1..en, delta_d, delta_theta_rad, v_l, v_r, m1..mn` with
//! units s, cm, rad, cm/s; `e` are the live ray readings and `m` the readings after
//! the sensor memory. One row per step, at the step's start, with the wheel speeds
//! applied during that step. With several robots a leading `robot` column names the
//! robot of each row.

use crate::simulation::sim::Simulation;
use std::fmt::Write;

/// Renders the recorded traces of `sim` (robots without a trace are skipped).
pub fn render(sim: &Simulation) -> String {
    let multi = sim.robots.len() > 1;
    let mut out = String::new();
    let mut header_done = false;
    for r in &sim.robots {
        let Some(trace) = &r.trace else { continue };
        if !header_done {
            if multi {
                out.push_str("robot,");
            }
            out.push_str(&trace.columns.join(","));
            out.push('\n');
            header_done = true;
        }
        for row in trace.rows() {
            if multi {
                out.push_str(&r.name);
                out.push(',');
            }
            for (i, v) in row.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                let _ = write!(out, "{v}");
            }
            out.push('\n');
        }
    }
    out
}
