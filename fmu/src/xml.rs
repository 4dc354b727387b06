//! modelDescription.xml, generated from the same [`ModelInfo`] the FMU serves.

use crate::fmi2::logger::CATEGORIES;
use crate::meta::{Causality, Initial, ModelInfo, VarType};
use std::fmt::Write;

/// The units every FMU declares (name, BaseUnit attributes). `cm`, `s` and `rad`
/// are the model's units; `cm/s` and `rad/s` are their rates.
pub const UNITS: [(&str, &str); 5] = [
    ("cm", r#"m="1" factor="0.01""#),
    ("s", r#"s="1""#),
    ("rad", r#"rad="1""#),
    ("cm/s", r#"m="1" s="-1" factor="0.01""#),
    ("rad/s", r#"s="-1" rad="1""#),
];

/// Escapes text for an XML attribute value.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            '\t' => out.push_str("&#9;"),
            c => out.push(c),
        }
    }
    out
}

/// The complete modelDescription.xml for `info`, served by a binary named
/// `<model_identifier>.so`.
pub fn model_description(info: &ModelInfo, model_identifier: &str) -> String {
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" author="wmr-fuzzy" version="{}" generationTool="wmr-fuzzy fmu {}" variableNamingConvention="structured" numberOfEventIndicators="0">"#,
        escape(&info.model_name),
        info.guid(),
        escape(&info.description),
        env!("CARGO_PKG_VERSION"),
        env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
        escape(model_identifier)
    );
    x.push_str("  <UnitDefinitions>\n");
    for (name, base) in UNITS {
        let _ = writeln!(
            x,
            r#"    <Unit name="{}"><BaseUnit {base}/></Unit>"#,
            escape(name)
        );
    }
    x.push_str("  </UnitDefinitions>\n");
    x.push_str("  <LogCategories>\n");
    for (name, desc) in CATEGORIES {
        let _ = writeln!(
            x,
            r#"    <Category name="{name}" description="{}"/>"#,
            escape(desc)
        );
    }
    x.push_str("  </LogCategories>\n");
    let e = info.default_experiment;
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" stepSize="{}"/>"#,
        crate::meta::format_real(e.start_time),
        crate::meta::format_real(e.stop_time),
        crate::meta::format_real(e.step_size)
    );
    x.push_str("  <ModelVariables>\n");
    for (i, v) in info.variables.iter().enumerate() {
        let _ = write!(
            x,
            r#"    <!-- index {} -->
    <ScalarVariable name="{}" valueReference="{}""#,
            i + 1,
            escape(&v.name),
            v.vr
        );
        if !v.description.is_empty() {
            let _ = write!(x, r#" description="{}""#, escape(&v.description));
        }
        let _ = write!(
            x,
            r#" causality="{}" variability="{}""#,
            v.causality.xml_name(),
            v.variability.xml_name()
        );
        if let Some(init) = v.initial {
            let _ = write!(x, r#" initial="{}""#, init.xml_name());
        }
        let _ = write!(x, ">\n      <{}", v.ty.xml_name());
        if let Some(s) = &v.start {
            let _ = write!(x, r#" start="{}""#, escape(&s.xml_text()));
        }
        if let (VarType::Real, Some(u)) = (v.ty, &v.unit) {
            let _ = write!(x, r#" unit="{}""#, escape(u));
        }
        x.push_str("/>\n    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n");
    x.push_str("  <ModelStructure>\n");
    let index = |vr: u32| vr + 1;
    let outputs: Vec<_> = info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    if !outputs.is_empty() {
        x.push_str("    <Outputs>\n");
        for v in &outputs {
            let deps: Vec<String> = v.depends_on.iter().map(|d| index(*d).to_string()).collect();
            let kinds = vec!["dependent"; deps.len()];
            let _ = writeln!(
                x,
                r#"      <Unknown index="{}" dependencies="{}" dependenciesKind="{}"/>"#,
                index(v.vr),
                deps.join(" "),
                kinds.join(" ")
            );
        }
        x.push_str("    </Outputs>\n");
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
        x.push_str("    <InitialUnknowns>\n");
        for v in initial {
            let _ = writeln!(x, r#"      <Unknown index="{}"/>"#, index(v.vr));
        }
        x.push_str("    </InitialUnknowns>\n");
    }
    x.push_str("  </ModelStructure>\n");
    x.push_str("</fmiModelDescription>\n");
    x
}
