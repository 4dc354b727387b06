//! `wmr simulate`: Simulate a scenario file: metrics (--json), figure (--svg), time series (--csv).
//!
//! Exit status: 0 when every robot reached its target (within 5 cm, with no
//! collision), 2 when the run completed but some robot did not, 1 when the
//! scenario or an output file is bad. The outputs are written in every case.

use robot::simulation::metrics::Metrics;
use robot::simulation::scenario::Scenario;
use robot::simulation::sim::Simulation;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `wmr simulate`.
#[derive(clap::Args)]
#[command(
    after_help = "Exit status: 0 when every robot reached its target (within 5 cm, no collision); \
2 when the run completed but some robot did not; 1 on errors (a bad scenario or output file)."
)]
pub struct Args {
    /// The scenario file (TOML).
    file: PathBuf,
    /// Print the metrics as JSON on stdout.
    #[arg(long)]
    json: bool,
    /// Write the figure (obstacles, start, target, paths) as SVG.
    #[arg(long, value_name = "FILE")]
    svg: Option<PathBuf>,
    /// Write the time series (t, x, y, theta_rad, e1..e3, delta_d, delta_theta_rad, v_l, v_r, m1..m3) as CSV (cm, s, rad, cm/s).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
}

/// Runs the command.
pub fn run(args: Args) -> ExitCode {
    match simulate(&args) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(2),
        Err(e) => {
            eprintln!("wmr simulate: {e}");
            ExitCode::from(1)
        }
    }
}

/// Runs the scenario and writes the outputs; returns whether every robot arrived.
fn simulate(args: &Args) -> Result<bool, String> {
    let scenario = Scenario::load(&args.file).map_err(|e| e.to_string())?;
    let record = args.svg.is_some() || args.csv.is_some();
    let mut sim = Simulation::new(&scenario, record).map_err(|e| e.to_string())?;
    let metrics = sim.run();
    if let Some(path) = &args.svg {
        let svg = robot::simulation::output::svg::Figure::from_simulation(&sim).render();
        std::fs::write(path, svg).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if let Some(path) = &args.csv {
        std::fs::write(path, robot::simulation::output::csv::render(&sim))
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if args.json {
        let text = serde_json::to_string_pretty(&metrics).map_err(|e| e.to_string())?;
        println!("{text}");
    } else {
        print_summary(&metrics);
    }
    Ok(metrics.reached)
}

fn print_summary(m: &Metrics) {
    println!(
        "{}: {} at t = {:.2} s",
        m.name,
        if m.reached { "reached" } else { "NOT reached" },
        m.time_s
    );
    for r in &m.robots {
        let clearance = r
            .min_clearance_cm
            .map_or("none".to_string(), |c| format!("{c:.2} cm"));
        println!(
            "  {}: reached {}, {} collision(s), min clearance {}, path {:.1} cm, final ({:.1}, {:.1}, {:.1}°)",
            r.name,
            r.reached,
            r.collisions,
            clearance,
            r.path_length_cm,
            r.final_pose.x,
            r.final_pose.y,
            r.final_pose.theta_deg
        );
    }
}
