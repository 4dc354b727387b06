//! Scenario files (TOML).
//!
//! ```toml
//! name = "fig15"
//! dt = 0.05                      # s
//! t_max = 600.0                  # s
//! target = [-350.0, 100.0]       # cm
//! obstacles = [[-50.0, 100.0, -52.0, -160.0]]  # [x1, y1, x2, y2], cm, any number
//! [[robots]]
//! name = "leader"
//! start = [0.0, 0.0, 0.0]        # x, y (cm), theta (degrees, 0 = +y, clockwise positive)
//! ```
//!
//! Optional `[params]` (for every robot) and `[robots.params]` (for one robot, over
//! `[params]`) tables override the robot's parameters:
//!
//! ```toml
//! [params]
//! wheel_base = 10.0              # cm
//! radius = 5.0                   # cm
//! max_wheel_speed = 20.0         # cm/s
//! integrator = "exact"           # or "euler"
//! sensor_angles = [-30.0, 0.0, 30.0]  # degrees, negative = left
//! sensor_range = 30.0            # cm
//! controller = "fuzzy"           # or "reactive" (the baseline)
//! rules = "../rules/navigation.fcl"   # relative to this file; default: the bundled rules
//! [params.memory]
//! side_hold = 35.0               # cm of wheel travel
//! front_hold = 0.0               # cm of wheel travel
//! release = 1.0                  # cm of reading per cm of travel
//! floor = 20.0                   # cm: a remembered reading shows no closer
//! point_hold = 40.0              # cm of wheel travel the point memory keeps a hit; 0 = off
//! ```
//!
//! A follower of a leader-follower formation is a `[[robots]]` entry with
//! `follow = "leader"` and `offset = [50.0, 150.0]` (distance in cm, bearing in
//! degrees from the followed robot's heading); its other keys are described in
//! [`crate::control::formation::spec`].
//!
//! Unknown keys, wrong types and bad values are errors that name the key and its
//! line: `fig15.toml:4:7: key `dt`: must be > 0, got -1`.

use crate::blocks::kinematics::{Integrator, Pose};
use crate::control::memory::MemoryParams;
use crate::control::reactive::ReactiveParams;
use crate::vehicle::{ControllerSpec, RobotConfig};
use crate::world::geometry::Segment;
use serde::Deserialize;
use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// A parsed, validated scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Scenario name.
    pub name: String,
    /// Step size, s.
    pub dt: f64,
    /// Simulated time limit, s.
    pub t_max: f64,
    /// Target, cm.
    pub target: [f64; 2],
    /// Segment obstacles, cm.
    pub obstacles: Vec<Segment>,
    /// The robots, in file order.
    pub robots: Vec<RobotSpec>,
}

/// One `[[robots]]` entry with its effective parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotSpec {
    /// Robot name (unique in the scenario).
    pub name: String,
    /// Start pose (heading converted to rad).
    pub start: Pose,
    /// Effective parameters: defaults, then `[params]`, then `[robots.params]`.
    pub config: RobotConfig,
    /// The formation role of a follower (`follow = …`), see [`crate::control::formation::spec`].
    pub follower: Option<crate::control::formation::FollowerSpec>,
}

/// A scenario error with the file, line, column and key it is about.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioError {
    /// File name as given (or `<string>`).
    pub file: String,
    /// 1-based line (0 when the file could not be read).
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// Dotted key path, e.g. `robots[0].start`; `None` for the top level.
    pub key: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if self.line > 0 {
            write!(f, ":{}:{}", self.line, self.column)?;
        }
        match &self.key {
            Some(k) => write!(f, ": key `{k}`: {}", self.message),
            None => write!(f, ": {}", self.message),
        }
    }
}

