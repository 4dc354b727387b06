//! `wmr paper` (the default job of `cargo run --release`): reproduce the paper.
//!
//! It runs the six scenarios of figs 15-20 from `scenarios/`, writes
//! `OUT/figNN.svg`, `OUT/metrics.json` (one `wmr simulate --json` entry per
//! scenario), packs the FMUs and `Robot.ssp` into `OUT/fmu/`, and writes
//! `OUT/report.html`: a self-contained page with the figures, a metrics table and
//! the list of deviations from the paper (from `docs/deviations.md`).

use indicatif::{ProgressBar, ProgressStyle};
use robot::simulation::metrics::Metrics;
use robot::simulation::output::svg::Figure;
use robot::simulation::scenario::Scenario;
use robot::simulation::sim::Simulation;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The paper's six scenarios, in figure order.
pub const FIGURES: [&str; 6] = ["fig15", "fig16", "fig17", "fig18", "fig19", "fig20"];

/// The deviations from the paper, shown in the report.
const DEVIATIONS: &str = include_str!("../../docs/deviations.md");

/// Arguments of `wmr paper`.
#[derive(clap::Args, Default)]
pub struct Args {
    /// Output directory.
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Directory holding `fig15.toml` … `fig20.toml` (default: `scenarios/`
    /// of the current directory, else of this source tree).
    #[arg(long)]
    pub scenarios: Option<PathBuf>,
    /// Skip packing the FMUs.
    #[arg(long)]
    pub no_fmu: bool,
}

/// One scenario's outcome.
struct Outcome {
    metrics: Metrics,
    svg: String,
}

/// Runs the whole job.
pub fn run(args: Args) -> ExitCode {
    let out = if args.out.as_os_str().is_empty() {
        PathBuf::from("out")
    } else {
        args.out.clone()
    };
    match job(&args, &out) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("wmr: {e}");
            ExitCode::FAILURE
        }
    }
}

fn scenario_dir(args: &Args) -> PathBuf {
    if let Some(d) = &args.scenarios {
        return d.clone();
    }
    let here = PathBuf::from("scenarios");
    if here.join("fig15.toml").is_file() {
        return here;
    }
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios")
}

fn job(args: &Args, out: &Path) -> Result<bool, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let dir = scenario_dir(args);
    let steps = FIGURES.len() as u64 + u64::from(!args.no_fmu) + 1;
    let bar = ProgressBar::new(steps);
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}").map_err(|e| e.to_string())?,
    );
    let mut outcomes = Vec::new();
    for fig in FIGURES {
        bar.set_message(format!("simulating {fig}"));
        let outcome = simulate(&dir.join(format!("{fig}.toml")))?;
        write(&out.join(format!("{fig}.svg")), &outcome.svg)?;
        outcomes.push(outcome);
        bar.inc(1);
    }
    let metrics: Vec<&Metrics> = outcomes.iter().map(|o| &o.metrics).collect();
    let json = serde_json::to_string_pretty(&metrics).map_err(|e| e.to_string())?;
    write(&out.join("metrics.json"), &(json + "\n"))?;
    let mut fmus = Vec::new();
    if !args.no_fmu {
        bar.set_message("packing FMUs");
        fmus = crate::pack::pack(&out.join("fmu"), 1)?;
        bar.inc(1);
    }
    bar.set_message("writing the report");
    let report = out.join("report.html");
    write(&report, &report_html(&outcomes, &fmus, out))?;
    bar.inc(1);
    bar.finish_and_clear();

    let mut all = true;
    for o in &outcomes {
        let m = &o.metrics;
        all &= m.reached;
        println!(
            "{:<6} {:<11} t = {:>7.1} s  collisions = {}",
            m.name,
            if m.reached { "reached" } else { "NOT reached" },
            m.time_s,
            m.robots.iter().map(|r| r.collisions).sum::<u32>()
        );
    }
    if !fmus.is_empty() {
        println!("FMUs   {}", out.join("fmu").display());
    }
    println!("report {}", report.display());
    Ok(all)
}

fn simulate(path: &Path) -> Result<Outcome, String> {
    let scenario = Scenario::load(path).map_err(|e| e.to_string())?;
    let mut sim = Simulation::new(&scenario, true).map_err(|e| e.to_string())?;
    let metrics = sim.run();
    let svg = Figure::from_simulation(&sim).render();
    Ok(Outcome { metrics, svg })
}

