//! The FMI 3.0 `modelDescription.xml` of a scenario's FMU: co-simulation only, the variables
//! of `interface::variables` for its vehicle, the scenario's initial speed as the start of
//! `speed_m_s`, and its duration as the default experiment.

use crate::interface::{self, Causality, Kind};
use std::fmt::Write;
use trackride_core::vehicle::Layout;

/// What the description says about the scenario.
#[derive(Clone, Debug)]
pub struct Description<'a> {
    /// The scenario's name.
    pub name: &'a str,
    pub layout: Layout,
    /// The scenario's speed at t = 0, m/s: the start value of `speed_m_s`.
    pub initial_speed_m_s: f64,
    /// The scenario's duration, s (the default experiment's stop time).
    pub duration_s: f64,
    /// The communication step advised (docs/COSIM.md), s.
    pub step_s: f64,
    /// The generating tool, "trackride 0.1.0".
    pub tool: &'a str,
}

/// `text` with the five XML special characters escaped.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if c.is_control() => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// A float as the shortest text that reads back to it.
fn number(x: f64) -> String {
    format!("{x:?}")
}

/// The description's XML.
pub fn model_description(d: &Description<'_>) -> String {
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="3.0" modelName="{}" description="{}" instantiationToken="{}" generationTool="{}" variableNamingConvention="flat">"#,
        escape(&format!("trackride: {}", d.name)),
        escape(&format!(
            "trackride's ride model of the scenario {}, {} stations, stepped from outside (MODEL.md section 11)",
            d.name,
            d.layout.count()
        )),
        interface::INSTANTIATION_TOKEN,
        escape(d.tool),
    );
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="false" canSerializeFMUState="false" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>"#,
        interface::MODEL_IDENTIFIER
    );
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="0.0" stopTime="{}" stepSize="{}"/>"#,
        number(d.duration_s),
        number(d.step_s)
    );
    let _ = writeln!(x, "  <ModelVariables>");
    let _ = writeln!(
        x,
        r#"    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="simulation time, s"/>"#
    );
    let variables = interface::variables(d.layout);
    for v in &variables {
        let description = if v.unit.is_empty() {
            v.description.clone()
        } else {
            format!("{}, {}", v.description, v.unit)
        };
        let (element, causality, variability, start) = match (v.kind, v.causality) {
            (Kind::Float64, Causality::Input) => {
                let start = if v.name == "speed_m_s" {
                    d.initial_speed_m_s
                } else {
                    0.0
                };
                ("Float64", "input", "continuous", Some(number(start)))
            }
            (Kind::Float64, Causality::Output) => ("Float64", "output", "continuous", None),
            (Kind::Float64, Causality::Parameter) => {
                ("Float64", "parameter", "fixed", Some("0.0".into()))
            }
            (Kind::Boolean, Causality::Parameter) => {
                ("Boolean", "parameter", "fixed", Some("false".into()))
            }
            (Kind::Boolean, _) => ("Boolean", "input", "discrete", Some("false".into())),
        };
        let _ = write!(
            x,
            r#"    <{element} name="{}" valueReference="{}" causality="{causality}" variability="{variability}""#,
            escape(&v.name),
            v.value_reference,
        );
        if let Some(s) = start {
            let _ = write!(x, r#" start="{s}""#);
        }
        let _ = writeln!(x, r#" description="{}"/>"#, escape(&description));
    }
    let _ = writeln!(x, "  </ModelVariables>");
    let _ = writeln!(x, "  <ModelStructure>");
    let outputs: Vec<_> = variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    for v in &outputs {
        let _ = writeln!(x, r#"    <Output valueReference="{}"/>"#, v.value_reference);
    }
    for v in &outputs {
        let _ = writeln!(
            x,
            r#"    <InitialUnknown valueReference="{}"/>"#,
            v.value_reference
        );
    }
    let _ = writeln!(x, "  </ModelStructure>");
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_description_lists_the_fixed_interface_and_the_vehicles_wheels() {
        let xml = model_description(&Description {
            name: "a <b> & \"c\"",
            layout: Layout::PAPER,
            initial_speed_m_s: 35.0 / 3.6,
            duration_s: 40.0,
            step_s: 1e-3,
            tool: "trackride test",
        });
        for name in [
            "speed_m_s",
            "driver_acc_m_s2",
            "bounce_m",
            "pitch_rad",
            "roll_rad",
            "bounce_acc_m_s2",
            "pitch_acc_rad_s2",
            "roll_acc_rad_s2",
            "ground_L1_m",
            "ground_R7_m",
        ] {
            assert!(xml.contains(&format!("name=\"{name}\"")), "{name}");
        }
        assert!(!xml.contains("ground_L8_m"));
        assert!(xml.contains(&format!("start=\"{:?}\"", 35.0 / 3.6)));
        assert!(xml.contains("a &lt;b&gt; &amp; &quot;c&quot;"));
        assert_eq!(xml.matches("<Output ").count(), 8);
    }
}
