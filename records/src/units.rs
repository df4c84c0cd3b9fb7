//! Unit conventions and conversion helpers.
//!
//! PEER files store acceleration in g, velocity in cm/s and displacement in cm. rockfrag works in SI
//! throughout: every [`Record`](crate::Record) holds m/s², m/s or m. The conversions are
//!
//! | quantity     | file unit | SI unit | factor (file → SI)                       |
//! |--------------|-----------|---------|------------------------------------------|
//! | acceleration | g         | m/s²    | × [`STANDARD_GRAVITY`] = 9.80665 (exact) |
//! | velocity     | cm/s      | m/s     | × 0.01                                   |
//! | displacement | cm        | m       | × 0.01                                   |
//!
//! g is the standard gravity 9.80665 m/s² (3rd CGPM, 1901), not a local gravity. Note that PEER's own
//! `.VT2` files are numerically consistent with integrating the `.AT2` with g ≈ 980.5 cm/s², i.e.
//! about 0.017 % below what this crate gets with 9.80665 m/s²; the difference is far below the
//! accuracy of the records and is not compensated.
use crate::Quantity;

/// Standard gravity used for every g ↔ m/s² conversion in rockfrag: g = 9.80665 m/s² (exact, CGPM 1901).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// Centimetres per metre (100).
pub const CM_PER_M: f64 = 100.0;

/// Acceleration in g → m/s² (× 9.80665).
pub fn g_to_mps2(a_g: f64) -> f64 {
    a_g * STANDARD_GRAVITY
}

/// Acceleration in m/s² → g (÷ 9.80665).
pub fn mps2_to_g(a_mps2: f64) -> f64 {
    a_mps2 / STANDARD_GRAVITY
}

/// Length (or velocity) in cm (cm/s) → m (m/s) (÷ 100).
pub fn cm_to_m(x_cm: f64) -> f64 {
    x_cm / CM_PER_M
}

/// Length (or velocity) in m (m/s) → cm (cm/s) (× 100).
pub fn m_to_cm(x_m: f64) -> f64 {
    x_m * CM_PER_M
}

impl Quantity {
    /// Unit the PEER file stores this quantity in: `"g"`, `"cm/s"` or `"cm"`.
    pub fn file_unit(self) -> &'static str {
        match self {
            Quantity::Acceleration => "g",
            Quantity::Velocity => "cm/s",
            Quantity::Displacement => "cm",
        }
    }

    /// SI unit of [`Record::values`](crate::Record::values): `"m/s²"`, `"m/s"` or `"m"`.
    pub fn si_unit(self) -> &'static str {
        match self {
            Quantity::Acceleration => "m/s²",
            Quantity::Velocity => "m/s",
            Quantity::Displacement => "m",
        }
    }

    /// Factor that turns a value in [`file_unit`](Self::file_unit) into SI: 9.80665, 0.01 or 0.01.
    pub fn file_to_si(self) -> f64 {
        match self {
            Quantity::Acceleration => STANDARD_GRAVITY,
            Quantity::Velocity | Quantity::Displacement => 1.0 / CM_PER_M,
        }
    }

    /// Convert one value from the file unit to SI.
    pub fn to_si(self, file_value: f64) -> f64 {
        match self {
            Quantity::Acceleration => g_to_mps2(file_value),
            Quantity::Velocity | Quantity::Displacement => cm_to_m(file_value),
        }
    }

    /// Convert one value from SI back to the file unit (inverse of [`to_si`](Self::to_si)).
    pub fn from_si(self, si_value: f64) -> f64 {
        match self {
            Quantity::Acceleration => mps2_to_g(si_value),
            Quantity::Velocity | Quantity::Displacement => m_to_cm(si_value),
        }
    }
}
