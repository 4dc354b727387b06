//! `Robot.ssp`: an SSP 1.0 system that wires Kinematics, DistanceSensor,
//! PositionDirection and FuzzyController into the full robot.
//!
//! fmpy 0.3.32 runs it with `fmpy.ssp.simulation.simulate_ssp` in Jacobi order
//! at a fixed step, starts every connector at 0.0 and applies no String
//! parameters, so the components' defaults are fig 16 (obstacles, target, start
//! pose at the origin heading +y, whose pose is 0 anyway): the coupled system is
//! right without any parameter set. Only connected variables are connectors, so
//! PositionDirection's `target_x`/`target_y` keep their start values.

use crate::archive::{dir_options, file_options};
use crate::error::PackError;
use crate::escape::escape;
use crate::stamp::Stamp;
use fmu::meta::{format_real, ModelInfo};
use std::io::Write;
use std::path::Path;

/// A component: instance name and model.
pub struct Component<'a> {
    /// The element name in the system.
    pub name: &'a str,
    /// The model (its FMU is `resources/<modelName>.fmu`).
    pub info: &'a ModelInfo,
}

/// `(start element, start connector, end element, end connector)`.
pub type Connection<'a> = (&'a str, &'a str, &'a str, &'a str);

/// The robot's wiring: pose to sensor and P&D, remembered readings and bearing
/// to the controller, wheel speeds to the kinematics and the sensor memory.
pub const ROBOT_CONNECTIONS: [Connection<'static>; 15] = [
    ("kinematics", "x", "sensor", "x"),
    ("kinematics", "y", "sensor", "y"),
    ("kinematics", "theta", "sensor", "theta"),
    ("kinematics", "x", "position", "x"),
    ("kinematics", "y", "position", "y"),
    ("kinematics", "theta", "position", "theta"),
    ("sensor", "m_left", "controller", "left"),
    ("sensor", "m_front", "controller", "front"),
    ("sensor", "m_right", "controller", "right"),
    ("position", "delta_d", "controller", "delta_d"),
    ("position", "delta_theta", "controller", "delta_theta"),
    ("controller", "v_left", "kinematics", "v_left"),
    ("controller", "v_right", "kinematics", "v_right"),
    ("controller", "v_left", "sensor", "v_left"),
    ("controller", "v_right", "sensor", "v_right"),
];

/// One component's `<ssd:Component>` with exactly its connected variables as connectors.
fn component(
    x: &mut String,
    c: &Component<'_>,
    connections: &[Connection<'_>],
) -> Result<(), PackError> {
    let mut used: Vec<(&str, &str)> = Vec::new();
    for &(se, sc, ee, ec) in connections {
        if se == c.name && !used.contains(&(sc, "output")) {
            used.push((sc, "output"));
        }
        if ee == c.name && !used.contains(&(ec, "input")) {
            used.push((ec, "input"));
        }
    }
    x.push_str(&format!(
        "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{}.fmu\">\n        <ssd:Connectors>\n",
        escape(c.name),
        escape(&c.info.model_name)
    ));
    for (var, kind) in used {
        let v = c
            .info
            .by_name(var)
            .ok_or_else(|| PackError::UnknownVariable {
                component: c.name.to_string(),
                model: c.info.model_name.clone(),
                var: var.to_string(),
            })?;
        if v.causality.xml_name() != kind {
            return Err(PackError::WrongKind {
                component: c.name.to_string(),
                var: var.to_string(),
                kind: kind.to_string(),
            });
        }
        x.push_str(&format!(
            "          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:{}/></ssd:Connector>\n",
            escape(var),
            v.ty.xml_name()
        ));
    }
    x.push_str("        </ssd:Connectors>\n      </ssd:Component>\n");
    Ok(())
}

/// The SystemStructure.ssd text. Each component lists exactly its connected
/// variables as connectors; every connection must name existing variables.
pub fn system_structure(
    name: &str,
    components: &[Component<'_>],
    connections: &[Connection<'_>],
    stop_time: f64,
) -> Result<String, PackError> {
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" version=\"1.0\" name=\"{}\" \
         generationTool=\"wmr-fuzzy fmu {}\">\n",
        escape(name),
        env!("CARGO_PKG_VERSION")
    ));
    x.push_str(&format!(
        "  <ssd:System name=\"{}\">\n    <ssd:Elements>\n",
        escape(name)
    ));
    for c in components {
        component(&mut x, c, connections)?;
    }
    x.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for &(se, sc, ee, ec) in connections {
        for e in [se, ee] {
            if !components.iter().any(|c| c.name == e) {
                return Err(PackError::UnknownElement(e.to_string()));
            }
        }
        x.push_str(&format!(
            "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>\n",
            escape(se),
            escape(sc),
            escape(ee),
            escape(ec)
        ));
    }
    x.push_str("    </ssd:Connections>\n  </ssd:System>\n");
    x.push_str(&format!(
        "  <ssd:DefaultExperiment startTime=\"0.0\" stopTime=\"{}\"/>\n",
        format_real(stop_time)
    ));
    x.push_str("</ssd:SystemStructureDescription>\n");
    Ok(x)
}

/// Writes an `.ssp` archive: `SystemStructure.ssd` plus the component FMUs,
/// copied from `fmu_dir/<modelName>.fmu` into `resources/`, with the same entry
/// modes and dates as the FMUs (`SOURCE_DATE_EPOCH`, see [`crate::stamp`]).
pub fn write_ssp(
    path: &Path,
    ssd: &str,
    components: &[Component<'_>],
    fmu_dir: &Path,
) -> Result<(), PackError> {
    write_ssp_dated(path, ssd, components, fmu_dir, Stamp::from_env()?)
}

/// [`write_ssp`] with the date given: `None` writes an undated archive.
pub fn write_ssp_dated(
    path: &Path,
    ssd: &str,
    components: &[Component<'_>],
    fmu_dir: &Path,
    stamp: Option<Stamp>,
) -> Result<(), PackError> {
    let (io, zerr) = (PackError::io(path), PackError::zip(path));
    let file = std::fs::File::create(path).map_err(&io)?;
    let mut z = zip::ZipWriter::new(file);
    let (f, d) = (file_options(stamp), dir_options(stamp));
    z.start_file("SystemStructure.ssd", f).map_err(&zerr)?;
    z.write_all(ssd.as_bytes()).map_err(&io)?;
    if !components.is_empty() {
        z.add_directory("resources/", d).map_err(&zerr)?;
    }
    let mut done: Vec<&str> = Vec::new();
    for c in components {
        if done.contains(&c.info.model_name.as_str()) {
            continue;
        }
        done.push(&c.info.model_name);
        let src = fmu_dir.join(format!("{}.fmu", c.info.model_name));
        let data = std::fs::read(&src).map_err(PackError::io(&src))?;
        z.start_file(format!("resources/{}.fmu", c.info.model_name), f)
            .map_err(&zerr)?;
        z.write_all(&data).map_err(&io)?;
    }
    z.finish().map_err(&zerr)?;
    Ok(())
}
