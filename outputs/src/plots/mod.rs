//! Plots as SVG text: contour plots of rocking spectra and overturning maps (thesis Figs 3.13,
//! 3.15–3.17, 4.12, 5.11).
//!
//! * [`ContourPlot`] — a scalar field `z(x, y)` on a rectangular grid, drawn as filled bands
//!   between the given levels, iso-lines at every level (marching squares with linear
//!   interpolation along the cell edges), a colour bar, axes (linear or logarithmic) with ticks
//!   and labels, and a title.
//! * [`BinaryMap`] — an overturning map: `z = 1` overturned, `0` safe, `NaN` no data; the
//!   overturned region is shaded and bounded by the iso-line `z = 0.5`.
//!
//! Only SVG is produced (no PNG: that would need a rasteriser dependency); the SVG is written by
//! hand, so no crate dependency is added. Output is deterministic: the same plot gives the same
//! bytes (every number is printed with a fixed number of decimals, elements are emitted in grid
//! order). Files are written atomically with [`crate::write_atomic`].
//!
//! ## Conventions
//! * `z` is row-major with `y` as the row: `z[j·x.len() + i] = z(x[i], y[j])` — the order of
//!   `rockfrag_rocking::SweepGrid::points` with `x` = frequency ratios and `y` = amplitude ratios.
//! * `x` and `y` are strictly increasing (and > 0 on a logarithmic axis), at least 2 values each;
//!   levels are finite and strictly increasing. `NaN` in `z` means "no data": a cell with a `NaN`
//!   corner is neither filled nor crossed by an iso-line, and shows the plot background
//!   (light grey, listed as "no data" in the legend).
//! * Interpolation is linear in the data values along cell edges (also on logarithmic axes, where
//!   only the drawing is logarithmic). Saddle cells (two opposite corners above a level, two
//!   below) are resolved by the mean of the four corners.
//! * Filled bands: each cell is clipped (Sutherland–Hodgman, linear along the cell edges) to each
//!   band `[L_k, L_{k+1})`; below the first level and at or above the last level are bands too.

mod contour;
mod svg;

pub use contour::{BinaryMap, ContourPlot, IsoLine};
