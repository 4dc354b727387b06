//! `Robot.ssp`: an SSP 1.0 system that wires Kinematics, DistanceSensor,
//! PositionDirection and FuzzyController into the full robot.
//!
//! The system has connectors of its own, with units: inputs `target_x`,
//! `target_y` (to PositionDirection's target inputs) and outputs `x`, `y`,
//! `theta` (the Kinematics pose). Every component input is connected (checked
//! when the SSD is written). A ParameterBinding on the system points to
//! `resources/Robot.ssv`, which holds fig 15: the target (`target_x`,
//! `target_y`, the system inputs' values) and the obstacles
//! (`sensor.obstacles`, the DistanceSensor's String parameter).
//!
//! fmpy 0.3.32's `simulate_ssp` does not read ParameterBindings, feeds system
//! inputs only from its `input=` argument (else 0.0), and applies no String
//! parameters; `tests/python/ssp_fig15.py` shows how to run the package with
//! its own parameter set anyway.

use crate::archive::{dir_options, file_options};
use crate::error::PackError;
use crate::escape::escape;
use crate::model_description::{generation_tool, AUTHOR, COPYRIGHT, LICENSE};
use crate::stamp::Stamp;
use fmu::meta::{format_real, Causality, ModelInfo, VarType, Variable, UNITS};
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

/// Whether a system connector feeds the system (an input) or shows a component
/// output outside it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// `kind="input"`: connected to the component input it names.
    Input,
    /// `kind="output"`: connected from the component output it names.
    Output,
}

/// A connector of the system itself: its name, direction and the component
/// variable it is connected to (type and unit are that variable's).
pub type SystemConnector<'a> = (&'a str, Direction, &'a str, &'a str);

/// Robot.ssp's own connectors.
pub const ROBOT_SYSTEM_CONNECTORS: [SystemConnector<'static>; 7] = [
    ("target_x", Direction::Input, "position", "target_x"),
    ("target_y", Direction::Input, "position", "target_y"),
    ("x", Direction::Output, "kinematics", "x"),
    ("y", Direction::Output, "kinematics", "y"),
    ("theta", Direction::Output, "kinematics", "theta"),
    ("arrived", Direction::Output, "position", "arrived"),
    ("collisions", Direction::Output, "sensor", "collisions"),
];

/// The parameter set file inside Robot.ssp.
pub const ROBOT_SSV: &str = "resources/Robot.ssv";

/// `scenarios/fig15.toml`, compiled in: the parameter set of Robot.ssp.
pub const FIG15_TOML: &str = include_str!("../../scenarios/fig15.toml");

/// A complete SSP: SystemStructure.ssd and the other files it names
/// (path inside the archive, text).
pub struct Ssp {
    /// SystemStructure.ssd.
    pub ssd: String,
    /// Further files, such as the `.ssv` parameter sets.
    pub files: Vec<(String, String)>,
}

/// The connector element for variable `v` seen as `kind`.
fn connector(x: &mut String, indent: &str, name: &str, kind: &str, v: &Variable) {
    let unit = match (v.ty, &v.unit) {
        (VarType::Real, Some(u)) => format!(" unit=\"{}\"", escape(u)),
        _ => String::new(),
    };
    x.push_str(&format!(
        "{indent}<ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:{}{unit}/></ssd:Connector>\n",
        escape(name),
        v.ty.xml_name()
    ));
}

fn lookup<'a>(c: &'a Component<'_>, var: &str) -> Result<&'a Variable, PackError> {
    c.info
        .by_name(var)
        .ok_or_else(|| PackError::UnknownVariable {
            component: c.name.to_string(),
            model: c.info.model_name.clone(),
            var: var.to_string(),
        })
}

