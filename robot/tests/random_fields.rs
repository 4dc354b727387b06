//! Unseen random obstacle fields: the fuzzy controller (with its sensor memory)
//! against the reactive baseline with a short memory, both with the same three rays.
//!
//! The fields come from `robot::world::fields` with seeds that were not used while tuning
//! the rules (tuning used other generators and seeds); each is written as scenario
//! TOML and parsed before it runs.

use robot::simulation::scenario::Scenario;
use robot::simulation::sim::Simulation;
use robot::world::fields::wall_field;

fn reached(scenario: &Scenario) -> bool {
    Simulation::new(scenario, false).unwrap().run().reached
}

#[test]
fn fuzzy_beats_the_reactive_baseline_on_unseen_wall_fields() {
    let (mut fuzzy, mut reactive, mut total) = (0, 0, 0);
    for seed in 1000..1080u64 {
        let text = wall_field(seed, 5);
        let s = Scenario::parse(&text, "field.toml", None).unwrap_or_else(|e| panic!("{e}"));
        let mut r = s.clone();
        for spec in &mut r.robots {
            spec.config = robot::vehicle::reactive_config();
        }
        total += 1;
        fuzzy += u32::from(reached(&s));
        reactive += u32::from(reached(&r));
    }
    println!("unseen wall fields: fuzzy {fuzzy}/{total}, reactive {reactive}/{total}");
    assert!(
        fuzzy > reactive + total / 5,
        "fuzzy {fuzzy}/{total} vs reactive {reactive}/{total}"
    );
    assert!(fuzzy * 10 >= total * 7, "fuzzy only {fuzzy}/{total}");
}
