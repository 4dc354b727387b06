//! `fcl plot FILE -o DIR`: one SVG per variable with its membership functions.

use crate::svg::{escape, series, Frame};
use fuzzy_dsl::model::{Membership, VarKind, Variable};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `fcl plot`.
#[derive(clap::Args)]
pub struct Args {
    /// The FCL file.
    file: PathBuf,
    /// Output directory (created if missing); writes `<variable>.svg`.
    #[arg(short, long)]
    out: PathBuf,
    /// Function block to plot (default: the first).
    #[arg(long)]
    block: Option<String>,
    /// Samples per curve.
    #[arg(long, default_value_t = 801)]
    samples: usize,
}

/// Writes one SVG per input and output variable.
pub fn run(args: Args) -> ExitCode {
    match plot(&args) {
        Ok(written) => {
            for p in written {
                println!("{}", p.display());
            }
            ExitCode::SUCCESS
        }
        Err(msg) => {
            eprint!("{msg}");
            ExitCode::FAILURE
        }
    }
}

fn plot(args: &Args) -> Result<Vec<PathBuf>, String> {
    let crate::eval::Loaded { engine, block: fb } =
        crate::eval::load_engine(&args.file, args.block.as_deref(), None)?;
    std::fs::create_dir_all(&args.out).map_err(|e| {
        format!(
            "{}: error: cannot create directory: {e}\n",
            args.out.display()
        )
    })?;
    let engine = &engine;
    let mut written = Vec::new();
    for var in &fb.variables {
        let degree: Box<dyn Fn(usize, f64) -> f64> = match var.kind {
            VarKind::Input => {
                let i = engine.input_index(&var.name).ok_or("input not compiled")?;
                Box::new(move |t, x| engine.input_term_degree(i, t, x).unwrap_or(f64::NAN))
            }
            VarKind::Output => {
                let i = engine
                    .output_index(&var.name)
                    .ok_or("output not compiled")?;
                Box::new(move |t, x| engine.output_term_degree(i, t, x).unwrap_or(f64::NAN))
            }
            VarKind::Local => continue,
        };
        let svg = variable_svg(var, &*degree, args.samples.max(2));
        let path = args.out.join(format!("{}.svg", var.name));
        std::fs::write(&path, svg)
            .map_err(|e| format!("{}: error: cannot write: {e}\n", path.display()))?;
        written.push(path);
    }
    Ok(written)
}

/// The x extent to plot: RANGE, else the span of the term parameters.
fn extent(var: &Variable) -> (f64, f64) {
    if let Some((lo, hi)) = var.range {
        if lo.is_finite() && hi.is_finite() && hi > lo {
            return (lo, hi);
        }
    }
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    let mut take = |v: f64| {
        if v.is_finite() {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    };
    for t in &var.terms {
        match &t.mf {
            Membership::Points(p) | Membership::Singletons(p) | Membership::Discrete(p) => {
                p.iter().for_each(|&(x, _)| take(x));
            }
            Membership::Gaussian { mean, sigma } => {
                take(mean - 3.0 * sigma);
                take(mean + 3.0 * sigma);
            }
            Membership::GaussianProduct {
                mean_a,
                sigma_a,
                mean_b,
                sigma_b,
            } => {
                take(mean_a - 3.0 * sigma_a);
                take(mean_b + 3.0 * sigma_b);
            }
            Membership::Bell { center, width, .. } => {
                take(center - 3.0 * width);
                take(center + 3.0 * width);
            }
            other => model_numbers(other).into_iter().for_each(&mut take),
        }
    }
    if lo >= hi {
        let c = if lo.is_finite() { lo } else { 0.0 };
        return (c - 1.0, c + 1.0);
    }
    (lo, hi)
}

/// The numeric parameters of a membership function (for its extent).
fn model_numbers(mf: &Membership) -> Vec<f64> {
    match serde_json::to_value(mf) {
        Ok(v) => {
            let mut out = Vec::new();
            collect_numbers(&v, &mut out);
            out
        }
        Err(_) => Vec::new(),
    }
}

fn collect_numbers(v: &serde_json::Value, out: &mut Vec<f64>) {
    match v {
        serde_json::Value::Number(n) => out.extend(n.as_f64()),
        serde_json::Value::Array(a) => a.iter().for_each(|x| collect_numbers(x, out)),
        serde_json::Value::Object(o) => o.values().for_each(|x| collect_numbers(x, out)),
        _ => {}
    }
}

fn variable_svg(var: &Variable, degree: &dyn Fn(usize, f64) -> f64, samples: usize) -> String {
    let (lo, hi) = extent(var);
    let frame = Frame {
        x: (lo, hi),
        y: (0.0, 1.05),
        size: (640.0, 360.0),
        margin: (50.0, 150.0, 30.0, 40.0),
    };
    let kind = match var.kind {
        VarKind::Input => "input",
        _ => "output",
    };
    let mut s = frame.begin(&format!("{} ({kind})", var.name), &var.name, "membership");
    for (t, term) in var.terms.iter().enumerate() {
        let colour = series(t);
        match &term.mf {
            Membership::Singleton(x0) => stem(&mut s, &frame, *x0, term.height, colour),
            Membership::Singletons(p) => p
                .iter()
                .for_each(|&(x0, y)| stem(&mut s, &frame, x0, y, colour)),
            Membership::Constant(c) => stem(&mut s, &frame, *c, 1.0, colour),
            Membership::Linear(_) | Membership::Function { .. } if var.kind != VarKind::Input => {}
            _ => {
                let mut d = String::new();
                for k in 0..samples {
                    let x = lo + (hi - lo) * k as f64 / (samples - 1) as f64;
                    let y = degree(t, x);
                    if !y.is_finite() {
                        continue;
                    }
                    let cmd = if d.is_empty() { 'M' } else { 'L' };
                    let _ = write!(d, "{cmd}{:.2},{:.2} ", frame.px(x), frame.py(y));
                }
                let _ = writeln!(
                    s,
                    "<path d=\"{d}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"2\"/>"
                );
            }
        }
        let ly = 40.0 + 18.0 * t as f64;
        let lx = frame.size.0 - frame.margin.1 + 12.0;
        let _ = writeln!(
            s,
            "<line x1=\"{lx}\" y1=\"{ly}\" x2=\"{}\" y2=\"{ly}\" stroke=\"{colour}\" stroke-width=\"3\"/>\
             <text x=\"{}\" y=\"{}\">{}</text>",
            lx + 18.0,
            lx + 24.0,
            ly + 4.0,
            escape(&term.name)
        );
    }
    s.push_str("</svg>\n");
    s
}

fn stem(s: &mut String, frame: &Frame, x: f64, y: f64, colour: &str) {
    let _ = writeln!(
        s,
        "<line x1=\"{0:.2}\" y1=\"{1:.2}\" x2=\"{0:.2}\" y2=\"{2:.2}\" stroke=\"{colour}\" stroke-width=\"2\"/>\
         <circle cx=\"{0:.2}\" cy=\"{2:.2}\" r=\"3\" fill=\"{colour}\"/>",
        frame.px(x),
        frame.py(0.0),
        frame.py(y)
    );
}
