//! Flexible rocking oscillator with an optional grounded inerter (thesis §5.2–5.3, eq 5.1–5.58).
//!
//! A lumped mass `m` at height `H` on an elastic column (lateral stiffness `k`, viscous damping
//! `c`) standing on a rigid base of half-width `B` that may uplift about either corner
//! (Fig 5.2); `R₀ = √(B² + H²)`, `tan α = B/H`, frequency parameter `p = √(g/R₀)` (eq 5.60).
//! A horizontal grounded inerter of apparent mass `m_r = σm` acts on the mass (point C).
//!
//! Coordinates: base rotation θ (positive = tilting about the corner `x = +B`, i.e. the mass moves
//! towards `+x`; `s = sgn θ` is the pivot side) and lateral column deformation `u` (in the base
//! frame, positive towards `+x`). With `a = u − sB` (body-frame abscissa of the mass from the
//! pivot), `c = cos θ`, `S = sin θ`, the mass is at `X = sB + a c + H S`, `Y = −a S + H c`
//! relative to the moving ground, `R² = a² + H²` (`R`, `β` of eq 5.1 are its polar coordinates).
//! `X` is the relative horizontal displacement of eq 5.2.
//!
//! The state vector for the integrator is `(θ, θ̇, u, u̇)` (N = 4).

use serde::{Deserialize, Serialize};

use crate::dopri5::{DenseStep, DormandPrince5, SegmentEnd};
use crate::solver::sign;
use crate::error::{in_range, positive, RockingError};
use crate::excitation::Excitation;
use crate::model::{InerterConfiguration, InitialState, SdofRocking, GRAVITY, OVERTURNING_ROTATION};
use crate::response::{EventKind, EventRecord, History, Response, Simulation};
use crate::roots::{golden_max, locate_crossing};
use crate::solver::{EventDirection, HybridSystem, SolveStats, SolveStatus, SolverSettings};

/// Impact model of the flexible oscillator at `θ = 0` (thesis §5.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum FlexibleImpactModel {
    /// Vertical Velocity Energy Loss (eq 5.55–5.58, the thesis' choice): the vertical velocity of
    /// the mass is lost, its horizontal velocity `Ẋ = u̇ + Hθ̇` is kept; a full-contact phase always
    /// follows with `θ̇₂ = 0`, `u̇₂ = u̇₁ + Hθ̇₁`. The inerter's flywheel velocity is continuous.
    #[default]
    Vvel,
    /// Adapted Acikgoz–DeJong model (eq 5.44–5.54): conservation of the moment of momentum about
    /// the impacting corner into either a fictitious full-contact phase (eq 5.47–5.49) or a
    /// fictitious rocking phase about the opposite corner with `u̇₂ = u̇₁` (eq 5.50–5.53); the
    /// phase of lower kinetic energy is taken; if that energy exceeds the pre-impact one, the
    /// horizontal-momentum rule eq 5.54 (`u̇₂ = u̇₁ + Hθ̇₁`, full contact) is used instead.
    AdaptedAdj,
}

/// Parameters of a [`FlexibleOscillator`] (plain data; validated by [`FlexibleOscillator::new`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlexibleOscillatorParameters {
    /// Slenderness α (rad), `0 < α < π/2`: `tan α = B/H`.
    pub slenderness: f64,
    /// Frequency parameter `p = √(g/R₀)` (rad/s, eq 5.60), > 0; fixes `R₀ = g/p²`.
    pub frequency_parameter: f64,
    /// Natural circular frequency ω_n of the fixed-base oscillator, `√(k/m)` (rad/s), > 0.
    pub natural_frequency: f64,
    /// Damping ratio ξ_fc of the oscillator in full contact (eq 5.3), `0 <= ξ <= 1`.
    pub full_contact_damping: f64,
    /// Damping ratio ξ_up used while uplifted (§5.2.3; the thesis adopts 0), `0 <= ξ <= 1`. The
    /// damping force is `2ξ_up ω_n m u̇` (eq 5.14 with `c = 2ξ_up ω_n m`).
    pub uplifted_damping: f64,
    /// Inerter (σ = m_r/m): single or clutched pair (eq 5.43).
    pub inerter: InerterConfiguration,
    /// Impact model.
    pub impact_model: FlexibleImpactModel,
}

