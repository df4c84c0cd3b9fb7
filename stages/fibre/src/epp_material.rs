//! [`EppMaterial`]: the uniaxial elastic–perfectly-plastic law shared by the base fibres
//! (compression-only with a gap at zero), the tendon (tension-only) and the dissipaters / fuses
//! (symmetric), with trial/committed state.
//!
//! The gap laws follow OpenSees `ElasticPPGap` with the `noDamage` flag (spec item 1: crushing
//! not permanent): a plastic offset `o` (zero-stress strain) moves with yielding, and is pulled
//! back towards the gap when the material unloads past it, never beyond the gap.

/// Which branch of the law a strain falls on (used to detect state changes).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EppRegion {
    /// Stress-free (open gap / slack tendon).
    Free,
    /// Elastic.
    Elastic,
    /// Yielded in tension (stress = +f_y).
    YieldTension,
    /// Yielded in compression (stress = −f_y).
    YieldCompression,
}

/// Kind of EPP law.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EppKind {
    /// Tension and compression, yield ±f_y (eq 7.23).
    Symmetric,
    /// Compression only, gap at zero, yield −f_y (timber fibres).
    CompressionGap,
    /// Tension only, gap at zero, yield +f_y (tendon).
    TensionGap,
}

/// Elastic–perfectly-plastic uniaxial material with trial and committed state.
#[derive(Debug, Clone, PartialEq)]
pub struct EppMaterial {
    kind: EppKind,
    modulus: f64,
    yield_stress: f64,
    committed_offset: f64,
    trial_strain: f64,
    ever_yielded: bool,
    /// `yield_stress / modulus`, and `evaluate(trial_strain)` cached (refreshed whenever the
    /// trial strain or the committed offset changes).
    yield_strain: f64,
    trial_state: (f64, f64, EppRegion),
}

impl EppMaterial {
    /// New material of modulus `modulus` (> 0) and yield stress magnitude `yield_stress` (> 0).
    pub fn new(kind: EppKind, modulus: f64, yield_stress: f64) -> Self {
        let mut m = Self { kind, modulus, yield_stress, committed_offset: 0.0, trial_strain: 0.0, ever_yielded: false, yield_strain: yield_stress / modulus, trial_state: (0.0, 0.0, EppRegion::Free) };
        m.trial_state = m.evaluate(0.0);
        m
    }
    /// Kind of law.
    pub fn kind(&self) -> EppKind {
        self.kind
    }
    /// Elastic modulus.
    pub fn modulus(&self) -> f64 {
        self.modulus
    }
    /// Yield stress magnitude.
    pub fn yield_stress(&self) -> f64 {
        self.yield_stress
    }
    /// Committed plastic offset (zero-stress strain).
    pub fn plastic_offset(&self) -> f64 {
        self.committed_offset
    }
    /// Whether the committed history has ever yielded.
    pub fn ever_yielded(&self) -> bool {
        self.ever_yielded
    }
    /// Trial strain.
    pub fn strain(&self) -> f64 {
        self.trial_strain
    }
    /// Set the trial strain.
    #[inline]
    pub fn set_trial_strain(&mut self, strain: f64) {
        self.trial_strain = strain;
        self.trial_state = self.evaluate(strain);
    }

    /// [`Self::set_trial_strain`] for a [`EppKind::CompressionGap`] material (the base fibres),
    /// without the dispatch on the kind; returns the trial stress.
    #[inline]
    pub(crate) fn set_trial_strain_compression_gap(&mut self, strain: f64) -> (f64, EppRegion) {
        debug_assert_eq!(self.kind, EppKind::CompressionGap);
        self.trial_strain = strain;
        let state = self.compression_gap_state(strain - self.committed_offset);
        self.trial_state = state;
        (state.0, state.2)
    }

