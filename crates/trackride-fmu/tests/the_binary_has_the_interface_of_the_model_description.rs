//! The FMU's binary and the model description `trackride fmu` writes agree: the same
//! instantiation token, and every variable of `trackride_cosim::interface` at the same value
//! reference with the same name and causality as the binary's own metadata (fmi-export's).

use fmi_export::fmi3::Model;
use trackride_cosim::interface::{self, Causality};
use trackride_fmu::TrackrideFmu;

#[test]
fn the_token_and_every_variable_match() {
    assert_eq!(
        TrackrideFmu::INSTANTIATION_TOKEN,
        interface::INSTANTIATION_TOKEN
    );
    let meta = TrackrideFmu::build_toplevel_metadata();
    let listed = format!("{:?}", meta.model_variables);
    let all = interface::all_variables();
    for v in &all {
        let at = listed
            .find(&format!("name: \"{}\"", v.name))
            .unwrap_or_else(|| panic!("{} is not in the binary: {listed}", v.name));
        let rest = &listed[at..];
        let vr = rest
            .find("value_reference: ")
            .map(|i| &rest[i + 17..])
            .and_then(|r| r.split(|c: char| !c.is_ascii_digit()).next())
            .unwrap();
        assert_eq!(vr, v.value_reference.to_string(), "{}", v.name);
        let causality = rest
            .find("causality: ")
            .map(|i| &rest[i + 11..])
            .map(|r| r.trim_start_matches("Some("))
            .and_then(|r| r.split(|c: char| !c.is_alphanumeric()).next())
            .unwrap();
        let want = match v.causality {
            Causality::Input => "Input",
            Causality::Output => "Output",
            Causality::Parameter => "Parameter",
        };
        assert_eq!(causality, want, "{}", v.name);
    }
}
