//! `wmr simulate` end to end: JSON metrics, SVG, CSV and error reporting.

use std::path::PathBuf;
use std::process::Command;

fn wmr() -> Command {
    Command::new(env!("CARGO_BIN_EXE_wmr"))
}

fn scenario(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../scenarios")
        .join(format!("{name}.toml"))
}

fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wmr-simulate-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn json_metrics_for_fig15() {
    let out = wmr()
        .args(["simulate", scenario("fig15").to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(v["name"], "fig15");
    assert_eq!(v["reached"], true);
    assert!(v["time_s"].as_f64().unwrap() > 0.0);
    assert!(v["formation_rms_cm"].is_null());
    let r = &v["robots"][0];
    assert_eq!(r["name"], "leader");
    assert_eq!(r["reached"], true);
    assert_eq!(r["collisions"], 0);
    assert!(r["min_clearance_cm"].as_f64().unwrap() > 0.0);
    assert!(r["path_length_cm"].as_f64().unwrap() > 400.0);
    let fin = r["final"].as_object().unwrap();
    assert_eq!(fin.len(), 3, "final: {{x, y, theta_deg}}");
    assert!(fin["theta_deg"].is_f64());
    let (x, y) = (fin["x"].as_f64().unwrap(), fin["y"].as_f64().unwrap());
    assert!((x + 350.0).hypot(y - 100.0) <= 5.0);
}

#[test]
fn svg_and_csv_files() {
    let dir = temp_dir("files");
    let svg = dir.join("fig16.svg");
    let csv = dir.join("fig16.csv");
    let out = wmr()
        .args(["simulate", scenario("fig16").to_str().unwrap()])
        .arg("--svg")
        .arg(&svg)
        .arg("--csv")
        .arg(&csv)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("fig16: reached"));
    let svg = std::fs::read_to_string(&svg).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("x (cm)") && svg.contains("<path"));
    assert_eq!(svg.matches(r#"stroke="black" stroke-width="3""#).count(), 1);
    let csv = std::fs::read_to_string(&csv).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,x,y,theta_rad,e1,e2,e3,delta_d,delta_theta_rad,v_l,v_r,m1,m2,m3"
    );
    let first: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|f| f.parse().unwrap())
        .collect();
    assert_eq!(first.len(), 14);
    assert_eq!(&first[..4], &[0.0, 0.0, 0.0, 0.0]);
    assert!(lines.count() > 100);
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn bad_scenario_names_key_and_line() {
    let dir = temp_dir("bad");
    let bad = dir.join("bad.toml");
    let text = std::fs::read_to_string(scenario("fig17"))
        .unwrap()
        .replace("dt = 0.05", "dt = -0.05");
    std::fs::write(&bad, &text).unwrap();
    let line = text.lines().position(|l| l.starts_with("dt =")).unwrap() + 1;
    let out = wmr()
        .args(["simulate", bad.to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(&format!("bad.toml:{line}:")), "{err}");
    assert!(err.contains("key `dt`"), "{err}");
    assert!(out.stdout.is_empty());

    std::fs::write(&bad, text.replace("dt = -0.05", "dt = 0.05\nspeed = 2")).unwrap();
    let out = wmr()
        .args(["simulate", bad.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(&format!("bad.toml:{}:", line + 1)), "{err}");
    assert!(err.contains("unknown field `speed`"), "{err}");

    let out = wmr()
        .args(["simulate", "/nonexistent/x.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot read"));
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn exit_status_is_2_when_a_robot_does_not_reach_its_target() {
    let dir = temp_dir("unreached");
    let short = dir.join("short.toml");
    let text = std::fs::read_to_string(scenario("fig15"))
        .unwrap()
        .replace("t_max = 600.0", "t_max = 5.0");
    std::fs::write(&short, text).unwrap();
    let out = wmr()
        .args(["simulate", short.to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("metrics still printed");
    assert_eq!(v["reached"], false);

    let help = wmr().args(["simulate", "--help"]).output().unwrap();
    let help = String::from_utf8_lossy(&help.stdout);
    assert!(
        help.contains("Exit status: 0 when every robot reached"),
        "{help}"
    );
    assert!(help.contains("2 when"), "{help}");
    std::fs::remove_dir_all(dir).ok();
}