impl FlexibleOscillatorParameters {
    /// A bare oscillator with `ξ_fc = ξ`, `ξ_up = 0` (thesis §5.2.3) and the VVEL impact model.
    pub fn new(slenderness: f64, frequency_parameter: f64, natural_frequency: f64, damping: f64) -> Self {
        Self {
            slenderness,
            frequency_parameter,
            natural_frequency,
            full_contact_damping: damping,
            uplifted_damping: 0.0,
            inerter: InerterConfiguration::None,
            impact_model: FlexibleImpactModel::Vvel,
        }
    }
    /// Sets ξ_fc and ξ_up.
    pub fn with_damping(mut self, full_contact: f64, uplifted: f64) -> Self {
        self.full_contact_damping = full_contact;
        self.uplifted_damping = uplifted;
        self
    }
    /// Sets the inerter.
    pub fn with_inerter(mut self, inerter: InerterConfiguration) -> Self {
        self.inerter = inerter;
        self
    }
    /// Sets the impact model.
    pub fn with_impact_model(mut self, impact_model: FlexibleImpactModel) -> Self {
        self.impact_model = impact_model;
        self
    }
}

/// A validated flexible rocking oscillator (thesis §5.2–5.3). See the module documentation for
/// the coordinates and the crate documentation for the equations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "FlexibleOscillatorParameters", into = "FlexibleOscillatorParameters")]
pub struct FlexibleOscillator {
    params: FlexibleOscillatorParameters,
    b: f64,
    h: f64,
    w: f64,
}

impl From<FlexibleOscillator> for FlexibleOscillatorParameters {
    fn from(o: FlexibleOscillator) -> Self {
        o.params
    }
}

impl TryFrom<FlexibleOscillatorParameters> for FlexibleOscillator {
    type Error = RockingError;
    fn try_from(p: FlexibleOscillatorParameters) -> Result<Self, Self::Error> {
        FlexibleOscillator::new(p)
    }
}

/// Accelerations and horizontal kinematics of the mass at one state.
#[derive(Debug, Clone, Copy)]
struct Kin {
    thdd: f64,
    udd: f64,
    xd: f64,
    xdd: f64,
}

