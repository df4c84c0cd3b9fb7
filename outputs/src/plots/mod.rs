//! Plots as SVG text (and PNG for the statistical plots): contour plots of rocking spectra and overturning maps (thesis Figs 3.13,
//! 3.15–3.17, 4.12, 5.11).
//!
//! * [`ContourPlot`] — a scalar field `z(x, y)` on a rectangular grid, drawn as filled bands
//!   between the given levels, iso-lines at every level (marching squares with linear
//!   interpolation along the cell edges), a colour bar, axes (linear or logarithmic) with ticks
//!   and labels, and a title.
//! * [`BinaryMap`] — an overturning map: `z = 1` overturned, `0` safe, `NaN` no data; the
//!   overturned region is shaded and bounded by the iso-line `z = 0.5`.
//!
//! The contour plots are produced as SVG only, written by hand. Output is deterministic: the
//! same plot gives the same bytes (every number is printed with a fixed number of decimals,
//! elements are emitted in grid order). Files are written atomically with [`crate::write_atomic`].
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

//!
//! ## Statistical plots (SVG and PNG)
//! * [`CloudPlot`] — log-log cloud of (IM, EDP) points per series, fitted medians EDP = a·IMᵇ
//!   (thesis Eq. 3.37) with dashed ±β band lines a·IMᵇ·exp(±β), optional capacity line
//!   (thesis Figs 3.19, 4.15, 7.31–7.33).
//! * [`FragilityPlot`] — lognormal fragility curves P = Φ(ln(IM/θ)/β) per series, with optional
//!   empirical points at (i − ½)/n and 0/1 outcomes, linear or logarithmic IM axis (thesis Figs
//!   3.21, 4.16, 7.35–7.36). Φ is evaluated locally ([`standard_normal_cdf`], Cody's erfc).
//! * [`LinePlot`] — lines with markers per series over a linear or logarithmic abscissa, with an
//!   optional reference line: response spectra such as θ_max/α against ω_n/p (thesis Fig 5.15).
//!
//! * [`ProfilePlot`] — height-wise profiles of a wall (mean peak floor displacement,
//!   acceleration, storey shear and moment per configuration, with dashed reference profiles;
//!   thesis Figs 7.11–7.14, 7.17–7.24), linear axes.
//!
//! All build one [`Scene`] — a list of primitives (lines, polylines, circles, polygons,
//! rectangles, text) tagged with their [`Role`] — rendered by two backends: SVG text (the
//! helpers above, 3-decimal coordinates) and a PNG raster ([`PNG_SCALE`]× the 760 × 540 canvas,
//! RGBA 8-bit, anti-aliased fills, a 5 × 7 bitmap font, encoded with the `png` crate). The two
//! can therefore not disagree about what is drawn where; both are deterministic (same plot, same
//! bytes).

mod cloud_plot;
mod contour;
mod font;
mod fragility_plot;
mod line_plot;
mod normal;
mod png;
mod profile_plot;
mod scene;
mod svg;

pub use cloud_plot::{CloudPlot, PowerLawFit, ScatterSeries};
pub use contour::{BinaryMap, ContourPlot, IsoLine};
pub use fragility_plot::{empirical_cdf, FragilityCurve, FragilityPlot};
pub use line_plot::{LinePlot, LineSeries};
pub use normal::{erfc, lognormal_cdf, standard_normal_cdf};
pub use profile_plot::{ProfilePlot, ProfileSeries};
pub use scene::{Anchor, AxisMap, Colour, MarkerShape, Primitive, Role, Scene, Shape, PNG_SCALE};
