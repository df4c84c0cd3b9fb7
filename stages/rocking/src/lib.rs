//! # rockfrag-rocking — analytical rocking models with inerters
//!
//! (Essay placeholder; replaced below.)
#![deny(missing_docs)]

pub mod block;
pub mod dopri5;
mod error;
pub mod excitation;
pub mod model;
pub mod response;
mod roots;
pub mod simulate;
pub mod solver;
pub mod wall;

pub use block::{inerter_restitution, BlockRestitution, RigidBlock, RigidBlockParameters};
pub use dopri5::DormandPrince5;
pub use error::RockingError;
pub use excitation::{CosinePulse, Excitation, FreeVibration, Harmonic, RickerWavelet, SampledMotion, SinePulse};
pub use model::{Formulation, InerterConfiguration, InitialState, Model, RestitutionConvention, GRAVITY, OVERTURNING_ROTATION};
pub use response::{EventKind, EventRecord, History, Response, Simulation};
pub use simulate::simulate;
pub use solver::{SolveStats, SolveStatus, SolverSettings};
pub use wall::{PostTensionedWall, PostTensionedWallParameters};