impl FlexibleOscillator {
    /// Validates: `0 < α < π/2` (open), `p > 0`, `ω_n > 0`, `ξ_fc, ξ_up ∈ [0, 1]`, `σ >= 0`.
    pub fn new(params: FlexibleOscillatorParameters) -> Result<Self, RockingError> {
        let alpha = in_range("slenderness", params.slenderness, 0.0, std::f64::consts::FRAC_PI_2)?;
        if alpha == 0.0 || alpha == std::f64::consts::FRAC_PI_2 {
            return Err(RockingError::OutOfRange { name: "slenderness", value: alpha, min: 0.0, max: std::f64::consts::FRAC_PI_2 });
        }
        let p = positive("frequency_parameter", params.frequency_parameter)?;
        let w = positive("natural_frequency", params.natural_frequency)?;
        in_range("full_contact_damping", params.full_contact_damping, 0.0, 1.0)?;
        in_range("uplifted_damping", params.uplifted_damping, 0.0, 1.0)?;
        params.inerter.validate()?;
        let r0 = GRAVITY / (p * p);
        if !(r0.is_finite() && r0 > 0.0) {
            return Err(RockingError::NotPositive { name: "frequency_parameter", value: p });
        }
        Ok(Self { params, b: r0 * alpha.sin(), h: r0 * alpha.cos(), w })
    }
    /// The parameters.
    pub fn parameters(&self) -> &FlexibleOscillatorParameters {
        &self.params
    }
    /// Slenderness α (rad).
    pub fn slenderness(&self) -> f64 {
        self.params.slenderness
    }
    /// Frequency parameter `p = √(g/R₀)` (rad/s).
    pub fn frequency_parameter(&self) -> f64 {
        self.params.frequency_parameter
    }
    /// Undeformed pivot-to-mass distance `R₀ = g/p²` (m).
    pub fn half_diagonal(&self) -> f64 {
        GRAVITY / (self.params.frequency_parameter * self.params.frequency_parameter)
    }
    /// Half-width `B = R₀ sin α` (m).
    pub fn half_width(&self) -> f64 {
        self.b
    }
    /// Height of the mass `H = R₀ cos α` (m).
    pub fn height(&self) -> f64 {
        self.h
    }
    /// Natural frequency ω_n (rad/s).
    pub fn natural_frequency(&self) -> f64 {
        self.w
    }
    /// Apparent mass ratio σ.
    pub fn apparent_mass_ratio(&self) -> f64 {
        self.params.inerter.apparent_mass_ratio()
    }
    /// Critical deformation of eq 5.5 for uplift about the corner `side` (±1) at deformation rate
    /// `u̇`, with damping ratio `xi`: `u_cr = s(gB − 2sHξω_n u̇)/(ω_n²H + g)`.
    pub fn critical_deformation(&self, deformation_velocity: f64, side: f64, xi: f64) -> f64 {
        side * (GRAVITY * self.b - 2.0 * side * self.h * xi * self.w * deformation_velocity) / (self.w * self.w * self.h + GRAVITY)
    }
    /// Critical deformation at zero velocity, `gB/(ω_n²H + g)` (eq 5.5 with `u̇ = 0`; eq 5.6 drops
    /// the `g` of the denominator).
    pub fn static_critical_deformation(&self) -> f64 {
        GRAVITY * self.b / (self.w * self.w * self.h + GRAVITY)
    }
    /// Quasi-static uplift threshold on `|ü_g|` (m/s²): the ground acceleration whose static
    /// deformation `|ü_g|/ω_n²` reaches [`Self::static_critical_deformation`],
    /// `ω_n² gB/(ω_n²H + g)` (→ `g tan α` as `ω_n → ∞`). Dynamic amplification may uplift the
    /// oscillator at lower amplitudes; the driver uses the deformation criterion, not this value.
    pub fn static_uplift_threshold(&self) -> f64 {
        self.w * self.w * self.static_critical_deformation()
    }
    /// Uplifted natural frequency of eq 5.41: `√((R₀² + H²σ)/(B²(1 + σ)))·ω_n`.
    pub fn uplifted_frequency(&self) -> f64 {
        let r0 = self.half_diagonal();
        let s = self.apparent_mass_ratio();
        ((r0 * r0 + self.h * self.h * s) / (self.b * self.b * (1.0 + s))).sqrt() * self.w
    }
    /// Mechanical energy per unit mass (J/kg) of the state `(θ, θ̇, u, u̇)` pivoting on `side`
    /// (irrelevant when `θ = θ̇ = 0`), measured from the upright undeformed rest position, with the
    /// inerter (if `engaged`) storing `½σẊ²`:
    /// `E = ½(u̇² + 2Hu̇θ̇ + R²θ̇²) + ½σ_eẊ² + g(Y − H) + ½ω_n²u²` (eq 5.61, per unit mass, with
    /// the `R²β̇²` reading the spec notes). Conserved with zero damping and no forcing between
    /// impacts (the Lagrangian keeps the inerter's centripetal terms).
    pub fn energy(&self, state: [f64; 4], side: f64, engaged: bool) -> f64 {
        let [th, thd, u, ud] = state;
        let sigma = if engaged { self.apparent_mass_ratio() } else { 0.0 };
        let (c, s) = (th.cos(), th.sin());
        let a = u - side * self.b;
        let y = -a * s + self.h * c;
        let xd = ud * c + thd * y;
        0.5 * (ud * ud + 2.0 * self.h * ud * thd + (a * a + self.h * self.h) * thd * thd)
            + 0.5 * sigma * xd * xd
            + GRAVITY * (y - self.h)
            + 0.5 * self.w * self.w * u * u
    }
    /// Relative horizontal displacement of the mass `X` (m, eq 5.2): `sB + a cos θ + H sin θ`
    /// while rocking (`= u` in full contact).
    pub fn horizontal_displacement(&self, rotation: f64, deformation: f64) -> f64 {
        if rotation == 0.0 {
            return deformation;
        }
        let side = rotation.signum();
        let a = deformation - side * self.b;
        side * self.b + a * rotation.cos() + self.h * rotation.sin()
    }
    /// Uplift function for `side` with damping `xi`, normalised by `gB`:
    /// `(s u (g + Hω_n²) + 2sHξω_n u̇ − gB)/(gB)`; positive beyond the critical deformation (eq 5.5).
    fn uplift_function(&self, u: f64, ud: f64, side: f64, xi: f64) -> f64 {
        let gb = GRAVITY * self.b;
        (side * u * (GRAVITY + self.h * self.w * self.w) + 2.0 * side * self.h * xi * self.w * ud - gb) / gb
    }
    /// The uplift criterion used by the driver for `side`: eq 5.5 must hold both with ξ_fc (the
    /// full-contact base moment of eq 5.4 exceeds the restoring moment) and with ξ_up (the
    /// rocking-phase equations give `sθ̈ > 0`, so the base really leaves the ground).
    fn uplift_criterion(&self, u: f64, ud: f64, side: f64) -> f64 {
        let a = self.uplift_function(u, ud, side, self.params.full_contact_damping);
        let b = self.uplift_function(u, ud, side, self.params.uplifted_damping);
        a.min(b)
    }
    /// Time derivative of the (unnormalised) uplift function for damping `xi`, up to the side sign.
    fn uplift_rate(&self, ud: f64, udd: f64, xi: f64) -> f64 {
        (ud * (GRAVITY + self.h * self.w * self.w) + 2.0 * self.h * xi * self.w * udd) / (GRAVITY * self.b)
    }