impl std::error::Error for ScenarioError {}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScenario {
    name: Spanned<String>,
    dt: Spanned<f64>,
    t_max: Spanned<f64>,
    target: Spanned<[f64; 2]>,
    #[serde(default)]
    obstacles: Vec<Spanned<[f64; 4]>>,
    #[serde(default)]
    params: Option<RawParams>,
    robots: Spanned<Vec<RawRobot>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRobot {
    name: Spanned<String>,
    start: Spanned<[f64; 3]>,
    #[serde(default)]
    params: Option<RawParams>,
    #[serde(default)]
    follow: Option<Spanned<String>>,
    #[serde(default)]
    offset: Option<Spanned<[f64; 2]>>,
    #[serde(default)]
    link: Option<Spanned<crate::control::formation::spec::RawLink>>,
    #[serde(default)]
    switching: Option<Spanned<crate::control::formation::spec::RawSwitching>>,
    #[serde(default)]
    formation_rules: Option<Spanned<String>>,
    #[serde(default)]
    c2_target: Option<Spanned<String>>,
}

#[derive(Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
enum ControllerKind {
    Fuzzy,
    Reactive,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawParams {
    wheel_base: Option<Spanned<f64>>,
    radius: Option<Spanned<f64>>,
    max_wheel_speed: Option<Spanned<f64>>,
    integrator: Option<Integrator>,
    sensor_angles: Option<Spanned<Vec<f64>>>,
    sensor_range: Option<Spanned<f64>>,
    controller: Option<ControllerKind>,
    rules: Option<Spanned<String>>,
    memory: Option<RawMemory>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawMemory {
    side_hold: Option<Spanned<f64>>,
    front_hold: Option<Spanned<f64>>,
    release: Option<Spanned<f64>>,
    floor: Option<Spanned<f64>>,
    point_hold: Option<Spanned<f64>>,
}

/// Where a scenario comes from: for messages and for relative rule paths.
struct Source<'a> {
    file: &'a str,
    text: &'a str,
    base: Option<&'a Path>,
}

impl Source<'_> {
    fn error_at(&self, span: Range<usize>, message: impl Into<String>) -> ScenarioError {
        let (line, column) = line_col(self.text, span.start);
        ScenarioError {
            file: self.file.to_string(),
            line,
            column,
            key: key_path(self.text, &span),
            message: message.into(),
        }
    }
}

/// 1-based line and column of byte `offset` in `text`.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let col = before.rfind('\n').map_or(offset, |i| offset - i - 1) + 1;
    (line, col)
}

/// The dotted path of the innermost key whose key-and-value range covers `span`.
fn key_path(text: &str, span: &Range<usize>) -> Option<String> {
    let doc = toml_edit::ImDocument::parse(text.to_string()).ok()?;
    let mut best: Option<(usize, String)> = None;
    visit_table(doc.as_table(), "", 0, span, &mut best);
    best.map(|(_, p)| p)
}

fn covers(r: &Range<usize>, span: &Range<usize>) -> bool {
    r.start <= span.start && span.end <= r.end.max(r.start + 1)
}

fn consider(
    path: String,
    depth: usize,
    range: Option<Range<usize>>,
    span: &Range<usize>,
    best: &mut Option<(usize, String)>,
) {
    if let Some(r) = range {
        if covers(&r, span) && best.as_ref().is_none_or(|(d, _)| depth >= *d) {
            *best = Some((depth, path));
        }
    }
}

fn join(a: Option<Range<usize>>, b: Option<Range<usize>>) -> Option<Range<usize>> {
    match (a, b) {
        (Some(a), Some(b)) => Some(a.start.min(b.start)..a.end.max(b.end)),
        (a, b) => a.or(b),
    }
}

fn visit_table(
    t: &toml_edit::Table,
    prefix: &str,
    depth: usize,
    span: &Range<usize>,
    best: &mut Option<(usize, String)>,
) {
    for (k, item) in t {
        let path = if prefix.is_empty() {
            k.to_string()
        } else {
            format!("{prefix}.{k}")
        };
        let key_span = t.key(k).and_then(toml_edit::Key::span);
        match item {
            toml_edit::Item::Table(sub) => {
                consider(
                    path.clone(),
                    depth + 1,
                    join(key_span, sub.span()),
                    span,
                    best,
                );
                visit_table(sub, &path, depth + 1, span, best);
            }
            toml_edit::Item::ArrayOfTables(arr) => {
                for (i, sub) in arr.iter().enumerate() {
                    let p = format!("{path}[{i}]");
                    consider(p.clone(), depth + 1, sub.span(), span, best);
                    visit_table(sub, &p, depth + 1, span, best);
                }
            }
            toml_edit::Item::Value(v) => {
                consider(
                    path.clone(),
                    depth + 1,
                    join(key_span, v.span()),
                    span,
                    best,
                );
                visit_value(v, &path, depth + 1, span, best);
            }
            toml_edit::Item::None => {}
        }
    }
}

