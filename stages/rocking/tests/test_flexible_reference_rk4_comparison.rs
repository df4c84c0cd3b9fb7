//! Independent reference for the flexible oscillator: the thesis' own rocking-phase equations
//! eq 5.31–5.32 in the Lagrangian coordinates (R, β) (upper-sign form; the lower-sign pivot is
//! handled by mirror symmetry θ → −θ, u → −u, ü_g → −ü_g), re-typed here and integrated with
//! fixed-step classical RK4; the full-contact phase eq 5.3, the uplift condition eq 5.5 (with both
//! ξ_fc and ξ_up), VVEL impact eq 5.58 or adapted ADJ eq 5.48–5.54 (in R, β, as printed), the clutch of eq 5.43 (on ẋ and ẍ of point C, eq 5.2), and
//! all events located by bisection on the step fraction. The crate integrates its own (θ, u)
//! Lagrangian with adaptive Dormand–Prince, so agreement also confirms that the crate's (θ, u)
//! equations are eq 5.31–5.32 transformed by eq 5.1.
//! Cases: ω_n/p = 10, α = 0.2, ξ_fc = 0.02, ξ_up = 0 (thesis defaults), VVEL and ADJ, bare /
//! single σ = 0.5 / clutched σ = 0.5 under a sine pulse (ω_g = 8p, a_g = 1.5 g tanα) and a cosine pulse
//! (ω_g = 6p, a_g = 1.2 g tanα), and the bare oscillator under the first 6 s of Rinaldi
//! (RSN1063 RRS228, a Table 5.1 record) scaled to PGA = 2 g tanα (VVEL).
//! Tolerance: relative 1e-4 on peak |θ|, peak |θ̈| and peak |u| (also on drift and absolute
//! acceleration); RK4 step ≈ 2e-5 s dividing the pulse period exactly (dt/250 for the record).
mod common;
use common::{read_at2, rel, G};
use rockfrag_rocking::*;

#[derive(Clone, Copy)]
struct Osc {
    b: f64,
    h: f64,
    w: f64,
    xi_fc: f64,
    xi_up: f64,
    sigma: f64,
    clutched: bool,
    /// Adapted ADJ impact (eq 5.44–5.54) instead of VVEL; `rest` = 1e-5·p·α (crate convention).
    adj: bool,
    rest: f64,
}

#[derive(Default, Debug)]
struct Peaks {
    rot: f64,
    acc: f64,
    def: f64,
    drift: f64,
    abs_acc: f64,
    impacts: usize,
    uplifted: bool,
}

/// Rocking state in the mirrored frame (upper sign): [R, Rd, beta, betad].
fn rocking_rhs(o: &Osc, y: [f64; 4], ag_m: f64, se: f64) -> ([f64; 4], f64, f64) {
    let [r, rd, be, bd] = y;
    let (c, s) = (be.cos(), be.sin());
    let q = (r * r - o.h * o.h).sqrt();
    // eq 5.31 (upper sign): Rdd + σ((Rdd − Rβd²)c² − (2Rdβd + Rβdd)cs) = ω²R(B/q − 1) − 2ξωR²Rd/q² + Rβd² + ag c − g s
    let rhs_a = o.w * o.w * r * (o.b / q - 1.0) - 2.0 * o.xi_up * o.w * r * r * rd / (q * q) + r * bd * bd + ag_m * c - G * s;
    // eq 5.32 (upper sign): βdd − (σ/R)((Rdd − Rβd²)cs − (2Rdβd + Rβdd)s²) = −2Rdβd/R − (g/R)c − (ag/R)s
    let rhs_b = -2.0 * rd * bd / r - G / r * c - ag_m / r * s;
    // Linear in (Rdd, βdd):
    let a11 = 1.0 + se * c * c;
    let a12 = -se * r * c * s;
    let f1 = rhs_a + se * r * bd * bd * c * c + 2.0 * se * rd * bd * c * s;
    let a21 = -se / r * c * s;
    let a22 = 1.0 + se * s * s;
    let f2 = rhs_b - se * bd * bd * c * s - 2.0 * se / r * rd * bd * s * s;
    let det = a11 * a22 - a12 * a21;
    let rdd = (f1 * a22 - a12 * f2) / det;
    let bdd = (a11 * f2 - a21 * f1) / det;
    ([rd, rdd, bd, bdd], rdd, bdd)
}

