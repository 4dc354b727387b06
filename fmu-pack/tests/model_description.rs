//! The checked-in `modelDescription/<Model>.xml` files must equal what the
//! library generates from its metadata (run with `BLESS=1`
//! to rewrite them), and every model's metadata must be consistent.

use std::path::PathBuf;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("workspace root")
        .join("modelDescription")
}

#[test]
fn checked_in_model_descriptions_are_current() {
    let update = std::env::var_os("BLESS").is_some();
    let models = fmu_pack::packed_models().expect("every model builds its metadata");
    assert!(models.len() >= 4);
    let mut stale = Vec::new();
    for info in &models {
        let xml = fmu_pack::model_description::model_description(info, &info.model_name);
        let path = dir().join(format!("{}.xml", info.model_name));
        if update {
            std::fs::create_dir_all(dir()).unwrap();
            std::fs::write(&path, &xml).unwrap();
        } else if std::fs::read_to_string(&path).ok().as_deref() != Some(xml.as_str()) {
            stale.push(path.display().to_string());
        }
    }
    assert!(
        stale.is_empty(),
        "stale modelDescription files (regenerate with BLESS=1 cargo test -p fmu-pack --test model_description): {stale:?}"
    );
}

#[test]
fn metadata_is_consistent_and_guids_are_distinct() {
    let models = fmu_pack::packed_models().unwrap();
    let mut guids = std::collections::HashSet::new();
    for info in &models {
        info.check()
            .unwrap_or_else(|e| panic!("{}: {e}", info.model_name));
        assert!(
            guids.insert(info.guid()),
            "{} shares a GUID",
            info.model_name
        );
        // Stable: the GUID is a pure function of the metadata.
        assert_eq!(info.guid(), info.clone().guid());
        for v in &info.variables {
            if v.ty != fmu::meta::VarType::Real {
                assert_ne!(
                    v.variability,
                    fmu::meta::Variability::Continuous,
                    "{}",
                    v.name
                );
            }
        }
    }
}

#[test]
fn every_unit_used_is_declared() {
    for info in fmu_pack::packed_models().unwrap() {
        for v in &info.variables {
            if let Some(u) = &v.unit {
                assert!(
                    fmu::meta::UNITS.iter().any(|(n, _)| n == u),
                    "{}.{} uses undeclared unit {u}",
                    info.model_name,
                    v.name
                );
            }
        }
    }
}

/// Whether `name` is a structured name of FMI 2.0 (section 2.2.9): B-names
/// (`nondigit {digit | nondigit}`) or Q-names (`'…'`), each with optional
/// array indices `[1,2]`, joined by `.`; or `der(name[,order])`.
fn is_structured(name: &str) -> bool {
    fn b_name(s: &[u8], i: &mut usize) -> bool {
        let nondigit = |c: u8| c == b'_' || c.is_ascii_alphabetic();
        match s.get(*i) {
            Some(&c) if nondigit(c) => {
                while s
                    .get(*i)
                    .is_some_and(|&c| nondigit(c) || c.is_ascii_digit())
                {
                    *i += 1;
                }
                true
            }
            Some(b'\'') => {
                *i += 1;
                let start = *i;
                while let Some(&c) = s.get(*i) {
                    match c {
                        b'\'' => break,
                        b'\\' => *i += 2,
                        _ => *i += 1,
                    }
                }
                let closed = s.get(*i) == Some(&b'\'') && *i > start;
                *i += 1;
                closed
            }
            _ => false,
        }
    }
    fn unsigned(s: &[u8], i: &mut usize) -> bool {
        let start = *i;
        while s.get(*i).is_some_and(u8::is_ascii_digit) {
            *i += 1;
        }
        *i > start
    }
    fn identifier(s: &[u8], i: &mut usize) -> bool {
        loop {
            if !b_name(s, i) {
                return false;
            }
            if s.get(*i) == Some(&b'[') {
                *i += 1;
                loop {
                    if !unsigned(s, i) {
                        return false;
                    }
                    match s.get(*i) {
                        Some(b',') => *i += 1,
                        Some(b']') => break,
                        _ => return false,
                    }
                }
                *i += 1;
            }
            if s.get(*i) != Some(&b'.') {
                return true;
            }
            *i += 1;
        }
    }
    let s = name.as_bytes();
    let mut i = 0;
    if let Some(inner) = name.strip_prefix("der(").and_then(|r| r.strip_suffix(')')) {
        let (id, order) = inner.split_once(',').unwrap_or((inner, "1"));
        let (id, mut j, mut k) = (id.as_bytes(), 0, 0);
        return identifier(id, &mut j)
            && j == id.len()
            && unsigned(order.as_bytes(), &mut k)
            && k == order.len();
    }
    identifier(s, &mut i) && i == s.len()
}

#[test]
fn the_structured_name_check_accepts_and_refuses_what_fmi_says() {
    for good in [
        "x",
        "follower1.x",
        "follower[1].x",
        "a[1,2].b_3",
        "'quoted name'.v",
        "der(kinematics.x)",
        "der(x,2)",
    ] {
        assert!(is_structured(good), "{good} refused");
    }
    for bad in [
        "",
        "1x",
        "a..b",
        "a.",
        "a[]",
        "a[1",
        "a b",
        "follower-1.x",
        "a[x]",
        "''",
    ] {
        assert!(!is_structured(bad), "{bad:?} accepted");
    }
}

#[test]
fn every_variable_name_is_a_structured_name() {
    let mut models = fmu_pack::packed_models().unwrap();
    let formation =
        std::fs::read_to_string(dir().parent().unwrap().join("rules/formation.fcl")).unwrap();
    models.push(fmu::models::fuzzy_controller::info("F", "formation.fcl", &formation).unwrap());
    for info in &models {
        let xml = fmu_pack::model_description::model_description(info, &info.model_name);
        assert!(xml.contains("variableNamingConvention=\"structured\""));
        for v in &info.variables {
            assert!(
                is_structured(&v.name),
                "{}: {:?} is not a structured name (FMI 2.0 section 2.2.9)",
                info.model_name,
                v.name
            );
        }
    }
}
