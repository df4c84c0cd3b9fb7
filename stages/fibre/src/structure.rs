//! [`Structure`]: a small generic assembly of the crate's elements on a fixed DOF numbering —
//! lumped masses, static loads, element lists — with resistance/tangent assembly, the static
//! Newton solver and the (massless-DOF-condensed) eigen-analysis. [`crate::FibreWall`] builds one
//! for a wall; tests build small ones (e.g. a linear SDOF with an inerter) directly.

use nalgebra::{DMatrix, DVector, SymmetricEigen};

use crate::dense_lu::DenseLu;
use crate::epp_spring::EppSpring;
use crate::error::FibreError;
use crate::fibre_section::FibreSection;
use crate::inerter::Inerter;
use crate::soil::SoilSprings;
use crate::tendon_truss::TendonTruss;
use crate::timoshenko_beam::TimoshenkoBeam;

/// A structural model in relative coordinates: `M ü + C u̇ + F_int(u) = P − M_g ι ü_g`.
#[derive(Debug, Clone)]
pub struct Structure {
    /// Number of free DOFs.
    pub n_dof: usize,
    /// Lumped structural masses per DOF (t); the Rayleigh α·M term uses these.
    pub mass: Vec<f64>,
    /// Ground-loaded masses `M_g ι` per DOF (t): the effective load is `−ground_mass·ü_g`.
    pub ground_mass: Vec<f64>,
    /// Constant nodal loads (gravity), kN.
    pub static_load: Vec<f64>,
    /// DOFs with horizontal (lateral) meaning, for modal classification.
    pub horizontal: Vec<bool>,
    /// Beam-columns (the only elements carrying the Rayleigh β·K term).
    pub beams: Vec<TimoshenkoBeam>,
    /// Zero-length fibre sections (rocking interfaces).
    pub sections: Vec<FibreSection>,
    /// Zero-length EPP springs (dissipaters).
    pub springs: Vec<EppSpring>,
    /// Tendons.
    pub tendons: Vec<TendonTruss>,
    /// Soil springs and dashpots.
    pub soils: Vec<SoilSprings>,
    /// Inerters.
    pub inerters: Vec<Inerter>,
    /// Rayleigh coefficients (α, β): `C = α M + β K_beams` while in full contact.
    pub rayleigh: (f64, f64),
    /// Committed displacements.
    pub u: Vec<f64>,
}

#[inline]
fn gather<const N: usize>(dofs: &[Option<usize>; N], u: &[f64]) -> [f64; N] {
    let mut out = [0.0; N];
    for (o, d) in out.iter_mut().zip(dofs) {
        if let Some(i) = d {
            *o = u[*i];
        }
    }
    out
}

#[inline]
fn scatter_vec<const N: usize>(dofs: &[Option<usize>; N], fe: &[f64; N], f: &mut [f64], scale: f64) {
    for (d, v) in dofs.iter().zip(fe) {
        if let Some(i) = d {
            f[*i] += scale * v;
        }
    }
}

#[inline]
fn scatter_mat<const N: usize>(dofs: &[Option<usize>; N], ke: &[[f64; N]; N], k: &mut DMatrix<f64>, scale: f64) {
    // column-major storage: entry (i, j) at j·nrows + i (the same additions as `k[(i, j)] +=`)
    let rows = k.nrows();
    let ks = k.as_mut_slice();
    for (a, da) in dofs.iter().enumerate() {
        if let Some(i) = *da {
            for (b, db) in dofs.iter().enumerate() {
                if let Some(j) = *db {
                    ks[j * rows + i] += scale * ke[a][b];
                }
            }
        }
    }
}

/// Every element's DOF numbers with the fixed ones (`None`) mapped to a padding slot `n_dof`, for
/// [`Structure::evaluate_padded`]: vectors of `n_dof + 1` entries whose last one is 0 in the
/// displacements and a scratch sum in the forces, so that gathers and scatters need no branch.
/// Built from a structure and valid while its element lists and DOF numbers stay as they were
/// (a transient run builds one at its start; crate-internal, so nothing else can change them).
#[derive(Debug, Clone)]
pub(crate) struct DofIndex {
    n_dof: usize,
    beams: Vec<[usize; 6]>,
    sections: Vec<[usize; 4]>,
    springs: Vec<[usize; 4]>,
    tendons: Vec<[usize; 4]>,
    soils: Vec<[usize; 3]>,
    fuses: Vec<Option<[usize; 4]>>,
}

