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
    #[inline]
    pub fn set_trial(&mut self, u: &[f64; 6]) {
        let dx = self.dx0 + u[3] - u[0];
        let dy = self.dy0 + u[4] - u[1];
        let ln = dx.hypot(dy);
        let (c, s) = (dx / ln, dy / ln);
        let (c0, s0) = (self.c0, self.s0);
        let rot = (c0 * s - s0 * c).atan2(c0 * c + s0 * s);
        let ul = (ln * ln - self.l0 * self.l0) / (ln + self.l0);
        let t1 = u[2] - rot;
        let t2 = u[5] - rot;
        self.c = c;
        self.s = s;
        self.ln = ln;
        self.s_over_ln = s / ln;
        self.c_over_ln = c / ln;
        self.basic_deformation = [ul, t1, t2];
        self.basic_force = [self.axial * ul, self.k11 * t1 + self.k12 * t2, self.k12 * t1 + self.k11 * t2];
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
    /// `K_t·x`: the global tangent of the trial state times `x`, without forming `K_t`
    /// (`K_t x = b_N·(EA/L_0·b_N·x + μ z·x) + z·(N L_n z·x + μ b_N·x − q_1 − q_2) + q_1 e₃ + q_2 e₆`,
    /// `μ = (M1+M2)/L_n`, `q = D_b·(x₃ − z·x, x₆ − z·x)`).
    #[inline]
    pub fn tangent_product(&self, x: &[f64; 6]) -> [f64; 6] {
        let (bn, z) = self.vectors();
        let [n, m1, m2] = self.basic_force;
        let msum = (m1 + m2) / self.ln;
        let mut pn = 0.0;
        let mut pz = 0.0;
        for k in 0..6 {
            pn += bn[k] * x[k];
            pz += z[k] * x[k];
        }
        let (p1, p2) = (x[2] - pz, x[5] - pz);
        let (q1, q2) = (self.k11 * p1 + self.k12 * p2, self.k12 * p1 + self.k11 * p2);
        let a = self.axial * pn + msum * pz;
        let b = n * self.ln * pz + msum * pn - q1 - q2;
        let mut out = [0.0; 6];
        for k in 0..6 {
            out[k] = bn[k] * a + z[k] * b;
        }
        out[2] += q1;
        out[5] += q2;
        out
    }
    /// Global tangent of the trial state.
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
        let mut kt = [[0.0; 6]; 6];
        for i in 0..6 {
            for j in 0..6 {
                kt[i][j] = self.axial * bn[i] * bn[j]
                    + self.k11 * (b1[i] * b1[j] + b2[i] * b2[j])
                    + self.k12 * (b1[i] * b2[j] + b2[i] * b1[j])
                    + n * ln * z[i] * z[j]
                    + msum * (bn[i] * z[j] + z[i] * bn[j]);
            }
        }
        kt
    }
}
