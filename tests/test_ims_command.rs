//! `rockfrag ims` on explicit files: shapes, column names and values against the ims crate.
//!
//! Reference: the spectral ordinates are recomputed here with `rockfrag_ims` directly on the
//! record read by `rockfrag_records` — this checks the plumbing (units, ordering, columns),
//! exact to the last bit; the numerical method itself is checked in stages/ims/tests.
mod common;
use common::*;

#[test]
fn ims_of_files_with_periods_damping_and_thresholds() {
    let tmp = tempfile::tempdir().unwrap();
    let records = tmp.path().join("r");
    copy_plain(&records, &["RSN1063_NORTHR_RRS228.AT2", "NST-N.AT2"]);
    let out = tmp.path().join("out");
    let f1 = records.join("RSN1063_NORTHR_RRS228.AT2");
    let f2 = records.join("NST-N.AT2");
    let o = rockfrag(&[
        "ims", f1.to_str().unwrap(), f2.to_str().unwrap(), "--out", out.to_str().unwrap(),
        "--periods", "0.1,1.0", "--damping", "0.02,0.05", "--threshold-g", "0.1,0.25", "-q",
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let ims = table(&out, "intensity_measures");
    assert_eq!(strings(&ims, "record_id"), vec!["NST-N", "RSN1063_NORTHR_RRS228"]);
    let t1 = floats(&ims, "t_uni_0p1g_s");
    let t2 = floats(&ims, "t_uni_0p25g_s");
    assert!(t1.iter().zip(&t2).all(|(a, b)| a >= b));
    let spectra = table(&out, "spectra");
    assert_eq!(spectra.num_rows(), 2 * 2 * 2);
    let record = rockfrag_records::read_file(&f1).unwrap();
    let motion = rockfrag_ims::GroundMotion::new(&record.values, record.dt).unwrap();
    let ids = strings(&spectra, "record_id");
    let (xi, t, sa) = (floats(&spectra, "damping"), floats(&spectra, "period_s"), floats(&spectra, "sa_g"));
    for i in (0..ids.len()).filter(|&i| ids[i] == "RSN1063_NORTHR_RRS228") {
        let direct = rockfrag_ims::sa_at_period(&motion, t[i], xi[i]).unwrap() / rockfrag_records::STANDARD_GRAVITY;
        assert_eq!(sa[i], direct, "T = {} xi = {}", t[i], xi[i]);
    }
    let pga = floats(&ims, "pga_g")[1];
    assert_eq!(pga, record.values.iter().fold(0.0f64, |m, v| m.max(v.abs())) / rockfrag_records::STANDARD_GRAVITY);
}