    /// (stress, tangent, region) at `strain` given the committed offset.
    #[inline]
    pub fn evaluate(&self, strain: f64) -> (f64, f64, EppRegion) {
        let (k, fy, o) = (self.modulus, self.yield_stress, self.committed_offset);
        let d = strain - o;
        let ey = self.yield_strain;
        match self.kind {
            EppKind::Symmetric => {
                if d > ey {
                    (fy, 0.0, EppRegion::YieldTension)
                } else if d < -ey {
                    (-fy, 0.0, EppRegion::YieldCompression)
                } else {
                    (k * d, k, EppRegion::Elastic)
                }
            }
            EppKind::CompressionGap => self.compression_gap_state(d),
            EppKind::TensionGap => {
                if d < 0.0 {
                    (0.0, 0.0, EppRegion::Free)
                } else if d <= ey {
                    (k * d, k, EppRegion::Elastic)
                } else {
                    (fy, 0.0, EppRegion::YieldTension)
                }
            }
        }
    }
    /// The compression-only gap law at `d = ε − offset`: open (`d > 0`), elastic, or crushed.
    #[inline(always)]
    fn compression_gap_state(&self, d: f64) -> (f64, f64, EppRegion) {
        if d > 0.0 {
            (0.0, 0.0, EppRegion::Free)
        } else if d >= -self.yield_strain {
            (self.modulus * d, self.modulus, EppRegion::Elastic)
        } else {
            (-self.yield_stress, 0.0, EppRegion::YieldCompression)
        }
    }
    /// Trial (stress, tangent, region).
    #[inline]
    pub fn trial(&self) -> (f64, f64, EppRegion) {
        self.trial_state
    }
    /// Trial stress.
    #[inline]
    pub fn stress(&self) -> f64 {
        self.trial().0
    }
    /// Recoverable (elastic) energy density ½σ²/E of the trial state.
    pub fn elastic_energy_density(&self) -> f64 {
        let s = self.stress();
        0.5 * s * s / self.modulus
    }

    /// Commit the trial state (update the plastic offset). A trial state on the elastic branch
    /// leaves the offset where it is (the cached trial region is that of the trial strain and
    /// the committed offset), so it commits without any work.
    #[inline]
    pub fn commit(&mut self) {
        if self.trial_state.2 == EppRegion::Elastic {
            return;
        }
        self.commit_inelastic();
    }
    /// [`Self::commit`] for a [`EppKind::CompressionGap`] material (the base fibres); returns
    /// whether the plastic offset moved (and the trial state was re-evaluated). An open gap
    /// with the offset at the gap (`o = 0`, trial strain `> 0`) keeps its offset, `min(ε, 0) = 0`.
    #[inline]
    pub(crate) fn commit_compression_gap(&mut self) -> bool {
        debug_assert_eq!(self.kind, EppKind::CompressionGap);
        match self.trial_state.2 {
            EppRegion::Elastic => false,
            EppRegion::Free if self.committed_offset == 0.0 => {
                self.committed_offset = 0.0;
                false
            }
            _ => {
                let o = self.committed_offset;
                self.commit_inelastic();
                self.committed_offset != o
            }
        }
    }
    /// [`Self::commit`] of a trial state off the elastic branch.
    fn commit_inelastic(&mut self) {
        let e = self.trial_strain;
        let ey = self.yield_strain;
        let o = self.committed_offset;
        let d = e - o;
        match self.kind {
            EppKind::Symmetric => {
                if d > ey {
                    self.committed_offset = e - ey;
                    self.ever_yielded = true;
                } else if d < -ey {
                    self.committed_offset = e + ey;
                    self.ever_yielded = true;
                }
            }
            EppKind::CompressionGap => {
                if d < -ey {
                    self.committed_offset = e + ey;
                    self.ever_yielded = true;
                } else if d > 0.0 {
                    self.committed_offset = e.min(0.0);
                }
            }
            EppKind::TensionGap => {
                if d > ey {
                    self.committed_offset = e - ey;
                    self.ever_yielded = true;
                } else if d < 0.0 {
                    self.committed_offset = e.max(0.0);
                }
            }
        }
        if self.committed_offset != o {
            self.trial_state = self.evaluate(e);
        }
    }
    /// Set the committed plastic offset directly (used by tests to sample random states).
    pub fn set_plastic_offset(&mut self, offset: f64) {
        self.committed_offset = offset;
        self.trial_state = self.evaluate(self.trial_strain);
    }
}
