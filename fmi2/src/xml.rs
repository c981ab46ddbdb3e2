//! `modelDescription.xml`, generated from the variable table.
//!
//! The output follows the FMI 2.0 XSD element order (ModelExchange for a model that declares
//! it with `Table::model_exchange`, CoSimulation, UnitDefinitions,
//! TypeDefinitions, LogCategories, DefaultExperiment, ModelVariables, ModelStructure), lists only
//! the units and types the variables use, and leaves out empty elements. The GUID is derived
//! from the file itself: the SHA-256 of the XML written with an empty GUID, so it changes
//! whenever anything in the interface changes and never otherwise.

use fmi_core::model::{Category, ModelInfo};
use fmi_core::vars::{fmt_real, Causality, Dependencies, Initial, StartValue, Table, VarType};
use fmi_core::xml::{digest_id, escape, unit_definitions, used_types};
use std::fmt::Write;

/// Generates the XML; returns it with its GUID.
pub fn model_description(info: &ModelInfo, table: &Table) -> (String, String) {
    let blank = write_xml(info, table, "");
    let guid = digest_id(&blank);
    (write_xml(info, table, &guid), guid)
}

fn write_xml(info: &ModelInfo, table: &Table, guid: &str) -> String {
    let mut x = String::new();
    let e = escape;
    // `write!` into a String cannot fail.
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" author="{}" version="{}" generationTool="stamas-fmu fmi2 {}" variableNamingConvention="structured" numberOfEventIndicators="{}">"#,
        e(info.model_name),
        e(guid),
        e(info.description),
        e(info.author),
        e(info.version),
        env!("CARGO_PKG_VERSION"),
        table.event_indicators.unwrap_or(0),
    );
    if table.event_indicators.is_some() {
        let _ = writeln!(
            x,
            r#"  <ModelExchange modelIdentifier="{}" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="{}"/>"#,
            e(info.model_identifier),
            table.directional_derivatives
        );
    }
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="{}"/>"#,
        e(info.model_identifier),
        table.directional_derivatives
    );

    unit_definitions(&mut x, table);

    let types = used_types(table);
    if !types.is_empty() || !table.enums.is_empty() {
        x.push_str("  <TypeDefinitions>\n");
        for t in types {
            let du = t
                .display_unit
                .map(|d| format!(r#" displayUnit="{}""#, e(d)))
                .unwrap_or_default();
            let _ = writeln!(x, r#"    <SimpleType name="{}">"#, e(t.name));
            let _ = writeln!(
                x,
                r#"      <Real quantity="{}" unit="{}"{du}/>"#,
                e(t.quantity),
                e(t.unit)
            );
            x.push_str("    </SimpleType>\n");
        }
        for en in &table.enums {
            let _ = writeln!(x, r#"    <SimpleType name="{}">"#, e(&en.name));
            x.push_str("      <Enumeration>\n");
            for (name, value, desc) in &en.items {
                let _ = writeln!(
                    x,
                    r#"        <Item name="{}" value="{value}" description="{}"/>"#,
                    e(name),
                    e(desc)
                );
            }
            x.push_str("      </Enumeration>\n");
            x.push_str("    </SimpleType>\n");
        }
        x.push_str("  </TypeDefinitions>\n");
    }

    x.push_str("  <LogCategories>\n");
    for (c, name) in Category::ALL {
        let _ = writeln!(
            x,
            r#"    <Category name="{}" description="{}"/>"#,
            e(name),
            e(&c.description(&crate::state::FACE))
        );
    }
    x.push_str("  </LogCategories>\n");

    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" tolerance="{}" stepSize="{}"/>"#,
        fmt_real(info.start_time),
        fmt_real(info.stop_time),
        fmt_real(info.tolerance),
        fmt_real(info.step_size)
    );

    x.push_str("  <ModelVariables>\n");
    for (i, v) in table.vars.iter().enumerate() {
        let d = &v.decl;
        // Write `initial` only where it is given and not implied (inputs have none).
        let initial = d
            .initial
            .filter(|_| d.causality != Causality::Input)
            .filter(|i| !(d.causality == Causality::Parameter && *i == Initial::Exact))
            .map(|i| format!(r#" initial="{}""#, i.as_str()))
            .unwrap_or_default();
        let _ = writeln!(x, "    <!-- index {} -->", i + 1);
        let _ = writeln!(
            x,
            r#"    <ScalarVariable name="{}" valueReference="{}" description="{}" causality="{}" variability="{}"{initial}>"#,
            e(&v.name),
            v.vr,
            e(&d.description),
            d.causality.as_str(),
            d.variability.as_str(),
        );
        let mut attrs = String::new();
        if let Some(t) = d.declared_type {
            let _ = write!(attrs, r#" declaredType="{}""#, e(t));
        }
        if let VarType::Enumeration(t) = &v.vtype {
            let _ = write!(attrs, r#" declaredType="{}""#, e(t));
        }
        if matches!(v.vtype, VarType::Real) {
            // A declared type supplies unit and display unit unless the variable overrides them.
            if let Some(u) = d.unit {
                let _ = write!(attrs, r#" unit="{}""#, e(u));
            }
            if let Some(du) = d.display_unit {
                let _ = write!(attrs, r#" displayUnit="{}""#, e(du));
            }
        }
        if matches!(
            v.vtype,
            VarType::Real | VarType::Integer | VarType::Enumeration(_)
        ) {
            let fmt = |x: f64| match v.vtype {
                VarType::Real => fmt_real(x),
                _ => format!("{}", x as i64),
            };
            if let Some(lo) = d.min {
                let _ = write!(attrs, r#" min="{}""#, fmt(lo));
            }
            if let Some(hi) = d.max {
                let _ = write!(attrs, r#" max="{}""#, fmt(hi));
            }
        }
        if let Some(state) = d.derivative {
            if let Some(i) = table.real_index(state) {
                let _ = write!(attrs, r#" derivative="{i}""#);
            }
        }
        if let Some(s) = &d.start {
            let text = match s {
                StartValue::Real(r) => fmt_real(*r),
                StartValue::Integer(i) => i.to_string(),
                StartValue::Boolean(b) => b.to_string(),
                StartValue::String(s) => e(s),
            };
            let _ = write!(attrs, r#" start="{text}""#);
        }
        let elem = match v.vtype {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Enumeration(_) => "Enumeration",
        };
        let _ = writeln!(x, "      <{elem}{attrs}/>");
        x.push_str("    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n");

    let outputs: Vec<(usize, &Dependencies, Option<u32>)> = table
        .vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.decl.causality == Causality::Output)
        .map(|(i, v)| {
            let real = (v.vtype.store() == fmi_core::Store::Real).then_some(v.vr);
            (i + 1, &v.decl.dependencies, real)
        })
        .collect();
    // A model with derivatives lists each Real unknown's knowns exactly (its
    // `Model::dependencies`), with their kind: "dependent", the general case.
    let exact = |vr: u32| -> Option<String> {
        let knowns = table.jacobian_dependencies.as_ref()?.get(&vr)?;
        // The Real knowns, and the non-Real inputs (`Model::discrete_dependencies`), by index.
        let mut positions: Vec<usize> = knowns
            .iter()
            .filter_map(|&k| table.real_index(k))
            .chain(
                table
                    .discrete_dependencies
                    .get(&vr)
                    .into_iter()
                    .flatten()
                    .map(|&p| p + 1),
            )
            .collect();
        positions.sort_unstable();
        let indices: Vec<String> = positions.iter().map(|i| i.to_string()).collect();
        let kinds = vec!["dependent"; indices.len()].join(" ");
        Some(format!(
            r#" dependencies="{}" dependenciesKind="{kinds}""#,
            indices.join(" ")
        ))
    };
    // The continuous states' derivatives, in state order (FMI 2.0 section 2.2.8).
    let states = table.states();
    let derivatives: Vec<usize> = states
        .iter()
        .filter_map(|&(_, der)| table.real_index(der))
        .collect();
    let state_indices: Vec<usize> = states
        .iter()
        .filter_map(|&(s, _)| table.real_index(s))
        .collect();
    // Outputs, calculated parameters, and the continuous states and their derivatives, that
    // are approx or calculated; in index order.
    let initial_unknowns: Vec<usize> = table
        .vars
        .iter()
        .enumerate()
        .filter(|(i, v)| {
            (matches!(
                v.decl.causality,
                Causality::Output | Causality::CalculatedParameter
            ) || derivatives.contains(&(i + 1))
                || state_indices.contains(&(i + 1)))
                && matches!(
                    v.effective_initial(),
                    Some(Initial::Approx) | Some(Initial::Calculated)
                )
        })
        .map(|(i, _)| i + 1)
        .collect();
    if outputs.is_empty() && initial_unknowns.is_empty() {
        x.push_str("  <ModelStructure/>\n");
    } else {
        x.push_str("  <ModelStructure>\n");
        if !outputs.is_empty() {
            let state_list = state_indices
                .iter()
                .map(|i| i.to_string())
                .collect::<Vec<_>>()
                .join(" ");
            x.push_str("    <Outputs>\n");
            for (i, dep, real) in outputs {
                if let Some(attrs) = real.and_then(exact) {
                    let _ = writeln!(x, r#"      <Unknown index="{i}"{attrs}/>"#);
                    continue;
                }
                match dep {
                    // No input feeds through; in Model Exchange an output may still depend
                    // on the continuous states (the other knowns there), so a model that
                    // offers it names them.
                    Dependencies::None if table.event_indicators.is_some() => {
                        let _ = writeln!(
                            x,
                            r#"      <Unknown index="{i}" dependencies="{state_list}"/>"#
                        );
                    }
                    Dependencies::None => {
                        let _ = writeln!(x, r#"      <Unknown index="{i}" dependencies=""/>"#);
                    }
                    Dependencies::All => {
                        let _ = writeln!(x, r#"      <Unknown index="{i}"/>"#);
                    }
                }
            }
            x.push_str("    </Outputs>\n");
        }
        if !derivatives.is_empty() {
            x.push_str("    <Derivatives>\n");
            for (i, &(_, der)) in derivatives.iter().zip(&states) {
                let attrs = exact(der).unwrap_or_default();
                let _ = writeln!(x, r#"      <Unknown index="{i}"{attrs}/>"#);
            }
            x.push_str("    </Derivatives>\n");
        }
        if !initial_unknowns.is_empty() {
            x.push_str("    <InitialUnknowns>\n");
            for i in initial_unknowns {
                let _ = writeln!(x, r#"      <Unknown index="{i}"/>"#);
            }
            x.push_str("    </InitialUnknowns>\n");
        }
        x.push_str("  </ModelStructure>\n");
    }
    x.push_str("</fmiModelDescription>\n");
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_core::Decl;

    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "T",
            model_identifier: "T",
            description: "a <test> & \"model\"",
            version: "1",
            author: "a",
            parameter_file: None,
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.01,
            tolerance: 1e-6,
        }
    }

    #[test]
    fn guid_follows_the_interface() {
        let mut t = Table::new();
        let _ = t.real("q", Decl::output().typ("Angle").desc("angle"));
        let (x1, g1) = model_description(&info(), &t);
        let (x2, g2) = model_description(&info(), &t);
        assert_eq!((x1.clone(), g1.clone()), (x2, g2));
        assert!(x1.contains(&format!(r#"guid="{g1}""#)));
        let _ = t.real("tau", Decl::input(0.0).typ("Torque").desc("torque"));
        let (x3, g3) = model_description(&info(), &t);
        assert_ne!(g1, g3);
        assert!(x3.contains(r#"<Unit name="N.m">"#) && x3.contains(r#"name="Torque""#));
        assert!(!x1.contains("N.m"), "only used units are written");
        assert!(x1.contains("a &lt;test&gt; &amp; &quot;model&quot;"));
    }
}
