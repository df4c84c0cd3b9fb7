//! # rockfrag-rocking — analytical rocking models with inerters
//!
//! Pure computation (no I/O) of the seismic rocking response of single-degree-of-freedom rocking
//! bodies equipped with inerters, after the PhD thesis *Seismic Control of Rocking Structures
//! Using Inerters* (2020; equation numbers below are the thesis'). It is the physics stage of the
//! `rockfrag` fragility pipeline: the CLI and sweep drivers build a [`Model`], an [`Excitation`]
//! and [`SolverSettings`], call [`simulate()`], and consume the serde-friendly [`Response`].
//!
//! ## Principal types
//! * Models: [`RigidBlock`] (Ch. 3), [`PostTensionedWall`] (Ch. 4) and [`FlexibleOscillator`]
//!   (Ch. 5, [`flexible`]), built from plain parameter structs ([`RigidBlockParameters`],
//!   [`PostTensionedWallParameters`], [`FlexibleOscillatorParameters`]) and validated on
//!   construction (`new(..) -> Result<_, RockingError>`; deserialisation re-validates through
//!   `#[serde(try_from = ..)]`). Wrapped in the [`Model`] enum.
//! * Excitations ([`excitation`]): [`SinePulse`], [`CosinePulse`], [`RickerWavelet`] (eq 4.8),
//!   [`Harmonic`], [`FreeVibration`], [`SampledMotion`] (piecewise-linear record).
//! * Solver ([`dopri5`], [`solver`]): Dormand–Prince 5(4) with dense output, breakpoint-aware
//!   stepping and event location on the dense output; [`SolveStatus`] and [`SolveStats`].
//! * Results ([`response`]): [`Response`] (peaks, flags, status) and optional [`History`].
//!
//! ## Governing equations
//! Rigid block of slenderness α (`slenderness`) and half-diagonal R, frequency parameter
//! `p = √(3g/(4R))` (`frequency_parameter`), inerter of apparent mass ratio σ = m_r/m
//! (`apparent_mass_ratio`), `φ = α·sgnθ − θ`:
//! * uplift from rest when `|ü_g| > g·tanα` (eq 3.1); the inerter carries no force before uplift,
//!   so it does not change the threshold (§3.3.1);
//! * rocking, eq 3.16–3.17: `θ̈ = −p_σ²(sin φ + (ü_g/g)cos φ)`, `p_σ² = 3g/(R(4 + 3σcos²φ))`;
//!   linearised eq 3.18–3.19: `θ̈ = −p_σ²(α sgnθ − θ + ü_g/g)`, `p_σ² = 3g/(R(4 + 3σ))`;
//! * clutched pair (eq 3.11): the inertance acts only while `ü/u̇ > 0` at the terminal, i.e. while
//!   `θ̇·θ̈ > 0` (the block speeds up); since `θ̈ = k·Q` with `k > 0` in both clutch states, the
//!   switches are the sign changes of `θ̇` and of the load `Q`, located as events;
//! * impact at θ = 0: the inerter's `r_σ` (eq 3.29, the default; Housner's `r = (1 − 3/2 sin²α)²`,
//!   eq 3.4, when σ = 0), Housner's r whatever σ, or a given r; inerter force per unit mass `F_r/m = σRθ̈cosφ` (eq 3.13).
//!
//! Post-tensioned wall (§4.2–4.4): seismic/gravity mass ratio `m_ratio`, `p_w = √(g/(R m_ratio))`
//! (eq 4.4), tendon `EA/W`, prestress `P0/W`, σ = m_r/m_sis: uplift at
//! `|ü_g| > (P0/W + 1)·g·tanα/m_ratio` (eq 4.21); rocking eq 4.27–4.28 (linearised 4.29–4.30);
//! restoring moment eq 4.13 and base shear `V_b = M_r(θ)/R` (eq 4.31); inerter force
//! `F_r = m_r R θ̈ cosφ` (eq 4.25 read with θ̈, spec note); a given restitution r.
//!
//! Flexible rocking oscillator (§5.2–5.3, [`flexible`]): mass `m` at height `H` on a column of
//! natural frequency `ω_n` (`natural_frequency`), rigid base of half-width `B`, `tan α = B/H`,
//! `R₀ = √(B² + H²) = g/p²` with `p = √(g/R₀)` (`frequency_parameter`, eq 5.60), damping ratio
//! `ξ_fc` in full contact and `ξ_up` uplifted (§5.2.3; default 0), horizontal grounded inerter
//! `σ = m_r/m` on the mass. State `(θ, θ̇, u, u̇)` (the solver's N = 4); θ = base rotation, u =
//! column deformation (eq 5.1 links them to the thesis' Lagrangian `R, β`).
//! * full contact, eq 5.3: `(1 + σ_e)ü + 2ξ_fc ω_n u̇ + ω_n² u = −ü_g`;
//! * uplift about side `s` (eq 5.4–5.5): `s·u > s·u_cr`, `u_cr = s(gB − 2sHξω_n u̇)/(ω_n²H + g)`,
//!   required **both** with `ξ = ξ_fc` (the full-contact base moment of eq 5.4 exceeds the
//!   restoring moment) **and** with `ξ = ξ_up` (the rocking equations then give `sθ̈ > 0`: at
//!   `θ = θ̇ = 0` they reduce to `θ̈(u − sB)² = g(u − sB) + H(2ξ_up ω_n u̇ + ω_n²u)`, which is eq 5.5
//!   with ξ_up). With ξ_up < ξ_fc eq 5.5 alone would start rocking phases that fall straight back
//!   (spec note). The criterion does not involve σ, as the thesis notes. Tangential threshold
//!   crossings are caught by also locating the extrema of the criterion;
//! * rocking, eq 5.31–5.32, derived here directly in `(θ, u)` from the Lagrangian of eq 5.7–5.16
//!   (the thesis' intermediate eq 5.19 and 5.26 contain slips, spec note; the final 5.31–5.32 are
//!   reproduced — the test suite integrates 5.31–5.32 in `(R, β)` independently and agrees to
//!   ~1e-7). With `a = u − sB`, `X = sB + a cosθ + H sinθ`, `Y = −a sinθ + H cosθ`:
//!   `T = ½m(u̇² + 2Hu̇θ̇ + (a² + H²)θ̇²) + ½m_r Ẋ²`, `V = mgY + ½ku²`, `D = ½cu̇²`,
//!   `Q_q = −m ü_g ∂X/∂q`, giving per unit mass
//!   `Hü + (a²+H²)θ̈ + 2au̇θ̇ + σ_e Y Ẍ − g(a cosθ + H sinθ) = −ü_g Y` and
//!   `ü + Hθ̈ − aθ̇² + σ_e cosθ Ẍ + 2ξ_up ω_n u̇ + ω_n²u − g sinθ = −ü_g cosθ`, with
//!   `Ẍ = ü cosθ + θ̈Y − 2u̇θ̇ sinθ − θ̇²(a cosθ + H sinθ)` (the inerter's centripetal terms are
//!   **kept**, as in eq 5.31–5.32, so the energy of eq 5.61 is conserved between impacts);
//! * clutched pair (eq 5.43): engaged while `Ẋ·Ẍ > 0`; since `Ẍ_engaged = Ẍ_free/(1 + m_r J M⁻¹ Jᵀ)`
//!   has the sign of `Ẍ_free`, the switches are the sign changes of `Ẋ` and `Ẍ`, located as events
//!   (also in full contact, where `Ẋ = u̇`);
//! * impact at `θ = 0` ([`FlexibleImpactModel`]): VVEL (default, eq 5.55–5.58) `θ̇₂ = 0`,
//!   `u̇₂ = u̇₁ + Hθ̇₁` then full contact; adapted ADJ (eq 5.44–5.54) by moment of momentum about
//!   the new pivot, fictitious full contact `u̇₂ = u̇₁ + Hθ̇₁ − θ̇₁(B² − u²)/((1 + σ_e)H)` or
//!   fictitious rocking `θ̇₂ = θ̇₁((1 + σ_e)H² − B² + u²)/((u + sB)² + (1 + σ_e)H²)` with `u̇₂ = u̇₁`
//!   (the phase of lower kinetic energy; eq 5.54 if that energy exceeds the pre-impact one). No
//!   restitution coefficient enters either model (the loss follows from the impact kinematics).
//!   The ADJ expressions are re-derived in `(θ, u)`; they equal eq 5.48 and 5.51–5.52 as printed
//!   (the reference test integrates with the printed `(R, β)` forms and agrees).
//! * outputs: `peak_deformation_m = max|u|`; `peak_drift = max|X|/H` with the exact `X` of eq 5.2
//!   (`≈ (u + Hθ)/H`, the `x/H` of Fig 5.6); `peak_abs_acceleration_g = max|Ẍ + ü_g|/g` (horizontal
//!   absolute acceleration of the mass); `peak_inerter_force = max|σ_e Ẍ|` per unit mass; peak θ̈
//!   over rocking phases only. Rigid limit (`ω_n/p → ∞`): a point-mass block (`RigidBlock` with
//!   `R = 3R₀/4`) with VVEL restitution `θ̇₂/θ̇₁ = cos²α`; the peak rotation converges as `(p/ω_n)²`.
//!
//! ## Conventions chosen (where the thesis is silent or ambiguous)
//! * **Restitution convention**: a *given* r is read through [`RestitutionConvention`]:
//!   `EnergyRatio` (default, eq 3.3: `θ̇₂ = √r·θ̇₁`) or `VelocityRatio` (`θ̇₂ = r·θ̇₁`). Housner's eq 3.4
//!   and eq 3.29 are energy ratios derived from angular momentum, so they always give
//!   `θ̇₂ = (1 − 3/2 sin²α + ¾σcos²α)/(1 + ¾σcos²α)·θ̇₁` (0.955 for α = 10°, as quoted in Fig 3.8).
//! * **Restitution of the block**: `r_σ` of eq 3.29 by default (Housner's eq 3.4 when bare).
//! * **Clutched pair at impact**: `r_σ` with the device's σ at every impact, as eq 3.29 (it makes
//!   no distinction by clutch state); the alternative "r_σ only if engaged just before impact,
//!   Housner's r otherwise" is [`BlockRestitution::InerterCorrectedIfEngaged`].
//! * **Overturning**: `|θ| >= π/2` ([`OVERTURNING_ROTATION`]).
//! * **Simultaneous events**: every event whose crossing lies within the location tolerance of the
//!   earliest one is applied at that instant before integration resumes, in every model, in the
//!   order overturning (ends the run), clutch switches (one toggle per switch event; the flexible
//!   model takes the sign of `Ẋ·Ẍ` on the post side), then the uplift or impact (after which the
//!   clutch is re-evaluated). With ξ_up = 0 the flexible model's uplift-rate event `∝ u̇` always
//!   coincides with the clutch event `Ẋ = u̇`; handling only the first of them lost clutch
//!   switches and made clutched results depend on rtol.
//! * **At rest**: after an impact the body is set to rest when `|θ̇₂| < 10⁻⁵·p·α` or when two
//!   impacts are closer than `10⁻⁹/p` (see [`simulate`](mod@simulate)); it re-uplifts when `|a_g|`
//!   exceeds the threshold again.
//! * **Centripetal term** of the inerter acceleration neglected, as in the thesis (eq 3.12, 4.25);
//!   consequently the nonlinear single-inerter equation does not conserve the energy including
//!   the flywheel exactly (the linearised one does).
//! * **Linearised thresholds**: the linearised equations use `g·α` (block) and
//!   `(P0/W + 1)·g·α/m_ratio` (wall), the values at which they themselves predict uplift.
//! * **Pulses** start at t = 0 (sine: `a·sin ω_g t`, cosine: `a·cos ω_g t`, one cycle); the
//!   Ricker wavelet is centred at a user time (default `1.5 T_g`). Positive `ü_g` rocks towards
//!   θ < 0. Excitations are right-continuous; the integrator never steps across a breakpoint, and
//!   for sampled records it clamps every step to the sample grid.
//! * **Peak angular acceleration** excludes the impulsive velocity jump at impact (thesis §3.3.3);
//!   the Dirac-delta impact forces of eq 3.30–3.31 are not implemented.
//! * **Units**: SI; rotations in rad; inerter force per unit mass (m/s²); wall base shear per W.
//! * **Flexible model, marginal uplifts**: an uplift whose rocking phase has zero length, or that
//!   ends in an impact with `|θ̇₁| < 10⁻⁵·p·α`, restarts full contact with the uplift criterion
//!   offset by twice its current (rounding-level) value, so it cannot chatter endlessly; more than
//!   64 events at one instant end the run with [`SolveStatus::StepSizeUnderflow`]. The flexible
//!   model has no "at rest" state (the column keeps vibrating in full contact). Overturning is
//!   `|θ| >= π/2` as for the rigid models. The initial column state is
//!   [`InitialState::with_deformation`].
//!
//! ## Not implemented
//! Dirac-delta impacts (eq 3.30–3.31); a linearised flexible formulation; a restitution factor on
//! top of the flexible impact models; base shear of the flexible model (`peak_base_shear` is
//! `None`).
//!
//! ## References
//! * G. W. Housner (1963), "The behavior of inverted pendulum structures during earthquakes",
//!   Bull. Seismol. Soc. Am. 53(2).
//! * N. Makris & G. Kampas (2016), "Seismic protection of structures with supplemental rotational
//!   inertia", J. Eng. Mech. 142(11).
//! * E. G. Dimitrakopoulos & M. J. DeJong (2012), "Revisiting the rocking block: closed-form
//!   solutions and similarity laws", Proc. R. Soc. A 468.
//! * M. F. Vassiliou & N. Makris (2015), "Dynamics of the vertically restrained rocking column",
//!   J. Eng. Mech. 141(12).
//! * R. Thiers-Moggia & C. Málaga-Chuquitaype (2019–2020), papers on rocking structures with
//!   inerters (Earthquake Eng. Struct. Dyn.; Eng. Struct.) cited in the thesis.
//! * J. R. Dormand & P. J. Prince (1980); E. Hairer, S. P. Nørsett & G. Wanner, *Solving ODEs I*.
#![deny(missing_docs)]

