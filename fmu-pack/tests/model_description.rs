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
