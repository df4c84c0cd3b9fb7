//! [`TendonTruss`]: the post-tensioning tendon, a corotational tension-only EPP truss with an
//! initial strain (OpenSees `corotTruss` + `InitStrainMaterial(ElasticPPGap)`, thesis §7.4,
//! spec item 3).
//!
//! With chord length `L_n`, unit vector `(c, s)` and `e = (−c, −s, c, s)`, the material strain is
//! `ε = (L_n − L_0)/L_0 + ε_0`, the force `N = A·σ(ε)` (tension-only EPP, E_pt, f_y,pt), the
//! resistance `N·e` and the tangent `(A E_t/L_0) e eᵀ + (N/L_n) w wᵀ`, `w = (s, −c, −s, c)`.

use crate::epp_material::{EppKind, EppMaterial};

/// Corotational tension-only tendon on (u1, v1, u2, v2).
#[derive(Debug, Clone, PartialEq)]
pub struct TendonTruss {
    /// Global DOFs of (u1, v1, u2, v2); `None` = fixed.
    pub dofs: [Option<usize>; 4],
    dx0: f64,
    dy0: f64,
    l0: f64,
    area: f64,
    initial_strain: f64,
    material: EppMaterial,
    c: f64,
    s: f64,
    ln: f64,
}

impl TendonTruss {
    /// Tendon between `start` and `end` (m), area `area` (m²), modulus `modulus` (kPa), yield
    /// stress `yield_stress` (kPa), initial strain `initial_strain`.
    pub fn new(dofs: [Option<usize>; 4], start: (f64, f64), end: (f64, f64), area: f64, modulus: f64, yield_stress: f64, initial_strain: f64) -> Self {
        let (dx0, dy0) = (end.0 - start.0, end.1 - start.1);
        let l0 = dx0.hypot(dy0);
        let mut t = Self {
            dofs,
            dx0,
            dy0,
            l0,
            area,
            initial_strain,
            material: EppMaterial::new(EppKind::TensionGap, modulus, yield_stress),
            c: dx0 / l0,
            s: dy0 / l0,
            ln: l0,
        };
        t.set_trial(&[0.0; 4]);
        t
    }
    /// Initial strain ε_0.
    pub fn initial_strain(&self) -> f64 {
        self.initial_strain
    }
    /// Set ε_0 (used by the elastic-shortening iteration).
    pub fn set_initial_strain(&mut self, eps0: f64) {
        self.initial_strain = eps0;
    }
    /// Unstressed (initial) length L_0.
    pub fn initial_length(&self) -> f64 {
        self.l0
    }
    /// Axial stiffness E·A/L_0.
    pub fn axial_stiffness(&self) -> f64 {
        self.material.modulus() * self.area / self.l0
    }
    /// The tendon material.
    pub fn material(&self) -> &EppMaterial {
        &self.material
    }
    /// Mutable material (tests sample random committed states).
    pub fn material_mut(&mut self) -> &mut EppMaterial {
        &mut self.material
    }
    /// Set the trial displacements.
    #[inline]
    pub fn set_trial(&mut self, u: &[f64; 4]) {
        let dx = self.dx0 + u[2] - u[0];
        let dy = self.dy0 + u[3] - u[1];
        let l2 = dx * dx + dy * dy;
        let ln = l2.sqrt();
        let inv = 1.0 / ln;
        self.c = dx * inv;
        self.s = dy * inv;
        self.ln = ln;
        let strain = (l2 - self.l0 * self.l0) / ((ln + self.l0) * self.l0) + self.initial_strain;
        self.material.set_trial_strain(strain);
    }
    /// Trial force N (kN, tension positive).
    #[inline]
    pub fn force(&self) -> f64 {
        self.area * self.material.stress()
    }
    /// Resistance N·e.
    #[inline]
    pub fn resistance(&self) -> [f64; 4] {
        let n = self.force();
        [-n * self.c, -n * self.s, n * self.c, n * self.s]
    }
    /// Tangent.
    #[inline]
    pub fn tangent(&self) -> [[f64; 4]; 4] {
        let (sig, et, _) = self.material.trial();
        let n = self.area * sig;
        let ka = self.area * et / self.l0;
        let kg = n / self.ln;
        let e = [-self.c, -self.s, self.c, self.s];
        let w = [self.s, -self.c, -self.s, self.c];
        let mut t = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                t[i][j] = ka * e[i] * e[j] + kg * w[i] * w[j];
            }
        }
        t
    }
    /// Stored elastic energy A·L_0·½σ²/E.
    pub fn strain_energy(&self) -> f64 {
        self.area * self.l0 * self.material.elastic_energy_density()
    }
    /// Commit.
    pub fn commit(&mut self) {
        self.material.commit();
    }
}
