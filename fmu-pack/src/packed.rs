//! What `wmr pack` writes: the six FMUs and `Robot.ssp`.

use crate::archive::write_fmu;
use crate::error::PackError;
use crate::ssp::{robot_system, write_ssp, Component};
use fmu::meta::ModelInfo;
use fmu::models::fuzzy_controller;
use std::path::{Path, PathBuf};

/// The models `wmr pack` writes, in order: the built-in ones, then the
/// FuzzyController made from the bundled navigation rules.
pub fn packed_models() -> Result<Vec<ModelInfo>, PackError> {
    packed_models_with(1)
}

/// [`packed_models`] with a Formation of `followers` followers (`wmr pack --followers`).
pub fn packed_models_with(followers: usize) -> Result<Vec<ModelInfo>, PackError> {
    let mut models = fmu::registry::builtin_models();
    if followers != 1 {
        let formation = fmu::models::formation_fmu::info_with(followers);
        for m in &mut models {
            if m.kind == formation.kind {
                *m = formation.clone();
            }
        }
    }
    models.push(fuzzy_controller::info(
        fuzzy_controller::DEFAULT_NAME,
        fmu::models::defaults::RULES_FILE,
        robot::control::fuzzy::NAVIGATION_FCL,
    )?);
    Ok(models)
}

/// Writes every packed model as `<out>/<Model>.fmu` with `library` (the bytes of
/// `libfmu.so`) as its binary; returns the paths.
pub fn write_packed_fmus(out: &Path, library: &[u8]) -> Result<Vec<PathBuf>, PackError> {
    write_packed_fmus_with(out, library, 1)
}

/// [`write_packed_fmus`] with a Formation of `followers` followers.
pub fn write_packed_fmus_with(
    out: &Path,
    library: &[u8],
    followers: usize,
) -> Result<Vec<PathBuf>, PackError> {
    std::fs::create_dir_all(out).map_err(PackError::io(out))?;
    let mut written = Vec::new();
    for info in packed_models_with(followers)? {
        let p = out.join(format!("{}.fmu", info.model_name));
        write_fmu(&p, &info, &info.model_name, library)?;
        written.push(p);
    }
    Ok(written)
}

/// Writes the six FMUs and `Robot.ssp` into `out`; returns the paths.
pub fn pack_all(out: &Path, library: &[u8]) -> Result<Vec<PathBuf>, PackError> {
    pack_all_with(out, library, 1)
}

/// [`pack_all`] with a Formation of `followers` followers (`wmr pack --followers N`).
pub fn pack_all_with(
    out: &Path,
    library: &[u8],
    followers: usize,
) -> Result<Vec<PathBuf>, PackError> {
    let mut written = write_packed_fmus_with(out, library, followers)?;
    let models = packed_models()?;
    let find = |name: &str| {
        models
            .iter()
            .find(|m| m.model_name == name)
            .ok_or_else(|| PackError::MissingModel(name.to_string()))
    };
    let components = [
        Component {
            name: "kinematics",
            info: find("Kinematics")?,
        },
        Component {
            name: "sensor",
            info: find("DistanceSensor")?,
        },
        Component {
            name: "position",
            info: find("PositionDirection")?,
        },
        Component {
            name: "controller",
            info: find(fuzzy_controller::DEFAULT_NAME)?,
        },
    ];
    let system = robot_system(&components)?;
    let ssp = out.join("Robot.ssp");
    write_ssp(&ssp, &system, &components, out)?;
    written.push(ssp);
    Ok(written)
}
