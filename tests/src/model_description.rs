//! Reads the parts of an FMI 2.0 modelDescription.xml a co-simulation master needs.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use std::collections::HashMap;

/// Errors reading a modelDescription.xml.
#[derive(Debug, thiserror::Error)]
pub enum DescriptionError {
    /// The XML itself is malformed.
    #[error("modelDescription.xml is not well-formed XML: {0}")]
    Xml(String),
    /// The XML is well-formed but breaks a rule of FMI 2.0.
    #[error("modelDescription.xml: {0}")]
    Invalid(String),
}

/// The base type of a scalar variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    /// `<Real>`.
    Real,
    /// `<Integer>`.
    Integer,
    /// `<Boolean>`.
    Boolean,
    /// `<String>`.
    String,
    /// `<Enumeration>` (an Integer on the ABI).
    Enumeration,
}

/// One `<ScalarVariable>`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    /// `name`.
    pub name: String,
    /// `valueReference`.
    pub value_reference: u32,
    /// `causality` (default `local`).
    pub causality: String,
    /// `variability` (default `continuous`).
    pub variability: String,
    /// `initial`, when given.
    pub initial: Option<String>,
    /// The element type.
    pub var_type: VarType,
    /// The `start` attribute, unparsed.
    pub start: Option<String>,
    /// The `unit` attribute of a Real.
    pub unit: Option<String>,
    /// The `min` attribute of a Real or Integer, parsed.
    pub min: Option<f64>,
    /// The `max` attribute of a Real or Integer, parsed.
    pub max: Option<f64>,
}

/// `<CoSimulation>`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CoSimulation {
    /// `modelIdentifier`: the shared library's base name.
    pub model_identifier: String,
    /// `canHandleVariableCommunicationStepSize`.
    pub can_handle_variable_step: bool,
    /// `canGetAndSetFMUstate`.
    pub can_get_and_set_state: bool,
    /// `canSerializeFMUstate`.
    pub can_serialize_state: bool,
    /// `canBeInstantiatedOnlyOncePerProcess`.
    pub only_once_per_process: bool,
}

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DefaultExperiment {
    /// `startTime`.
    pub start_time: Option<f64>,
    /// `stopTime`.
    pub stop_time: Option<f64>,
    /// `tolerance`.
    pub tolerance: Option<f64>,
    /// `stepSize`.
    pub step_size: Option<f64>,
}

/// A parsed modelDescription.xml.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ModelDescription {
    /// `fmiVersion`.
    pub fmi_version: String,
    /// `modelName`.
    pub model_name: String,
    /// `guid`.
    pub guid: String,
    /// `<CoSimulation>`, if present.
    pub co_simulation: Option<CoSimulation>,
    /// Whether a `<ModelExchange>` element is present.
    pub has_model_exchange: bool,
    /// `<DefaultExperiment>`.
    pub default_experiment: DefaultExperiment,
    /// Unit names from `<UnitDefinitions>`.
    pub units: Vec<String>,
    /// `<ModelVariables>`, in order (index i is the 1-based index i+1).
    pub variables: Vec<ScalarVariable>,
    /// 1-based indices listed in `<ModelStructure><Outputs>`.
    pub output_indices: Vec<usize>,
    /// 1-based indices listed in `<ModelStructure><InitialUnknowns>`.
    pub initial_unknown_indices: Vec<usize>,
    by_name: HashMap<String, usize>,
}

impl ModelDescription {
    /// Parses the XML text.
    pub fn parse(xml: &str) -> Result<ModelDescription, DescriptionError> {
        let mut reader = Reader::from_str(xml);
        reader.config_mut().trim_text(true);
        let mut md = ModelDescription::default();
        let mut path: Vec<String> = Vec::new();
        let mut pending: Option<ScalarVariable> = None;
        let mut seen_root = false;
        loop {
            let event = reader.read_event().map_err(|e| {
                DescriptionError::Xml(format!("{e} at byte {}", reader.buffer_position()))
            })?;
            match event {
                Event::Start(e) => {
                    let name = element_name(&e);
                    md.open(&e, &name, &path, &mut pending, &mut seen_root)?;
                    path.push(name);
                }
                Event::Empty(e) => {
                    let name = element_name(&e);
                    md.open(&e, &name, &path, &mut pending, &mut seen_root)?;
                    md.close(&name, &mut pending)?;
                }
                Event::End(e) => {
                    let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                    path.pop();
                    md.close(&name, &mut pending)?;
                }
                Event::Eof => break,
                _ => {}
            }
        }
        if !seen_root {
            return Err(DescriptionError::Invalid(
                "no <fmiModelDescription> root element".into(),
            ));
        }
        for (i, v) in md.variables.iter().enumerate() {
            if md.by_name.insert(v.name.clone(), i).is_some() {
                return Err(DescriptionError::Invalid(format!(
                    "variable name {:?} is not unique",
                    v.name
                )));
            }
        }
        Ok(md)
    }