/// Physical quantities from the mirrored rocking state: (θ', θ̇', θ̈', u', u̇', x', ẋ', ẍ').
fn rocking_phys(o: &Osc, y: [f64; 4], rdd: f64, bdd: f64) -> [f64; 8] {
    let [r, rd, be, bd] = y;
    let q = (r * r - o.h * o.h).sqrt();
    let th = be - (o.h / r).asin();
    let thd = bd + o.h * rd / (r * q);
    let qdd = -o.h * (rdd / (r * q) - rd * rd * (2.0 * r * r - o.h * o.h) / (r * r * q * q * q));
    let thdd = bdd - qdd;
    let u = o.b - q;
    let ud = -r * rd / q;
    let x = o.b - r * be.cos();
    let xd = -rd * be.cos() + r * bd * be.sin();
    let xdd = -rdd * be.cos() + 2.0 * rd * bd * be.sin() + r * bdd * be.sin() + r * bd * bd * be.cos();
    [th, thd, thdd, u, ud, x, xd, xdd]
}

fn to_rb(o: &Osc, th: f64, thd: f64, u: f64, ud: f64) -> [f64; 4] {
    let a = u - o.b; // mirrored, upper sign
    let r = (a * a + o.h * o.h).sqrt();
    let rd = a * ud / r;
    let q = (r * r - o.h * o.h).sqrt();
    let be = th + (o.h / r).asin();
    let bd = thd - o.h * rd / (r * q);
    [r, rd, be, bd]
}

