//! Default parameter values taken from the shipped scenario files, so that an FMU
//! run with its defaults is the scenario (and fmpy's SSP runner, which cannot set
//! String parameters, still sees fig 16's obstacles), and the other constants the
//! models share.

use crate::meta::info::DefaultExperiment;
use robot::simulation::scenario::Scenario;

/// `scenarios/fig16.toml`, compiled in.
pub const FIG16_TOML: &str = include_str!("../../../scenarios/fig16.toml");

/// `scenarios/fig19.toml`, compiled in: the default formation.
pub const FIG19_TOML: &str = include_str!("../../../scenarios/fig19.toml");

/// The bundled rule file's name in `resources/`.
pub const RULES_FILE: &str = "navigation.fcl";

/// The default experiment shared by the robot models: 0.05 s steps.
pub const ROBOT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start_time: 0.0,
    stop_time: 120.0,
    step_size: 0.05,
};

fn parse(text: &str, name: &str) -> Scenario {
    // The files are compiled in and checked by this crate's tests, so a parse
    // failure is a build defect; it is still reported, not hidden.
    Scenario::parse(text, name, None)
        .unwrap_or_else(|e| panic!("the bundled {name} does not parse: {e}"))
}

// No process-wide caches here: the library is dlopen'ed and dlclose'd by masters,
// and a static that owns heap memory would be lost at every dlclose.

/// The fig 16 scenario: the default of the single-robot FMUs.
pub fn fig16() -> Scenario {
    parse(FIG16_TOML, "scenarios/fig16.toml")
}

/// The fig 19 scenario: the default formation.
pub fn fig19() -> Scenario {
    parse(FIG19_TOML, "scenarios/fig19.toml")
}

#[cfg(test)]
mod tests {
    #[test]
    fn fig16_parses() {
        let s = super::fig16();
        assert_eq!(s.target, [300.0, 200.0]);
        assert_eq!(s.robots.len(), 1);
    }

    #[test]
    fn fig19_parses_with_followers() {
        let s = super::fig19();
        assert!(s.robots.len() > 1);
        assert!(s.robots.iter().skip(1).all(|r| r.follower.is_some()));
    }
}
