//! Success rates on seeded random fields: the fuzzy controller with and without its
//! sensor memory, and the reactive baseline.
//!
//! `cargo run --release -p robot --example compare [FIELDS]` (default 100 per kind).

use robot::control::memory::MemoryParams;
use robot::simulation::scenario::Scenario;
use robot::simulation::sim::Simulation;
use robot::world::fields::{clutter_field, wall_field};

/// Makes the scenario TOML of one field from a seed.
type Generator = fn(u64) -> String;

fn main() {
    let n: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(100);
    let kinds: [(&str, Generator); 3] = [
        ("walls (5 walls)", |s| wall_field(s, 5)),
        ("clutter (12 segments)", |s| clutter_field(s, 12)),
        ("clutter (25 segments)", |s| clutter_field(s, 25)),
    ];
    println!(
        "{:24} {:>14} {:>14} {:>14}",
        "field", "fuzzy", "fuzzy, no mem", "reactive"
    );
    for (label, make) in kinds {
        let mut counts = [0u32; 3];
        for seed in 2000..2000 + n {
            let base = Scenario::parse(&make(seed), "field.toml", None).expect("valid field");
            let mut no_memory = base.clone();
            let mut reactive = base.clone();
            for spec in &mut no_memory.robots {
                spec.config.memory = MemoryParams::NONE;
            }
            for spec in &mut reactive.robots {
                spec.config = robot::vehicle::reactive_config();
            }
            for (k, s) in [base, no_memory, reactive].iter().enumerate() {
                counts[k] += u32::from(Simulation::new(s, false).expect("builds").run().reached);
            }
        }
        println!(
            "{label:24} {:>10}/{n:<3} {:>10}/{n:<3} {:>10}/{n:<3}",
            counts[0], counts[1], counts[2]
        );
    }
}
