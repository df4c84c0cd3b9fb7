//! Independent fixed-step reference integrator for the tests: classical RK4 with a tiny constant
//! step, events (uplift, impact, clutch switch, overturning) located by bisection on the step
//! fraction (re-integrating a shortened RK4 step). Equations are re-typed from the thesis
//! (eq 3.16–3.17, 3.29 / eq 4.27–4.28) rather than taken from the crate.
#![allow(dead_code)]

pub const G: f64 = 9.80665;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Clutch {
    Always,
    Clutched,
}

#[derive(Clone, Copy, Debug)]
pub enum RefModel {
    /// Nonlinear block: alpha, R, sigma, clutch, velocity factor at impact (engaged, disengaged).
    Block { alpha: f64, r: f64, sigma: f64, clutch: Clutch, e_engaged: f64, e_free: f64 },
    /// Nonlinear PT wall: alpha, R, m_ratio, EA/W, P0/W, sigma, velocity factor.
    Wall { alpha: f64, r: f64, m: f64, ea: f64, p0: f64, sigma: f64, e: f64 },
}

impl RefModel {
    fn threshold(&self) -> f64 {
        match *self {
            RefModel::Block { alpha, .. } => G * alpha.tan(),
            RefModel::Wall { alpha, m, p0, .. } => (p0 + 1.0) * G * alpha.tan() / m,
        }
    }
    fn p_alpha(&self) -> (f64, f64) {
        match *self {
            RefModel::Block { alpha, r, .. } => ((3.0 * G / (4.0 * r)).sqrt(), alpha),
            RefModel::Wall { alpha, r, m, .. } => ((G / (r * m)).sqrt(), alpha),
        }
    }
    /// Q such that theta'' = k * Q.
    fn q(&self, th: f64, ag: f64, s: f64) -> f64 {
        match *self {
            RefModel::Block { alpha, .. } => {
                let phi = alpha * s - th;
                -(phi.sin() + ag / G * phi.cos())
            }
            RefModel::Wall { alpha, m, ea, p0, .. } => {
                let phi = alpha * s - th;
                -(phi.sin() + m * ag / G * phi.cos() + alpha.sin() * (ea * alpha.tan() * th.sin() + s * p0 * ((1.0 + th.cos()) / 2.0).sqrt()))
            }
        }
    }
    fn k(&self, th: f64, s: f64, engaged: bool) -> f64 {
        match *self {
            RefModel::Block { alpha, r, sigma, .. } => {
                let se = if engaged { sigma } else { 0.0 };
                let c = (alpha * s - th).cos();
                3.0 * G / (r * (4.0 + 3.0 * se * c * c))
            }
            RefModel::Wall { alpha, r, m, sigma, .. } => {
                let se = if engaged { sigma } else { 0.0 };
                let c = (alpha * s - th).cos();
                G / (m * r * (1.0 + se * c * c))
            }
        }
    }
    fn clutched(&self) -> bool {
        matches!(self, RefModel::Block { clutch: Clutch::Clutched, sigma, .. } if *sigma > 0.0)
    }
    fn e(&self, engaged: bool) -> f64 {
        match *self {
            RefModel::Block { e_engaged, e_free, .. } => if engaged { e_engaged } else { e_free },
            RefModel::Wall { e, .. } => e,
        }
    }
}

#[derive(Debug, Clone)]
pub struct RefResult {
    /// (time, kind): 0 impact, 1 overturn, 2 clutch switch, 3 uplift.
    pub events: Vec<(f64, u8)>,
    pub peak_rotation: f64,
    pub peak_acceleration: f64,
    pub overturned: bool,
    pub impacts: usize,
    pub uplifted: bool,
}

