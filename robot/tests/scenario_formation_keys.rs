//! The formation keys of a scenario's `[[robots]]` entry (parsed by
//! `robot::control::formation::spec`): values, defaults and the errors' key paths.

use robot::control::formation::C2Target;
use robot::simulation::scenario::{Scenario, ScenarioError};

const PAIR: &str = r#"name = "pair"
dt = 0.05
t_max = 60.0
target = [0.0, 300.0]
[[robots]]
name = "leader"
start = [0.0, 0.0, 0.0]
[[robots]]
name = "f"
follow = "leader"
offset = [50.0, 150.0]
start = [25.0, -43.3, 0.0]
"#;

fn err(text: &str) -> ScenarioError {
    Scenario::parse(text, "s.toml", None).unwrap_err()
}

#[test]
fn parses_a_follower() {
    let s = Scenario::parse(PAIR, "s.toml", None).unwrap();
    assert!(s.robots[0].follower.is_none());
    let f = s.robots[1].follower.as_ref().unwrap();
    assert_eq!(f.follow, "leader");
    assert_eq!(f.offset.distance_cm, 50.0);
    assert!((f.offset.bearing_deg() - 150.0).abs() < 1e-12);
    assert_eq!(f.link, robot::control::formation::LinkConfig::IDEAL);
    assert_eq!(f.switching, None);
    assert_eq!(f.c2_target, C2Target::Track);
    let text = format!(
        "{PAIR}[robots.link]\nlatency_s = 0.1\ndrop_probability = 0.25\nseed = 9\non_drop = \"hold\"\n[robots.switching]\nhold_s = 2.0\n"
    );
    let s = Scenario::parse(&text, "s.toml", None).unwrap();
    let f = s.robots[1].follower.as_ref().unwrap();
    assert_eq!(f.link.drop_probability, 0.25);
    assert_eq!(f.link.seed, 9);
    assert_eq!(f.link.on_drop, robot::control::formation::DropPolicy::Hold);
    assert_eq!(f.switching.unwrap().hold_s, 2.0);
    assert_eq!(
        f.switching.unwrap().exit_cm,
        30.0,
        "the rest from the defaults"
    );
}

#[test]
fn unknown_or_circular_follow_is_an_error_at_its_line() {
    let e = err(&PAIR.replace("follow = \"leader\"", "follow = \"boss\""));
    assert_eq!(
        (e.line, e.key.as_deref()),
        (10, Some("robots[1].follow")),
        "{e}"
    );
    assert!(e.message.contains("no robot named `boss`"), "{e}");
    let e = err(&PAIR.replace("follow = \"leader\"", "follow = \"f\""));
    assert!(e.message.contains("cannot follow itself"), "{e}");
    let looped = PAIR.replace(
        "name = \"leader\"\n",
        "name = \"leader\"\nfollow = \"f\"\noffset = [50.0, 180.0]\n",
    );
    let e = err(&looped);
    assert!(e.message.contains("loop"), "{e}");
}

#[test]
fn formation_keys_need_a_follower_and_an_offset() {
    let e = err(&PAIR.replace(
        "start = [0.0, 0.0, 0.0]",
        "start = [0.0, 0.0, 0.0]\noffset = [1.0, 2.0]",
    ));
    assert_eq!(e.key.as_deref(), Some("robots[0].offset"), "{e}");
    assert!(e.message.contains("only for a follower"), "{e}");
    let e = err(&PAIR.replace("offset = [50.0, 150.0]\n", ""));
    assert_eq!(e.key.as_deref(), Some("robots[1].follow"), "{e}");
    assert!(e.message.contains("needs `offset"), "{e}");
    let e = err(&PAIR.replace("offset = [50.0, 150.0]", "offset = [-5.0, 150.0]"));
    assert_eq!(
        (e.line, e.key.as_deref()),
        (11, Some("robots[1].offset")),
        "{e}"
    );
}

#[test]
fn bad_link_and_switching_values_name_their_key() {
    let e = err(&format!("{PAIR}[robots.link]\ndrop_probability = 1.5\n"));
    assert_eq!(
        (e.line, e.key.as_deref()),
        (14, Some("robots[1].link.drop_probability")),
        "{e}"
    );
    let e = err(&format!("{PAIR}[robots.link]\nlossy = true\n"));
    assert!(e.message.contains("unknown field `lossy`"), "{e}");
    let e = err(&format!("{PAIR}[robots.link]\non_drop = \"guess\"\n"));
    assert_eq!(e.key.as_deref(), Some("robots[1].link.on_drop"), "{e}");
    let e = err(&format!("{PAIR}[robots.switching]\nenter_cm = 40.0\n"));
    assert!(
        e.message.contains("exit_cm"),
        "enter above exit breaks the hysteresis: {e}"
    );
    let e = err(&PAIR.replace(
        "offset = [50.0, 150.0]",
        "offset = [50.0, 150.0]\nc2_target = \"wall\"",
    ));
    assert_eq!(e.key.as_deref(), Some("robots[1].c2_target"), "{e}");
    let ok = PAIR.replace(
        "offset = [50.0, 150.0]",
        "offset = [50.0, 150.0]\nc2_target = \"slot\"",
    );
    let s = Scenario::parse(&ok, "s.toml", None).unwrap();
    assert_eq!(
        s.robots[1].follower.as_ref().unwrap().c2_target,
        C2Target::Slot
    );
    let e = err(&format!("{PAIR}[robots.switching]\nhold_s = -1.0\n"));
    assert_eq!(e.key.as_deref(), Some("robots[1].switching.hold_s"), "{e}");
}
