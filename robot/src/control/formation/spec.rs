//! The formation keys of a scenario's `[[robots]]` entry.
//!
//! ```toml
//! [[robots]]
//! name = "follower1"
//! follow = "leader"              # the leader or another follower (columns)
//! offset = [50.0, 150.0]         # slot: distance (cm), bearing (deg) from its heading
//! start = [25.0, -43.3, 0.0]
//! formation_rules = "../rules/formation.fcl"   # C1; default: the bundled rules
//! c2_target = "track"            # what C2 steers for: "track" (default) or "slot"
//! [robots.link]                  # optional; default: ideal
//! latency_s = 0.0
//! drop_probability = 0.1
//! seed = 7
//! on_drop = "extrapolate"        # or "hold"
//! max_extrapolation_s = 1.0
//! [robots.switching]             # optional; defaults from the sensor range
//! enter_cm = 27.0
//! exit_cm = 30.0
//! hold_s = 1.0
//! exit_angle_deg = 45.0
//! exit_near_cm = 15.0
//! ```
//!
//! The scenario parser deserializes these into the `Raw*` types here and calls
//! [`follower_spec`] for every robot and [`check_chains`] once, so the rules for
//! formations live in one place.

use super::follower::{C2Target, FollowerSpec};
use super::link::{DropPolicy, LinkConfig};
use super::reference::Offset;
use super::switching::SwitchConfig;
use serde::Deserialize;
use std::ops::Range;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// `[robots.link]` as written.
#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct RawLink {
    latency_s: Option<Spanned<f64>>,
    drop_probability: Option<Spanned<f64>>,
    seed: Option<Spanned<u64>>,
    on_drop: Option<Spanned<String>>,
    max_extrapolation_s: Option<Spanned<f64>>,
}

/// `[robots.switching]` as written.
#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct RawSwitching {
    enter_cm: Option<Spanned<f64>>,
    exit_cm: Option<Spanned<f64>>,
    hold_s: Option<Spanned<f64>>,
    exit_angle_deg: Option<Spanned<f64>>,
    exit_near_cm: Option<Spanned<f64>>,
}

/// The formation keys of one robot entry, borrowed from the parsed TOML.
#[derive(Debug, Clone, Copy)]
pub struct RawFollow<'a> {
    /// `follow`.
    pub follow: Option<&'a Spanned<String>>,
    /// `offset`.
    pub offset: Option<&'a Spanned<[f64; 2]>>,
    /// `[robots.link]`.
    pub link: Option<&'a Spanned<RawLink>>,
    /// `[robots.switching]`.
    pub switching: Option<&'a Spanned<RawSwitching>>,
    /// `formation_rules`.
    pub formation_rules: Option<&'a Spanned<String>>,
    /// `c2_target`.
    pub c2_target: Option<&'a Spanned<String>>,
}

/// Builds a scenario error at a byte span (the parser's error constructor).
pub type ErrorAt<'a, E> = &'a dyn Fn(Range<usize>, String) -> E;

fn finite<E>(
    v: &Spanned<f64>,
    ok: impl Fn(f64) -> bool,
    what: &str,
    err: ErrorAt<E>,
) -> Result<f64, E> {
    let x = *v.get_ref();
    if x.is_finite() && ok(x) {
        Ok(x)
    } else {
        Err(err(v.span(), format!("must be {what}, got {x}")))
    }
}

/// The follower spec of a robot entry: `None` for a robot without `follow`.
///
/// `sensor_range` is the robot's ray range (for the switching defaults); `base`
/// resolves a relative `formation_rules` path.
pub fn follower_spec<E>(
    raw: RawFollow<'_>,
    sensor_range: f64,
    base: Option<&Path>,
    err: ErrorAt<E>,
) -> Result<Option<FollowerSpec>, E> {
    let Some(follow) = raw.follow else {
        let stray = [
            raw.offset.map(|v| ("offset", v.span())),
            raw.link.map(|v| ("link", v.span())),
            raw.switching.map(|v| ("switching", v.span())),
            raw.formation_rules.map(|v| ("formation_rules", v.span())),
            raw.c2_target.map(|v| ("c2_target", v.span())),
        ];
        if let Some((key, span)) = stray.into_iter().flatten().next() {
            return Err(err(
                span,
                format!("`{key}` is only for a follower: add `follow = \"<robot name>\"`"),
            ));
        }
        return Ok(None);
    };
    if follow.get_ref().trim().is_empty() {
        return Err(err(follow.span(), "must name a robot".into()));
    }
    let Some(offset) = raw.offset else {
        return Err(err(
            follow.span(),
            "a follower needs `offset = [distance_cm, bearing_deg]` (the paper's is [50.0, 150.0])"
                .into(),
        ));
    };
    let [d, b] = *offset.get_ref();
    let offset = Offset::from_cm_deg(d, b).map_err(|e| err(offset.span(), e.to_string()))?;
    let mut spec = FollowerSpec::new(follow.get_ref().clone(), offset);
    if let Some(l) = raw.link {
        spec.link = link_config(l, err)?;
    }
    if let Some(s) = raw.switching {
        spec.switching = Some(switch_config(s, sensor_range, err)?);
    }
    if let Some(v) = raw.c2_target {
        spec.c2_target = C2Target::parse(v.get_ref()).map_err(|e| err(v.span(), e.to_string()))?;
    }
    if let Some(r) = raw.formation_rules {
        let path = PathBuf::from(r.get_ref());
        let full = match (path.is_absolute(), base) {
            (false, Some(b)) => b.join(path),
            _ => path,
        };
        spec.rules = std::fs::read_to_string(&full)
            .map_err(|e| err(r.span(), format!("cannot read {}: {e}", full.display())))?;
        spec.origin = full.display().to_string();
    }
    Ok(Some(spec))
}