/// `ag(t, t_mid)`: ground acceleration at t, using the smooth piece that contains `t_mid`.
pub fn reference(model: RefModel, ag: &dyn Fn(f64, f64) -> f64, duration: f64, h: f64) -> RefResult {
    let (p, alpha) = model.p_alpha();
    let thr = model.threshold();
    let mut res = RefResult { events: Vec::new(), peak_rotation: 0.0, peak_acceleration: 0.0, overturned: false, impacts: 0, uplifted: false };
    let mut t = 0.0;
    let mut y = [0.0f64, 0.0];
    let mut rocking = false;
    let mut s = 1.0;
    let mut engaged = true;
    let n = (duration / h).round() as usize;
    let mut i = 0usize;
    let acc = |t: f64, tm: f64, y: &[f64; 2], s: f64, en: bool| model.k(y[0], s, en) * model.q(y[0], ag(t, tm), s);
    let rk4 = |t0: f64, y0: [f64; 2], dt: f64, tm: f64, s: f64, en: bool| -> [f64; 2] {
        let f = |tt: f64, yy: [f64; 2]| [yy[1], acc(tt, tm, &yy, s, en)];
        let k1 = f(t0, y0);
        let k2 = f(t0 + dt / 2.0, [y0[0] + dt / 2.0 * k1[0], y0[1] + dt / 2.0 * k1[1]]);
        let k3 = f(t0 + dt / 2.0, [y0[0] + dt / 2.0 * k2[0], y0[1] + dt / 2.0 * k2[1]]);
        let k4 = f(t0 + dt, [y0[0] + dt * k3[0], y0[1] + dt * k3[1]]);
        [y0[0] + dt / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]), y0[1] + dt / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])]
    };
    // Bisection helper: smallest fraction tau in (0, dt] such that pred(state at t0 + tau) holds.
    let bisect = |t0: f64, y0: [f64; 2], dt: f64, tm: f64, s: f64, en: bool, pred: &dyn Fn(f64, [f64; 2]) -> bool| -> (f64, [f64; 2]) {
        let (mut lo, mut hi) = (0.0, dt);
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if pred(t0 + mid, rk4(t0, y0, mid, tm, s, en)) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        (t0 + hi, rk4(t0, y0, hi, tm, s, en))
    };
    while i < n {
        let t_next = (i + 1) as f64 * h;
        let tm = 0.5 * (t + t_next);
        let dt = t_next - t;
        if !rocking {
            let a_end = ag(t_next, tm);
            if a_end.abs() > thr {
                // locate threshold crossing by bisection on t
                let (mut lo, mut hi) = (t, t_next);
                for _ in 0..80 {
                    let mid = 0.5 * (lo + hi);
                    if ag(mid, tm).abs() > thr { hi = mid } else { lo = mid }
                }
                t = hi;
                res.events.push((t, 3));
                s = -ag(hi, tm).signum();
                rocking = true;
                res.uplifted = true;
                engaged = true;
                y = [0.0, 0.0];
                continue; // the rest of this grid interval is integrated below
            }
            t = t_next;
            i += 1;
            continue;
        }
        let yn = rk4(t, y, dt, tm, s, engaged);
        // events in priority of time
        let impact = s * yn[0] <= 0.0;
        let over = s * yn[0] >= std::f64::consts::FRAC_PI_2;
        let prod0 = y[1] * model.q(y[0], ag(t, tm), s);
        let prod1 = yn[1] * model.q(yn[0], ag(t_next - 1e-300, tm), s);
        // A mismatch between the clutch state and the sign of θ̇·Q at the step end means a switch
        // happened in the step (including at its very start, when the forcing jumped there).
        let _ = prod0;
        let clutch = model.clutched() && ((engaged && prod1 < 0.0) || (!engaged && prod1 > 0.0));
        if impact || over || clutch {
            let mut cands: Vec<(f64, [f64; 2], u8)> = Vec::new();
            if impact {
                let (te, ye) = bisect(t, y, dt, tm, s, engaged, &|_, yy| s * yy[0] <= 0.0);
                cands.push((te, ye, 0));
            }
            if over {
                let (te, ye) = bisect(t, y, dt, tm, s, engaged, &|_, yy| s * yy[0] >= std::f64::consts::FRAC_PI_2);
                cands.push((te, ye, 1));
            }
            if clutch {
                let want_pos = !engaged;
                let (te, ye) = bisect(t, y, dt, tm, s, engaged, &|tt, yy| {
                    let pr = yy[1] * model.q(yy[0], ag(tt, tm), s);
                    if want_pos { pr > 0.0 } else { pr < 0.0 }
                });
                cands.push((te, ye, 2));
            }
            cands.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
            let (te, ye, kind) = cands[0];
            // peaks up to the event (pre-jump)
            res.peak_rotation = res.peak_rotation.max(ye[0].abs());
            res.peak_acceleration = res.peak_acceleration.max(acc(te, tm, &ye, s, engaged).abs());
            t = te;
            res.events.push((t, kind));
            match kind {
                0 => {
                    res.impacts += 1;
                    let v2 = model.e(engaged) * ye[1];
                    y = [0.0, v2];
                    if v2.abs() < 1e-5 * p * alpha {
                        rocking = false;
                        y = [0.0, 0.0];
                    } else {
                        s = v2.signum();
                        let q = model.q(0.0, ag(t, tm), s);
                        engaged = !model.clutched() || v2 * q > 0.0;
                        res.peak_acceleration = res.peak_acceleration.max(acc(t, tm, &y, s, engaged).abs());
                    }
                }
                1 => {
                    res.overturned = true;
                    res.peak_rotation = std::f64::consts::FRAC_PI_2;
                    return res;
                }
                _ => {
                    y = ye;
                    engaged = !engaged;
                    res.peak_acceleration = res.peak_acceleration.max(acc(t, tm, &y, s, engaged).abs());
                }
            }
            continue;
        }
        y = yn;
        t = t_next;
        i += 1;
        res.peak_rotation = res.peak_rotation.max(y[0].abs());
        res.peak_acceleration = res.peak_acceleration.max(acc(t, tm, &y, s, engaged).abs());
        // also the right limit at the start of the next grid interval
        if i < n {
            let tm2 = t + 0.5 * h;
            res.peak_acceleration = res.peak_acceleration.max(acc(t, tm2, &y, s, engaged).abs());
        }
    }
    res
}

/// Reads a PEER AT2 record (gzip): returns (accelerations in m/s², dt).
pub fn read_at2(path: &str) -> (Vec<f64>, f64) {
    use std::io::Read;
    let f = std::fs::File::open(path).expect("open record");
    let mut text = String::new();
    flate2::read::GzDecoder::new(f).read_to_string(&mut text).expect("gunzip");
    let mut lines = text.lines();
    for _ in 0..3 {
        lines.next();
    }
    let header = lines.next().expect("header");
    let up = header.to_uppercase();
    let npts: usize = up.split("NPTS=").nth(1).unwrap().split(',').next().unwrap().trim().parse().unwrap();
    let dt: f64 = up.split("DT=").nth(1).unwrap().split_whitespace().next().unwrap().parse().unwrap();
    let acc: Vec<f64> = lines.flat_map(|l| l.split_whitespace().map(|v| v.parse::<f64>().unwrap() * G).collect::<Vec<_>>()).collect();
    assert_eq!(acc.len(), npts);
    (acc, dt)
}

pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}