    /// Whether the state `(0, 0, u, u̇)` can uplift about `side` under `ag`: the criterion is
    /// positive and the rocking-phase equations give `sθ̈ > 0` (guards against rounding at the
    /// threshold).
    fn can_uplift(&self, u: f64, ud: f64, ag: f64, side: f64) -> bool {
        let k = self.kinematics(&[0.0, 0.0, u, ud], ag, true, side, false);
        self.uplift_criterion(u, ud, side) > 0.0 && side * k.thdd > 0.0
    }

    fn kinematics(&self, y: &[f64; 4], ag: f64, rocking: bool, side: f64, engaged: bool) -> Kin {
        let sigma = if engaged { self.apparent_mass_ratio() } else { 0.0 };
        let w2 = self.w * self.w;
        let [th, thd, u, ud] = *y;
        if !rocking {
            let xi = self.params.full_contact_damping;
            let udd = (-ag - 2.0 * xi * self.w * ud - w2 * u) / (1.0 + sigma);
            return Kin { thdd: 0.0, udd, xd: ud, xdd: udd };
        }
        let xi = self.params.uplifted_damping;
        let h = self.h;
        let (c, s) = (th.cos(), th.sin());
        let a = u - side * self.b;
        let xr = a * c + h * s;
        let yy = -a * s + h * c;
        let r2 = a * a + h * h;
        let d = -2.0 * ud * thd * s - thd * thd * xr;
        let m11 = r2 + sigma * yy * yy;
        let m12 = h + sigma * yy * c;
        let m22 = 1.0 + sigma * c * c;
        let f1 = -ag * yy + GRAVITY * xr - 2.0 * a * ud * thd - sigma * yy * d;
        let f2 = -ag * c + a * thd * thd + GRAVITY * s - 2.0 * xi * self.w * ud - w2 * u - sigma * c * d;
        let det = m11 * m22 - m12 * m12;
        let thdd = (f1 * m22 - m12 * f2) / det;
        let udd = (m11 * f2 - m12 * f1) / det;
        let xd = ud * c + thd * yy;
        let xdd = c * udd + yy * thdd + d;
        Kin { thdd, udd, xd, xdd }
    }
}

/// Rigid limit (`ω_n → ∞`, `u ≡ 0`) of the oscillator as a point-mass rocking block, so that
/// parameter queries through [`crate::Model`] work uniformly: `θ̈ = −p²/(1 + σcos²φ)·(sin φ +
/// (ü_g/g)cos φ)`. Never used to simulate the flexible model.
impl SdofRocking for FlexibleOscillator {
    fn uplift_threshold(&self) -> f64 {
        self.static_uplift_threshold()
    }
    fn frequency_parameter(&self) -> f64 {
        self.params.frequency_parameter
    }
    fn slenderness(&self) -> f64 {
        self.params.slenderness
    }
    fn load(&self, theta: f64, ag: f64, side: f64) -> f64 {
        let phi = self.params.slenderness * side - theta;
        -(phi.sin() + ag / GRAVITY * phi.cos())
    }
    fn stiffness_factor(&self, theta: f64, side: f64, engaged: bool) -> f64 {
        let sigma = if engaged { self.apparent_mass_ratio() } else { 0.0 };
        let c = (self.params.slenderness * side - theta).cos();
        let p = self.params.frequency_parameter;
        p * p / (1.0 + sigma * c * c)
    }
    fn inerter(&self) -> InerterConfiguration {
        self.params.inerter
    }
    fn impact_velocity_factor(&self, _engaged: bool) -> f64 {
        let c = self.params.slenderness.cos();
        c * c
    }
    fn inerter_force_per_mass(&self, theta: f64, angular_acceleration: f64, side: f64, engaged: bool) -> f64 {
        if !engaged {
            return 0.0;
        }
        let c = (self.params.slenderness * side - theta).cos();
        self.apparent_mass_ratio() * self.half_diagonal() * angular_acceleration * c
    }
    fn base_shear_rocking(&self, _theta: f64) -> Option<f64> {
        None
    }
    fn base_shear_at_rest(&self, _ag: f64) -> Option<f64> {
        None
    }
}

/// Post-impact rocking `|θ̇|` below this fraction of `p·α` (ADJ only) starts a full-contact phase.
const REST_VELOCITY_FRACTION: f64 = 1e-5;
/// Two ADJ impacts closer than this many `1/p` start a full-contact phase.
const REST_IMPACT_INTERVAL: f64 = 1e-9;
/// More than this many located events at one and the same instant end the run
/// ([`SolveStatus::StepSizeUnderflow`]) instead of looping.
const MAX_EVENTS_AT_ONE_INSTANT: u32 = 64;