    fn open(
        &mut self,
        e: &BytesStart<'_>,
        name: &str,
        path: &[String],
        pending: &mut Option<ScalarVariable>,
        seen_root: &mut bool,
    ) -> Result<(), DescriptionError> {
        let attrs = attributes(e)?;
        let parent = path.last().map(String::as_str);
        match name {
            "fmiModelDescription" => {
                *seen_root = true;
                self.fmi_version = attrs.get("fmiVersion").cloned().unwrap_or_default();
                self.model_name = required(&attrs, "modelName", name)?;
                self.guid = required(&attrs, "guid", name)?;
            }
            "CoSimulation" => {
                self.co_simulation = Some(CoSimulation {
                    model_identifier: required(&attrs, "modelIdentifier", name)?,
                    can_handle_variable_step: flag(
                        &attrs,
                        "canHandleVariableCommunicationStepSize",
                    ),
                    can_get_and_set_state: flag(&attrs, "canGetAndSetFMUstate"),
                    can_serialize_state: flag(&attrs, "canSerializeFMUstate"),
                    only_once_per_process: flag(&attrs, "canBeInstantiatedOnlyOncePerProcess"),
                });
            }
            "ModelExchange" => self.has_model_exchange = true,
            "DefaultExperiment" => {
                self.default_experiment = DefaultExperiment {
                    start_time: number(&attrs, "startTime")?,
                    stop_time: number(&attrs, "stopTime")?,
                    tolerance: number(&attrs, "tolerance")?,
                    step_size: number(&attrs, "stepSize")?,
                };
            }
            "Unit" if parent == Some("UnitDefinitions") => {
                self.units.push(required(&attrs, "name", name)?);
            }
            "ScalarVariable" => {
                let vr = required(&attrs, "valueReference", name)?;
                *pending = Some(ScalarVariable {
                    name: required(&attrs, "name", name)?,
                    value_reference: vr.parse().map_err(|_| {
                        DescriptionError::Invalid(format!("valueReference {vr:?} is not a u32"))
                    })?,
                    causality: attrs
                        .get("causality")
                        .cloned()
                        .unwrap_or_else(|| "local".into()),
                    variability: attrs
                        .get("variability")
                        .cloned()
                        .unwrap_or_else(|| "continuous".into()),
                    initial: attrs.get("initial").cloned(),
                    var_type: VarType::Real,
                    start: None,
                    unit: None,
                    min: None,
                    max: None,
                });
            }
            "Real" | "Integer" | "Boolean" | "String" | "Enumeration"
                if parent == Some("ScalarVariable") =>
            {
                if let Some(var) = pending.as_mut() {
                    var.var_type = match name {
                        "Real" => VarType::Real,
                        "Integer" => VarType::Integer,
                        "Boolean" => VarType::Boolean,
                        "String" => VarType::String,
                        _ => VarType::Enumeration,
                    };
                    var.start = attrs.get("start").cloned();
                    var.unit = attrs.get("unit").cloned();
                    let bound = |key: &str| -> Result<Option<f64>, DescriptionError> {
                        attrs
                            .get(key)
                            .map(|b| {
                                b.parse().map_err(|_| {
                                    DescriptionError::Invalid(format!(
                                        "{key}=\"{b}\" is not a number"
                                    ))
                                })
                            })
                            .transpose()
                    };
                    var.min = bound("min")?;
                    var.max = bound("max")?;
                }
            }
            "Unknown" => {
                let index: usize = required(&attrs, "index", name)?.parse().map_err(|_| {
                    DescriptionError::Invalid("ModelStructure index is not a number".into())
                })?;
                match parent {
                    Some("Outputs") => self.output_indices.push(index),
                    Some("InitialUnknowns") => self.initial_unknown_indices.push(index),
                    _ => {}
                }
            }
            _ => {}
        }
        Ok(())
    }

    fn close(
        &mut self,
        name: &str,
        pending: &mut Option<ScalarVariable>,
    ) -> Result<(), DescriptionError> {
        if name == "ScalarVariable" {
            let var = pending
                .take()
                .ok_or_else(|| DescriptionError::Invalid("unbalanced <ScalarVariable>".into()))?;
            self.variables.push(var);
        }
        Ok(())
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.by_name.get(name).map(|&i| &self.variables[i])
    }

    /// Variables of the given causality, in declaration order.
    pub fn with_causality<'a>(
        &'a self,
        causality: &'a str,
    ) -> impl Iterator<Item = &'a ScalarVariable> + 'a {
        self.variables
            .iter()
            .filter(move |v| v.causality == causality)
    }

    /// The shared library's base name, from `<CoSimulation>`.
    pub fn model_identifier(&self) -> Option<&str> {
        self.co_simulation
            .as_ref()
            .map(|cs| cs.model_identifier.as_str())
    }
}

