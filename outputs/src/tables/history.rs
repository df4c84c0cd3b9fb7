//! `history.parquet` of `rockfrag simulate --history`: the time history of one case.
use crate::{Column, ColumnData as D, Table};

/// A response history, column-wise.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct HistoryColumns {
    /// Time (s).
    pub t_s: Vec<f64>,
    /// Ground acceleration (g).
    pub ground_acceleration_g: Vec<f64>,
    /// Rotation θ (rad).
    pub rotation_rad: Vec<f64>,
    /// Angular velocity θ̇ (rad/s).
    pub angular_velocity_rad_s: Vec<f64>,
    /// Angular acceleration θ̈ (rad/s²).
    pub angular_acceleration_rad_s2: Vec<f64>,
    /// Inerter force per unit rocking mass (N/kg).
    pub inerter_force_n_per_kg: Vec<f64>,
}

/// Build the `history` table.
pub fn history_table(h: &HistoryColumns) -> Table {
    Table::new("history")
        .with(Column::new("t_s", "s", "time", D::F64(h.t_s.clone())))
        .with(Column::new("ground_acceleration_g", "g", "ground acceleration", D::F64(h.ground_acceleration_g.clone())))
        .with(Column::new("rotation_rad", "rad", "rotation theta", D::F64(h.rotation_rad.clone())))
        .with(Column::new("angular_velocity_rad_s", "rad/s", "angular velocity", D::F64(h.angular_velocity_rad_s.clone())))
        .with(Column::new("angular_acceleration_rad_s2", "rad/s^2", "angular acceleration", D::F64(h.angular_acceleration_rad_s2.clone())))
        .with(Column::new("inerter_force_n_per_kg", "N/kg", "inerter force per unit rocking mass", D::F64(h.inerter_force_n_per_kg.clone())))
}