fn padded<const N: usize>(dofs: &[Option<usize>; N], pad: usize) -> [usize; N] {
    let mut out = [pad; N];
    for (o, d) in out.iter_mut().zip(dofs) {
        if let Some(i) = d {
            *o = *i;
        }
    }
    out
}

impl DofIndex {
    /// The padded DOF numbers of every element of `s`.
    pub(crate) fn new(s: &Structure) -> Self {
        let n = s.n_dof;
        Self {
            n_dof: n,
            beams: s.beams.iter().map(|b| padded(&b.dofs, n)).collect(),
            sections: s.sections.iter().map(|e| padded(&e.dofs, n)).collect(),
            springs: s.springs.iter().map(|e| padded(&e.dofs, n)).collect(),
            tendons: s.tendons.iter().map(|e| padded(&e.dofs, n)).collect(),
            soils: s.soils.iter().map(|e| padded(&e.dofs, n)).collect(),
            fuses: s.inerters.iter().map(|ine| ine.fuse.as_ref().map(|(_, f)| padded(&f.dofs, n))).collect(),
        }
    }
    /// The padded DOF numbers of the beam-columns.
    pub(crate) fn beams(&self) -> &[[usize; 6]] {
        &self.beams
    }
}

#[inline]
fn gather_padded<const N: usize>(index: &[usize; N], u: &[f64]) -> [f64; N] {
    let mut out = [0.0; N];
    for (o, &i) in out.iter_mut().zip(index) {
        *o = u[i];
    }
    out
}

#[inline]
fn scatter_padded<const N: usize>(index: &[usize; N], fe: &[f64; N], f: &mut [f64]) {
    for (&i, v) in index.iter().zip(fe) {
        f[i] += v;
    }
}

/// Modal analysis results: periods (s, longest first), mode shapes over all DOFs (massless DOFs
/// recovered from the static condensation, each normalised to unit generalised mass), and each
/// mode's fraction of generalised mass on horizontal DOFs.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalAnalysis {
    /// Periods (s), longest first.
    pub periods: Vec<f64>,
    /// Mode shapes (one vector per mode, over all DOFs).
    pub mode_shapes: Vec<Vec<f64>>,
    /// Fraction of each mode's generalised mass that sits on horizontal DOFs (lateral modes > ½).
    pub horizontal_mass_fraction: Vec<f64>,
}

impl ModalAnalysis {
    /// Indices of the lateral modes (horizontal mass fraction > ½), longest period first.
    pub fn lateral_modes(&self) -> Vec<usize> {
        (0..self.periods.len()).filter(|&i| self.horizontal_mass_fraction[i] > 0.5).collect()
    }
}

impl Structure {
    /// An empty structure with `n_dof` DOFs.
    pub fn new(n_dof: usize) -> Self {
        Self {
            n_dof,
            mass: vec![0.0; n_dof],
            ground_mass: vec![0.0; n_dof],
            static_load: vec![0.0; n_dof],
            horizontal: vec![false; n_dof],
            beams: Vec::new(),
            sections: Vec::new(),
            springs: Vec::new(),
            tendons: Vec::new(),
            soils: Vec::new(),
            inerters: Vec::new(),
            rayleigh: (0.0, 0.0),
            u: vec![0.0; n_dof],
        }
    }

