//! Strict case files and thesis defaults (issue 10, part 3).
//!
//! * A key that does not apply is an error naming the key and the file, never silently ignored:
//!   `sigma` without an inerter, `amplitude_g` on a record, `m_ratio` on a block, `restitution`
//!   on the flexible oscillator (also in a study's `[[structures]]`).
//! * Angles in messages are in the user's unit (degrees for `alpha_deg`).
//! * A missing record file is reported once (its cause was printed twice).
//! * Defaults follow the thesis: a block with an inerter and no `restitution` key uses r_σ
//!   (eq 3.29) — the same model as `restitution = "inerter"`; the flexible oscillator's ξ_fc
//!   defaults to 0.02 (§5.5, Fig 5.15), ξ_up to 0 (§5.2.3).
//! * The default study still parses (its blocks keep `restitution = "inerter"`).
//!
//! Reference: the documented behaviour (exact string / equality checks).
mod common;
use common::*;
use std::path::Path;

const BLOCK: &str = "[model]\ntype = \"rigid_block\"\nalpha_deg = 10.0\nhalf_diagonal_m = 1.0\n";
const PULSE: &str = "\n[excitation]\ntype = \"sine_pulse\"\nfrequency_ratio = 2.0\namplitude_ratio = 2.0\nduration_s = 2.0\n";
const FLEX: &str = "[model]\ntype = \"flexible_oscillator\"\nalpha_rad = 0.15\nfrequency_parameter_rad_s = 1.0\nnatural_frequency_rad_s = 10.0\n";

fn load_err(dir: &Path, text: &str) -> String {
    let path = dir.join("case.toml");
    std::fs::write(&path, text).unwrap();
    match rockfrag::simulate::Case::load(&path) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => format!("{e:#}"),
    }
}

#[test]
fn keys_that_do_not_apply_are_errors_naming_key_and_file() {
    let tmp = tempfile::tempdir().unwrap();
    let record = shipped().join("RSN1063_NORTHR_RRS228.AT2.gz");
    let rec = format!("\n[excitation]\ntype = \"record\"\nfile = \"{}\"\n", record.display());
    for (text, key) in [
        (format!("{BLOCK}sigma = 1.0\n{PULSE}"), "`sigma`"),
        (format!("{BLOCK}{rec}amplitude_g = 0.3\n"), "`excitation.amplitude_g`"),
        (format!("{BLOCK}m_ratio = 5.0\n{PULSE}"), "`m_ratio`"),
        (format!("{FLEX}restitution = 0.9\n{PULSE}"), "`restitution`"),
        (format!("{FLEX}formulation = \"linearised\"\n{PULSE}"), "`formulation`"),
        (format!("{BLOCK}inerter = \"single\"\n{PULSE}"), "`sigma`"),
        (format!("{BLOCK}restitution = \"housner\"\nrestitution_convention = \"velocity_ratio\"\n{PULSE}"), "`restitution_convention`"),
        (format!("{BLOCK}{PULSE}phase_rad = 0.1\n"), "`excitation.phase_rad`"),
        (format!("{BLOCK}{PULSE}file = \"x.AT2\"\n"), "`excitation.file`"),
    ] {
        let e = load_err(tmp.path(), &text);
        assert!(e.contains(key) && e.contains("case.toml"), "{key}: {e}");
    }
}

#[test]
fn angles_are_reported_in_degrees() {
    let tmp = tempfile::tempdir().unwrap();
    let e = load_err(tmp.path(), &format!("[model]\ntype = \"rigid_block\"\nalpha_deg = 95.0\nhalf_diagonal_m = 1.0\n{PULSE}"));
    assert!(e.contains("alpha_deg") && e.contains("95") && e.contains("degrees") && !e.contains("1.658"), "{e}");
}

#[test]
fn a_missing_record_file_is_reported_once() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("case.toml");
    std::fs::write(&path, format!("{BLOCK}\n[excitation]\ntype = \"record\"\nfile = \"missing.AT2\"\n")).unwrap();
    let o = rockfrag(&["simulate", path.to_str().unwrap()]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success());
    assert!(stderr.contains("missing.AT2"), "{stderr}");
    let cause = std::io::Error::from(std::io::ErrorKind::NotFound).to_string();
    let os = stderr.matches("os error 2").count();
    assert!(os == 1 || (os == 0 && stderr.matches(cause.as_str()).count() <= 1), "cause printed more than once: {stderr}");
}

#[test]
fn defaults_follow_the_thesis() {
    let tmp = tempfile::tempdir().unwrap();
    let load = |text: &str| {
        let path = tmp.path().join("case.toml");
        std::fs::write(&path, text).unwrap();
        rockfrag::simulate::Case::load(&path).unwrap().model
    };
    for inerter in ["single", "clutched"] {
        let implicit = load(&format!("{BLOCK}inerter = \"{inerter}\"\nsigma = 0.5\n{PULSE}"));
        let explicit = load(&format!("{BLOCK}inerter = \"{inerter}\"\nsigma = 0.5\nrestitution = \"inerter\"\n{PULSE}"));
        assert_eq!(implicit, explicit, "{inerter}");
        let rockfrag_rocking::Model::RigidBlock(b) = implicit else { panic!() };
        assert_eq!(b.parameters().restitution, rockfrag_rocking::BlockRestitution::InerterCorrected);
    }
    let rockfrag_rocking::Model::FlexibleOscillator(o) = load(&format!("{FLEX}inerter = \"clutched\"\nsigma = 0.5\n{PULSE}")) else { panic!() };
    assert_eq!(o.parameters().full_contact_damping, 0.02);
    assert_eq!(o.parameters().uplifted_damping, 0.0);
}

#[test]
fn studies_apply_the_same_rules() {
    let default = Path::new(env!("CARGO_MANIFEST_DIR")).join("studies/default.toml");
    rockfrag::study::Study::load(&default).unwrap();
    let text = std::fs::read_to_string(&default).unwrap();
    let bad = text.replacen("restitution = \"inerter\" }", "restitution = \"inerter\", m_ratio = 5.0 }", 1);
    assert_ne!(bad, text);
    let e = rockfrag::study::Study::parse("study.toml", &bad, default.parent().unwrap()).unwrap_err().to_string();
    assert!(e.contains("m_ratio") && e.contains("study.toml"), "{e}");
}
