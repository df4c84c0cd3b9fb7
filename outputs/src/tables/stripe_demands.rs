//! `stripe_demands.parquet`: the storey demands of records scaled to fixed IM levels — the
//! multiple-stripe analysis stripes (Baker 2015) and, with a hazard curve, the IM level of each
//! study return period — one row per structure × configuration × IM × level × record × storey,
//! with the run's whole-structure demands repeated on each of its storey rows. These are the
//! demand samples *at an intensity* that `rockfrag export pelicun` writes per level.
use super::per_row_unit;
use crate::{Column, ColumnData as D, Table};

/// One storey of one run of a record scaled to an IM level.
#[derive(Debug, Clone, PartialEq)]
pub struct StripeDemandRow {
    /// Structure name.
    pub structure: String,
    /// Configuration name.
    pub configuration: String,
    /// Model kind (`post_tensioned_wall`, `rigid_block`, `fibre_wall`).
    pub model: String,
    /// `msa_stripe` or `return_period`.
    pub level_kind: String,
    /// Return period (yr) of a `return_period` level; NaN for a stripe.
    pub return_period_yr: f64,
    /// MAFE 1/T of a `return_period` level (1/yr); NaN for a stripe.
    pub mafe_per_yr: f64,
    /// IM the records are scaled on.
    pub im_name: String,
    /// Unit of the IM.
    pub im_unit: String,
    /// IM level.
    pub im_value: f64,
    /// Records the level ran on: `all` or `first_<n>`.
    pub record_set: String,
    /// Record id.
    pub record_id: String,
    /// Scale factor: IM level / the record's IM at scale 1.
    pub scale_factor: f64,
    /// Run status (`completed`, or the model's failure status).
    pub status: String,
    /// Detail of a non-completed status.
    pub status_detail: String,
    /// The body overturned (analytical models; false for walls).
    pub overturned: bool,
    /// Storeys of the structure (1 for the analytical models).
    pub n_storeys: u64,
    /// Storey (1 = ground storey).
    pub storey: u64,
    /// Peak inter-storey drift ratio of the storey (analytical post-tensioned wall: θ).
    pub interstorey_drift: f64,
    /// Peak absolute acceleration of the storey's top floor (g; analytical wall: R·θ̈/g).
    pub floor_acceleration_g: f64,
    /// Peak roof drift ratio of the run (NaN for the analytical models).
    pub peak_roof_drift: f64,
    /// Peak base rotation of the run (rad; the analytical models' peak |θ|).
    pub peak_base_rotation_rad: f64,
    /// PGA of the scaled record (g).
    pub pga_g: f64,
    /// Sa(T1, 5 %) of the scaled record (g; NaN for the analytical models).
    pub sa_t1_g: f64,
    /// T1 of Sa(T1) (s; NaN for the analytical models).
    pub t1_s: f64,
}

/// Build the `stripe_demands` table.
pub fn stripe_demands_table(rows: &[StripeDemandRow]) -> Table {
    let s = |g: &dyn Fn(&StripeDemandRow) -> String| D::Str(rows.iter().map(g).collect());
    let f = |g: &dyn Fn(&StripeDemandRow) -> f64| D::F64(rows.iter().map(g).collect());
    let u = |g: &dyn Fn(&StripeDemandRow) -> u64| D::U64(rows.iter().map(g).collect());
    let im_unit = per_row_unit(rows.iter().map(|r| r.im_unit.as_str()), "im_unit");
    Table::new("stripe_demands")
        .with(Column::new("structure", "", "structure name (study file)", s(&|r| r.structure.clone())))
        .with(Column::new("configuration", "", "configuration name (study file)", s(&|r| r.configuration.clone())))
        .with(Column::new("model", "", "post_tensioned_wall | rigid_block | fibre_wall", s(&|r| r.model.clone())))
        .with(Column::new("level_kind", "", "msa_stripe | return_period", s(&|r| r.level_kind.clone())))
        .with(Column::new("return_period_yr", "yr", "return period of a return_period level (NaN for a stripe)", f(&|r| r.return_period_yr)))
        .with(Column::new("mafe_per_yr", "1/yr", "mean annual frequency of exceedance 1/T of the level (NaN for a stripe)", f(&|r| r.mafe_per_yr)))
        .with(Column::new("im_name", "", "intensity measure the records are scaled on", s(&|r| r.im_name.clone())))
        .with(Column::new("im_unit", "", "unit of the intensity measure", s(&|r| r.im_unit.clone())))
        .with(Column::new("im_value", &im_unit, "IM level (unit: im_unit)", f(&|r| r.im_value)))
        .with(Column::new("record_set", "", "records the level ran on: all or first_<n>", s(&|r| r.record_set.clone())))
        .with(Column::new("record_id", "", "record id (records.record_id)", s(&|r| r.record_id.clone())))
        .with(Column::new("scale_factor", "1", "IM level / the record's IM at scale 1", f(&|r| r.scale_factor)))
        .with(Column::new("status", "", "run status: completed, or the model's failure status", s(&|r| r.status.clone())))
        .with(Column::new("status_detail", "", "detail of a non-completed status", s(&|r| r.status_detail.clone())))
        .with(Column::new("overturned", "", "the body overturned (analytical models)", D::Bool(rows.iter().map(|r| r.overturned).collect())))
        .with(Column::new("n_storeys", "1", "storeys of the structure (1 for the analytical models)", u(&|r| r.n_storeys)))
        .with(Column::new("storey", "1", "storey (1 = ground storey); its top floor has the same number", u(&|r| r.storey)))
        .with(Column::new("interstorey_drift", "1", "peak inter-storey drift ratio of the storey (analytical wall: theta)", f(&|r| r.interstorey_drift)))
        .with(Column::new("floor_acceleration_g", "g", "peak absolute acceleration of the storey's top floor (analytical wall: R theta''/g)", f(&|r| r.floor_acceleration_g)))
        .with(Column::new("peak_roof_drift", "1", "peak roof drift ratio of the run (NaN for analytical models)", f(&|r| r.peak_roof_drift)))
        .with(Column::new("peak_base_rotation_rad", "rad", "peak base rotation of the run (analytical models: peak |theta|)", f(&|r| r.peak_base_rotation_rad)))
        .with(Column::new("pga_g", "g", "PGA of the scaled record", f(&|r| r.pga_g)))
        .with(Column::new("sa_t1_g", "g", "Sa(T1, 5 %) of the scaled record (NaN for analytical models)", f(&|r| r.sa_t1_g)))
        .with(Column::new("t1_s", "s", "period T1 of sa_t1_g (NaN for analytical models)", f(&|r| r.t1_s)))
}
