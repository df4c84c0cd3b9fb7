//! [`FibreSection`]: the zero-length rocking interface between the foundation node and the wall
//! base node (thesis §6.2.2, §7.4; spec item 1).
//!
//! Kinematics (small rotations, as OpenSees `zeroLengthSection`): the gap closure of fibre `i` at
//! `y_i` from the centreline is `δ_i = (v_b + θ_b·y_i) − (v_f + θ_f·y_i)`; its force is
//! `F_i = A_i·σ(δ_i)` with the compression-only EPP gap law of modulus `E_par/L_e` (eq 7.14, 7.28)
//! and yield `−f_y,t` (eq 7.29 distributed by the Lobatto weights). Resistance on
//! `(v_f, θ_f, v_b, θ_b)`: `(−ΣF, −ΣF y, ΣF, ΣF y)`; tangent `Σ k_i b_i b_iᵀ`, `b_i = (−1, −y_i, 1, y_i)`.
//! The horizontal DOF is shared by the two nodes (shear key), so the section has no shear.

use crate::epp_material::{EppKind, EppMaterial, EppRegion};

/// Zero-length fibre section on the DOFs (v_f, θ_f, v_b, θ_b).
#[derive(Debug, Clone, PartialEq)]
pub struct FibreSection {
    /// Global DOFs of (v_f, θ_f, v_b, θ_b); `None` = fixed.
    pub dofs: [Option<usize>; 4],
    positions: Vec<f64>,
    areas: Vec<f64>,
    fibres: Vec<EppMaterial>,
    /// `(N, M, region signature)` of the trial state, computed by [`Self::set_trial`] in the same
    /// pass as the fibre strains (same operations and order as [`Self::section_forces`] and
    /// [`Self::region_signature`] compute them); `None` after anything else changed the fibres.
    cache: Option<(f64, f64, u64)>,
}

const SIGNATURE_SEED: u64 = 0xcbf2_9ce4_8422_2325;
const SIGNATURE_PRIME: u64 = 0x100_0000_01b3;

impl FibreSection {
    /// Section of fibres at `positions` (m, ascending) with `areas` (m²), modulus `modulus`
    /// (kN/m³ = stress per metre of closure) and yield stress `yield_stress` (kPa).
    pub fn new(dofs: [Option<usize>; 4], positions: Vec<f64>, areas: Vec<f64>, modulus: f64, yield_stress: f64) -> Self {
        let fibres = positions.iter().map(|_| EppMaterial::new(EppKind::CompressionGap, modulus, yield_stress)).collect();
        Self { dofs, positions, areas, fibres, cache: None }
    }
    /// Number of fibres.
    pub fn n_fibres(&self) -> usize {
        self.fibres.len()
    }
    /// Fibre positions from the centreline (m).
    pub fn positions(&self) -> &[f64] {
        &self.positions
    }
    /// Fibre materials.
    pub fn fibres(&self) -> &[EppMaterial] {
        &self.fibres
    }
    /// Mutable fibre materials (tests sample random committed states).
    pub fn fibres_mut(&mut self) -> &mut [EppMaterial] {
        self.cache = None;
        &mut self.fibres
    }
    /// Set the trial displacements (v_f, θ_f, v_b, θ_b).
    #[inline]
    pub fn set_trial(&mut self, u: &[f64; 4]) {
        let dv = u[2] - u[0];
        let dt = u[3] - u[1];
        let (mut n, mut m) = (0.0, 0.0);
        let mut h = SIGNATURE_SEED;
        for ((f, y), a) in self.fibres.iter_mut().zip(&self.positions).zip(&self.areas) {
            // every fibre is a compression-only gap (`Self::new`)
            let (stress, region) = f.set_trial_strain_compression_gap(dv + dt * y);
            let force = a * stress;
            n += force;
            m += force * y;
            h = (h ^ region as u64).wrapping_mul(SIGNATURE_PRIME);
        }
        self.cache = Some((n, m, h));
    }
    /// Axial force N (> 0 tension) and moment M (about the centreline) of the trial state.
    #[inline]
    pub fn section_forces(&self) -> (f64, f64) {
        if let Some((n, m, _)) = self.cache {
            return (n, m);
        }
        let (mut n, mut m) = (0.0, 0.0);
        for ((f, y), a) in self.fibres.iter().zip(&self.positions).zip(&self.areas) {
            let force = a * f.stress();
            n += force;
            m += force * y;
        }
        (n, m)
    }
    /// Resistance on (v_f, θ_f, v_b, θ_b).
    #[inline]
    pub fn resistance(&self) -> [f64; 4] {
        let (n, m) = self.section_forces();
        [-n, -m, n, m]
    }
    /// Tangent on (v_f, θ_f, v_b, θ_b).
    #[inline]
    pub fn tangent(&self) -> [[f64; 4]; 4] {
        let (mut s0, mut s1, mut s2) = (0.0, 0.0, 0.0);
        for ((f, y), a) in self.fibres.iter().zip(&self.positions).zip(&self.areas) {
            let k = a * f.trial().1;
            s0 += k;
            s1 += k * y;
            s2 += k * y * y;
        }
        [[s0, s1, -s0, -s1], [s1, s2, -s1, -s2], [-s0, -s1, s0, s1], [-s1, -s2, s1, s2]]
    }
    /// Stored elastic energy Σ A_i ½σ_i²/E of the trial state.
    pub fn strain_energy(&self) -> f64 {
        self.fibres.iter().zip(&self.areas).map(|(f, a)| a * f.elastic_energy_density()).sum()
    }
    /// Whether either extreme fibre is decompressed (positive gap beyond its plastic offset):
    /// the uplift criterion of spec item 6.
    pub fn edge_open(&self) -> bool {
        let first = self.fibres.first().map(|f| f.trial().2 == EppRegion::Free).unwrap_or(false);
        let last = self.fibres.last().map(|f| f.trial().2 == EppRegion::Free).unwrap_or(false);
        first || last
    }
    /// A signature of the fibres' regions (changes when any fibre changes branch).
    pub fn region_signature(&self) -> u64 {
        if let Some((_, _, h)) = self.cache {
            return h;
        }
        let mut h: u64 = SIGNATURE_SEED;
        for f in &self.fibres {
            h = (h ^ f.trial().2 as u64).wrapping_mul(SIGNATURE_PRIME);
        }
        h
    }
    /// Commit all fibres (a moved plastic offset re-evaluates a fibre's trial state, so the
    /// cached section forces are then dropped; they stay valid when no offset moved).
    pub fn commit(&mut self) {
        let mut moved = false;
        for f in &mut self.fibres {
            // every fibre is a compression-only gap (`Self::new`)
            moved |= f.commit_compression_gap();
        }
        if moved {
            self.cache = None;
        }
    }
    /// Whether any fibre has ever yielded (crushed).
    pub fn crushed(&self) -> bool {
        self.fibres.iter().any(|f| f.ever_yielded())
    }
}