/// `#[serde(try_from = "Raw")]` support for a validated type: a plain `Raw` struct with the same
/// fields and a `TryFrom<Raw>` that calls the validating constructor with them, in order.
macro_rules! validated_serde {
    ($ty:ident, $raw:ident { $($field:ident: $t:ty),* }, $ctor:expr) => {
        #[derive(serde::Deserialize)]
        struct $raw { $($field: $t),* }
        impl TryFrom<$raw> for $ty {
            type Error = crate::error::RockingError;
            fn try_from(raw: $raw) -> Result<Self, Self::Error> {
                let $raw { $($field),* } = raw;
                $ctor($($field),*)
            }
        }
    };
}

pub mod block;
pub mod dopri5;
mod error;
pub mod excitation;
pub mod flexible;
pub mod model;
pub mod response;
mod roots;
pub mod simulate;
pub mod solver;
pub mod wall;

pub use block::{inerter_restitution, BlockRestitution, RigidBlock, RigidBlockParameters};
pub use dopri5::DormandPrince5;
pub use error::RockingError;
pub use flexible::{FlexibleImpactModel, FlexibleOscillator, FlexibleOscillatorParameters};
pub use excitation::{CosinePulse, Excitation, FreeVibration, Harmonic, RickerWavelet, SampledMotion, SinePulse};
pub use model::{Formulation, InerterConfiguration, InitialState, Model, RestitutionConvention, GRAVITY, OVERTURNING_ROTATION};
pub use response::{EventKind, EventRecord, History, Response, Simulation};
pub use simulate::simulate;
pub use solver::{SolveStats, SolveStatus, SolverSettings};
pub use wall::{PostTensionedWall, PostTensionedWallParameters};
pub mod sweep; pub use sweep::{evaluate, evaluate_grid, excitation_for, PulseKind, SweepGrid, SweepPoint, SweepResult, SweepSettings};