fn rk4<const N: usize>(f: &dyn Fn(f64, [f64; N]) -> [f64; N], t: f64, y: [f64; N], h: f64) -> [f64; N] {
    let add = |a: [f64; N], b: [f64; N], k: f64| {
        let mut r = a;
        for i in 0..N {
            r[i] += k * b[i];
        }
        r
    };
    let k1 = f(t, y);
    let k2 = f(t + h / 2.0, add(y, k1, h / 2.0));
    let k3 = f(t + h / 2.0, add(y, k2, h / 2.0));
    let k4 = f(t + h, add(y, k3, h));
    let mut r = y;
    for i in 0..N {
        r[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    r
}

fn reference(o: Osc, ag: &dyn Fn(f64, f64) -> f64, duration: f64, h: f64) -> Peaks {
    let mut pk = Peaks::default();
    let n = (duration / h).round() as usize;
    let mut t = 0.0;
    let mut rocking = false;
    let mut side = 1.0;
    let mut engaged = true;
    let mut fc = [0.0f64, 0.0]; // (u, u̇) in full contact, physical
    let mut rb = [0.0f64; 4];
    let ucr_ok = |u: f64, ud: f64, s: f64| {
        let k = o.w * o.w * o.h + G;
        [o.xi_fc, o.xi_up].iter().all(|&xi| s * u > (G * o.b - 2.0 * s * o.h * xi * o.w * ud) / k)
    };
    // Full-contact acceleration (eq 5.3).
    let fc_acc = |u: f64, ud: f64, a: f64, se: f64| (-a - 2.0 * o.xi_fc * o.w * ud - o.w * o.w * u) / (1.0 + se);
    let se_of = |en: bool| if en { o.sigma } else { 0.0 };
    let record_fc = |pk: &mut Peaks, u: f64, ud: f64, a: f64, se: f64| {
        let udd = fc_acc(u, ud, a, se);
        pk.def = pk.def.max(u.abs());
        pk.drift = pk.drift.max(u.abs() / o.h);
        pk.abs_acc = pk.abs_acc.max((udd + a).abs() / G);
    };
    let record_rock = |pk: &mut Peaks, y: [f64; 4], a_m: f64, se: f64| {
        let (_, rdd, bdd) = rocking_rhs(&o, y, a_m, se);
        let ph = rocking_phys(&o, y, rdd, bdd);
        pk.rot = pk.rot.max(ph[0].abs());
        pk.acc = pk.acc.max(ph[2].abs());
        pk.def = pk.def.max(ph[3].abs());
        pk.drift = pk.drift.max(ph[5].abs() / o.h);
        pk.abs_acc = pk.abs_acc.max((ph[7] + a_m).abs() / G);
        ph
    };
    let mut i = 0usize;
    let mut guard = 0;
    let mut last_impact = f64::NEG_INFINITY;
    while i < n {
        let t_next = (i + 1) as f64 * h;
        let tm = 0.5 * (i as f64 * h + t_next);
        let dt = t_next - t;
        if dt <= 1e-15 {
            t = t_next;
            i += 1;
            continue;
        }
        guard += 1;
        assert!(guard < 50 * n, "reference stuck at t={t}");
        if !rocking {
            let se = se_of(engaged);
            // Immediate uplift?
            for s in [1.0, -1.0] {
                if ucr_ok(fc[0], fc[1], s) {
                    rocking = true;
                    side = s;
                }
            }
            if rocking {
                pk.uplifted = true;
                rb = to_rb(&o, 0.0, 0.0, side * fc[0], side * fc[1]);
                engaged = clutch_state(&o, rb, side * ag(t, tm));
                continue;
            }
            let f = |tt: f64, y: [f64; 2]| [y[1], fc_acc(y[0], y[1], ag(tt, tm), se)];
            let y1 = rk4(&f, t, fc, dt);
            let up_at = |y: [f64; 2]| ucr_ok(y[0], y[1], 1.0) || ucr_ok(y[0], y[1], -1.0);
            let clutch_flip = |tt: f64, y0: [f64; 2], y: [f64; 2]| {
                o.clutched && {
                    let p0 = y0[1] * fc_acc(y0[0], y0[1], ag(t, tm), se);
                    let p1 = y[1] * fc_acc(y[0], y[1], ag(tt, tm), se);
                    (p0 > 0.0) != (p1 > 0.0) && p0 != 0.0 && p1 != 0.0
                }
            };
            if up_at(y1) || clutch_flip(t_next, fc, y1) {
                let (mut lo, mut hi) = (0.0, dt);
                for _ in 0..80 {
                    let mid = 0.5 * (lo + hi);
                    let ym = rk4(&f, t, fc, mid);
                    if up_at(ym) || clutch_flip(t + mid, fc, ym) {
                        hi = mid
                    } else {
                        lo = mid
                    }
                }
                let y = rk4(&f, t, fc, hi);
                t += hi;
                let upl = up_at(y);
                fc = y;
                record_fc(&mut pk, fc[0], fc[1], ag(t, tm), se);
                if !upl {
                    engaged = !engaged;
                }
                continue; // uplift handled at the top of the loop
            }
            fc = y1;
            t = t_next;
            i += 1;
            record_fc(&mut pk, fc[0], fc[1], ag(t, tm), se);
        } else {
            let se = se_of(engaged);
            let s = side;
            let f = |tt: f64, y: [f64; 4]| rocking_rhs(&o, y, s * ag(tt, tm), se).0;
            let y1 = rk4(&f, t, rb, dt);
            let theta = |y: [f64; 4]| y[2] - (o.h / y[0]).asin();
            let prod = |tt: f64, y: [f64; 4]| {
                let (_, rdd, bdd) = rocking_rhs(&o, y, s * ag(tt, tm), se);
                let ph = rocking_phys(&o, y, rdd, bdd);
                ph[6] * ph[7]
            };
            let p0 = prod(t, rb);
            let flip = |tt: f64, y: [f64; 4]| o.clutched && p0 != 0.0 && (prod(tt, y) > 0.0) != (p0 > 0.0);
            let hit = |tt: f64, y: [f64; 4]| theta(y) <= 0.0 || flip(tt, y);
            if hit(t_next, y1) {
                let (mut lo, mut hi) = (0.0, dt);
                for _ in 0..80 {
                    let mid = 0.5 * (lo + hi);
                    if hit(t + mid, rk4(&f, t, rb, mid)) {
                        hi = mid
                    } else {
                        lo = mid
                    }
                }
                let y = rk4(&f, t, rb, hi);
                t += hi;
                let ph = record_rock(&mut pk, y, s * ag(t, tm), se);
                if theta(y) <= 0.0 {
                    // VVEL (eq 5.58) in physical coordinates.
                    pk.impacts += 1;
                    let (thd, u, ud) = (s * ph[1], s * ph[3], s * ph[4]);
                    fc = [u, ud + o.h * thd];
                    rocking = false;
                    if o.adj {
                        // Adapted ADJ in the (mirrored, upper-sign) Lagrangian variables.
                        let [r1, rd1, b1, bd1] = y;
                        let um = ph[3];
                        let (bb, hh) = (o.b, o.h);
                        let sg = se;
                        let xd1 = -rd1 * b1.cos() + r1 * bd1 * b1.sin();
                        let t1 = 0.5 * (rd1 * rd1 + r1 * r1 * bd1 * bd1) + 0.5 * sg * xd1 * xd1;
                        // eq 5.48 (fictitious full contact) and 5.49.
                        let ud_fc = -2.0 * bb * rd1 / (r1 * (1.0 + sg)) + hh * bd1 / (1.0 + sg) * (1.0 - (bb * bb - um * um) / (hh * hh))
                            + sg / (1.0 + sg) * (-rd1 * (bb - um) / r1 + hh * bd1);
                        let e_fc = 0.5 * (1.0 + sg) * ud_fc * ud_fc;
                        // eq 5.52, 5.51 (fictitious rocking about the opposite corner), 5.53.
                        let r2 = ((bb + um).powi(2) + hh * hh).sqrt();
                        let q2 = (r2 * r2 - hh * hh).sqrt();
                        let rd2 = -rd1 * (r1 / r2) * ((bb + um) / (bb - um));
                        let bd2 = ((hh * hh - bb * bb + um * um) * bd1 - 2.0 * hh * bb / r1 * rd1
                            + sg * hh * (-rd1 * (bb - um) / r1 + hh * bd1 - rd2 * (bb + um) / r2))
                            / (r2 * r2 + sg * hh * hh);
                        let thd2 = bd2 - hh * rd2 / (r2 * q2); // rotation rate about the new pivot (pre-impact mirrored sign)
                        let xd2 = ph[4] + hh * thd2;
                        let e_r = 0.5 * (rd2 * rd2 + r2 * r2 * bd2 * bd2) + 0.5 * sg * xd2 * xd2;
                        let rock_ok = thd2 < 0.0 && thd2.abs() >= o.rest && t - last_impact >= 1e-9 / (G / (bb * bb + hh * hh).sqrt()).sqrt();
                        let (rock, e) = if rock_ok && e_r < e_fc { (true, e_r) } else { (false, e_fc) };
                        if e <= t1 * (1.0 + 1e-12) {
                            if rock {
                                rocking = true;
                                side = -s;
                                rb = to_rb(&o, 0.0, -thd2, side * u, side * ud);
                                engaged = clutch_state(&o, rb, side * ag(t, tm));
                            } else {
                                fc = [u, s * ud_fc];
                            }
                        }
                        // else eq 5.54: the VVEL state set above.
                    }
                    last_impact = t;
                    let a = ag(t, tm);
                    if o.clutched && !rocking {
                        let udd = fc_acc(fc[0], fc[1], a, se);
                        let pr = fc[1] * udd;
                        engaged = pr > 0.0 || fc[1] == 0.0 || udd == 0.0;
                    }
                } else {
                    rb = y;
                    engaged = !engaged;
                }
                continue;
            }
            rb = y1;
            t = t_next;
            i += 1;
            record_rock(&mut pk, rb, s * ag(t, tm), se);
        }
    }
    pk
}

fn clutch_state(o: &Osc, rb: [f64; 4], a_m: f64) -> bool {
    if !o.clutched {
        return true;
    }
    let (_, rdd, bdd) = rocking_rhs(o, rb, a_m, o.sigma);
    let ph = rocking_phys(o, rb, rdd, bdd);
    let p = ph[6] * ph[7];
    p > 0.0 || ph[6] == 0.0 || ph[7] == 0.0
}

fn check(label: &str, r: &Response, p: &Peaks) {
    let e = [
        rel(r.peak_rotation_rad, p.rot),
        rel(r.peak_angular_acceleration_rad_s2, p.acc),
        rel(r.peak_deformation_m.unwrap(), p.def),
        rel(r.peak_drift.unwrap(), p.drift),
        rel(r.peak_abs_acceleration_g.unwrap(), p.abs_acc),
    ];
    eprintln!(
        "{label}: theta {:.6e}/{:.6e} thdd {:.6e}/{:.6e} u {:.6e}/{:.6e} drift {:.4e}/{:.4e} acc {:.4e}/{:.4e} impacts {}/{} rel {:.1e} {:.1e} {:.1e} {:.1e} {:.1e}",
        r.peak_rotation_rad, p.rot, r.peak_angular_acceleration_rad_s2, p.acc, r.peak_deformation_m.unwrap(), p.def,
        r.peak_drift.unwrap(), p.drift, r.peak_abs_acceleration_g.unwrap(), p.abs_acc, r.impacts, p.impacts, e[0], e[1], e[2], e[3], e[4]
    );
    assert!(r.uplifted && p.uplifted && !r.overturned, "{label}");
    for (k, name) in ["rotation", "angular acceleration", "deformation", "drift", "absolute acceleration"].iter().enumerate() {
        assert!(e[k] < 1e-4, "{label}: peak {name} rel error {}", e[k]);
    }
}

fn settings() -> SolverSettings {
    SolverSettings::with_tolerances(1e-10, 1e-13).unwrap()
}

#[test]
fn pulses_match_rk4_reference() {
    let (alpha, p) = (0.2f64, 1.5);
    let duration = 4.0;
    for impact in [FlexibleImpactModel::Vvel, FlexibleImpactModel::AdaptedAdj] {
        for (label, inerter) in [
            ("bare", InerterConfiguration::None),
            ("single", InerterConfiguration::Single { apparent_mass_ratio: 0.5 }),
            ("clutched", InerterConfiguration::ClutchedPair { apparent_mass_ratio: 0.5 }),
        ] {
            let fo = FlexibleOscillator::new(FlexibleOscillatorParameters::new(alpha, p, 10.0 * p, 0.02).with_inerter(inerter).with_impact_model(impact)).unwrap();
            let o = Osc {
                b: fo.half_width(),
                h: fo.height(),
                w: 10.0 * p,
                xi_fc: 0.02,
                xi_up: 0.0,
                sigma: inerter.apparent_mass_ratio(),
                clutched: matches!(inerter, InerterConfiguration::ClutchedPair { .. }),
                adj: impact == FlexibleImpactModel::AdaptedAdj,
                rest: 1e-5 * p * alpha,
            };
            for (shape, wg, amp) in [("sine", 8.0 * p, 1.5 * G * alpha.tan()), ("cosine", 6.0 * p, 1.2 * G * alpha.tan())] {
                let tp = 2.0 * std::f64::consts::PI / wg;
                let h = tp / (tp / 2e-5).round();
                let (sim, refr) = if shape == "sine" {
                    let exc = SinePulse::new(amp, wg, duration).unwrap();
                    let ag = move |t: f64, tm: f64| if tm < tp { amp * (wg * t).sin() } else { 0.0 };
                    (simulate(&Model::from(fo), &exc, &InitialState::at_rest(), &settings(), false), reference(o, &ag, duration, h))
                } else {
                    let exc = CosinePulse::new(amp, wg, duration).unwrap();
                    let ag = move |t: f64, tm: f64| if tm < tp { amp * (wg * t).cos() } else { 0.0 };
                    (simulate(&Model::from(fo), &exc, &InitialState::at_rest(), &settings(), false), reference(o, &ag, duration, h))
                };
                check(&format!("{impact:?} {label} {shape}"), &sim.response, &refr);
            }
        }
    }
}

#[test]
fn rinaldi_record_matches_rk4_reference() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../catalogue/data/records/RSN1063_NORTHR_RRS228.AT2.gz");
    let (acc, dt) = read_at2(path);
    let n = ((6.0 / dt).round() as usize).min(acc.len());
    let acc: Vec<f64> = acc[..n].to_vec();
    let pga = acc.iter().fold(0.0f64, |a, &x| a.max(x.abs()));
    let (alpha, p) = (0.2f64, 1.5);
    let scale = 2.0 * G * alpha.tan() / pga;
    let exc = SampledMotion::new(acc.clone(), dt, scale).unwrap();
    let duration = exc.duration();
    let fo = FlexibleOscillator::new(FlexibleOscillatorParameters::new(alpha, p, 10.0 * p, 0.02)).unwrap();
    let sim = simulate(&Model::from(fo), &exc, &InitialState::at_rest(), &settings(), false);
    let ag = move |t: f64, tm: f64| {
        let k = (tm / dt).floor() as usize;
        if k + 1 >= acc.len() {
            return 0.0;
        }
        scale * (acc[k] + (acc[k + 1] - acc[k]) * (t - k as f64 * dt) / dt)
    };
    let o = Osc { b: fo.half_width(), h: fo.height(), w: 10.0 * p, xi_fc: 0.02, xi_up: 0.0, sigma: 0.0, clutched: false, adj: false, rest: 1e-5 * p * alpha };
    let refr = reference(o, &ag, duration, dt / 250.0);
    check("bare Rinaldi RRS228", &sim.response, &refr);
}
