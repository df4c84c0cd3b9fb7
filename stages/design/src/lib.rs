//! Seismic design of post-tensioned CLT rocking walls with inerters (thesis Ch. 7, §7.2–7.8).
//!
//! Pure computation, no I/O: a [`BuildingSpec`] (TOML, validated) goes in, a [`WallDesign`]
//! with every design table, the fibre-model archetype TOML and plain [`DesignTable`]s comes out.
//!
//! # Procedure ([`design`])
//! 1. **Loads** (§7.2, Table 7.1): W_i = (G_k + φ ψ_2 Q_k) A_trib per floor (EN 1998-1 §3.4.2,
//!    §4.2.4), gravity load per wall P_i = W_i/4 (1/16 of a floor), masses m_i = W_i/g.
//! 2. **Spectrum** ([`spectrum`]): EN 1998-1 §3.2.2.2 Type 1/2, ground A–E, S_e(T, ξ) with the
//!    damping correction R_ξ = (0.07/(0.02 + ξ))^½ of thesis eq 7.12 (selectable: EN 1998-1
//!    eq 3.6 η = (0.10/(0.05 + ξ))^½ ≥ 0.55), S_De = S_e (T/2π)².
//! 3. **Displacement profile** (eq 7.7–7.8): δ_i = (1 − k_el) h_i/h_n + k_el·3/2 (h_i/h_n)² (1 − h_i/(3h_n)),
//!    Δ_i = θ_d h_n δ_i, with k_el = 0.1 + 0.6/μ iterated.
//! 4. **Substitute structure** (eq 7.1–7.3): Δ_d, m_e, H_e.
//! 5. **Damping** (eq 7.11–7.12): ξ_eq = ξ_el + κ ξ_J with ξ_el = 0.02 and Jacobsen's ratio of the
//!    idealised flag loop of the section, ξ_J = (2/π)(M_s/M_d)(1 − 1/μ). The thesis corrects ξ_J
//!    with the factors of its Fig 7.3 (Priestley et al. 2007 Fig 3.12), not given numerically;
//!    this crate uses κ = 0.186/0.35 ≈ 0.531 ([`ddbd::FLAG_AREA_CORRECTION`]): the ratio of the
//!    time-history-calibrated coefficient of the flag-shape design equation, Priestley et al.
//!    (2007) eq 3.17d, ξ = 0.05 + 0.186 (μ−1)/(πμ) for β = 0.35, to the Jacobsen coefficient β of
//!    the same loop. A spec may set another κ or prescribe ξ_eq.
//! 6. **Effective period** (§7.3.5): T_e from the ξ-reduced displacement spectrum, or eq 7.24
//!    T_e = Δ_d/Δ_D,ξ · T_D when Δ_d exceeds the corner displacement (the 9-storey wall).
//! 7. **Forces** (eq 7.4–7.6): K_e = 4π² m_e/T_e², V_b = K_e Δ_d, F_i ∝ m_i Δ_i,
//!    M_d = Σ F_i h_i (+ optional C Σ W_i Δ_i P-Δ term, off by default).
//! 8. **Section** ([`section`], eq 7.13–7.27, Fig 7.6): at θ_imp = (1 − k_el) θ_d, iterate the
//!    neutral axis c to vertical equilibrium (timber EPP stress block with ε_c = θc/L_e,
//!    L_e = 65 (l_w/c − 1) mm; tendon T = T_0 + E A θ(l_w/2 − c)/l_ub; dissipaters EPP with 2Δ_a
//!    slip), sizing A_s and T_pt,0 so that M_s = M_d/(1+λ) and M_pt + M_w = λ M_s; cables: given or
//!    least count with T ≤ 0.9 f_y A; bars: smallest standard diameter; checks ε_c ≤ 2ε_y,
//!    T ≤ 0.9 f_y A, (T_0 + N)/A_w ≤ 0.4 f_y,t, ε_s ≤ 5 %.
//! 9. **Yield and ductility** (eq 7.9): θ_y at first yield of the tension dissipater (section
//!    analysis), plus the footing rotation θ_f = M(θ_y)/K_r on the soil (eq 6.3); Δ_w,e the
//!    elastic flexural + shear deflection at H_e of the wall (Timoshenko cantilever) under the
//!    eq 7.6 forces scaled to the section moment M(θ_y); Δ_y = (θ_y + θ_f) H_e + Δ_w,e,
//!    μ = Δ_d/Δ_y; steps 3–9 repeat to a fixed point ([`DesignConvergence`], a status; cycling
//!    automatic cable counts / fuse lengths are frozen at the larger choice). μ ≤ 2/3 (k_el ≥ 1,
//!    no base rotation left) is [`DesignError::Infeasible`], naming the driving inputs.
//! 10. **Inerters** ([`inerter`]): φ = R_1/R_2 from equal frequency parameters (eq 7.30–7.34),
//!     φ_el = φ(1 − k_el) + k_el (eq 7.36); ball-screw devices (eq 7.37–7.43; m_r per device =
//!     σ Σm/2 for the pair); fuse bars f_y A ≥ E_d = γ_I E_k (Table 7.9); EC5 plate connection
//!     for V_d,γ = γ_ov f_y A_fuse (eq 7.44–7.49).
//! 11. **Record selection** ([`selection`], §7.5): k unscaled records whose mean spectrum
//!     (the thesis: spectral displacement at 2 %) matches a target (the 2 %-damped S_De) by
//!     relative MSE; exhaustive when C(n, k) is small, else multi-start pairwise-swap search,
//!     with a continuous-relaxation lower bound so the optimality gap is reported.
//!
//! # Principal types
//! [`ElasticSpectrum`], [`SubstituteStructure`], [`RockingSection`] / [`SectionState`],
//! [`BallScrewInerter`], [`ScrewConnectionSpec`], [`select_records`], [`BuildingSpec`],
//! [`WallDesign`] (fields per thesis table: `sdof` 7.2, `forces` 7.3, `wall` 7.5,
//! `dissipaters` 7.6, `predimension` 7.7, `devices` 7.8, `fuses` 7.9, `connections` 7.11),
//! and [`rockfrag_fibre::WallArchetype`]: the design emits the fibre model's own archetype type
//! ([`WallDesign::archetype`], validated by the fibre crate; [`WallDesign::archetype_toml`] is
//! its TOML), so there is no second copy of the archetype schema to drift.
//!
//! # Readings of the thesis (stated, not tuned)
//! * Δ_w,e of eq 7.9 is what the text defines — the wall's elastic deformation at H_e at the
//!   instant the dissipaters activate — computed from the wall's E I_w, G A_v and the design force
//!   distribution at first yield ([`ddbd::WallDeformation::Cantilever`]). Eq 7.10 as printed is
//!   dimensionally a rotation; × H_e it gives about a third of that deformation (3.5 vs ≈ 11 mm
//!   at the roof, 3 storeys) and μ ≈ 6–7 (selectable: `eq_7_10_times_he`). With the cantilever
//!   reading and the footing rotation the designed walls' yield roof drift is within 4 % of their
//!   fibre-model pushover (tests/test_design_yield_drift_fibre.rs), and μ ≈ 4.3/4.1/4.3 (thesis
//!   Table 7.7 k_el ⇒ 4.3/3.75/3.75; the 6/9-storey gap is the damping, next item).
//! * Table 7.2 ξ_eq rests on Fig 7.3 correction factors not given numerically (and not one
//!   μ-dependent factor: tests/test_building_thesis_tables.rs, item 2); κ = 0.531 gives
//!   0.124/0.122/0.124 vs 0.13/0.11/0.11.
//! * Table 7.3 M_d ≠ V_b H_e; Table 7.8 m_r is per device; the fuse, bar, device-geometry and
//!   screw-row choices of Tables 7.5–7.11 are designer's inputs in `buildings/*.toml`; E_k of
//!   Table 7.9 comes from response-history analyses (Fig 7.27) and is an input.
//!
//! # References
//! * M. J. N. Priestley, G. M. Calvi, M. J. Kowalsky (2007), *Displacement-Based Seismic Design of
//!   Structures*, IUSS Press, Pavia.
//! * S. Pampanin, D. Marriott, A. Palermo (2010), *PRESSS Design Handbook*, NZ Concrete Society.
//! * M. P. Newcombe (2011), *Seismic design of post-tensioned timber frame and wall buildings*,
//!   PhD thesis, Univ. of Canterbury; F. Sarti (2015), PhD thesis, Univ. of Canterbury.
//! * T. J. Sullivan et al. (2012), *A Model Code for the Displacement-Based Seismic Design of
//!   Structures*, IUSS Press (eq 7.24).
//! * EN 1998-1:2004 Eurocode 8 §3.2.2; EN 1995-1-1:2004 Eurocode 5 §8.2.3, §8.3, §8.7.
//! * L. S. Jacobsen (1930), "Steady forced vibration as influenced by damping", Trans. ASME.
//! * S. Nakamura et al. (2014), ball-screw-and-gear inerters (thesis ref. [96]).
#![deny(missing_docs)]

pub mod building;
pub mod ddbd;
mod error;
pub mod inerter;
pub mod section;
pub mod selection;
pub mod spectrum;

pub use building::{design, BuildingSpec, ColumnValues, DesignColumn, DesignConvergence, DesignTable, WallDesign};

/// Version of the design computation: bumped when the same building gives different numbers
/// (2: eq 7.9 cantilever wall deformation + footing rotation, issue 10), for cache keys of
/// stages that use [`design`].
pub const DESIGN_VERSION: u32 = 2;
pub use ddbd::{substitute_structure, SubstituteStructure};
pub use error::DesignError;
pub use inerter::{BallScrewInerter, ScrewConnectionSpec};
pub use section::{RockingSection, SectionState};
pub use selection::{select_records, Selection, SelectionSearch, SelectionSettings};
pub use spectrum::{DampingCorrection, ElasticSpectrum, GroundType, SpectrumType};
