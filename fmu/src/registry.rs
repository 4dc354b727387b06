//! The models this library serves, and how `fmi2Instantiate` picks one from a GUID.

use crate::meta::info::{ModelInfo, ModelKind};
use crate::model::{Context, Model};
use crate::models;
use crate::models::fuzzy_controller::{FclError, FuzzyController};
use fuzzy_dsl::Engine;
use std::path::{Path, PathBuf};

/// What an instance is made from: the model's metadata and, for a
/// FuzzyController, the engine compiled when its FCL was read (so the FCL is
/// parsed once per `fmi2Instantiate`; `fmi2Reset` clones the engine).
#[derive(Debug, Clone)]
pub struct Prototype {
    /// The metadata.
    pub info: ModelInfo,
    engine: Option<Engine>,
}

impl From<ModelInfo> for Prototype {
    /// A prototype without a compiled engine (a FuzzyController compiles its
    /// resource when created).
    fn from(info: ModelInfo) -> Self {
        Prototype { info, engine: None }
    }
}

/// Why no model serves a GUID.
#[derive(Debug, thiserror::Error)]
pub enum ResolveError {
    /// Not built in, and no resources to read an FCL file from.
    #[error("GUID {0} belongs to none of this library's built-in models, and there is no resource directory to read an FCL file from")]
    Unknown(String),
    /// Not built in, and the FCL resource is unusable.
    #[error(
        "GUID {guid} is not built in, and the FuzzyController resource is unusable:\n{source}"
    )]
    Resource {
        /// The GUID asked for.
        guid: String,
        /// Why the resource is unusable.
        source: FclError,
    },
    /// A Formation layout resource that is unusable.
    #[error(
        "GUID {guid} is not built in, and the Formation layout resource is unusable: {source}"
    )]
    Formation {
        /// The GUID asked for.
        guid: String,
        /// Why the layout is unusable.
        source: models::formation_fmu::LayoutError,
    },
    /// The FCL resource defines another model.
    #[error("GUID mismatch: the resources in {} give {found}, the master asked for {guid}", dir.display())]
    Mismatch {
        /// The resource directory.
        dir: PathBuf,
        /// The GUID of its model.
        found: String,
        /// The GUID asked for.
        guid: String,
    },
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
/// their GUID alone; any other GUID must be that of the Formation whose layout
/// (`formation.json`, `wmr pack --followers N`) is in `resource_dir`, or else of
/// the FuzzyController defined by the one `.fcl` file there.
pub fn resolve(guid: &str, resource_dir: Option<&Path>) -> Result<Prototype, ResolveError> {
    if let Some(m) = builtin_models().into_iter().find(|m| m.guid() == guid) {
        return Ok(m.into());
    }
    let Some(dir) = resource_dir else {
        return Err(ResolveError::Unknown(guid.to_string()));
    };
    if dir.join(models::formation_fmu::LAYOUT_FILE).is_file() {
        let info = models::formation_fmu::from_resources(dir).map_err(|source| {
            ResolveError::Formation {
                guid: guid.to_string(),
                source,
            }
        })?;
        same_guid(&info, guid, dir)?;
        return Ok(info.into());
    }
    let (info, engine) =
        models::fuzzy_controller::from_resources(dir).map_err(|source| ResolveError::Resource {
            guid: guid.to_string(),
            source,
        })?;
    same_guid(&info, guid, dir)?;
    Ok(Prototype {
        info,
        engine: Some(engine),
    })
}

/// Checks that the model rebuilt from the resources in `dir` is the one the master asked for.
fn same_guid(info: &ModelInfo, guid: &str, dir: &Path) -> Result<(), ResolveError> {
    let found = info.guid();
    if found == guid {
        return Ok(());
    }
    Err(ResolveError::Mismatch {
        dir: dir.to_owned(),
        found,
        guid: guid.to_string(),
    })
}

/// Creates the model behind `proto`.
pub fn create(proto: &Prototype, ctx: &Context) -> Result<Box<dyn Model>, FclError> {
    Ok(match proto.info.kind {
        ModelKind::Kinematics => Box::new(models::kinematics::Kinematics::default()),
        ModelKind::PositionDirection => {
            Box::new(models::position_direction::PositionDirection::default())
        }
        ModelKind::DistanceSensor => Box::new(models::distance_sensor::DistanceSensor::default()),
        ModelKind::Robot => Box::new(models::robot_fmu::RobotModel::new(ctx)),
        ModelKind::Formation => {
            Box::new(models::formation_fmu::FormationModel::new(ctx, &proto.info))
        }
        ModelKind::FuzzyController => match &proto.engine {
            Some(engine) => Box::new(FuzzyController::with_engine(engine.clone())),
            None => Box::new(FuzzyController::new(&proto.info)?),
        },
    })
}

/// Whether instances of `info` read files from `resources/` (then an unusable
/// resource location makes `fmi2Instantiate` fail).
pub fn needs_resources(info: &ModelInfo) -> bool {
    !info.resources.is_empty()
}