struct Phase<'a> {
    osc: &'a FlexibleOscillator,
    excitation: &'a dyn Excitation,
    rocking: bool,
    side: f64,
    engaged: bool,
    clutched: bool,
    /// Margin subtracted from the (normalised) uplift criterion in the uplift events: 0 normally;
    /// after a marginal uplift that fell straight back (zero-length rocking or an impact with
    /// `|θ̇₁| < 10⁻⁵·p·α`) it is `2·max(G₊, G₋, 0) + 10⁻¹²` at the restart and stays until the
    /// criterion is negative on both sides, so that the same rounding-level exceedance cannot
    /// re-trigger an endless chatter.
    uplift_margin: f64,
}

impl Phase<'_> {
    fn kin(&self, t: f64, y: &[f64; 4]) -> Kin {
        self.osc.kinematics(y, self.excitation.acceleration(t), self.rocking, self.side, self.engaged)
    }
}

impl HybridSystem<4> for Phase<'_> {
    fn derivatives(&self, t: f64, y: &[f64; 4], dydt: &mut [f64; 4]) {
        let k = self.kin(t, y);
        dydt[0] = if self.rocking { y[1] } else { 0.0 };
        dydt[1] = k.thdd;
        dydt[2] = y[3];
        dydt[3] = k.udd;
    }
    fn event_count(&self) -> usize {
        match (self.rocking, self.clutched) {
            (true, false) => 2,
            (true, true) => 4,
            (false, false) => 4,
            (false, true) => 6,
        }
    }
    fn events(&self, t: f64, y: &[f64; 4], values: &mut [f64]) {
        let k = self.kin(t, y);
        let base = if self.rocking {
            values[0] = self.side * y[0];
            values[1] = OVERTURNING_ROTATION - self.side * y[0];
            2
        } else {
            let p = &self.osc.params;
            values[0] = self.osc.uplift_criterion(y[2], y[3], 1.0) - self.uplift_margin;
            values[1] = self.osc.uplift_criterion(y[2], y[3], -1.0) - self.uplift_margin;
            values[2] = self.osc.uplift_rate(y[3], k.udd, p.full_contact_damping);
            values[3] = self.osc.uplift_rate(y[3], k.udd, p.uplifted_damping);
            4
        };
        if self.clutched {
            values[base] = k.xd;
            values[base + 1] = k.xdd;
        }
    }
    fn event_direction(&self, index: usize) -> EventDirection {
        match (self.rocking, index) {
            (true, 0 | 1) => EventDirection::Falling,
            (false, 0 | 1) => EventDirection::Rising,
            _ => EventDirection::Either,
        }
    }
    fn initial_event_sign(&self, index: usize, value: f64) -> f64 {
        if self.rocking && index == 0 && value == 0.0 {
            return 1.0;
        }
        if !self.rocking && index <= 1 && value >= 0.0 {
            return -1.0;
        }
        sign(value)
    }
}


#[derive(Default)]
struct Peaks {
    rotation: f64,
    velocity: f64,
    acceleration: f64,
    deformation: f64,
    drift: f64,
    abs_acceleration: f64,
    inerter: f64,
}

/// Quantities tracked for peaks at one instant (all non-negative).
fn quantities(osc: &FlexibleOscillator, y: &[f64; 4], k: &Kin, ag: f64, rocking: bool, engaged: bool) -> [f64; 7] {
    let sigma = if engaged { osc.apparent_mass_ratio() } else { 0.0 };
    [
        y[0].abs(),
        y[1].abs(),
        if rocking { k.thdd.abs() } else { 0.0 },
        y[2].abs(),
        osc.horizontal_displacement(y[0], y[2]).abs() / osc.h,
        (k.xdd + ag).abs() / GRAVITY,
        (sigma * k.xdd).abs(),
    ]
}

fn engaged_for(phase: &Phase<'_>, t: f64, y: &[f64; 4]) -> bool {
    if !phase.clutched {
        return true;
    }
    let k = phase.kin(t, y);
    let prod = k.xd * k.xdd;
    prod > 0.0 || k.xd == 0.0 || k.xdd == 0.0
}

