//! [`TimoshenkoBeam`]: elastic shear-flexible (Timoshenko) 2-D beam-column with corotational
//! geometry (Crisfield 1991, §7.3; local stiffness as OpenSees `ElasticTimoshenkoBeam2d`).
//!
//! Local (basic) deformations from the global displacements `(u1, v1, θ1, u2, v2, θ2)`:
//! `u_l = L_n − L_0`, `θ̄_i = θ_i − (β − β_0)` where `β` is the chord angle; basic forces
//! `N = EA/L_0·u_l`, `[M1, M2] = EI/(L_0(1+Φ))·[[4+Φ, 2−Φ], [2−Φ, 4+Φ]]·[θ̄1, θ̄2]`,
//! `Φ = 12EI/(G A_v L_0²)`. Global resistance `f = Bᵀq` with `B = [b_N; e₃ − z; e₆ − z]`,
//! `b_N = (−c, −s, 0, c, s, 0)`, `z = (s, −c, 0, −s, c, 0)/L_n`; tangent
//! `K = BᵀDB + (N/L_n)·w wᵀ + ((M1+M2)/L_n)(b_N zᵀ + z b_Nᵀ)`, `w = L_n z`.

/// Corotational elastic Timoshenko beam-column (6 DOFs: u, v, θ at each end).
#[derive(Debug, Clone, PartialEq)]
pub struct TimoshenkoBeam {
    /// Global DOF numbers of (u1, v1, θ1, u2, v2, θ2); `None` = fixed.
    pub dofs: [Option<usize>; 6],
    dx0: f64,
    dy0: f64,
    l0: f64,
    axial: f64,
    k11: f64,
    k12: f64,
    /// Initial direction cosines dx0/L_0, dy0/L_0.
    c0: f64,
    s0: f64,
    // trial state (s/L_n and c/L_n cached for z)
    c: f64,
    s: f64,
    ln: f64,
    s_over_ln: f64,
    c_over_ln: f64,
    basic_deformation: [f64; 3],
    basic_force: [f64; 3],
}

