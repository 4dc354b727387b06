//! Writing `.fmu` archives: modelDescription.xml at the root,
//! `binaries/linux64/<modelIdentifier>.so`, `resources/` and
//! `documentation/index.html`.

use crate::meta::{Causality, ModelInfo};
use crate::xml::{escape, model_description};
use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

/// A model identifier made from `name`: a C identifier (letters, digits, `_`).
pub fn identifier(name: &str) -> Result<String, String> {
    let ok = !name.is_empty()
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !name.starts_with(|c: char| c.is_ascii_digit());
    if ok {
        Ok(name.to_string())
    } else {
        Err(format!(
            "model name {name:?} is not a C identifier (letters, digits and _, not starting with a digit)"
        ))
    }
}

/// Writes `output` as a FuzzyController FMU of the FCL text `text`, read from
/// `shown` (the path the user gave, for diagnostics). The model name defaults
/// to the output file's stem; an invalid FCL file is refused with its
/// diagnostics, and no FMU is written.
pub fn export_fcl(
    text: &str,
    shown: &Path,
    output: &Path,
    model_name: Option<&str>,
    library: &[u8],
) -> Result<(), String> {
    let name = match model_name {
        Some(n) => identifier(n)?,
        None => {
            let stem = output
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            identifier(&stem).map_err(|e| format!("{e}; pass --model-name"))?
        }
    };
    let file_name = shown
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "rules.fcl".into());
    let file_name = if file_name.to_ascii_lowercase().ends_with(".fcl") {
        file_name
    } else {
        format!("{file_name}.fcl")
    };
    let shown = shown.display().to_string();
    let info = crate::models::fuzzy_controller::info(&name, &file_name, text).map_err(|diags| {
        // Render against the path the user gave, not the resource name.
        let again = fuzzy_dsl::Engine::from_fcl(text)
            .err()
            .map(|d| fuzzy_dsl::diag::render_all(&d, text, &shown));
        format!(
            "{} is not a valid FCL file:\n{}",
            shown,
            again.unwrap_or(diags)
        )
    })?;
    write_fmu(output, &info, &name, library)
}

/// `documentation/index.html`: the model and a table of its variables.
pub fn documentation(info: &ModelInfo) -> String {
    let mut rows = String::new();
    for v in &info.variables {
        let start = v.start.as_ref().map(|s| s.xml_text()).unwrap_or_default();
        let start = if start.len() > 60 {
            format!("{}…", start.chars().take(60).collect::<String>())
        } else {
            start
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(&v.name),
            v.vr,
            v.ty.xml_name(),
            v.causality.xml_name(),
            v.variability.xml_name(),
            escape(&start),
            escape(v.unit.as_deref().unwrap_or("")),
            escape(&v.description)
        ));
    }
    let inputs = info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .count();
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name}</title>\
         <style>body{{font-family:sans-serif;max-width:60em;margin:2em auto}}\
         table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:.2em .5em}}</style>\
         </head><body>\n<h1>{name}</h1>\n<p>{desc}</p>\n\
         <p>FMI 2.0 co-simulation, GUID <code>{guid}</code>, {n} variables ({inputs} inputs). \
         Units: cm, s, rad. Heading θ is measured from +y, clockwise positive.</p>\n\
         <table>\n<tr><th>name</th><th>vr</th><th>type</th><th>causality</th><th>variability</th>\
         <th>start</th><th>unit</th><th>description</th></tr>\n{rows}</table>\n</body></html>\n",
        name = escape(&info.model_name),
        desc = escape(&info.description),
        guid = info.guid(),
        n = info.variables.len(),
    )
}

fn options() -> SimpleFileOptions {
    SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(
            zip::DateTime::from_date_and_time(2024, 1, 1, 0, 0, 0).unwrap_or_default(),
        )
        .unix_permissions(0o644)
}

/// Writes `path` as an FMU of `info` with the given model identifier, whose
/// binary is `library` (the bytes of `libfmu.so`).
pub fn write_fmu(
    path: &Path,
    info: &ModelInfo,
    model_identifier: &str,
    library: &[u8],
) -> Result<(), String> {
    identifier(model_identifier)?;
    let err = |e: zip::result::ZipError| format!("{}: {e}", path.display());
    let io = |e: std::io::Error| format!("{}: {e}", path.display());
    let tmp = path.with_extension("fmu.tmp");
    let file = File::create(&tmp).map_err(io)?;
    let mut z = zip::ZipWriter::new(file);
    let o = options();
    z.start_file("modelDescription.xml", o).map_err(err)?;
    z.write_all(model_description(info, model_identifier).as_bytes())
        .map_err(io)?;
    z.add_directory("binaries/", o).map_err(err)?;
    z.add_directory("binaries/linux64/", o).map_err(err)?;
    z.start_file(
        format!("binaries/linux64/{model_identifier}.so"),
        o.unix_permissions(0o755),
    )
    .map_err(err)?;
    z.write_all(library).map_err(io)?;
    z.add_directory("resources/", o).map_err(err)?;
    for (name, data) in &info.resources {
        z.start_file(format!("resources/{name}"), o).map_err(err)?;
        z.write_all(data).map_err(io)?;
    }
    z.add_directory("documentation/", o).map_err(err)?;
    z.start_file("documentation/index.html", o).map_err(err)?;
    z.write_all(documentation(info).as_bytes()).map_err(io)?;
    z.finish().map_err(err)?;
    std::fs::rename(&tmp, path).map_err(io)?;
    Ok(())
}

/// The models `wmr pack` writes, in order: the built-in ones, then the
/// FuzzyController made from the bundled navigation rules.
pub fn packed_models() -> Result<Vec<ModelInfo>, String> {
    let mut models = crate::registry::builtin_models();
    models.push(crate::models::fuzzy_controller::info(
        crate::models::fuzzy_controller::DEFAULT_NAME,
        crate::models::robot_fmu::RULES_FILE,
        robot::controller::NAVIGATION_FCL,
    )?);
    Ok(models)
}

/// Writes every packed model as `<out>/<Model>.fmu`; returns the paths.
pub fn write_packed_fmus(out: &Path, library: &[u8]) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut written = Vec::new();
    for info in packed_models()? {
        let p = out.join(format!("{}.fmu", info.model_name));
        write_fmu(&p, &info, &info.model_name, library)?;
        written.push(p);
    }
    Ok(written)
}

/// Writes the six FMUs and `Robot.ssp` into `out`; returns the paths.
pub fn pack_all(out: &Path, library: &[u8]) -> Result<Vec<PathBuf>, String> {
    let mut written = write_packed_fmus(out, library)?;
    let models = packed_models()?;
    let find = |name: &str| {
        models
            .iter()
            .find(|m| m.model_name == name)
            .ok_or_else(|| format!("no {name} model"))
    };
    let (kin, sen, pos, ctl) = (
        find("Kinematics")?,
        find("DistanceSensor")?,
        find("PositionDirection")?,
        find(crate::models::fuzzy_controller::DEFAULT_NAME)?,
    );
    use crate::ssp::{system_structure, write_ssp, Component, ROBOT_CONNECTIONS};
    let components = [
        Component {
            name: "kinematics",
            info: kin,
        },
        Component {
            name: "sensor",
            info: sen,
        },
        Component {
            name: "position",
            info: pos,
        },
        Component {
            name: "controller",
            info: ctl,
        },
    ];
    let ssd = system_structure("Robot", &components, &ROBOT_CONNECTIONS, 120.0)?;
    let ssp = out.join("Robot.ssp");
    write_ssp(&ssp, &ssd, &components, out)?;
    written.push(ssp);
    Ok(written)
}
