//! modelDescription.xml, generated from the same [`ModelInfo`] the FMU serves.

use crate::stamp::Stamp;
use crate::xml_writer::XmlOut;
use fmu::fmi2::logger::CATEGORIES;
use fmu::meta::{format_real, Causality, Initial, ModelInfo, VarType, Variable, UNITS};

/// The `CoSimulation` capability flags, in the order they are written.
const CAPABILITIES: [(&str, &str); 10] = [
    ("needsExecutionTool", "false"),
    ("canHandleVariableCommunicationStepSize", "true"),
    ("canInterpolateInputs", "false"),
    ("maxOutputDerivativeOrder", "0"),
    ("canRunAsynchronuously", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canNotUseMemoryManagementFunctions", "true"),
    ("canGetAndSetFMUstate", "true"),
    ("canSerializeFMUstate", "true"),
    ("providesDirectionalDerivative", "false"),
];

/// `author`: who wrote the models (the name in LICENSE-MIT).
pub const AUTHOR: &str = "The wmr-fuzzy developers";
/// `license`: the workspace's licence (LICENSE-MIT and LICENSE-APACHE).
pub const LICENSE: &str = "MIT OR Apache-2.0";
/// `copyright`: as in LICENSE-MIT.
pub const COPYRIGHT: &str = "Copyright (c) 2026 The wmr-fuzzy developers";

/// `generationTool`: this crate's name and version.
pub fn generation_tool() -> String {
    format!("wmr-fuzzy fmu-pack {}", env!("CARGO_PKG_VERSION"))
}

/// The complete modelDescription.xml for `info`, served by a binary named
/// `<model_identifier>.so`, without `generationDateAndTime` (what an undated
/// build writes; the checked-in golden files are this).
pub fn model_description(info: &ModelInfo, model_identifier: &str) -> String {
    model_description_at(info, model_identifier, None)
}

/// [`model_description`] generated at `stamp` (`generationDateAndTime`), as
/// [`crate::write_fmu`] writes it when `SOURCE_DATE_EPOCH` is set.
pub fn model_description_at(
    info: &ModelInfo,
    model_identifier: &str,
    stamp: Option<Stamp>,
) -> String {
    let mut x = XmlOut::new();
    let guid = info.guid();
    let version = env!("CARGO_PKG_VERSION");
    let tool = generation_tool();
    let date = stamp.map(Stamp::iso8601);
    let mut attrs = vec![
        ("fmiVersion", "2.0"),
        ("modelName", &info.model_name),
        ("guid", &guid),
        ("description", &info.description),
        ("author", AUTHOR),
        ("version", version),
        ("copyright", COPYRIGHT),
        ("license", LICENSE),
        ("generationTool", &tool),
    ];
    if let Some(d) = &date {
        attrs.push(("generationDateAndTime", d));
    }
    attrs.extend([
        ("variableNamingConvention", "structured"),
        ("numberOfEventIndicators", "0"),
    ]);
    x.start("fmiModelDescription", &attrs);
    x.newline(1);
    let mut cs = vec![("modelIdentifier", model_identifier)];
    cs.extend(CAPABILITIES);
    x.empty("CoSimulation", &cs);
    header_sections(&mut x, info);
    x.newline(1);
    x.start("ModelVariables", &[]);
    for (i, v) in info.variables.iter().enumerate() {
        scalar_variable(&mut x, i + 1, v);
    }
    x.newline(1);
    x.end("ModelVariables");
    model_structure(&mut x, info);
    x.newline(0);
    x.end("fmiModelDescription");
    x.newline(0);
    x.finish()
}

/// UnitDefinitions, LogCategories and DefaultExperiment.
fn header_sections(x: &mut XmlOut, info: &ModelInfo) {
    x.newline(1);
    x.start("UnitDefinitions", &[]);
    for (name, base) in UNITS {
        x.newline(2);
        x.start("Unit", &[("name", name)]);
        x.empty("BaseUnit", base);
        x.end("Unit");
    }
    x.newline(1);
    x.end("UnitDefinitions");
    x.newline(1);
    x.start("LogCategories", &[]);
    for (name, desc) in CATEGORIES {
        x.newline(2);
        x.empty("Category", &[("name", name), ("description", desc)]);
    }
    x.newline(1);
    x.end("LogCategories");
    let e = info.default_experiment;
    let (start, stop, step) = (
        format_real(e.start_time),
        format_real(e.stop_time),
        format_real(e.step_size),
    );
    x.newline(1);
    x.empty(
        "DefaultExperiment",
        &[
            ("startTime", &start),
            ("stopTime", &stop),
            ("stepSize", &step),
        ],
    );
}

/// One `<ScalarVariable>` preceded by its `<!-- index N -->` comment.
fn scalar_variable(x: &mut XmlOut, index: usize, v: &Variable) {
    x.newline(2);
    x.comment(&format!(" index {index} "));
    x.newline(2);
    let vr = v.vr.to_string();
    let mut attrs = vec![("name", v.name.as_str()), ("valueReference", &vr)];
    if !v.description.is_empty() {
        attrs.push(("description", &v.description));
    }
    attrs.push(("causality", v.causality.xml_name()));
    attrs.push(("variability", v.variability.xml_name()));
    if let Some(init) = v.initial {
        attrs.push(("initial", init.xml_name()));
    }
    x.start("ScalarVariable", &attrs);
    x.newline(3);
    let start = v.start.as_ref().map(fmu::meta::Value::xml_text);
    let mut ty_attrs = Vec::new();
    if let Some(s) = &start {
        ty_attrs.push(("start", s.as_str()));
    }
    if let (VarType::Real, Some(u)) = (v.ty, &v.unit) {
        ty_attrs.push(("unit", u.as_str()));
    }
    let bounds = [("min", v.min), ("max", v.max)].map(|(k, b)| (k, b.map(|b| v.bound_text(b))));
    if matches!(v.ty, VarType::Real | VarType::Integer) {
        for (k, b) in &bounds {
            if let Some(b) = b {
                ty_attrs.push((k, b.as_str()));
            }
        }
    }
    x.empty(v.ty.xml_name(), &ty_attrs);
    x.newline(2);
    x.end("ScalarVariable");
}

/// `ModelStructure`: every output with its direct dependencies, and the initial unknowns.
fn model_structure(x: &mut XmlOut, info: &ModelInfo) {
    x.newline(1);
    x.start("ModelStructure", &[]);
    let index = |vr: u32| (vr + 1).to_string();
    let outputs: Vec<_> = info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    if !outputs.is_empty() {
        x.newline(2);
        x.start("Outputs", &[]);
        for v in &outputs {
            let deps: Vec<String> = v.depends_on.iter().map(|d| index(*d)).collect();
            let kinds = vec!["dependent"; deps.len()];
            let (i, deps, kinds) = (index(v.vr), deps.join(" "), kinds.join(" "));
            x.newline(3);
            x.empty(
                "Unknown",
                &[
                    ("index", &i),
                    ("dependencies", &deps),
                    ("dependenciesKind", &kinds),
                ],
            );
        }
        x.newline(2);
        x.end("Outputs");
    }
    let initial: Vec<_> = info
        .variables
        .iter()
        .filter(|v| {
            (v.causality == Causality::Output
                && matches!(v.initial, Some(Initial::Approx | Initial::Calculated)))
                || v.causality == Causality::CalculatedParameter
        })
        .collect();
    if !initial.is_empty() {
        x.newline(2);
        x.start("InitialUnknowns", &[]);
        for v in initial {
            x.newline(3);
            x.empty("Unknown", &[("index", &index(v.vr))]);
        }
        x.newline(2);
        x.end("InitialUnknowns");
    }
    x.newline(1);
    x.end("ModelStructure");
}
