//! Writing `.fmu` archives: modelDescription.xml at the root,
//! `binaries/linux64/<modelIdentifier>.so`, `resources/` and
//! `documentation/index.html`.

use crate::meta::{Causality, ModelInfo};
use crate::xml::{escape, model_description};
use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

/// The file name of the shared library Cargo builds from this crate.
pub const LIBRARY_FILE: &str = "libfmu.so";

/// Finds `libfmu.so`: `$WMR_FMU_LIB` if set, else the newest of the copies
/// next to `exe`, in its `deps/` folder, or in its parent (Cargo puts the
/// library of a dependency in `target/<profile>/deps/`, and that of a selected
/// package in `target/<profile>/`; test executables live in `deps/`).
pub fn find_library(exe: &Path) -> Result<PathBuf, String> {
    if let Some(p) = std::env::var_os("WMR_FMU_LIB") {
        let p = PathBuf::from(p);
        return if p.is_file() {
            Ok(p)
        } else {
            Err(format!("WMR_FMU_LIB={} is not a file", p.display()))
        };
    }
    let dir = exe.parent().unwrap_or(Path::new("."));
    let mut candidates = vec![dir.join(LIBRARY_FILE), dir.join("deps").join(LIBRARY_FILE)];
    if let Some(up) = dir.parent() {
        candidates.push(up.join(LIBRARY_FILE));
    }
    candidates
        .iter()
        .filter_map(|p| {
            let t = std::fs::metadata(p).and_then(|m| m.modified()).ok()?;
            Some((t, p.clone()))
        })
        .max()
        .map(|(_, p)| p)
        .ok_or_else(|| {
            format!(
                "cannot find {LIBRARY_FILE} next to {} (looked in {}); build it with \
                 `cargo build --release -p fmu` or set WMR_FMU_LIB",
                exe.display(),
                candidates
                    .iter()
                    .map(|p| p.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })
}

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
/// binary is a copy of `library`.
pub fn write_fmu(
    path: &Path,
    info: &ModelInfo,
    model_identifier: &str,
    library: &Path,
) -> Result<(), String> {
    identifier(model_identifier)?;
    let binary =
        std::fs::read(library).map_err(|e| format!("cannot read {}: {e}", library.display()))?;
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
    z.write_all(&binary).map_err(io)?;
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
        robot::control::fuzzy::NAVIGATION_FCL,
    )?);
    Ok(models)
}

/// Writes every packed model as `<out>/<Model>.fmu`; returns the paths.
pub fn write_packed_fmus(out: &Path, library: &Path) -> Result<Vec<PathBuf>, String> {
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
pub fn pack_all(out: &Path, library: &Path) -> Result<Vec<PathBuf>, String> {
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