fn visit_value(
    v: &toml_edit::Value,
    path: &str,
    depth: usize,
    span: &Range<usize>,
    best: &mut Option<(usize, String)>,
) {
    match v {
        toml_edit::Value::Array(a) => {
            for (i, e) in a.iter().enumerate() {
                let p = format!("{path}[{i}]");
                consider(p.clone(), depth + 1, e.span(), span, best);
                visit_value(e, &p, depth + 1, span, best);
            }
        }
        toml_edit::Value::InlineTable(t) => {
            for (k, e) in t {
                let p = format!("{path}.{k}");
                let key_span = t.key(k).and_then(toml_edit::Key::span);
                consider(p.clone(), depth + 1, join(key_span, e.span()), span, best);
                visit_value(e, &p, depth + 1, span, best);
            }
        }
        _ => {}
    }
}

impl Scenario {
    /// Reads and validates a scenario file; a relative `rules` path is resolved
    /// against the file's directory.
    pub fn load(path: &Path) -> Result<Scenario, ScenarioError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| ScenarioError {
            file: file.clone(),
            line: 0,
            column: 0,
            key: None,
            message: format!("cannot read: {e}"),
        })?;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Scenario::parse(&text, &file, Some(&base))
    }

    /// Parses and validates scenario `text`. `file` names it in errors; `base` is the
    /// directory for relative `rules` paths (`None`: rule files must be absolute).
    pub fn parse(text: &str, file: &str, base: Option<&Path>) -> Result<Scenario, ScenarioError> {
        let src = Source { file, text, base };
        let raw: RawScenario = toml::from_str(text).map_err(|e| {
            let span = e.span().unwrap_or(0..0);
            src.error_at(span, e.message().to_string())
        })?;
        src.build(raw)
    }
}

fn check_f64(
    src: &Source<'_>,
    v: &Spanned<f64>,
    ok: impl Fn(f64) -> bool,
    what: &str,
) -> Result<f64, ScenarioError> {
    let x = *v.get_ref();
    if x.is_finite() && ok(x) {
        Ok(x)
    } else {
        Err(src.error_at(v.span(), format!("must be {what}, got {x}")))
    }
}

