//! Golden intensity measures against an independent implementation.
//!
//! Reference: `tests/reference/ims_reference.csv`, made by `tests/reference/make_ims_reference.py`
//! (standard-library Python, written separately from rockfrag-ims; Sa by classical RK4 with 20
//! substeps per dt — not Nigam–Jennings). Tolerances (relative) from tests/reference/README.md:
//! PGA 1e-12; PGV, PGD, Arias, CAV, t_uni 1e-9; Sa 1e-8 (the script's RK4 error is ≤ 5.5e-10).
mod common;
use common::*;
use std::path::Path;

#[test]
fn pipeline_ims_match_the_independent_python_reference() {
    let reference = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/reference/ims_reference.csv")).unwrap();
    let mut lines = reference.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.filter(|l| !l.trim().is_empty()).map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 4);

    let tmp = tempfile::tempdir().unwrap();
    let files: Vec<String> = rows.iter().map(|r| format!("{:?}", shipped().join(format!("{}.AT2.gz", r[0])).display().to_string())).collect();
    let study = tmp.path().join("golden.toml");
    std::fs::write(
        &study,
        format!(
            "[study]\nname = \"golden\"\nrecords = [{}]\n\n[selection]\ncomponents = \"all\"\ninclude_uncatalogued = true\n\n\
             [ims.spectrum]\nperiods_s = [0.5]\n\n\
             [[ims.t_uni]]\nname = \"block_alpha10\"\nrule = \"rigid_block\"\nalpha_deg = 10.0\n\n\
             [[ims.t_uni]]\nname = \"pt_wall_alpha10\"\nrule = \"post_tensioned_wall\"\nalpha_deg = 10.0\np0_over_w = 5.0\nm_ratio = 5.0\n\n\
             [[ims.sa]]\nname = \"t0p5\"\nperiod_s = 0.5\n\n[[ims.sa]]\nname = \"t1p0\"\nperiod_s = 1.0\n",
            files.join(", ")
        ),
    )
    .unwrap();
    let out = tmp.path().join("out");
    let o = rockfrag(&["run", "--study", study.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "{:?}", text(&o));
    let ims = table(&out, "intensity_measures");
    let ids = strings(&ims, "record_id");
    for row in &rows {
        let i = ids.iter().position(|id| id == row[0]).unwrap_or_else(|| panic!("{} missing", row[0]));
        for (c, name) in header.iter().enumerate().skip(1) {
            let want: f64 = row[c].parse().unwrap();
            let got = floats(&ims, name)[i];
            let tol = match *name {
                "pga_g" => 1e-12,
                n if n.starts_with("sa_") => 1e-8,
                _ => 1e-9,
            };
            let rel = (got - want).abs() / want.abs().max(1e-300);
            assert!(rel <= tol, "{} {name}: {got} vs reference {want} (rel {rel:e} > {tol:e})", row[0]);
        }
    }
}