fn observe(phase: &Phase<'_>, step: &DenseStep<4>, peaks: &mut Peaks, history: Option<&mut History>) {
    let osc = phase.osc;
    let t0 = step.t_start();
    let t1 = step.t_end();
    let eval = |tt: f64| {
        let yy = step.state_at(tt);
        let ag = phase.excitation.acceleration(tt);
        let k = osc.kinematics(&yy, ag, phase.rocking, phase.side, phase.engaged);
        (yy, k, quantities(osc, &yy, &k, ag, phase.rocking, phase.engaged))
    };
    let mut samples = [(0.0, [0.0; 7]); 5];
    for (j, s) in samples.iter_mut().enumerate() {
        let tt = if j == 4 { t1 } else { t0 + (t1 - t0) * j as f64 / 4.0 };
        *s = (tt, eval(tt).2);
    }
    let mut current = [peaks.rotation, peaks.velocity, peaks.acceleration, peaks.deformation, peaks.drift, peaks.abs_acceleration, peaks.inerter];
    for (q, cur) in current.iter_mut().enumerate() {
        let mut best = 0;
        for j in 1..5 {
            if samples[j].1[q] > samples[best].1[q] {
                best = j;
            }
        }
        let mut v = samples[best].1[q];
        if (1..=3).contains(&best) && v > *cur && t1 > t0 {
            let (lo, hi) = (samples[best - 1].0, samples[best + 1].0);
            let (_, m) = golden_max(|tt| eval(tt).2[q], lo, hi, 1e-10 * (hi - lo));
            v = v.max(m);
        }
        *cur = cur.max(v);
    }
    [peaks.rotation, peaks.velocity, peaks.acceleration, peaks.deformation, peaks.drift, peaks.abs_acceleration, peaks.inerter] = current;
    if let Some(h) = history {
        let (yy, k, _) = eval(t1);
        push(h, phase, t1, &yy, &k);
    }
}

fn push(h: &mut History, phase: &Phase<'_>, t: f64, y: &[f64; 4], k: &Kin) {
    let sigma = if phase.engaged { phase.osc.apparent_mass_ratio() } else { 0.0 };
    h.push(t, y[0], y[1], if phase.rocking { k.thdd } else { 0.0 }, sigma * k.xdd);
    h.deformation.push(y[2]);
    h.deformation_velocity.push(y[3]);
}

fn event(h: Option<&mut History>, t: f64, kind: EventKind, before: f64, after: f64) {
    if let Some(h) = h {
        h.events.push(EventRecord { t, kind, angular_velocity_before: before, angular_velocity_after: after });
    }
}

/// From a located uplift crossing `tc` on the full-contact dense step, moves forward by the
/// smallest doubling increment (from one ulp) at which [`FlexibleOscillator::can_uplift`] holds,
/// within the step; returns the time and the rocking-phase start state `(0, 0, u, u̇)`.
fn nudge_to_uplift(osc: &FlexibleOscillator, excitation: &dyn Excitation, step: &DenseStep<4>, tc: f64, side: f64) -> (f64, [f64; 4]) {
    let limit = step.t_start() + step.step_size();
    let ok = |tt: f64| {
        let yy = step.state_at(tt);
        osc.can_uplift(yy[2], yy[3], excitation.acceleration(tt), side)
    };
    let mut tu = tc;
    let mut d = f64::EPSILON * tc.abs().max(1e-300);
    for _ in 0..80 {
        if ok(tu) || tc + d > limit {
            break;
        }
        tu = tc + d;
        d *= 2.0;
    }
    let yy = step.state_at(tu);
    (tu, [0.0, 0.0, yy[2], yy[3]])
}

