//! The models this library serves, and how `fmi2Instantiate` picks one from a GUID.

use crate::meta::ModelInfo;
use crate::model::{Context, Model};
use crate::models;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Which implementation serves a model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ModelKind {
    /// The WMRD block.
    Kinematics,
    /// The position-and-direction block.
    PositionDirection,
    /// The distance sensors with their memory.
    DistanceSensor,
    /// The complete robot.
    Robot,
    /// A controller from any FCL file.
    FuzzyController,
    /// A leader and its followers.
    Formation,
}

/// The metadata of every model with a fixed interface, in packing order.
pub fn builtin_models() -> Vec<ModelInfo> {
    vec![
        models::robot_fmu::info(),
        models::formation_fmu::info(),
        models::kinematics::info(),
        models::distance_sensor::info(),
        models::position_direction::info(),
    ]
}

/// The built-in model whose `modelName` is `name`.
pub fn builtin(name: &str) -> Option<ModelInfo> {
    builtin_models().into_iter().find(|m| m.model_name == name)
}

/// Finds the model an FMU with `guid` serves. Built-in models are recognised by
/// their GUID alone; any other GUID must be that of the FuzzyController defined by
/// the one `.fcl` file in `resource_dir`.
pub fn resolve(guid: &str, resource_dir: Option<&Path>) -> Result<ModelInfo, String> {
    if let Some(m) = builtin_models().into_iter().find(|m| m.guid() == guid) {
        return Ok(m);
    }
    let Some(dir) = resource_dir else {
        return Err(format!(
            "GUID {guid} belongs to none of this library's built-in models, and there is no resource directory to read an FCL file from"
        ));
    };
    let info = models::fuzzy_controller::from_resources(dir).map_err(|e| {
        format!("GUID {guid} is not built in, and the FuzzyController resource is unusable:\n{e}")
    })?;
    if info.guid() != guid {
        return Err(format!(
            "GUID mismatch: the FCL in {} gives {}, the master asked for {guid}",
            dir.display(),
            info.guid()
        ));
    }
    Ok(info)
}

/// Creates the model behind `info`.
pub fn create(info: &ModelInfo, ctx: &Context) -> Result<Box<dyn Model>, String> {
    Ok(match info.kind {
        ModelKind::Kinematics => Box::new(models::kinematics::Kinematics::default()),
        ModelKind::PositionDirection => Box::new(models::position_direction::PositionDirection),
        ModelKind::DistanceSensor => Box::new(models::distance_sensor::DistanceSensor::default()),
        ModelKind::Robot => Box::new(models::robot_fmu::RobotModel::new(ctx)),
        ModelKind::Formation => Box::new(models::formation_fmu::FormationModel::new(ctx)),
        ModelKind::FuzzyController => {
            Box::new(models::fuzzy_controller::FuzzyController::new(info)?)
        }
    })
}

/// Whether instances of `info` read files from `resources/` (then an unusable
/// resource location makes `fmi2Instantiate` fail).
pub fn needs_resources(info: &ModelInfo) -> bool {
    !info.resources.is_empty()
}
