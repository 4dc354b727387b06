//! `fcl surface FILE --x IN --y IN --output OUT -o FILE.svg`: a control-surface
//! heat map of one output over two inputs, the other inputs fixed by `--set`.

use crate::svg::{colour, escape, Frame};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `fcl surface`.
#[derive(clap::Args)]
pub struct Args {
    /// The FCL file.
    file: PathBuf,
    /// Input on the horizontal axis.
    #[arg(long)]
    x: String,
    /// Input on the vertical axis.
    #[arg(long)]
    y: String,
    /// Output to colour by.
    #[arg(long)]
    output: String,
    /// SVG file to write.
    #[arg(short = 'o', long = "out")]
    out: PathBuf,
    /// Fix another input: `NAME=VALUE` (repeatable). Unset inputs sit at mid-range.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Grid cells per axis.
    #[arg(long, default_value_t = 60)]
    grid: usize,
}

/// Writes the heat map.
pub fn run(args: Args) -> ExitCode {
    match surface(&args) {
        Ok(()) => {
            println!("{}", args.out.display());
            ExitCode::SUCCESS
        }
        Err(msg) => {
            eprint!("{msg}");
            ExitCode::FAILURE
        }
    }
}

fn surface(args: &Args) -> Result<(), String> {
    let crate::eval::Loaded {
        mut engine,
        block: fb,
    } = crate::eval::load_engine(&args.file, None, None)?;
    let names = engine.input_names().to_vec();
    let find_input = |n: &str| {
        names.iter().position(|x| x == n).ok_or_else(|| {
            format!(
                "error: `{n}` is not an input of `{}`; inputs: {}\n",
                fb.name,
                names.join(", ")
            )
        })
    };
    let ix = find_input(&args.x)?;
    let iy = find_input(&args.y)?;
    let out = engine.output_index(&args.output).ok_or_else(|| {
        format!(
            "error: `{}` is not an output of `{}`; outputs: {}\n",
            args.output,
            fb.name,
            engine.output_names().join(", ")
        )
    })?;
    let range_of = |n: &str| -> Result<(f64, f64), String> {
        fb.variable(n)
            .and_then(|v| v.range)
            .filter(|(lo, hi)| lo.is_finite() && hi.is_finite() && hi > lo)
            .ok_or_else(|| format!("error: input `{n}` has no finite RANGE to sweep\n"))
    };
    let mut inputs = vec![0.0; engine.input_names().len()];
    for (i, n) in engine.input_names().iter().enumerate() {
        inputs[i] = range_of(n).map_or(0.0, |(lo, hi)| 0.5 * (lo + hi));
    }
    for s in &args.set {
        let (n, v) = s
            .split_once('=')
            .ok_or_else(|| format!("error: --set `{s}`: expected NAME=VALUE\n"))?;
        let i = find_input(n.trim())?;
        inputs[i] = v
            .trim()
            .parse()
            .map_err(|_| format!("error: --set `{s}`: `{v}` is not a number\n"))?;
    }
    let (xr, yr) = (range_of(&args.x)?, range_of(&args.y)?);
    let n = args.grid.max(2);
    let mut outputs = vec![0.0; engine.output_names().len()];
    let mut z = vec![f64::NAN; n * n];
    for j in 0..n {
        for i in 0..n {
            inputs[ix] = xr.0 + (xr.1 - xr.0) * (i as f64 + 0.5) / n as f64;
            inputs[iy] = yr.0 + (yr.1 - yr.0) * (j as f64 + 0.5) / n as f64;
            engine.evaluate(&inputs, &mut outputs);
            z[j * n + i] = outputs[out];
        }
    }
    let fixed: Vec<String> = engine
        .input_names()
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != ix && *i != iy)
        .map(|(i, n)| format!("{n}={}", inputs[i]))
        .collect();
    let title = if fixed.is_empty() {
        args.output.clone()
    } else {
        format!("{} ({})", args.output, fixed.join(", "))
    };
    let svg = draw(args, &title, (xr, yr), n, &z);
    std::fs::write(&args.out, svg)
        .map_err(|e| format!("{}: error: cannot write: {e}\n", args.out.display()))
}

/// The heat map of `z` (`n` × `n` cells over the ranges `xr` × `yr`, row-major
/// from the bottom) with its colour bar, as an SVG document.
fn draw(
    args: &Args,
    title: &str,
    (xr, yr): ((f64, f64), (f64, f64)),
    n: usize,
    z: &[f64],
) -> String {
    let (zmin, zmax) = z
        .iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let frame = Frame {
        x: xr,
        y: yr,
        size: (640.0, 560.0),
        margin: (60.0, 110.0, 30.0, 45.0),
    };
    let mut s = frame.begin(title, &args.x, &args.y);
    let (cw, ch) = ((xr.1 - xr.0) / n as f64, (yr.1 - yr.0) / n as f64);
    let span = if zmax > zmin { zmax - zmin } else { 1.0 };
    for j in 0..n {
        for i in 0..n {
            let v = z[j * n + i];
            let fill = if v.is_finite() {
                colour((v - zmin) / span)
            } else {
                "#ffffff".into()
            };
            let (x0, y1) = (xr.0 + cw * i as f64, yr.0 + ch * (j + 1) as f64);
            let _ = writeln!(
                s,
                "<rect x=\"{:.2}\" y=\"{:.2}\" width=\"{:.2}\" height=\"{:.2}\" fill=\"{fill}\"/>",
                frame.px(x0),
                frame.py(y1),
                frame.px(x0 + cw) - frame.px(x0) + 0.5,
                frame.py(y1 - ch) - frame.py(y1) + 0.5
            );
        }
    }
    // Colour bar.
    let bx = frame.size.0 - frame.margin.1 + 20.0;
    let (top, bottom) = (frame.margin.2, frame.size.1 - frame.margin.3);
    for k in 0..50 {
        let t = k as f64 / 49.0;
        let y = bottom - (bottom - top) * (k as f64 + 1.0) / 50.0;
        let _ = writeln!(
            s,
            "<rect x=\"{bx}\" y=\"{y:.2}\" width=\"20\" height=\"{:.2}\" fill=\"{}\"/>",
            (bottom - top) / 50.0 + 0.5,
            colour(t)
        );
    }
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{top}\">{}</text><text x=\"{}\" y=\"{bottom}\">{}</text>\
         <text x=\"{bx}\" y=\"{}\">{}</text>",
        bx + 24.0,
        fmt_num(zmax),
        bx + 24.0,
        fmt_num(zmin),
        top - 10.0,
        escape(&args.output)
    );
    s.push_str("</svg>\n");
    s
}

fn fmt_num(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.4}")
    } else {
        "nan".into()
    }
}
