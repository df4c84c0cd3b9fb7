//! The hazard stage: fragilities convolved with a site hazard curve (thesis eq 7.50).
//!
//! Reference: for a power-law hazard λ(im) = k0·im^(−k) (exactly log-log linear, so the curve is
//! represented without interpolation error) and a lognormal fragility (θ, β), the mean annual
//! frequency is k0·θ^(−k)·exp(k²β²/2) (Cornell et al. 2002). The curve spans θ·e^(±12β), so the
//! truncated tails are below 1e-20 relative; tolerance 1e-6 relative.
mod common;
use common::*;

#[test]
fn hazard_results_match_the_cornell_closed_form() {
    let tmp = tempfile::tempdir().unwrap();
    let records = tmp.path().join("r");
    copy_plain(&records, &["RSN1063_NORTHR_RRS228.AT2", "RSN1003_NORTHR_STN020.AT2", "NST-N.AT2", "RSN1106_KOBE_KJM000.AT2"]);
    let (k0, k) = (1e-4, 2.5);
    let mut csv = String::from("im,mafe\n");
    for i in 0..=400 {
        let im = 1e-5 * (1e9f64).powf(i as f64 / 400.0);
        csv.push_str(&format!("{im:e},{:e}\n", k0 * im.powf(-k)));
    }
    std::fs::write(tmp.path().join("hazard.csv"), csv).unwrap();
    let extra = "[[structures]]\nname = \"wall\"\n\
        model = { type = \"post_tensioned_wall\", alpha_deg = 10.0, half_diagonal_m = 9.0, m_ratio = 5.0, ea_over_w_tan2_alpha = 1.5, p0_over_w = 5.0, restitution = 0.85 }\n\
        limit_states = [{ edp = \"peak_rotation_rad\", capacity = 0.0075 }]\n\n\
        [hazard]\nfile = \"hazard.csv\"\nim = \"pga_g\"\n";
    let study = study(tmp.path(), &records, extra);
    let out = tmp.path().join("out");
    let o = rockfrag(&["run", "--study", study.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "{:?}", text(&o));
    let h = table(&out, "hazard_results");
    assert!(h.num_rows() >= 1, "at least the cloud PGA fragility is convolved");
    let (theta, beta, maf) = (floats(&h, "median"), floats(&h, "beta"), floats(&h, "mean_annual_frequency"));
    for i in 0..h.num_rows() {
        let want = k0 * theta[i].powf(-k) * (k * k * beta[i] * beta[i] / 2.0).exp();
        assert!((maf[i] - want).abs() <= 1e-6 * want, "row {i}: {} vs {want}", maf[i]);
    }
    assert!(strings(&h, "im").iter().all(|s| s == "pga_g"));

    // a malformed curve names the file and line, and nothing is run
    std::fs::write(tmp.path().join("hazard.csv"), "im,mafe\n0.1,1e-2\n0.2,abc\n").unwrap();
    let out2 = tmp.path().join("out2");
    let o = rockfrag(&["run", "--study", study.to_str().unwrap(), "--out", out2.to_str().unwrap(), "-q"]);
    let (_, stderr) = text(&o);
    assert!(!o.status.success());
    assert!(stderr.contains("hazard.csv") && stderr.contains("line 3"), "{stderr}");
    assert!(!out2.exists());
}