fn link_config<E>(raw: &Spanned<RawLink>, err: ErrorAt<E>) -> Result<LinkConfig, E> {
    let l = raw.get_ref();
    let mut c = LinkConfig::IDEAL;
    if let Some(v) = &l.latency_s {
        c.latency_s = finite(v, |x| x >= 0.0, "a finite number >= 0", err)?;
    }
    if let Some(v) = &l.drop_probability {
        c.drop_probability = finite(v, |x| (0.0..=1.0).contains(&x), "in [0, 1]", err)?;
    }
    if let Some(v) = &l.seed {
        c.seed = *v.get_ref();
    }
    if let Some(v) = &l.on_drop {
        c.on_drop = DropPolicy::parse(v.get_ref()).map_err(|e| err(v.span(), e.to_string()))?;
    }
    if let Some(v) = &l.max_extrapolation_s {
        c.max_extrapolation_s = finite(v, |x| x >= 0.0, "a finite number >= 0", err)?;
    }
    c.validate().map_err(|e| err(raw.span(), e.to_string()))?;
    Ok(c)
}

fn switch_config<E>(
    raw: &Spanned<RawSwitching>,
    sensor_range: f64,
    err: ErrorAt<E>,
) -> Result<SwitchConfig, E> {
    let s = raw.get_ref();
    let mut c = SwitchConfig::for_range(sensor_range);
    let nonneg = |x: f64| x >= 0.0;
    if let Some(v) = &s.enter_cm {
        c.enter_cm = finite(v, |x| x > 0.0, "a finite number > 0", err)?;
    }
    if let Some(v) = &s.exit_cm {
        c.exit_cm = finite(v, |x| x > 0.0, "a finite number > 0", err)?;
    }
    if let Some(v) = &s.hold_s {
        c.hold_s = finite(v, nonneg, "a finite number >= 0", err)?;
    }
    if let Some(v) = &s.exit_angle_deg {
        c.exit_angle_deg = finite(v, |x| (0.0..=180.0).contains(&x), "in [0, 180]", err)?;
    }
    if let Some(v) = &s.exit_near_cm {
        c.exit_near_cm = finite(v, nonneg, "a finite number >= 0", err)?;
    }
    c.validate().map_err(|e| err(raw.span(), e.to_string()))?;
    Ok(c)
}

/// A robot's name and, for a follower, the followed name with the span of its
/// `follow` value.
pub type ChainEntry = (String, Option<(String, Range<usize>)>);

/// Checks that every `follow` names another robot of the scenario and that
/// following never loops; returns, per robot, the index of the followed robot.
///
/// `robots` lists each robot's name and, for followers, the followed name with the
/// span of its `follow` value.
pub fn check_chains<E>(robots: &[ChainEntry], err: ErrorAt<E>) -> Result<Vec<Option<usize>>, E> {
    let mut followed = Vec::with_capacity(robots.len());
    for (name, f) in robots {
        match f {
            None => followed.push(None),
            Some((target, span)) => {
                if target == name {
                    return Err(err(
                        span.clone(),
                        format!("robot `{name}` cannot follow itself"),
                    ));
                }
                let j = robots
                    .iter()
                    .position(|(n, _)| n == target)
                    .ok_or_else(|| {
                        let names: Vec<&str> = robots.iter().map(|(n, _)| n.as_str()).collect();
                        err(
                            span.clone(),
                            format!("no robot named `{target}` (robots: {})", names.join(", ")),
                        )
                    })?;
                followed.push(Some(j));
            }
        }
    }
    for (i, (name, f)) in robots.iter().enumerate() {
        let mut k = i;
        for _ in 0..robots.len() {
            match followed[k] {
                Some(j) => k = j,
                None => break,
            }
        }
        if followed[k].is_some() {
            let span = f.as_ref().map(|(_, s)| s.clone()).unwrap_or(0..0);
            return Err(err(
                span,
                format!("robot `{name}` is in a loop of followers: someone must lead"),
            ));
        }
    }
    Ok(followed)
}

/// The leader at the head of robot `i`'s chain, given [`check_chains`]' result.
pub fn root_of(followed: &[Option<usize>], i: usize) -> usize {
    let mut k = i;
    while let Some(j) = followed[k] {
        k = j;
    }
    k
}