impl Source<'_> {
    fn build(&self, raw: RawScenario) -> Result<Scenario, ScenarioError> {
        let name = raw.name.get_ref().clone();
        if name.trim().is_empty() {
            return Err(self.error_at(raw.name.span(), "must not be empty"));
        }
        let dt = check_f64(self, &raw.dt, |x| x > 0.0, "a finite number > 0")?;
        let t_max = check_f64(self, &raw.t_max, |x| x > 0.0, "a finite number > 0")?;
        if t_max < dt {
            return Err(self.error_at(
                raw.t_max.span(),
                format!("must be >= dt ({dt}), got {t_max}"),
            ));
        }
        let target = *raw.target.get_ref();
        if target.iter().any(|v| !v.is_finite()) {
            return Err(self.error_at(raw.target.span(), "coordinates must be finite"));
        }
        let mut obstacles = Vec::with_capacity(raw.obstacles.len());
        for o in &raw.obstacles {
            let v = *o.get_ref();
            if v.iter().any(|c| !c.is_finite()) {
                return Err(self.error_at(o.span(), "coordinates must be finite"));
            }
            obstacles.push(Segment::from(v));
        }
        if raw.robots.get_ref().is_empty() {
            return Err(self.error_at(raw.robots.span(), "at least one robot is needed"));
        }
        let mut base_config = RobotConfig::default();
        if let Some(p) = &raw.params {
            self.apply(p, &mut base_config)?;
        }
        let mut robots: Vec<RobotSpec> = Vec::new();
        for r in raw.robots.get_ref() {
            let rname = r.name.get_ref().clone();
            if rname.trim().is_empty() {
                return Err(self.error_at(r.name.span(), "must not be empty"));
            }
            if robots.iter().any(|o| o.name == rname) {
                return Err(self.error_at(r.name.span(), format!("duplicate robot name `{rname}`")));
            }
            let s = *r.start.get_ref();
            if s.iter().any(|c| !c.is_finite()) {
                return Err(self.error_at(r.start.span(), "values must be finite"));
            }
            let mut config = base_config.clone();
            if let Some(p) = &r.params {
                self.apply(p, &mut config)?;
            }
            let follow = crate::control::formation::spec::RawFollow {
                follow: r.follow.as_ref(),
                offset: r.offset.as_ref(),
                link: r.link.as_ref(),
                switching: r.switching.as_ref(),
                formation_rules: r.formation_rules.as_ref(),
                c2_target: r.c2_target.as_ref(),
            };
            let err = |span: Range<usize>, msg: String| self.error_at(span, msg);
            let follower = crate::control::formation::spec::follower_spec(
                follow,
                config.sensors.reach(),
                self.base,
                &err,
            )?;
            robots.push(RobotSpec {
                name: rname,
                start: Pose::from_degrees(s[0], s[1], s[2]),
                config,
                follower,
            });
        }
        let chains: Vec<crate::control::formation::spec::ChainEntry> = raw
            .robots
            .get_ref()
            .iter()
            .map(|r| {
                let f = r.follow.as_ref().map(|f| (f.get_ref().clone(), f.span()));
                (r.name.get_ref().clone(), f)
            })
            .collect();
        crate::control::formation::spec::check_chains(&chains, &|span, msg| {
            self.error_at(span, msg)
        })?;
        Ok(Scenario {
            name,
            dt,
            t_max,
            target,
            obstacles,
            robots,
        })
    }

    fn apply(&self, p: &RawParams, c: &mut RobotConfig) -> Result<(), ScenarioError> {
        let pos = |x: f64| x > 0.0;
        let nonneg = |x: f64| x >= 0.0;
        if let Some(v) = &p.wheel_base {
            c.kinematics.wheel_base = check_f64(self, v, pos, "a finite number > 0")?;
        }
        if let Some(v) = &p.radius {
            c.kinematics.radius = check_f64(self, v, nonneg, "a finite number >= 0")?;
        }
        if let Some(v) = &p.max_wheel_speed {
            c.kinematics.max_wheel_speed = check_f64(self, v, pos, "a finite number > 0")?;
        }
        if let Some(i) = p.integrator {
            c.kinematics.integrator = i;
        }
        if let Some(v) = &p.sensor_angles {
            let a = v.get_ref();
            if a.is_empty() || a.iter().any(|x| !x.is_finite()) {
                return Err(self.error_at(v.span(), "must be a non-empty list of finite angles"));
            }
            c.sensors.set_angles(a);
        }
        if let Some(v) = &p.sensor_range {
            c.sensors
                .set_range(check_f64(self, v, pos, "a finite number > 0")?);
        }
        if let Some(m) = &p.memory {
            if let Some(v) = &m.side_hold {
                c.memory.side_hold = check_f64(self, v, nonneg, "a finite number >= 0")?;
            }
            if let Some(v) = &m.front_hold {
                c.memory.front_hold = check_f64(self, v, nonneg, "a finite number >= 0")?;
            }
            if let Some(v) = &m.release {
                let x = *v.get_ref();
                if x.is_nan() || x <= 0.0 {
                    return Err(self.error_at(v.span(), format!("must be > 0, got {x}")));
                }
                c.memory.release = x;
            }
            if let Some(v) = &m.floor {
                c.memory.floor = check_f64(self, v, nonneg, "a finite number >= 0")?;
            }
            if let Some(v) = &m.point_hold {
                c.memory.point_hold = check_f64(self, v, nonneg, "a finite number >= 0")?;
            }
        }
        match p.controller {
            Some(ControllerKind::Reactive) => {
                c.controller = ControllerSpec::Reactive(ReactiveParams::default());
                if p.memory.is_none() {
                    c.memory = crate::vehicle::reactive_config().memory;
                }
            }
            Some(ControllerKind::Fuzzy)
                if !matches!(c.controller, ControllerSpec::Fuzzy { .. }) =>
            {
                c.controller = ControllerSpec::default();
                if p.memory.is_none() {
                    c.memory = MemoryParams::default();
                }
            }
            Some(ControllerKind::Fuzzy) | None => {}
        }
        if let Some(r) = &p.rules {
            if !matches!(c.controller, ControllerSpec::Fuzzy { .. }) {
                return Err(self.error_at(r.span(), "rules need controller = \"fuzzy\""));
            }
            let path = PathBuf::from(r.get_ref());
            let full = match (path.is_absolute(), self.base) {
                (true, _) => path,
                (false, Some(b)) => b.join(path),
                (false, None) => path,
            };
            let text = std::fs::read_to_string(&full).map_err(|e| {
                self.error_at(r.span(), format!("cannot read {}: {e}", full.display()))
            })?;
            c.controller = ControllerSpec::Fuzzy {
                rules: text,
                origin: full.display().to_string(),
            };
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"name = "t"
dt = 0.05
t_max = 60.0
target = [-350.0, 100.0]
obstacles = [
  [-50.0, 100.0, -52.0, -160.0],
  [-100.0, 200.0, -101.0, -50.0],
]
[[robots]]
name = "leader"
start = [0.0, 0.0, 90.0]
"#;

    fn err(text: &str) -> ScenarioError {
        Scenario::parse(text, "s.toml", None).unwrap_err()
    }

    #[test]
    fn parses_the_issue_schema() {
        let s = Scenario::parse(GOOD, "s.toml", None).unwrap();
        assert_eq!(s.name, "t");
        assert_eq!(s.dt, 0.05);
        assert_eq!(s.target, [-350.0, 100.0]);
        assert_eq!(s.obstacles.len(), 2);
        assert_eq!(s.obstacles[1], Segment::new(-100.0, 200.0, -101.0, -50.0));
        assert_eq!(s.robots[0].name, "leader");
        assert!((s.robots[0].start.theta - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert_eq!(s.robots[0].config, RobotConfig::default());
    }

    #[test]
    fn unknown_top_level_key() {
        let e = err(&GOOD.replace("dt = 0.05", "dt = 0.05\nspeed = 3"));
        assert_eq!((e.line, e.column), (3, 1));
        assert_eq!(e.key.as_deref(), Some("speed"));
        assert!(e.message.contains("unknown field `speed`"), "{e}");
        assert!(
            e.to_string()
                .starts_with("s.toml:3:1: key `speed`: unknown field"),
            "{e}"
        );
    }

    #[test]
    fn unknown_key_in_a_robot() {
        let e = err(&format!("{GOOD}colour = \"red\"\n"));
        assert_eq!(e.line, 12);
        assert_eq!(e.key.as_deref(), Some("robots[0].colour"), "{e}");
    }

    #[test]
    fn wrong_type_names_key_and_line() {
        let e = err(&GOOD.replace("dt = 0.05", "dt = \"fast\""));
        assert_eq!((e.line, e.key.as_deref()), (2, Some("dt")), "{e}");
        assert!(e.message.contains("invalid type"), "{e}");
    }

    #[test]
    fn bad_values_name_key_and_line() {
        let e = err(&GOOD.replace("dt = 0.05", "dt = -1.0"));
        assert_eq!((e.line, e.key.as_deref()), (2, Some("dt")), "{e}");
        assert!(e.message.contains("> 0"), "{e}");
        let e = err(&GOOD.replace("start = [0.0, 0.0, 90.0]", "start = [0.0, 0.0]"));
        assert_eq!(
            (e.line, e.key.as_deref()),
            (11, Some("robots[0].start")),
            "{e}"
        );
        let e = err(&GOOD.replace("[-100.0, 200.0, -101.0, -50.0]", "[-100.0, 200.0, -101.0]"));
        assert_eq!((e.line, e.key.as_deref()), (7, Some("obstacles[1]")), "{e}");
        let e = err(&GOOD.replace("t_max = 60.0", "t_max = nan"));
        assert_eq!((e.line, e.key.as_deref()), (3, Some("t_max")), "{e}");
    }

    #[test]
    fn missing_key() {
        let e = err(&GOOD.replace("t_max = 60.0\n", ""));
        assert!(e.message.contains("missing field `t_max`"), "{e}");
        let e = err(&GOOD.replace("name = \"leader\"\n", ""));
        assert!(e.message.contains("missing field `name`"), "{e}");
        assert_eq!(e.key.as_deref(), Some("robots[0]"), "{e}");
    }

    #[test]
    fn params_tables() {
        // [params] may come after [[robots]]: TOML allows a new top-level table.
        let text = format!(
            "{}\n[params]\nwheel_base = 12.0\nsensor_range = 40.0\n[params.memory]\nside_hold = 20.0\npoint_hold = 0.0\n",
            GOOD.trim_end()
        );
        let s = Scenario::parse(&text, "s.toml", None).unwrap();
        let c = &s.robots[0].config;
        assert_eq!(c.kinematics.wheel_base, 12.0);
        assert!(c.sensors.rays().iter().all(|r| r.range == 40.0), "{c:?}");
        assert_eq!(c.memory.side_hold, 20.0);
        assert_eq!(c.memory.point_hold, 0.0);
        assert_eq!(c.kinematics.radius, 5.0);

        let per_robot = format!("{GOOD}[robots.params]\nradius = 7.5\ncontroller = \"reactive\"\n");
        let s = Scenario::parse(&per_robot, "s.toml", None).unwrap();
        assert_eq!(s.robots[0].config.kinematics.radius, 7.5);
        assert!(matches!(
            s.robots[0].config.controller,
            ControllerSpec::Reactive(_)
        ));

        let bad = format!("{GOOD}[robots.params]\nradius = -1.0\n");
        let e = err(&bad);
        assert_eq!(
            (e.line, e.key.as_deref()),
            (13, Some("robots[0].params.radius")),
            "{e}"
        );
        let bad = format!("{GOOD}[robots.params]\nintegrator = \"rk4\"\n");
        let e = err(&bad);
        assert_eq!(
            (e.line, e.key.as_deref()),
            (13, Some("robots[0].params.integrator")),
            "{e}"
        );
        let bad = format!("{GOOD}[robots.params.memory]\nhold = 3\n");
        let e = err(&bad);
        assert_eq!(
            e.key.as_deref(),
            Some("robots[0].params.memory.hold"),
            "{e}"
        );
    }

    #[test]
    fn rules_file_errors() {
        let bad = format!("{GOOD}[robots.params]\nrules = \"/nonexistent/x.fcl\"\n");
        let e = err(&bad);
        assert_eq!(
            (e.line, e.key.as_deref()),
            (13, Some("robots[0].params.rules")),
            "{e}"
        );
        assert!(e.message.contains("cannot read"), "{e}");
    }

    #[test]
    fn duplicate_and_empty() {
        let two = format!("{GOOD}[[robots]]\nname = \"leader\"\nstart = [1.0, 1.0, 0.0]\n");
        let e = err(&two);
        assert_eq!(
            (e.line, e.key.as_deref()),
            (13, Some("robots[1].name")),
            "{e}"
        );
        let e = err(&GOOD.replace(
            "[[robots]]\nname = \"leader\"\nstart = [0.0, 0.0, 90.0]\n",
            "robots = []\n",
        ));
        assert!(e.message.contains("at least one robot"), "{e}");
    }

    #[test]
    fn line_col_counts_from_one() {
        assert_eq!(line_col("ab\ncd", 0), (1, 1));
        assert_eq!(line_col("ab\ncd", 4), (2, 2));
    }
}