/// Runs the flexible oscillator (see [`crate::simulate()`]).
pub(crate) fn run(osc: &FlexibleOscillator, excitation: &dyn Excitation, initial: &InitialState, settings: &SolverSettings, record: bool) -> Simulation {
    let t_end = excitation.duration();
    let integrator = DormandPrince5::new(*settings);
    let mut stats = SolveStats::default();
    let mut history = if record { Some(History::default()) } else { None };
    let p = osc.frequency_parameter();
    let alpha = osc.slenderness();
    let clutched = osc.params.inerter.is_clutched();
    let rest_velocity = REST_VELOCITY_FRACTION * p * alpha;
    let rest_interval = REST_IMPACT_INTERVAL / p;
    let next_bp = |tt: f64| excitation.next_breakpoint(tt);

    let mut y = [initial.rotation_rad(), initial.angular_velocity_rad_s(), initial.deformation_m(), initial.deformation_velocity_m_s()];
    let mut peaks = Peaks {
        rotation: y[0].abs(),
        velocity: y[1].abs(),
        deformation: y[2].abs(),
        drift: osc.horizontal_displacement(y[0], y[2]).abs() / osc.h,
        ..Peaks::default()
    };
    let mut t = 0.0;
    let mut rocking = y[0] != 0.0 || y[1] != 0.0;
    let mut uplifted = rocking;
    let mut side = if y[0] != 0.0 { sign(y[0]) } else { sign(y[1]) };
    let mut engaged = true;
    let mut h_next: Option<f64> = None;
    let mut last_impact = f64::NEG_INFINITY;
    let mut same_instant = 0u32;
    let mut last_event_t = f64::NAN;
    let mut fresh = true;
    let mut reevaluate_clutch = true;
    let mut spurious = false;
    let mut uplift_margin = 0.0;
    let mut rocking_start = f64::NAN;
    let status;

    loop {
        if t >= t_end {
            status = SolveStatus::Completed;
            break;
        }
        if !fresh {
            if t == last_event_t {
                same_instant += 1;
                if same_instant > MAX_EVENTS_AT_ONE_INSTANT {
                    status = SolveStatus::StepSizeUnderflow { t };
                    break;
                }
            } else {
                same_instant = 0;
                last_event_t = t;
            }
        }
        fresh = false;
        if !rocking {
            let g_max = osc.uplift_criterion(y[2], y[3], 1.0).max(osc.uplift_criterion(y[2], y[3], -1.0));
            if spurious {
                uplift_margin = 2.0 * g_max.max(0.0) + 1e-12;
            } else if g_max < 0.0 {
                uplift_margin = 0.0;
            }
        }
        if !rocking && !spurious {
            // Immediate uplift (e.g. right after a VVEL impact with a large u̇₂).
            let ag = excitation.acceleration(t);
            let up = osc.can_uplift(y[2], y[3], ag, 1.0) && osc.uplift_criterion(y[2], y[3], 1.0) > uplift_margin;
            let down = osc.can_uplift(y[2], y[3], ag, -1.0) && osc.uplift_criterion(y[2], y[3], -1.0) > uplift_margin;
            if up || down {
                side = if up { 1.0 } else { -1.0 };
                rocking_start = t;
                rocking = true;
                reevaluate_clutch = true;
                uplifted = true;
                y[0] = 0.0;
                y[1] = 0.0;
                stats.events += 1;
                event(history.as_mut(), t, EventKind::Uplift, 0.0, 0.0);
            }
        }
        if rocking {
            uplift_margin = 0.0;
        }
        let mut phase = Phase { osc, excitation, rocking, side, engaged, clutched, uplift_margin };
        spurious = false;
        if reevaluate_clutch {
            engaged = engaged_for(&phase, t, &y);
            phase.engaged = engaged;
            reevaluate_clutch = false;
        }
        if let Some(h) = history.as_mut() {
            let k = phase.kin(t, &y);
            push(h, &phase, t, &y, &k);
        }
        let mut last_step: Option<DenseStep<4>> = None;
        let seg = {
            let mut observer = |step: &DenseStep<4>| {
                observe(&phase, step, &mut peaks, history.as_mut());
                last_step = Some(*step);
            };
            integrator.integrate(&phase, t, y, t_end, h_next, &next_bp, &mut stats, &mut observer)
        };
        t = seg.t;
        y = seg.y;
        h_next = Some(seg.h_next);
        if let Some(end) = seg.end.terminal_status(t, &stats) {
            status = end;
            break;
        }
        let SegmentEnd::Event { fired, .. } = seg.end else {
            status = SolveStatus::Completed; // unreachable: every other end is terminal above
            break;
        };
        // All events that fired at this instant, in a defined order: overturning (terminal),
        // clutch switches (no state jump), then the uplift or impact (after which the clutch is
        // re-evaluated from the new state).
        let clutch_base = if rocking { 2 } else { 4 };
        if rocking && fired.contains(1) {
            stats.events += 1;
            peaks.rotation = peaks.rotation.max(OVERTURNING_ROTATION);
            event(history.as_mut(), t, EventKind::Overturned, y[1], y[1]);
            status = SolveStatus::Overturned { t };
            break;
        }
        let switches = if clutched { fired.count_in(clutch_base..clutch_base + 2) } else { 0 };
        if switches > 0 {
            // Clutch switch (eq 5.43): Ẋ or Ẍ changed sign. The state is on the post side of
            // every fired crossing, so the sign of Ẋ·Ẍ there decides; at an exact zero, each
            // fired sign change toggles the clutch once.
            stats.events += switches as u64;
            let k = phase.kin(t, &y);
            let prod = k.xd * k.xdd;
            let now = if prod > 0.0 {
                true
            } else if prod < 0.0 {
                false
            } else {
                engaged ^ (switches % 2 == 1)
            };
            if now != engaged {
                engaged = now;
                let kind = if engaged { EventKind::ClutchEngaged } else { EventKind::ClutchReleased };
                event(history.as_mut(), t, kind, y[1], y[1]);
            }
            phase.engaged = engaged;
        }
        let Some(index) = (0..clutch_base).find(|&i| fired.contains(i)) else {
            continue;
        };
        if !rocking {
            match index {
                0 | 1 => {
                    side = if index == 0 { 1.0 } else { -1.0 };
                    if let Some(step) = last_step {
                        let (tu, yu) = nudge_to_uplift(osc, excitation, &step, t, side);
                        t = tu;
                        y = yu;
                    }
                }
                _ => {
                    // Extremum of an uplift function: check for a tangential crossing that the
                    // sampling missed inside the last step, and locate it.
                    let mut found: Option<(f64, f64)> = None;
                    if let Some(step) = last_step {
                        for s in [1.0, -1.0] {
                            if osc.uplift_criterion(y[2], y[3], s) > uplift_margin {
                                let t0 = step.t_start();
                                let g = |tt: f64| {
                                    let yy = step.state_at(tt);
                                    osc.uplift_criterion(yy[2], yy[3], s) - uplift_margin
                                };
                                let tc = if g(t0) > 0.0 {
                                    t0
                                } else {
                                    locate_crossing(g, t0, t, -1.0, settings.event_tol() * t.abs().max(1.0))
                                };
                                if found.is_none() || found.is_some_and(|(tf, _)| tc < tf) {
                                    found = Some((tc, s));
                                }
                            }
                        }
                        if let Some((tc, s)) = found {
                            let (tu, yu) = nudge_to_uplift(osc, excitation, &step, tc, s);
                            t = tu;
                            y = yu;
                            side = s;
                        }
                    }
                    if found.is_none() {
                        continue;
                    }
                }
            }
            rocking = true;
            uplifted = true;
            reevaluate_clutch = true;
            rocking_start = t;
            y[0] = 0.0;
            y[1] = 0.0;
            h_next = None;
            stats.events += 1;
            event(history.as_mut(), t, EventKind::Uplift, 0.0, 0.0);
            continue;
        }
        if index == 1 {
            stats.events += 1;
            peaks.rotation = peaks.rotation.max(OVERTURNING_ROTATION);
            event(history.as_mut(), t, EventKind::Overturned, y[1], y[1]);
            status = SolveStatus::Overturned { t };
            break;
        }
        // Impact at θ = 0.
        stats.events += 1;
        stats.impacts += 1;
        if let Some(h) = history.as_mut() {
            let k = phase.kin(t, &y);
            push(h, &phase, t, &y, &k);
        }
        let v1 = y[1];
        if t == rocking_start || v1.abs() < rest_velocity {
            // Zero-length rocking phase or negligible impact: the uplift was marginal.
            spurious = true;
        }
        let sigma = if engaged { osc.apparent_mass_ratio() } else { 0.0 };
        let (u, ud1) = (y[2], y[3]);
        let hh = osc.h;
        let vvel = ud1 + hh * v1;
        let accumulating = t - last_impact < rest_interval;
        last_impact = t;
        let mut next: (bool, f64, f64) = (false, 0.0, vvel); // (rocking, θ̇₂, u̇₂)
        if osc.params.impact_model == FlexibleImpactModel::AdaptedAdj {
            let bb = osc.b;
            let ke = |thd: f64, ud: f64, piv: f64| {
                let a = u - piv * bb;
                let xd = ud + hh * thd;
                0.5 * (ud * ud + 2.0 * hh * ud * thd + (a * a + hh * hh) * thd * thd) + 0.5 * sigma * xd * xd
            };
            let t1 = ke(v1, ud1, side);
            let ud_fc = ud1 + hh * v1 - v1 * (bb * bb - u * u) / ((1.0 + sigma) * hh);
            let e_fc = 0.5 * (1.0 + sigma) * ud_fc * ud_fc;
            let thd_r = v1 * ((1.0 + sigma) * hh * hh - bb * bb + u * u) / ((u + side * bb).powi(2) + (1.0 + sigma) * hh * hh);
            let e_r = ke(thd_r, ud1, -side);
            let rocking_ok = sign(thd_r) == -side && thd_r.abs() >= rest_velocity && !accumulating;
            let (chosen, e) = if rocking_ok && e_r < e_fc { ((true, thd_r, ud1), e_r) } else { ((false, 0.0, ud_fc), e_fc) };
            next = if e > t1 * (1.0 + 1e-12) { (false, 0.0, vvel) } else { chosen };
        }
        let (rock2, v2, ud2) = next;
        y = [0.0, v2, u, ud2];
        event(history.as_mut(), t, EventKind::Impact, v1, v2);
        h_next = None;
        reevaluate_clutch = true;
        if rock2 {
            side = -side;
        } else {
            rocking = false;
        }
    }

    let overturned = matches!(status, SolveStatus::Overturned { .. });
    let response = Response {
        status,
        stats,
        uplifted,
        overturned,
        peak_rotation_rad: peaks.rotation,
        peak_angular_velocity_rad_s: peaks.velocity,
        peak_angular_acceleration_rad_s2: peaks.acceleration,
        impacts: stats.impacts,
        peak_inerter_force: peaks.inerter,
        peak_base_shear: None,
        peak_deformation_m: Some(peaks.deformation),
        peak_drift: Some(peaks.drift),
        peak_abs_acceleration_g: Some(peaks.abs_acceleration),
        end_time_s: t,
    };
    Simulation { response, history }
}
