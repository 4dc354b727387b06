//! `documentation/index.html`: the model and a table of its variables.

use crate::escape::escape;
use fmu::meta::{Causality, ModelInfo, Variable};

/// One table row.
fn row(v: &Variable) -> String {
    let start = v
        .start
        .as_ref()
        .map(fmu::meta::Value::xml_text)
        .unwrap_or_default();
    let start = if start.len() > 60 {
        format!("{}…", start.chars().take(60).collect::<String>())
    } else {
        start
    };
    format!(
        "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
        escape(&v.name),
        v.vr,
        v.ty.xml_name(),
        v.causality.xml_name(),
        v.variability.xml_name(),
        escape(&start),
        escape(v.unit.as_deref().unwrap_or("")),
        escape(&v.description)
    )
}

/// The page for `info`.
pub fn documentation(info: &ModelInfo) -> String {
    let rows: String = info.variables.iter().map(row).collect();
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