impl TimoshenkoBeam {
    /// Beam between initial positions `(x1, y1)` and `(x2, y2)` (m), modulus `e` (kPa), area `a`
    /// (m²), inertia `i` (m⁴), shear modulus `g` (kPa), shear area `a_v` (m²).
    #[allow(clippy::too_many_arguments)]
    pub fn new(dofs: [Option<usize>; 6], start: (f64, f64), end: (f64, f64), e: f64, a: f64, i: f64, g: f64, a_v: f64) -> Self {
        let (dx0, dy0) = (end.0 - start.0, end.1 - start.1);
        let l0 = dx0.hypot(dy0);
        let phi = 12.0 * e * i / (g * a_v * l0 * l0);
        let f = e * i / (l0 * (1.0 + phi));
        let mut b = Self {
            dofs,
            dx0,
            dy0,
            l0,
            axial: e * a / l0,
            k11: f * (4.0 + phi),
            k12: f * (2.0 - phi),
            c0: dx0 / l0,
            s0: dy0 / l0,
            c: dx0 / l0,
            s: dy0 / l0,
            ln: l0,
            s_over_ln: 0.0,
            c_over_ln: 0.0,
            basic_deformation: [0.0; 3],
            basic_force: [0.0; 3],
        };
        b.set_trial(&[0.0; 6]);
        b
    }
    /// Initial length L_0.
    pub fn initial_length(&self) -> f64 {
        self.l0
    }
    /// Set the trial global displacements.
    ///
    /// The chord length is `√(dx² + dy²)` (no overflow at element magnitudes) and the chord
    /// rotation `β − β_0 = atan2(c_0 s − s_0 c, c_0 c + s_0 s)` is evaluated by
    /// [`Self::small_angle_atan2`] (a series for the small rotations of a wall storey, the
    /// library `atan2` otherwise).
    #[inline]
    pub fn set_trial(&mut self, u: &[f64; 6]) {
        let dx = self.dx0 + u[3] - u[0];
        let dy = self.dy0 + u[4] - u[1];
        let l2 = dx * dx + dy * dy;
        let ln = l2.sqrt();
        let inv = 1.0 / ln;
        let (c, s) = (dx * inv, dy * inv);
        let (c0, s0) = (self.c0, self.s0);
        let rot = Self::small_angle_atan2(c0 * s - s0 * c, c0 * c + s0 * s);
        let ul = (l2 - self.l0 * self.l0) / (ln + self.l0);
        let t1 = u[2] - rot;
        let t2 = u[5] - rot;
        self.c = c;
        self.s = s;
        self.ln = ln;
        self.s_over_ln = s * inv;
        self.c_over_ln = c * inv;
        self.basic_deformation = [ul, t1, t2];
        self.basic_force = [self.axial * ul, self.k11 * t1 + self.k12 * t2, self.k12 * t1 + self.k11 * t2];
    }
    /// `atan2(y, x)` to within 2 ulp of [`f64::atan2`]: for `x > 0` and `|y| ≤ x/10` (the chord
    /// rotations of a storey beam) by the odd Taylor series of `atan(t)`, `t = y/x`, through
    /// `t¹⁵` (truncation `< t¹⁷/17`, relative `< 10⁻¹⁶/17`), otherwise (and for NaN) by
    /// [`f64::atan2`]. A zero result is `+0` whatever the sign of `y`.
    #[inline]
    pub fn small_angle_atan2(y: f64, x: f64) -> f64 {
        if x > 0.0 && y.abs() <= 0.1 * x {
            let t = y / x;
            let t2 = t * t;
            let mut p = -1.0 / 15.0;
            p = p * t2 + 1.0 / 13.0;
            p = p * t2 - 1.0 / 11.0;
            p = p * t2 + 1.0 / 9.0;
            p = p * t2 - 1.0 / 7.0;
            p = p * t2 + 1.0 / 5.0;
            p = p * t2 - 1.0 / 3.0;
            t + t * (t2 * p)
        } else {
            y.atan2(x)
        }
    }
    /// Basic forces (N, M1, M2) of the trial state (N > 0 in tension, end moments counter-clockwise
    /// positive on the element).
    pub fn basic_force(&self) -> [f64; 3] {
        self.basic_force
    }
    /// Shear force (M1 + M2)/L_n of the trial state.
    pub fn shear(&self) -> f64 {
        (self.basic_force[1] + self.basic_force[2]) / self.ln
    }
    /// Strain energy ½ q·d of the trial state.
    pub fn strain_energy(&self) -> f64 {
        0.5 * (0..3).map(|k| self.basic_force[k] * self.basic_deformation[k]).sum::<f64>()
    }
    #[inline]
    fn vectors(&self) -> ([f64; 6], [f64; 6]) {
        let (c, s, zs, zc) = (self.c, self.s, self.s_over_ln, self.c_over_ln);
        ([-c, -s, 0.0, c, s, 0.0], [zs, -zc, 0.0, -zs, zc, 0.0])
    }
    /// Global resistance of the trial state.
    #[inline]
    pub fn resistance(&self) -> [f64; 6] {
        let (bn, z) = self.vectors();
        let [n, m1, m2] = self.basic_force;
        let mut f = [0.0; 6];
        for k in 0..6 {
            f[k] = n * bn[k] - (m1 + m2) * z[k];
        }
        f[2] += m1;
        f[5] += m2;
        f
    }
    /// Global tangent of the trial state.
    ///
    /// Every entry is the sum `EA/L_0·b_N,i b_N,j + k_11(b1_i b1_j + b2_i b2_j) + k_12(b1_i b2_j +
    /// b2_i b1_j) + N L_n z_i z_j + (M1+M2)/L_n·(b_N,i z_j + z_i b_N,j)` (`b1 = e₃ − z`,
    /// `b2 = e₆ − z`), evaluated only for the DOFs (u1, v1, θ1, θ2): the entries on (u2, v2)
    /// follow exactly by negation (`b_N`, `z`, `b1`, `b2` change sign from end 1 to end 2 on the
    /// translations, and rounding is symmetric).
    #[inline]
    pub fn tangent(&self) -> [[f64; 6]; 6] {
        let (bn, z) = self.vectors();
        let [n, m1, m2] = self.basic_force;
        let mut b1 = [0.0; 6];
        let mut b2 = [0.0; 6];
        for k in 0..6 {
            b1[k] = -z[k];
            b2[k] = -z[k];
        }
        b1[2] += 1.0;
        b2[5] += 1.0;
        let ln = self.ln;
        let msum = (m1 + m2) / ln;
        let entry = |i: usize, j: usize| {
            self.axial * bn[i] * bn[j]
                + self.k11 * (b1[i] * b1[j] + b2[i] * b2[j])
                + self.k12 * (b1[i] * b2[j] + b2[i] * b1[j])
                + n * ln * z[i] * z[j]
                + msum * (bn[i] * z[j] + z[i] * bn[j])
        };
        // independent DOFs (u1, v1, θ1, θ2) and, per global DOF, (independent index, sign)
        const IND: [usize; 4] = [0, 1, 2, 5];
        const MAP: [(usize, f64); 6] = [(0, 1.0), (1, 1.0), (2, 1.0), (0, -1.0), (1, -1.0), (3, 1.0)];
        let mut r = [[0.0; 4]; 4];
        for (a, &i) in IND.iter().enumerate() {
            for (b, &j) in IND.iter().enumerate() {
                r[a][b] = entry(i, j);
            }
        }
        let mut kt = [[0.0; 6]; 6];
        for (row, &(a, sa)) in kt.iter_mut().zip(&MAP) {
            for (x, &(b, sb)) in row.iter_mut().zip(&MAP) {
                let v = r[a][b];
                *x = if sa == sb { v } else { -v };
            }
        }
        kt
    }
    /// The product `tangent()·x` of the trial state's global tangent with `x`, without forming
    /// the matrix (about 35 flops; e.g. for the Rayleigh damping force `β K_beam v`). From the
    /// factored form `K = BᵀDB + (N/L_n)·w wᵀ + ((M1+M2)/L_n)(b_N zᵀ + z b_Nᵀ)`: with
    /// `a = b_N·x`, `ζ = z·x`, the basic forces `q = D·(a, x_θ1 − ζ, x_θ2 − ζ)`, the product is
    /// `(q_0 + m ζ)·b_N + (N L_n ζ + m a − q_1 − q_2)·z + q_1 e_θ1 + q_2 e_θ2`, `m = (M1+M2)/L_n`.
    /// Equal to `tangent()·x` up to round-off (not bit for bit: the sums are ordered differently).
    #[inline]
    pub fn tangent_product(&self, x: &[f64; 6]) -> [f64; 6] {
        let (c, s, zs, zc) = (self.c, self.s, self.s_over_ln, self.c_over_ln);
        let [n, m1, m2] = self.basic_force;
        let msum = (m1 + m2) / self.ln;
        let (du, dv) = (x[3] - x[0], x[4] - x[1]);
        let a = c * du + s * dv;
        let zeta = zc * dv - zs * du;
        let (b1, b2) = (x[2] - zeta, x[5] - zeta);
        let q0 = self.axial * a;
        let q1 = self.k11 * b1 + self.k12 * b2;
        let q2 = self.k12 * b1 + self.k11 * b2;
        let alpha = q0 + msum * zeta;
        let gamma = n * self.ln * zeta + msum * a - q1 - q2;
        let r0 = zs * gamma - c * alpha;
        let r1 = -(s * alpha + zc * gamma);
        [r0, r1, q1, -r0, -r1, q2]
    }
}
