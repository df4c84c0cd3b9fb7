//! [`Inerter`]: a grounded inerter (thesis §6.2.3, eq 6.6–6.7) on a structural DOF, optionally
//! through an EPP fuse (Table 7.9) and optionally clutched (eq 6.8), spec item 7.
//!
//! The inerter is a mass `m_r` on a terminal coordinate measured relative to the ground: its
//! force is `F_R = m_r·ẍ_t` (relative acceleration), and it is *not* loaded by the ground
//! acceleration (a grounded device reacts on the ground). Without a fuse the terminal is the
//! structural DOF itself (`x_t = u_1`: `m_r` is added to the relative mass matrix only). With a
//! fuse the terminal is an extra DOF linked to the structure by the fuse spring `δ = u_1 − x_t`.
//!
//! Clutch: after each converged step the inerter is engaged iff `ü_1·u̇_1 ≥ 0` (floor-1
//! relative kinematics, Listing 6.1). While disengaged the terminal carries no force (no mass
//! on the rigid DOF; with a fuse, the terminal is held during the step and the fuse is frozen).
//! With a fuse, after every step taken disengaged — including the one after which the clutch
//! re-engages — and at every release, the transient solver puts the terminal at zero fuse force
//! moving with floor 1 (`x_t = u_1 − δ_p`, `ẋ_t = u̇_1`, `ẍ_t = ü_1` or, as an option, 0: see
//! `TerminalReset`), so every
//! engagement starts with the fuse unstressed and the terminal at floor 1's velocity.

use crate::epp_spring::EppSpring;

/// Grounded inerter, optionally fused and clutched.
#[derive(Debug, Clone, PartialEq)]
pub struct Inerter {
    /// Structural DOF the device acts on (floor-1 horizontal).
    pub structure_dof: usize,
    /// Terminal DOF and fuse, if the connection is not rigid.
    pub fuse: Option<(usize, EppSpring)>,
    /// m_r (t).
    pub inertance: f64,
    /// Clutched (eq 6.8).
    pub clutched: bool,
    /// Current engagement (always true when not clutched).
    pub engaged: bool,
    trial_acceleration: f64,
}

impl Inerter {
    /// New inerter.
    pub fn new(structure_dof: usize, fuse: Option<(usize, EppSpring)>, inertance: f64, clutched: bool) -> Self {
        Self { structure_dof, fuse, inertance, clutched, engaged: true, trial_acceleration: 0.0 }
    }
    /// DOF carrying the inertance (the terminal, or the structural DOF when rigid).
    pub fn mass_dof(&self) -> usize {
        self.fuse.as_ref().map(|(t, _)| *t).unwrap_or(self.structure_dof)
    }
    /// Mass the device adds on [`Self::mass_dof`] now (m_r if engaged, else 0).
    pub fn active_mass(&self) -> f64 {
        if self.engaged {
            self.inertance
        } else {
            0.0
        }
    }
    /// Set the trial (relative) acceleration of the terminal.
    pub fn set_trial_acceleration(&mut self, a: f64) {
        self.trial_acceleration = a;
    }
    /// Inertial resistance `m_r·ẍ_t` of the terminal (0 if disengaged).
    pub fn resistance(&self) -> f64 {
        self.active_mass() * self.trial_acceleration
    }
    /// Tangent of the resistance with respect to the terminal acceleration (the inertance).
    pub fn tangent(&self) -> f64 {
        self.active_mass()
    }
    /// Clutch rule (eq 6.8): engaged iff `a·v ≥ 0`; always engaged when not clutched.
    pub fn clutch_rule(&self, velocity: f64, acceleration: f64) -> bool {
        !self.clutched || acceleration * velocity >= 0.0
    }
}
