//! `rockfrag design`: every table, the report and the fibre archetype are written; the archetype
//! loads in the fibre model and its bare pushover to the design roof drift reaches the design
//! moment (issue 6).
//!
//! References and tolerances (second method: the nonlinear fibre model against the design's
//! section analysis, two independent models of the same wall):
//! * like for like, same provided reinforcement: the fibre base moment Σ F_i h_i at the design
//!   drift (inverted-triangular pattern) vs the design's section moment capacity at θ_imp with
//!   the provided bars (`design_checks.moment_capacity`), within 6 %;
//! * like for like with M_d: the same pushover with the dissipater area the design *requires*
//!   (before rounding up to standard bars, `table_7_6_dissipaters.required_area`) vs
//!   M_d (`table_7_3_forces.design_moment`), within 6 %;
//! * the wall as designed (provided bars ≥ required) reaches at least M_d (inequality);
//! * a bad building file: non-zero exit naming the file and the field, nothing written.
//!
//! The written archetype as it is, against M_d, is printed: +4.0/+6.8/+0.6/+5.4 % (3, 6, 9
//! storeys, the 4-storey example) because the provided bars exceed the required area (6
//! storeys: 2 Ø24 = 9.05e-4 m² for 7.69e-4 m²); with the required area +1.5/+0.3/−0.4/+4.9 %;
//! see the README section on walls.
mod common;
use common::*;
use rockfrag_design::BuildingSpec;
use rockfrag_fibre::{pushover, FibreWall, LoadPattern, PushoverStatus, WallArchetype};
use std::path::{Path, PathBuf};

fn example_building() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("buildings/example_4_storey_soil_c.toml")
}

fn scalar(dir: &Path, table_name: &str, column: &str) -> f64 {
    let t = table(dir, table_name);
    let v = floats(&t, column);
    assert_eq!(v.len(), 1, "{table_name}.{column}");
    v[0]
}

fn moment_at(archetype: &WallArchetype, drift: f64) -> f64 {
    let wall = FibreWall::new(archetype, "bare").unwrap();
    let r = pushover(&wall, LoadPattern::InvertedTriangular, drift, 60).unwrap();
    assert_eq!(r.status, PushoverStatus::Completed);
    let last = r.steps.last().unwrap();
    assert!((last.roof_drift - drift).abs() < 1e-12);
    last.base_moment_kn_m
}

#[test]
fn designed_walls_reach_their_design_moment_in_the_fibre_model() {
    let example = example_building();
    let buildings: Vec<(String, BuildingSpec)> = vec![
        ("@thesis-3".into(), BuildingSpec::thesis(3).unwrap()),
        ("@thesis-6".into(), BuildingSpec::thesis(6).unwrap()),
        ("@thesis-9".into(), BuildingSpec::thesis(9).unwrap()),
        (example.display().to_string(), BuildingSpec::from_toml_str(&std::fs::read_to_string(&example).unwrap()).unwrap()),
    ];
    for (reference, spec) in buildings {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("design");
        let o = rockfrag(&["design", &reference, "--out", out.to_str().unwrap()]);
        assert!(o.status.success(), "{reference}: {:?}", text(&o));

        // every table, with units; the report lists every table with units
        let design = rockfrag_design::design(&spec).unwrap();
        let report = std::fs::read_to_string(out.join("design_report.md")).unwrap();
        for t in design.tables() {
            let written = table(&out, &format!("design_{}", t.name));
            assert_eq!(written.columns.len(), t.columns.len(), "{reference} {}", t.name);
            for (w, c) in written.columns.iter().zip(&t.columns) {
                assert_eq!(w.name, c.name);
                if let rockfrag_design::ColumnValues::Numbers(v) = &c.values {
                    assert!(!w.unit.is_empty(), "{reference} {}.{} has no unit", t.name, c.name);
                    assert_eq!(&floats(&written, &c.name), v, "{reference} {}.{}", t.name, c.name);
                }
            }
            assert!(report.contains(&format!("### {}", t.name)), "{reference}: report lacks {}", t.name);
        }
        assert!(report.contains("kN m") && report.contains("## Convergence") && report.contains("## Checks"));
        assert_eq!(table(&out, "design_table_7_3_forces").column("design_moment").unwrap().unit, "kN m");

        // the archetype loads in the fibre model; pushovers to the design drift
        let archetype = WallArchetype::from_toml_str(&std::fs::read_to_string(out.join("archetype.toml")).unwrap()).unwrap();
        let drift = spec.performance.roof_drift;
        let md = scalar(&out, "design_table_7_3_forces", "design_moment");
        let capacity = scalar(&out, "design_design_checks", "moment_capacity");
        let required = scalar(&out, "design_table_7_6_dissipaters", "required_area");
        let provided = scalar(&out, "design_table_7_6_dissipaters", "area_per_side");
        assert_eq!(archetype.dissipaters().area_per_side_m2, provided);
        let m_fibre = moment_at(&archetype, drift);
        let mut value: toml::Table = toml::from_str(&std::fs::read_to_string(out.join("archetype.toml")).unwrap()).unwrap();
        value["dissipaters"].as_table_mut().unwrap().insert("area_per_side_m2".into(), toml::Value::Float(required));
        let as_required = WallArchetype::from_toml_str(&toml::to_string(&value).unwrap()).unwrap();
        let m_required = moment_at(&as_required, drift);
        println!(
            "{reference}: drift {drift}: M_d {md:.1}, fibre(required A_s) {m_required:.1} ({:+.2} %); capacity(provided) {capacity:.1}, fibre(provided) {m_fibre:.1} ({:+.2} %); fibre(provided)/M_d {:+.2} %",
            100.0 * (m_required / md - 1.0),
            100.0 * (m_fibre / capacity - 1.0),
            100.0 * (m_fibre / md - 1.0)
        );
        assert!((m_required - md).abs() <= 0.06 * md, "{reference}: fibre {m_required} vs M_d {md} (required bars)");
        assert!((m_fibre - capacity).abs() <= 0.06 * capacity, "{reference}: fibre {m_fibre} vs capacity {capacity} (provided bars)");
        assert!(m_fibre >= md, "{reference}: the designed wall does not reach M_d: {m_fibre} < {md}");
    }
}

#[test]
fn a_bad_building_file_names_file_and_field_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let good = std::fs::read_to_string(example_building()).unwrap();
    let cases = [
        ("negative_pga.toml", good.replace("peak_ground_acceleration_g = 0.3", "peak_ground_acceleration_g = -0.3"), "site.peak_ground_acceleration_g"),
        ("typed_storeys.toml", good.replace("storeys = 4", "storeys = \"four\""), "storeys"),
    ];
    for (name, body, field) in cases {
        assert_ne!(body, good, "{name}: the edit did not apply");
        let path = tmp.path().join(name);
        std::fs::write(&path, body).unwrap();
        let out = tmp.path().join(format!("out_{name}"));
        let o = rockfrag(&["design", path.to_str().unwrap(), "--out", out.to_str().unwrap()]);
        let (_, stderr) = text(&o);
        assert!(!o.status.success(), "{name}");
        assert!(stderr.contains(name) && stderr.contains(field), "{name}: {stderr}");
        assert!(!out.exists(), "{name}: output written");
    }
    let o = rockfrag(&["design", "@thesis-5", "--out", tmp.path().join("x").to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(text(&o).1.contains("@thesis-5"));
}
