//! Default parameter values taken from the shipped scenario files, so that an FMU
//! run with its defaults is the scenario (and fmpy's SSP runner, which cannot set
//! String parameters, still sees fig 16's obstacles).

use robot::simulation::scenario::Scenario;

/// `scenarios/fig16.toml`, compiled in.
pub const FIG16_TOML: &str = include_str!("../../../scenarios/fig16.toml");

/// The fig 16 scenario: the default of the single-robot FMUs.
pub fn fig16() -> Scenario {
    // The file is compiled in and checked by this crate's tests, so a parse
    // failure is a build defect; it is still reported, not hidden.
    Scenario::parse(FIG16_TOML, "scenarios/fig16.toml", None)
        .unwrap_or_else(|e| panic!("the bundled fig16.toml does not parse: {e}"))
}

#[cfg(test)]
mod tests {
    #[test]
    fn fig16_parses() {
        let s = super::fig16();
        assert_eq!(s.target, [300.0, 200.0]);
        assert_eq!(s.robots.len(), 1);
    }
}