fn write(path: &Path, text: &str) -> Result<(), String> {
    std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn num(v: Option<f64>, digits: usize) -> String {
    match v {
        Some(v) if v.is_finite() => format!("{v:.digits$}"),
        _ => "–".into(),
    }
}

/// The self-contained HTML report.
fn report_html(outcomes: &[Outcome], fmus: &[PathBuf], out: &Path) -> String {
    let mut h = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <title>WMR fuzzy navigation: the paper's scenarios</title>\n<style>\
         body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\
         table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:4px 8px;text-align:right}\
         th{background:#eee}td:first-child,td:nth-child(2){text-align:left}\
         .figs{display:flex;flex-wrap:wrap;gap:1em}.fig{flex:1 1 480px}.fig svg{width:100%;height:auto}\
         .ok{color:#070}.bad{color:#b00;font-weight:bold}code{background:#f3f3f3;padding:0 3px}\
         </style></head><body>\n<h1>Wheeled mobile robots: the paper's six scenarios</h1>\n\
         <p>Generated by <code>cargo run --release</code> (<code>wmr paper</code>). Units: cm, s; \
         heading θ from +y, clockwise positive. Reached = within 5 cm of the target (followers: \
         of their slot, once the leader has stopped) with no collision.</p>\n",
    );
    h.push_str(
        "<h2>Metrics</h2>\n<table><tr><th>scenario</th><th>robot</th><th>reached</th>\
        <th>arrival time (s)</th><th>path length (cm)</th><th>min clearance (cm)</th>\
        <th>collisions</th><th>formation RMS (cm)</th></tr>\n",
    );
    for o in outcomes {
        let m = &o.metrics;
        for (i, r) in m.robots.iter().enumerate() {
            let (class, word) = if r.reached {
                ("ok", "yes")
            } else {
                ("bad", "no")
            };
            let scenario = if i == 0 { esc(&m.name) } else { String::new() };
            let time = if i == 0 {
                format!("{:.1}", m.time_s)
            } else {
                String::new()
            };
            let rms = if i == 0 {
                num(m.formation_rms_cm, 2)
            } else {
                String::new()
            };
            let _ = writeln!(
                h,
                "<tr><td>{scenario}</td><td>{}</td><td class=\"{class}\">{word}</td><td>{time}</td>\
                 <td>{:.1}</td><td>{}</td><td>{}</td><td>{rms}</td></tr>",
                esc(&r.name),
                r.path_length_cm,
                num(r.min_clearance_cm, 2),
                r.collisions,
            );
        }
    }
    h.push_str(
        "</table>\n<p>The same numbers, in the <code>wmr simulate --json</code> schema, \
        are in <code>metrics.json</code>.</p>\n<h2>Figures</h2>\n<div class=\"figs\">\n",
    );
    for o in outcomes {
        let _ = writeln!(
            h,
            "<div class=\"fig\"><h3>{}</h3>\n{}</div>",
            esc(&o.metrics.name),
            strip_xml_prolog(&o.svg)
        );
    }
    h.push_str("</div>\n");
    if !fmus.is_empty() {
        h.push_str("<h2>FMUs</h2>\n<ul>\n");
        for f in fmus {
            let shown = f.strip_prefix(out).unwrap_or(f);
            let _ = writeln!(
                h,
                "<li><code>{}</code></li>",
                esc(&shown.display().to_string())
            );
        }
        h.push_str("</ul>\n");
    }
    h.push_str("<h2>Where this model deviates from the paper, and why</h2>\n");
    let parser = pulldown_cmark::Parser::new(DEVIATIONS);
    pulldown_cmark::html::push_html(&mut h, parser);
    h.push_str("</body></html>\n");
    h
}

fn strip_xml_prolog(svg: &str) -> &str {
    match svg.find("<svg") {
        Some(i) => &svg[i..],
        None => svg,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_report_embeds_figures_metrics_and_deviations() {
        let metrics: Metrics = serde_json::from_str(
            r#"{"name":"figX","reached":false,"time_s":12.5,"formation_rms_cm":null,
                "robots":[{"name":"leader","reached":false,"collisions":2,
                "min_clearance_cm":null,"path_length_cm":100.0,"final":{"x":0.0,"y":1.0,"theta_deg":2.0}}]}"#,
        )
        .expect("metrics JSON");
        let outcomes = [Outcome {
            metrics,
            svg: "<?xml version=\"1.0\"?><svg id=\"f\"></svg>".into(),
        }];
        let html = report_html(&outcomes, &[], Path::new("out"));
        assert!(html.contains("<svg id=\"f\"></svg>"));
        assert!(!html.contains("<?xml"));
        assert!(html.contains("<td class=\"bad\">no</td><td>12.5</td>"));
        assert!(html.contains("<td>100.0</td><td>–</td><td>2</td>"));
        assert!(html.contains("<h2>Where this model deviates"));
        assert!(
            html.matches("<h3>").count() > 1,
            "deviation headings are rendered"
        );
    }
}
