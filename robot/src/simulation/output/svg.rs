//! SVG figures in the style of the paper's figs 15-20: obstacles in black, the first
//! robot's path solid blue, other robots' paths dashed red, start and target marked,
//! equal-scale axes in cm with a grid.

use crate::simulation::sim::Simulation;
use crate::world::geometry::Segment;
use std::fmt::Write;

/// One robot's path.
#[derive(Debug, Clone, PartialEq)]
pub struct PathLine {
    /// Legend label.
    pub name: String,
    /// Points `[x, y]` in cm.
    pub points: Vec<[f64; 2]>,
    /// Dashed red (a follower) instead of solid blue.
    pub dashed: bool,
}

/// Everything a figure shows.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Figure {
    /// Title above the plot.
    pub title: String,
    /// Segment obstacles.
    pub obstacles: Vec<Segment>,
    /// Target points.
    pub targets: Vec<[f64; 2]>,
    /// Paths; each path's first point is drawn as its start.
    pub paths: Vec<PathLine>,
    /// Robot body radius, cm (the final pose is drawn as a circle of this radius).
    pub body_radius: f64,
}

impl Figure {
    /// The figure of a recorded simulation (robots without a trace show only their
    /// start and end).
    pub fn from_simulation(sim: &Simulation) -> Figure {
        let paths = sim
            .robots
            .iter()
            .enumerate()
            .map(|(i, r)| {
                let mut points: Vec<[f64; 2]> = match &r.trace {
                    Some(t) => t.rows().map(|row| [row[1], row[2]]).collect(),
                    None => vec![[r.start.x, r.start.y]],
                };
                points.push([r.state.pose.x, r.state.pose.y]);
                PathLine {
                    name: r.name.clone(),
                    points,
                    dashed: i > 0,
                }
            })
            .collect();
        let mut targets: Vec<[f64; 2]> = Vec::new();
        for r in sim.robots.iter().filter(|r| r.follower.is_none()) {
            if !targets.contains(&r.target) {
                targets.push(r.target);
            }
        }
        Figure {
            title: sim.name.clone(),
            obstacles: sim.map.segments().to_vec(),
            targets,
            paths,
            body_radius: sim
                .robots
                .first()
                .map_or(5.0, |r| r.robot.config().kinematics.radius),
        }
    }

    /// Renders the SVG document.
    pub fn render(&self) -> String {
        let f = Frame::fit(self);
        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.1} {h:.1}" font-family="Helvetica, Arial, sans-serif" font-size="12">"#,
            w = f.w,
            h = f.h
        );
        let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="22" text-anchor="middle" font-size="14">{}</text>"#,
            f.ml + f.pw / 2.0,
            escape(&self.title)
        );
        f.grid(&mut s);
        f.axes(&mut s);
        self.obstacles_svg(&f, &mut s);
        for p in &self.paths {
            self.path_svg(&f, p, &mut s);
        }
        self.targets_svg(&f, &mut s);
        self.legend_svg(&f, &mut s);
        let _ = writeln!(s, "</svg>");
        s
    }

    fn obstacles_svg(&self, f: &Frame, s: &mut String) {
        let _ = writeln!(
            s,
            r#"<g stroke="black" stroke-width="3" stroke-linecap="round">"#
        );
        for o in &self.obstacles {
            let _ = writeln!(
                s,
                r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}"/>"#,
                f.px(o.a.x),
                f.py(o.a.y),
                f.px(o.b.x),
                f.py(o.b.y)
            );
        }
        let _ = writeln!(s, "</g>");
    }

    /// A path, its start and its final body.
    fn path_svg(&self, f: &Frame, p: &PathLine, s: &mut String) {
        let (color, dash) = style(p);
        let mut d = String::new();
        let mut last: Option<(f64, f64)> = None;
        for q in &p.points {
            let (a, b) = (f.px(q[0]), f.py(q[1]));
            // Thin the polyline: skip points closer than 0.5 px to the last kept one.
            if let Some((la, lb)) = last {
                if (a - la).hypot(b - lb) < 0.5 {
                    continue;
                }
            }
            let _ = write!(
                d,
                "{}{a:.1},{b:.1}",
                if last.is_none() { "M" } else { " L" }
            );
            last = Some((a, b));
        }
        if let Some(q) = p.points.last() {
            let (a, b) = (f.px(q[0]), f.py(q[1]));
            if last != Some((a, b)) {
                let _ = write!(d, " L{a:.1},{b:.1}");
            }
        }
        let _ = writeln!(
            s,
            r#"<path d="{d}" fill="none" stroke="{color}" stroke-width="2"{dash}><title>{}</title></path>"#,
            escape(&p.name)
        );
        if let Some(q) = p.points.first() {
            let _ = writeln!(
                s,
                r#"<circle cx="{:.1}" cy="{:.1}" r="5" fill="white" stroke="{color}" stroke-width="2"><title>start {}</title></circle>"#,
                f.px(q[0]),
                f.py(q[1]),
                escape(&p.name)
            );
        }
        if let Some(q) = p.points.last() {
            let _ = writeln!(
                s,
                r#"<circle cx="{:.1}" cy="{:.1}" r="{:.1}" fill="{color}" fill-opacity="0.25" stroke="{color}"/>"#,
                f.px(q[0]),
                f.py(q[1]),
                (self.body_radius * f.scale).max(2.0)
            );
        }
    }

    /// Targets: a cross in a circle.
    fn targets_svg(&self, f: &Frame, s: &mut String) {
        for t in &self.targets {
            let (a, b) = (f.px(t[0]), f.py(t[1]));
            let _ = writeln!(
                s,
                r##"<g stroke="#008000" stroke-width="2" fill="none"><circle cx="{a:.1}" cy="{b:.1}" r="7"/><line x1="{:.1}" y1="{b:.1}" x2="{:.1}" y2="{b:.1}"/><line x1="{a:.1}" y1="{:.1}" x2="{a:.1}" y2="{:.1}"/><title>target ({}, {})</title></g>"##,
                a - 10.0,
                a + 10.0,
                b - 10.0,
                b + 10.0,
                fmt_tick(t[0]),
                fmt_tick(t[1])
            );
        }
    }

    fn legend_svg(&self, f: &Frame, s: &mut String) {
        let mut ly = f.mt + 16.0;
        for p in &self.paths {
            let (color, dash) = style(p);
            let _ = writeln!(
                s,
                r#"<line x1="{:.1}" y1="{ly:.1}" x2="{:.1}" y2="{ly:.1}" stroke="{color}" stroke-width="2"{dash}/><text x="{:.1}" y="{:.1}">{}</text>"#,
                f.ml + 10.0,
                f.ml + 40.0,
                f.ml + 46.0,
                ly + 4.0,
                escape(&p.name)
            );
            ly += 16.0;
        }
    }
}

