//! The Formation model with N followers: its variables, its resolution by GUID
//! from the `formation.json` resource, and a 3-follower run through the
//! instance API to the target without collisions.

use fmu::fmi2::instance::Instance;
use fmu::fmi2::logger::Logger;
use fmu::meta::{ModelInfo, Value, VarType};
use fmu::model::Context;
use fmu::models::formation_fmu::{info, info_with, LAYOUT_FILE};
use std::path::PathBuf;

fn resources(info: &ModelInfo, tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fmu-followers-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    for (n, data) in &info.resources {
        std::fs::write(d.join(n), data).unwrap();
    }
    d
}

#[test]
fn n_followers_have_structured_names_slots_and_their_own_guid() {
    let one = info();
    let three = info_with(3);
    three.check().unwrap();
    for k in 1..=3 {
        for v in [
            "x",
            "y",
            "theta",
            "mode",
            "collisions",
            "arrived",
            "arrival_time",
            "offset.distance",
            "offset.bearing",
            "x0",
        ] {
            let name = format!("follower[{k}].{v}");
            assert!(three.by_name(&name).is_some(), "{name} missing");
        }
    }
    assert!(three.by_name("follower[4].x").is_none());
    assert!(one.by_name("follower[1].x").is_some());
    assert!(one.by_name("follower[2].x").is_none());
    assert_ne!(one.guid(), three.guid());
    // The staggered column: each follower 50 cm from the one ahead, sides alternating.
    let start = |i: &ModelInfo, n: &str| match &i.by_name(n).unwrap().start {
        Some(Value::Real(x)) => *x,
        other => panic!("{n}: {other:?}"),
    };
    let b1 = start(&three, "follower[1].offset.bearing");
    assert_eq!(start(&three, "follower[2].offset.bearing"), -b1);
    assert_eq!(start(&three, "follower[3].offset.bearing"), b1);
    assert_eq!(start(&three, "follower[3].offset.distance"), 50.0);
    let doc = &three
        .by_name("follower[3].offset.distance")
        .unwrap()
        .description;
    assert!(doc.contains("follower[2]"), "{doc}");
    // Follower 2 starts straight behind the leader (right then left of it).
    assert!(start(&three, "follower[2].x0").abs() < 1e-9);
    // Units on every physical Real.
    for v in &three.variables {
        if v.ty == VarType::Real && !v.name.ends_with("release") {
            assert!(v.unit.is_some(), "{} has no unit", v.name);
        }
    }
}

#[test]
fn the_runtime_rebuilds_an_n_follower_formation_from_its_layout_resource() {
    let three = info_with(3);
    let dir = resources(&three, "resolve");
    let found = fmu::registry::resolve(&three.guid(), Some(&dir)).unwrap();
    assert_eq!(found.info.guid(), three.guid());
    assert!(found.info.by_name("follower[3].x").is_some());
    // Another layout gives another GUID: a mismatch, named as such.
    std::fs::write(dir.join(LAYOUT_FILE), br#"{"followers": 2}"#).unwrap();
    let e = fmu::registry::resolve(&three.guid(), Some(&dir))
        .unwrap_err()
        .to_string();
    assert!(e.contains("mismatch"), "{e}");
    for bad in [&br#"{"followers": 0}"#[..], b"not json"] {
        std::fs::write(dir.join(LAYOUT_FILE), bad).unwrap();
        let e = fmu::registry::resolve(&three.guid(), Some(&dir))
            .unwrap_err()
            .to_string();
        assert!(e.contains("layout"), "{e}");
    }
}

fn real(i: &mut Instance, name: &str) -> f64 {
    let v = i.info().by_name(name).unwrap().vr;
    let mut out = f64::NAN;
    i.get("fmi2GetReal", VarType::Real, &[v], |_, x| {
        if let Value::Real(x) = x {
            out = *x;
        }
    })
    .unwrap();
    out
}

fn int(i: &mut Instance, name: &str) -> i32 {
    let v = i.info().by_name(name).unwrap().vr;
    let mut out = -1;
    i.get("fmi2GetInteger", VarType::Integer, &[v], |_, x| {
        if let Value::Integer(x) = x {
            out = *x;
        }
    })
    .unwrap();
    out
}

#[test]
fn three_followers_reach_the_target_without_collisions() {
    let three = info_with(3);
    let dir = resources(&three, "run");
    let proto = fmu::registry::resolve(&three.guid(), Some(&dir)).unwrap();
    let logger = Logger::new(None, std::ptr::null_mut(), "t", false);
    let mut i = Instance::new(
        "t",
        proto.info,
        Context {
            resource_dir: Some(dir),
        },
        logger,
    )
    .unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let h = 0.5;
    for n in 0..600 {
        i.do_step(n as f64 * h, h).unwrap();
    }
    let at = real(&mut i, "arrival_time");
    assert!(at > 0.0, "not all arrived by 300 s");
    let names = ["leader", "follower[1]", "follower[2]", "follower[3]"];
    for n in names {
        assert_eq!(int(&mut i, &format!("{n}.collisions")), 0, "{n} collided");
    }
    let (tx, ty) = (real(&mut i, "target_x"), real(&mut i, "target_y"));
    let d = (real(&mut i, "leader.x") - tx).hypot(real(&mut i, "leader.y") - ty);
    assert!(d <= 5.0, "leader {d} cm from the target");
    for n in &names[1..] {
        assert!(
            real(&mut i, &format!("{n}.error")) <= 5.0,
            "{n} off its slot"
        );
    }
}