fn element_name(e: &BytesStart<'_>) -> String {
    String::from_utf8_lossy(e.name().as_ref()).into_owned()
}

fn attributes(e: &BytesStart<'_>) -> Result<HashMap<String, String>, DescriptionError> {
    let mut map = HashMap::new();
    for attr in e.attributes() {
        let attr = attr.map_err(|err| DescriptionError::Xml(err.to_string()))?;
        let key = String::from_utf8_lossy(attr.key.as_ref()).into_owned();
        let value = attr
            .unescape_value()
            .map_err(|err| DescriptionError::Xml(err.to_string()))?
            .into_owned();
        map.insert(key, value);
    }
    Ok(map)
}

fn required(
    attrs: &HashMap<String, String>,
    key: &str,
    element: &str,
) -> Result<String, DescriptionError> {
    attrs.get(key).cloned().ok_or_else(|| {
        DescriptionError::Invalid(format!("<{element}> lacks the required attribute {key}"))
    })
}

fn flag(attrs: &HashMap<String, String>, key: &str) -> bool {
    attrs.get(key).is_some_and(|v| v == "true")
}

fn number(attrs: &HashMap<String, String>, key: &str) -> Result<Option<f64>, DescriptionError> {
    attrs
        .get(key)
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .map_err(|_| DescriptionError::Invalid(format!("{key}={v:?} is not a number")))
        })
        .transpose()
}

#[cfg(test)]
mod tests {
    use super::*;

    const SAMPLE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Kin &amp; Co" guid="{abc}">
  <CoSimulation modelIdentifier="Kinematics" canHandleVariableCommunicationStepSize="true"
     canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <UnitDefinitions><Unit name="cm"/><Unit name="rad"><BaseUnit rad="1"/></Unit></UnitDefinitions>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.05"/>
  <ModelVariables>
    <ScalarVariable name="v_left" valueReference="0" causality="input"><Real start="0" unit="cm"/></ScalarVariable>
    <ScalarVariable name="x" valueReference="1" causality="output" initial="exact"><Real start="1.5"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="2" causality="output" variability="discrete"><Integer/></ScalarVariable>
    <ScalarVariable name="obstacles" valueReference="3" causality="parameter" variability="fixed"><String start="1 2 3 4"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2"/><Unknown index="3" dependencies="1"/></Outputs>
    <InitialUnknowns><Unknown index="3"/></InitialUnknowns></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn parses_header_capabilities_and_variables() {
        let md = ModelDescription::parse(SAMPLE).unwrap();
        assert_eq!(md.fmi_version, "2.0");
        assert_eq!(md.model_name, "Kin & Co");
        assert_eq!(md.guid, "{abc}");
        let cs = md.co_simulation.as_ref().unwrap();
        assert_eq!(cs.model_identifier, "Kinematics");
        assert!(cs.can_handle_variable_step && cs.can_get_and_set_state && cs.can_serialize_state);
        assert!(!cs.only_once_per_process);
        assert_eq!(md.units, ["cm", "rad"]);
        assert_eq!(md.default_experiment.step_size, Some(0.05));
        assert_eq!(md.variables.len(), 4);
        let v = md.variable("v_left").unwrap();
        assert_eq!((v.value_reference, v.var_type), (0, VarType::Real));
        assert_eq!(v.variability, "continuous");
        assert_eq!(v.unit.as_deref(), Some("cm"));
        let n = md.variable("n").unwrap();
        assert_eq!((n.var_type, n.start.as_deref()), (VarType::Integer, None));
        let s = md.variable("obstacles").unwrap();
        assert_eq!(s.var_type, VarType::String);
        assert_eq!(s.start.as_deref(), Some("1 2 3 4"));
        assert_eq!(md.output_indices, [2, 3]);
        assert_eq!(md.initial_unknown_indices, [3]);
        assert_eq!(md.with_causality("output").count(), 2);
    }

    #[test]
    fn rejects_missing_guid_and_duplicates_and_bad_xml() {
        let no_guid = SAMPLE.replace(r#"guid="{abc}""#, "");
        assert!(matches!(
            ModelDescription::parse(&no_guid),
            Err(DescriptionError::Invalid(m)) if m.contains("guid")
        ));
        let dup = SAMPLE.replace(r#"name="n""#, r#"name="x""#);
        assert!(ModelDescription::parse(&dup).is_err());
        assert!(matches!(
            ModelDescription::parse("<fmiModelDescription guid='1' modelName='m'><a></b>"),
            Err(DescriptionError::Xml(_))
        ));
        assert!(ModelDescription::parse("<other/>").is_err());
    }
}