    /// Total mass on each DOF now (structural + engaged inerters).
    pub fn total_mass(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.mass);
        for ine in &self.inerters {
            out[ine.mass_dof()] += ine.active_mass();
        }
    }

    /// Set every element's trial state from `u`, assemble the internal force into `f` and, if
    /// given, the tangent into `k` (both overwritten). Disengaged fuses carry no force.
    pub fn evaluate(&mut self, u: &[f64], f: &mut [f64], mut k: Option<&mut DMatrix<f64>>) {
        f.iter_mut().for_each(|x| *x = 0.0);
        if let Some(k) = k.as_deref_mut() {
            k.as_mut_slice().fill(0.0);
        }
        for b in &mut self.beams {
            b.set_trial(&gather(&b.dofs, u));
            scatter_vec(&b.dofs, &b.resistance(), f, 1.0);
            if let Some(k) = k.as_deref_mut() {
                scatter_mat(&b.dofs, &b.tangent(), k, 1.0);
            }
        }
        for s in &mut self.sections {
            s.set_trial(&gather(&s.dofs, u));
            scatter_vec(&s.dofs, &s.resistance(), f, 1.0);
            if let Some(k) = k.as_deref_mut() {
                scatter_mat(&s.dofs, &s.tangent(), k, 1.0);
            }
        }
        for s in &mut self.springs {
            s.set_trial(&gather(&s.dofs, u));
            scatter_vec(&s.dofs, &s.resistance(), f, 1.0);
            if let Some(k) = k.as_deref_mut() {
                scatter_mat(&s.dofs, &s.tangent(), k, 1.0);
            }
        }
        for t in &mut self.tendons {
            t.set_trial(&gather(&t.dofs, u));
            scatter_vec(&t.dofs, &t.resistance(), f, 1.0);
            if let Some(k) = k.as_deref_mut() {
                scatter_mat(&t.dofs, &t.tangent(), k, 1.0);
            }
        }
        for s in &mut self.soils {
            s.set_trial(&gather(&s.dofs, u));
            scatter_vec(&s.dofs, &s.resistance(), f, 1.0);
            if let Some(k) = k.as_deref_mut() {
                scatter_mat(&s.dofs, &s.tangent(), k, 1.0);
            }
        }
        for ine in &mut self.inerters {
            let engaged = ine.engaged;
            if let Some((_, fuse)) = ine.fuse.as_mut() {
                fuse.set_trial(&gather(&fuse.dofs, u));
                if engaged {
                    scatter_vec(&fuse.dofs, &fuse.resistance(), f, 1.0);
                    if let Some(k) = k.as_deref_mut() {
                        scatter_mat(&fuse.dofs, &fuse.tangent(), k, 1.0);
                    }
                }
            }
        }
    }

    /// [`Self::evaluate`] without the tangent, on padded vectors (`u` and `f` of `n_dof + 1`
    /// entries, `u[n_dof] = 0`; `f[n_dof]` receives the fixed DOFs' terms and means nothing):
    /// the same trial states and the same sums in the same order as [`Self::evaluate`], so `f`
    /// is bitwise the same. `index` must be [`DofIndex::new`] of this structure.
    pub(crate) fn evaluate_padded(&mut self, index: &DofIndex, u: &[f64], f: &mut [f64]) {
        debug_assert!(index.n_dof == self.n_dof && index.beams.len() == self.beams.len() && index.fuses.len() == self.inerters.len());
        f.iter_mut().for_each(|x| *x = 0.0);
        for (b, i) in self.beams.iter_mut().zip(&index.beams) {
            b.set_trial(&gather_padded(i, u));
            scatter_padded(i, &b.resistance(), f);
        }
        for (e, i) in self.sections.iter_mut().zip(&index.sections) {
            e.set_trial(&gather_padded(i, u));
            scatter_padded(i, &e.resistance(), f);
        }
        for (e, i) in self.springs.iter_mut().zip(&index.springs) {
            e.set_trial(&gather_padded(i, u));
            scatter_padded(i, &e.resistance(), f);
        }
        for (e, i) in self.tendons.iter_mut().zip(&index.tendons) {
            e.set_trial(&gather_padded(i, u));
            scatter_padded(i, &e.resistance(), f);
        }
        for (e, i) in self.soils.iter_mut().zip(&index.soils) {
            e.set_trial(&gather_padded(i, u));
            scatter_padded(i, &e.resistance(), f);
        }
        for (ine, i) in self.inerters.iter_mut().zip(&index.fuses) {
            let engaged = ine.engaged;
            if let (Some((_, fuse)), Some(i)) = (ine.fuse.as_mut(), i) {
                fuse.set_trial(&gather_padded(i, u));
                if engaged {
                    scatter_padded(i, &fuse.resistance(), f);
                }
            }
        }
    }

    /// Assemble the tangent of the elements' current trial states into `k` (overwritten): the
    /// tangent [`Self::evaluate`] assembles, without setting the trial state again.
    pub fn assemble_tangent(&self, k: &mut DMatrix<f64>) {
        k.as_mut_slice().fill(0.0);
        for b in &self.beams {
            scatter_mat(&b.dofs, &b.tangent(), k, 1.0);
        }
        for s in &self.sections {
            scatter_mat(&s.dofs, &s.tangent(), k, 1.0);
        }
        for s in &self.springs {
            scatter_mat(&s.dofs, &s.tangent(), k, 1.0);
        }
        for t in &self.tendons {
            scatter_mat(&t.dofs, &t.tangent(), k, 1.0);
        }
        for s in &self.soils {
            scatter_mat(&s.dofs, &s.tangent(), k, 1.0);
        }
        for ine in &self.inerters {
            if let Some((_, fuse)) = ine.fuse.as_ref() {
                if ine.engaged {
                    scatter_mat(&fuse.dofs, &fuse.tangent(), k, 1.0);
                }
            }
        }
    }

    /// Damping matrix now (overwritten into `c`): soil dashpots always, plus — if
    /// `rayleigh_active` — `α·M` on the structural masses and `β·K` of the beam-columns at their
    /// current (trial) state.
    pub fn damping_matrix(&self, rayleigh_active: bool, c: &mut DMatrix<f64>) {
        c.fill(0.0);
        for s in &self.soils {
            scatter_mat(&s.dofs, &s.damping_matrix(), c, 1.0);
        }
        if rayleigh_active {
            let (alpha, beta) = self.rayleigh;
            if alpha != 0.0 {
                for i in 0..self.n_dof {
                    c[(i, i)] += alpha * self.mass[i];
                }
            }
            if beta != 0.0 {
                for b in &self.beams {
                    scatter_mat(&b.dofs, &b.tangent(), c, beta);
                }
            }
        }
    }

    /// Commit all element states (and record `u` as committed).
    pub fn commit(&mut self, u: &[f64]) {
        self.u.copy_from_slice(u);
        for s in &mut self.sections {
            s.commit();
        }
        for s in &mut self.springs {
            s.commit();
        }
        for t in &mut self.tendons {
            t.commit();
        }
        for ine in &mut self.inerters {
            if let Some((_, fuse)) = ine.fuse.as_mut() {
                if ine.engaged {
                    fuse.commit();
                }
            }
        }
    }

    /// A signature of all material branches (changes when any fibre, spring, tendon or fuse
    /// changes branch): the transient solver refactorises its tangent when it changes.
    pub fn region_signature(&self) -> u64 {
        self.signature(true)
    }

    /// [`Self::region_signature`] of every element but the fibre sections (whose branch changes
    /// the transient solver applies to its factors as a rank-2 update).
    pub fn region_signature_without_sections(&self) -> u64 {
        self.signature(false)
    }

    fn signature(&self, sections: bool) -> u64 {
        let mut h: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut mix = |x: u64| h = (h ^ x).wrapping_mul(0x100_0000_01b3);
        if sections {
            for s in &self.sections {
                mix(s.region_signature());
            }
        }
        for s in &self.springs {
            mix(s.material().trial().2 as u64);
        }
        for t in &self.tendons {
            mix(t.material().trial().2 as u64);
        }
        for ine in &self.inerters {
            mix(ine.engaged as u64);
            if let Some((_, fuse)) = &ine.fuse {
                mix(fuse.material().trial().2 as u64);
            }
        }
        h
    }

    /// Whether any rocking interface has an open edge (trial state), spec item 6.
    pub fn uplifted(&self) -> bool {
        self.sections.iter().any(|s| s.edge_open())
    }

    /// Stored elastic energy of all elements in their trial state, minus the work potential of
    /// the static loads at `u` (`−P·u`).
    pub fn potential_energy(&self, u: &[f64]) -> f64 {
        let mut e: f64 = self.beams.iter().map(|b| b.strain_energy()).sum();
        e += self.sections.iter().map(|s| s.strain_energy()).sum::<f64>();
        e += self.springs.iter().map(|s| s.strain_energy()).sum::<f64>();
        e += self.tendons.iter().map(|t| t.strain_energy()).sum::<f64>();
        e += self.soils.iter().map(|s| s.strain_energy()).sum::<f64>();
        for ine in &self.inerters {
            if let Some((_, fuse)) = &ine.fuse {
                if ine.engaged {
                    e += fuse.strain_energy();
                }
            }
        }
        e - self.static_load.iter().zip(u).map(|(p, x)| p * x).sum::<f64>()
    }

    /// Static Newton solution of `F_int(u) = λ·P_static + extra` from the committed state in
    /// `n_steps` equal load increments of λ (0 → 1); commits the result.
    pub fn solve_static(&mut self, n_steps: usize, tolerance: f64, max_iterations: usize) -> Result<(), FibreError> {
        let n = self.n_dof;
        let mut u = self.u.clone();
        let mut f = vec![0.0; n];
        let mut k = DMatrix::zeros(n, n);
        let mut lu = DenseLu::new(n);
        let mut r = vec![0.0; n];
        let p = self.static_load.clone();
        for step in 1..=n_steps.max(1) {
            let lambda = step as f64 / n_steps.max(1) as f64;
            let mut converged = false;
            let mut norm = f64::INFINITY;
            for _ in 0..max_iterations {
                self.evaluate(&u, &mut f, Some(&mut k));
                norm = 0.0;
                for i in 0..n {
                    r[i] = lambda * p[i] - f[i];
                    norm = norm.max(r[i].abs());
                }
                if norm <= tolerance {
                    converged = true;
                    break;
                }
                lu.factor(&k).map_err(|(row, pivot)| FibreError::Singular { what: "static tangent".into(), row, pivot })?;
                lu.solve(&mut r);
                for i in 0..n {
                    u[i] += r[i];
                }
            }
            if !converged {
                return Err(FibreError::StaticNotConverged { stage: format!("gravity+prestress load step {step}"), iterations: max_iterations, residual: norm });
            }
        }
        self.evaluate(&u, &mut f, None);
        self.commit(&u);
        Ok(())
    }

    /// Tangent stiffness at the committed state.
    pub fn committed_tangent(&mut self) -> DMatrix<f64> {
        let n = self.n_dof;
        let mut f = vec![0.0; n];
        let mut k = DMatrix::zeros(n, n);
        let u = self.u.clone();
        self.evaluate(&u, &mut f, Some(&mut k));
        k
    }

    /// Eigen-analysis of the structure linearised at the committed state, with the structural
    /// masses plus `extra_mass` per DOF; DOFs without mass are condensed statically
    /// (`K_c = K_mm − K_mo K_oo⁻¹ K_om`).
    pub fn modal_analysis(&mut self, extra_mass: Option<&[f64]>) -> Result<ModalAnalysis, FibreError> {
        let n = self.n_dof;
        let k_full = self.committed_tangent();
        let k_full = (&k_full + k_full.transpose()) * 0.5;
        let mass: Vec<f64> = (0..n).map(|i| self.mass[i] + extra_mass.map(|e| e[i]).unwrap_or(0.0)).collect();
        let m_idx: Vec<usize> = (0..n).filter(|&i| mass[i] > 0.0).collect();
        let o_idx: Vec<usize> = (0..n).filter(|&i| mass[i] <= 0.0).collect();
        let (nm, no) = (m_idx.len(), o_idx.len());
        let kmm = DMatrix::from_fn(nm, nm, |i, j| k_full[(m_idx[i], m_idx[j])]);
        let kmo = DMatrix::from_fn(nm, no, |i, j| k_full[(m_idx[i], o_idx[j])]);
        let koo = DMatrix::from_fn(no, no, |i, j| k_full[(o_idx[i], o_idx[j])]);
        // T = −K_oo⁻¹ K_om (no × nm)
        let t = if no > 0 {
            let lu = koo.lu();
            lu.solve(&(-kmo.transpose())).ok_or_else(|| FibreError::Singular { what: "massless-DOF condensation".into(), row: 0, pivot: 0.0 })?
        } else {
            DMatrix::zeros(0, nm)
        };
        let kc = &kmm + &kmo * &t;
        let inv_sqrt: Vec<f64> = m_idx.iter().map(|&i| 1.0 / mass[i].sqrt()).collect();
        let a = DMatrix::from_fn(nm, nm, |i, j| 0.5 * (kc[(i, j)] + kc[(j, i)]) * inv_sqrt[i] * inv_sqrt[j]);
        let eig = SymmetricEigen::new(a);
        let mut order: Vec<usize> = (0..nm).collect();
        order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
        let mut periods = Vec::with_capacity(nm);
        let mut shapes = Vec::with_capacity(nm);
        let mut fractions = Vec::with_capacity(nm);
        for &c in &order {
            let w2 = eig.eigenvalues[c];
            periods.push(if w2 > 0.0 { 2.0 * std::f64::consts::PI / w2.sqrt() } else { f64::INFINITY });
            let phi_m = DVector::from_fn(nm, |i, _| eig.eigenvectors[(i, c)] * inv_sqrt[i]);
            let phi_o = &t * &phi_m;
            let mut full = vec![0.0; n];
            for (k, &i) in m_idx.iter().enumerate() {
                full[i] = phi_m[k];
            }
            for (k, &i) in o_idx.iter().enumerate() {
                full[i] = phi_o[k];
            }
            let total: f64 = m_idx.iter().map(|&i| mass[i] * full[i] * full[i]).sum();
            let horiz: f64 = m_idx.iter().filter(|&&i| self.horizontal[i]).map(|&i| mass[i] * full[i] * full[i]).sum();
            fractions.push(if total > 0.0 { horiz / total } else { 0.0 });
            shapes.push(full);
        }
        Ok(ModalAnalysis { periods, mode_shapes: shapes, horizontal_mass_fraction: fractions })
    }
}