/// A path's colour and dash attribute: dashed red for a follower, solid blue.
fn style(p: &PathLine) -> (&'static str, &'static str) {
    if p.dashed {
        ("#d62728", r#" stroke-dasharray="6 4""#)
    } else {
        ("#1f3fff", "")
    }
}

/// The plot area: the data window in cm (grid-aligned), the scale and the margins.
struct Frame {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
    step: f64,
    scale: f64,
    pw: f64,
    ph: f64,
    ml: f64,
    mt: f64,
    w: f64,
    h: f64,
}

impl Frame {
    /// The window around everything `fig` shows, at equal scale (the longer side
    /// gets 640 px).
    fn fit(fig: &Figure) -> Frame {
        let mut xs: Vec<f64> = Vec::new();
        let mut ys: Vec<f64> = Vec::new();
        for s in &fig.obstacles {
            xs.extend([s.a.x, s.b.x]);
            ys.extend([s.a.y, s.b.y]);
        }
        for t in &fig.targets {
            xs.push(t[0]);
            ys.push(t[1]);
        }
        for p in &fig.paths {
            for q in &p.points {
                xs.push(q[0]);
                ys.push(q[1]);
            }
        }
        let (x0, x1) = lo_hi(&xs);
        let (y0, y1) = lo_hi(&ys);
        let span = (x1 - x0).max(y1 - y0).max(50.0);
        let step = nice_step(span / 8.0);
        let pad = 0.5 * step;
        let (x0, x1) = (
            ((x0 - pad) / step).floor() * step,
            ((x1 + pad) / step).ceil() * step,
        );
        let (y0, y1) = (
            ((y0 - pad) / step).floor() * step,
            ((y1 + pad) / step).ceil() * step,
        );
        let scale = 640.0 / (x1 - x0).max(y1 - y0);
        let (pw, ph) = ((x1 - x0) * scale, (y1 - y0) * scale);
        let (ml, mt, mr, mb) = (70.0, 40.0, 20.0, 55.0);
        Frame {
            x0,
            x1,
            y0,
            y1,
            step,
            scale,
            pw,
            ph,
            ml,
            mt,
            w: ml + pw + mr,
            h: mt + ph + mb,
        }
    }

    fn px(&self, x: f64) -> f64 {
        self.ml + (x - self.x0) * self.scale
    }

    fn py(&self, y: f64) -> f64 {
        self.mt + (self.y1 - y) * self.scale
    }

    /// The grid values from `lo` to `hi` (inclusive, up to rounding).
    fn ticks(&self, lo: f64, hi: f64) -> impl Iterator<Item = f64> {
        let step = self.step;
        std::iter::successors(Some(lo), move |g| Some(g + step))
            .take_while(move |g| *g <= hi + 1e-9)
    }

    fn grid(&self, s: &mut String) {
        let (ml, mt, pw, ph) = (self.ml, self.mt, self.pw, self.ph);
        let _ = writeln!(s, r##"<g stroke="#dddddd" stroke-width="1">"##);
        for gx in self.ticks(self.x0, self.x1) {
            let _ = writeln!(
                s,
                r#"<line x1="{0:.1}" y1="{1:.1}" x2="{0:.1}" y2="{2:.1}"/>"#,
                self.px(gx),
                mt,
                mt + ph
            );
        }
        for gy in self.ticks(self.y0, self.y1) {
            let _ = writeln!(
                s,
                r#"<line x1="{1:.1}" y1="{0:.1}" x2="{2:.1}" y2="{0:.1}"/>"#,
                self.py(gy),
                ml,
                ml + pw
            );
        }
        let _ = writeln!(s, "</g>");
        let _ = writeln!(
            s,
            r#"<rect x="{ml}" y="{mt}" width="{pw:.1}" height="{ph:.1}" fill="none" stroke="black"/>"#
        );
    }

    fn axes(&self, s: &mut String) {
        let (ml, mt, pw, ph) = (self.ml, self.mt, self.pw, self.ph);
        for gx in self.ticks(self.x0, self.x1) {
            let _ = writeln!(
                s,
                r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
                self.px(gx),
                mt + ph + 16.0,
                fmt_tick(gx)
            );
        }
        for gy in self.ticks(self.y0, self.y1) {
            let _ = writeln!(
                s,
                r#"<text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"#,
                ml - 6.0,
                self.py(gy) + 4.0,
                fmt_tick(gy)
            );
        }
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">x (cm)</text>"#,
            ml + pw / 2.0,
            mt + ph + 40.0
        );
        let _ = writeln!(
            s,
            r#"<text transform="translate(18 {:.1}) rotate(-90)" text-anchor="middle">y (cm)</text>"#,
            mt + ph / 2.0
        );
    }
}

/// The least and greatest finite value of `v` (−100, 100 without any).
fn lo_hi(v: &[f64]) -> (f64, f64) {
    let finite = v.iter().copied().filter(|x| x.is_finite());
    let lo = finite.clone().fold(f64::INFINITY, f64::min);
    let hi = finite.fold(f64::NEG_INFINITY, f64::max);
    if lo > hi {
        (-100.0, 100.0)
    } else {
        (lo, hi)
    }
}

/// The 1-2-5 step nearest above `raw`.
fn nice_step(raw: f64) -> f64 {
    let p = 10f64.powf(raw.log10().floor());
    for m in [1.0, 2.0, 5.0, 10.0] {
        if m * p >= raw {
            return m * p;
        }
    }
    10.0 * p
}

fn fmt_tick(v: f64) -> String {
    let r = (v * 100.0).round() / 100.0;
    if r == r.trunc() {
        format!("{}", r as i64)
    } else {
        format!("{r}")
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_all_parts() {
        let f = Figure {
            title: "fig <15>".into(),
            obstacles: vec![Segment::new(-50.0, 100.0, -52.0, -160.0)],
            targets: vec![[-350.0, 100.0]],
            paths: vec![
                PathLine {
                    name: "leader".into(),
                    points: vec![[0.0, 0.0], [-10.0, 50.0], [-350.0, 100.0]],
                    dashed: false,
                },
                PathLine {
                    name: "f1".into(),
                    points: vec![[10.0, 0.0], [-340.0, 90.0]],
                    dashed: true,
                },
            ],
            body_radius: 5.0,
        };
        let s = f.render();
        assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
        assert!(s.contains("fig &lt;15&gt;"));
        assert!(s.contains(r#"stroke="black" stroke-width="3""#));
        assert!(s.contains("#1f3fff") && s.contains("stroke-dasharray"));
        assert!(s.contains("target (-350, 100)"));
        assert!(s.contains("x (cm)") && s.contains("y (cm)"));
        assert_eq!(s.matches("<path").count(), 2);
    }

    #[test]
    fn ticks() {
        assert_eq!(nice_step(43.0), 50.0);
        assert_eq!(nice_step(12.0), 20.0);
        assert_eq!(nice_step(100.0), 100.0);
        assert_eq!(fmt_tick(-350.0), "-350");
        assert_eq!(fmt_tick(2.5), "2.5");
    }
}