/// One component's `<ssd:Component>`: its connected variables and the ones a
/// system connector or parameter names, each with its causality as kind. Every
/// input of the model must be connected.
fn component(
    x: &mut String,
    c: &Component<'_>,
    connections: &[Connection<'_>],
    system: &[SystemConnector<'_>],
    parameters: &[(&str, &str)],
) -> Result<(), PackError> {
    let mut used: Vec<(&str, &str)> = Vec::new();
    let mut add = |var, kind| {
        if !used.contains(&(var, kind)) {
            used.push((var, kind));
        }
    };
    for &(se, sc, ee, ec) in connections {
        if se == c.name {
            add(sc, "output");
        }
        if ee == c.name {
            add(ec, "input");
        }
    }
    for &(_, dir, e, var) in system {
        if e == c.name {
            add(
                var,
                if dir == Direction::Input {
                    "input"
                } else {
                    "output"
                },
            );
        }
    }
    for &(e, var) in parameters {
        if e == c.name {
            add(var, "parameter");
        }
    }
    for v in &c.info.variables {
        if v.causality == Causality::Input && !used.contains(&(v.name.as_str(), "input")) {
            return Err(PackError::UnconnectedInput {
                component: c.name.to_string(),
                var: v.name.clone(),
            });
        }
    }
    x.push_str(&format!(
        "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{}.fmu\">\n        <ssd:Connectors>\n",
        escape(c.name),
        escape(&c.info.model_name)
    ));
    for (var, kind) in used {
        let v = lookup(c, var)?;
        if v.causality.xml_name() != kind {
            return Err(PackError::WrongKind {
                component: c.name.to_string(),
                var: var.to_string(),
                kind: kind.to_string(),
            });
        }
        connector(x, "          ", var, kind, v);
    }
    x.push_str("        </ssd:Connectors>\n      </ssd:Component>\n");
    Ok(())
}

/// The system's connectors and their connections to the components.
fn system_connectors(
    components: &[Component<'_>],
    system: &[SystemConnector<'_>],
) -> Result<(String, String), PackError> {
    let (mut conns, mut wires) = (String::new(), String::new());
    for &(name, dir, e, var) in system {
        let c = components
            .iter()
            .find(|c| c.name == e)
            .ok_or_else(|| PackError::UnknownElement(e.to_string()))?;
        let v = lookup(c, var)?;
        let (kind, wire) = match dir {
            Direction::Input => (
                "input",
                format!(
                    "startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"",
                    escape(name),
                    escape(e),
                    escape(var)
                ),
            ),
            Direction::Output => (
                "output",
                format!(
                    "startElement=\"{}\" startConnector=\"{}\" endConnector=\"{}\"",
                    escape(e),
                    escape(var),
                    escape(name)
                ),
            ),
        };
        connector(&mut conns, "      ", name, kind, v);
        wires.push_str(&format!("      <ssd:Connection {wire}/>\n"));
    }
    Ok((conns, wires))
}

/// `author`, `copyright`, `license` and `generationTool`, as in the FMUs.
fn top_level_metadata() -> String {
    format!(
        "author=\"{}\" copyright=\"{}\" license=\"{}\" generationTool=\"{}\"",
        escape(AUTHOR),
        escape(COPYRIGHT),
        escape(LICENSE),
        escape(&generation_tool())
    )
}

/// The SystemStructure.ssd text. Each component lists its connected variables
/// as connectors (every input must be connected); `system` gives the system's
/// own connectors; `bindings` are `.ssv` files bound to the system, which set
/// the component parameters `parameters` (element, variable; listed as
/// `kind="parameter"` connectors).
pub fn system_structure(
    name: &str,
    components: &[Component<'_>],
    connections: &[Connection<'_>],
    system: &[SystemConnector<'_>],
    bindings: &[&str],
    parameters: &[(&str, &str)],
    stop_time: f64,
) -> Result<String, PackError> {
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" version=\"1.0\" name=\"{}\" {}>\n",
        escape(name),
        top_level_metadata()
    ));
    x.push_str(&format!("  <ssd:System name=\"{}\">\n", escape(name)));
    let (conns, wires) = system_connectors(components, system)?;
    if !conns.is_empty() {
        x.push_str(&format!(
            "    <ssd:Connectors>\n{conns}    </ssd:Connectors>\n"
        ));
    }
    if !bindings.is_empty() {
        x.push_str("    <ssd:ParameterBindings>\n");
        for b in bindings {
            x.push_str(&format!(
                "      <ssd:ParameterBinding type=\"application/x-ssp-parameter-set\" source=\"{}\"/>\n",
                escape(b)
            ));
        }
        x.push_str("    </ssd:ParameterBindings>\n");
    }
    x.push_str("    <ssd:Elements>\n");
    for c in components {
        component(&mut x, c, connections, system, parameters)?;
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
    x.push_str(&wires);
    x.push_str("    </ssd:Connections>\n  </ssd:System>\n");
    x.push_str(&units("ssd"));
    x.push_str(&format!(
        "  <ssd:DefaultExperiment startTime=\"0.0\" stopTime=\"{}\"/>\n",
        format_real(stop_time)
    ));
    x.push_str("</ssd:SystemStructureDescription>\n");
    Ok(x)
}

/// `<prefix:Units>` with every unit the models declare.
fn units(prefix: &str) -> String {
    let mut x = format!("  <{prefix}:Units>\n");
    for (name, base) in UNITS {
        let attrs: String = base.iter().map(|(k, v)| format!(" {k}=\"{v}\"")).collect();
        x.push_str(&format!(
            "    <ssc:Unit name=\"{}\"><ssc:BaseUnit{attrs}/></ssc:Unit>\n",
            escape(name)
        ));
    }
    x.push_str(&format!("  </{prefix}:Units>\n"));
    x
}

/// One value of a parameter set.
pub enum ParameterValue {
    /// A Real with its unit.
    Real(f64, &'static str),
    /// A String.
    String(String),
}

/// An SSV parameter set: `(name, value)` pairs, names relative to the element
/// the set is bound to.
pub fn parameter_set(name: &str, parameters: &[(String, ParameterValue)]) -> String {
    let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<ssv:ParameterSet xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"{}\" {}>\n  <ssv:Parameters>\n",
        escape(name),
        top_level_metadata()
    ));
    for (n, v) in parameters {
        let value = match v {
            ParameterValue::Real(r, unit) => format!(
                "<ssv:Real value=\"{}\" unit=\"{}\"/>",
                format_real(*r),
                escape(unit)
            ),
            ParameterValue::String(s) => format!("<ssv:String value=\"{}\"/>", escape(s)),
        };
        x.push_str(&format!(
            "    <ssv:Parameter name=\"{}\">{value}</ssv:Parameter>\n",
            escape(n)
        ));
    }
    x.push_str("  </ssv:Parameters>\n");
    x.push_str(&units("ssv"));
    x.push_str("</ssv:ParameterSet>\n");
    x
}

/// Robot.ssp: the four components wired into the robot, its own connectors,
/// and fig 15 as the bound parameter set.
pub fn robot_system(components: &[Component<'_>]) -> Result<Ssp, PackError> {
    let fig15 =
        robot::simulation::scenario::Scenario::parse(FIG15_TOML, "scenarios/fig15.toml", None)
            .map_err(|e| PackError::Scenario(e.to_string()))?;
    let params = [
        (
            "target_x".to_string(),
            ParameterValue::Real(fig15.target[0], "cm"),
        ),
        (
            "target_y".to_string(),
            ParameterValue::Real(fig15.target[1], "cm"),
        ),
        (
            "sensor.obstacles".to_string(),
            ParameterValue::String(fmu::models::obstacles::format(&fig15.obstacles)),
        ),
    ];
    let ssd = system_structure(
        "Robot",
        components,
        &ROBOT_CONNECTIONS,
        &ROBOT_SYSTEM_CONNECTORS,
        &[ROBOT_SSV],
        &[("sensor", "obstacles")],
        fig15.t_max.min(200.0),
    )?;
    Ok(Ssp {
        ssd,
        files: vec![(ROBOT_SSV.to_string(), parameter_set("fig15", &params))],
    })
}

/// Writes an `.ssp` archive: `SystemStructure.ssd`, its other files, and the component FMUs,
/// copied from `fmu_dir/<modelName>.fmu` into `resources/`, with the same entry
/// modes and dates as the FMUs (`SOURCE_DATE_EPOCH`, see [`crate::stamp`]).
pub fn write_ssp(
    path: &Path,
    ssp: &Ssp,
    components: &[Component<'_>],
    fmu_dir: &Path,
) -> Result<(), PackError> {
    write_ssp_dated(path, ssp, components, fmu_dir, Stamp::from_env()?)
}

/// [`write_ssp`] with the date given: `None` writes an undated archive.
pub fn write_ssp_dated(
    path: &Path,
    ssp: &Ssp,
    components: &[Component<'_>],
    fmu_dir: &Path,
    stamp: Option<Stamp>,
) -> Result<(), PackError> {
    let (io, zerr) = (PackError::io(path), PackError::zip(path));
    let file = std::fs::File::create(path).map_err(&io)?;
    let mut z = zip::ZipWriter::new(file);
    let (f, d) = (file_options(stamp), dir_options(stamp));
    z.start_file("SystemStructure.ssd", f).map_err(&zerr)?;
    z.write_all(ssp.ssd.as_bytes()).map_err(&io)?;
    if !components.is_empty() || !ssp.files.is_empty() {
        z.add_directory("resources/", d).map_err(&zerr)?;
    }
    for (name, text) in &ssp.files {
        z.start_file(name.as_str(), f).map_err(&zerr)?;
        z.write_all(text.as_bytes()).map_err(&io)?;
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The four models of Robot.ssp (not through `crate::packed`, which uses this module).
    fn models() -> Vec<ModelInfo> {
        let mut m = fmu::registry::builtin_models();
        m.push(
            fmu::models::fuzzy_controller::info(
                fmu::models::fuzzy_controller::DEFAULT_NAME,
                fmu::models::defaults::RULES_FILE,
                robot::control::fuzzy::NAVIGATION_FCL,
            )
            .unwrap(),
        );
        m
    }

    fn robot_components(models: &[ModelInfo]) -> Vec<Component<'_>> {
        let find = |n: &str| models.iter().find(|m| m.model_name == n).unwrap();
        vec![
            Component {
                name: "kinematics",
                info: find("Kinematics"),
            },
            Component {
                name: "sensor",
                info: find("DistanceSensor"),
            },
            Component {
                name: "position",
                info: find("PositionDirection"),
            },
            Component {
                name: "controller",
                info: find("FuzzyController"),
            },
        ]
    }

    #[test]
    fn robot_ssd_has_system_connectors_a_binding_and_a_fig15_parameter_set() {
        let models = models();
        let ssp = robot_system(&robot_components(&models)).unwrap();
        for want in [
            r#"<ssd:Connector name="target_x" kind="input"><ssc:Real unit="cm"/>"#,
            r#"<ssd:Connector name="theta" kind="output"><ssc:Real unit="rad"/>"#,
            r#"<ssd:ParameterBinding type="application/x-ssp-parameter-set" source="resources/Robot.ssv"/>"#,
            r#"<ssd:Connection startConnector="target_y" endElement="position" endConnector="target_y"/>"#,
            r#"<ssd:Connection startElement="kinematics" startConnector="x" endConnector="x"/>"#,
            r#"<ssd:Connector name="obstacles" kind="parameter"><ssc:String/>"#,
        ] {
            assert!(ssp.ssd.contains(want), "{want} missing:\n{}", ssp.ssd);
        }
        let (name, ssv) = &ssp.files[0];
        assert_eq!(name, ROBOT_SSV);
        assert!(
            ssv.contains(r#"<ssv:Parameter name="target_x"><ssv:Real value="-350.0" unit="cm"/>"#),
            "{ssv}"
        );
        assert!(ssv.contains(r#"<ssv:Parameter name="sensor.obstacles"><ssv:String value="-50.0 100.0 -52.0 -160.0; "#), "{ssv}");
    }

    #[test]
    fn an_unconnected_component_input_is_refused() {
        let models = models();
        let comps = robot_components(&models);
        // Without the system's target inputs, PositionDirection's target is dangling.
        let e = system_structure(
            "Robot",
            &comps,
            &ROBOT_CONNECTIONS,
            &ROBOT_SYSTEM_CONNECTORS[2..],
            &[],
            &[],
            10.0,
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("position.target_x is an input but nothing is connected"),
            "{e}"
        );
    }
}
