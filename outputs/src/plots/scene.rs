//! One list of drawing primitives ([`Scene`]) rendered by two backends (SVG text in `svg.rs`,
//! an RGBA raster encoded as PNG in `png.rs`), so that the two outputs of a statistical plot
//! can never disagree about what is drawn where.
//!
//! Coordinates are SVG user units (pixels of the 760 × 540 canvas, origin top left, y down); the
//! PNG backend multiplies them by [`PNG_SCALE`].

use super::svg::{self, Axis};

/// Pixels of the PNG raster per canvas unit (the PNG is `PNG_SCALE`× the SVG canvas).
pub const PNG_SCALE: u32 = 2;

/// An opaque sRGB colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Colour {
    /// Red, 0–255.
    pub r: u8,
    /// Green, 0–255.
    pub g: u8,
    /// Blue, 0–255.
    pub b: u8,
}

impl Colour {
    /// Black.
    pub const BLACK: Colour = Colour::rgb(0, 0, 0);
    /// White.
    pub const WHITE: Colour = Colour::rgb(255, 255, 255);
    /// Mid grey (legend frames, grid).
    pub const GREY: Colour = Colour::rgb(0x80, 0x80, 0x80);

    /// A colour from its components.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Self { r, g, b }
    }

    /// `#rrggbb`.
    pub fn hex(&self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
    }

    /// The `k`-th colour of the series palette (the ten "tab10" colours, cycled).
    pub fn series(k: usize) -> Colour {
        const PALETTE: [Colour; 10] = [
            Colour::rgb(0x1f, 0x77, 0xb4),
            Colour::rgb(0xff, 0x7f, 0x0e),
            Colour::rgb(0x2c, 0xa0, 0x2c),
            Colour::rgb(0xd6, 0x27, 0x28),
            Colour::rgb(0x94, 0x67, 0xbd),
            Colour::rgb(0x8c, 0x56, 0x4b),
            Colour::rgb(0xe3, 0x77, 0xc2),
            Colour::rgb(0x7f, 0x7f, 0x7f),
            Colour::rgb(0xbc, 0xbd, 0x22),
            Colour::rgb(0x17, 0xbe, 0xcf),
        ];
        PALETTE[k % PALETTE.len()]
    }
}

/// Horizontal alignment of a text relative to its anchor point (SVG `text-anchor`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    /// The text starts at the point.
    Start,
    /// The text is centred on the point.
    Middle,
    /// The text ends at the point.
    End,
}

/// Marker shapes, cycled per series.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MarkerShape {
    /// Filled circle.
    Circle,
    /// Filled square.
    Square,
    /// Filled triangle (apex up).
    Triangle,
    /// Filled diamond.
    Diamond,
}

impl MarkerShape {
    /// The marker of series `k`: circle, square, triangle, diamond, circle, ...
    pub fn series(k: usize) -> Self {
        [Self::Circle, Self::Square, Self::Triangle, Self::Diamond][k % 4]
    }
}

/// A drawing primitive in canvas coordinates.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A straight segment.
    Line {
        /// Start point.
        from: (f64, f64),
        /// End point.
        to: (f64, f64),
        /// Stroke colour.
        colour: Colour,
        /// Stroke width.
        width: f64,
        /// Dash pattern `[on, off]` (starting with a dash), or solid.
        dash: Option<[f64; 2]>,
    },
    /// An open polyline.
    Polyline {
        /// Vertices (at least 2).
        points: Vec<(f64, f64)>,
        /// Stroke colour.
        colour: Colour,
        /// Stroke width.
        width: f64,
        /// Dash pattern `[on, off]`, or solid; the pattern continues across vertices.
        dash: Option<[f64; 2]>,
    },
    /// A filled circle.
    Circle {
        /// Centre.
        centre: (f64, f64),
        /// Radius.
        radius: f64,
        /// Fill colour.
        fill: Colour,
    },
    /// A filled polygon (non-zero winding).
    Polygon {
        /// Vertices (at least 3).
        points: Vec<(f64, f64)>,
        /// Fill colour.
        fill: Colour,
    },
    /// An axis-aligned rectangle, filled and/or stroked.
    Rect {
        /// Left edge.
        x: f64,
        /// Top edge.
        y: f64,
        /// Width.
        width: f64,
        /// Height.
        height: f64,
        /// Fill colour, or none.
        fill: Option<Colour>,
        /// Stroke colour and width, or none.
        stroke: Option<(Colour, f64)>,
    },
    /// A line of text; `at` is on the baseline.
    Text {
        /// Anchor point (baseline).
        at: (f64, f64),
        /// The text.
        text: String,
        /// Font size (canvas units).
        size: f64,
        /// Horizontal alignment.
        anchor: Anchor,
        /// Rotated 90° counter-clockwise about `at` (vertical axis labels).
        vertical: bool,
        /// Colour.
        colour: Colour,
    },
}

/// What a primitive represents (the SVG `class`; tests select primitives by it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Canvas background.
    Background,
    /// Title.
    Title,
    /// Plot-area frame.
    Frame,
    /// Tick mark.
    Tick,
    /// Tick label.
    TickLabel,
    /// Axis label.
    AxisLabel,
    /// Data marker of scatter series `k` (cloud plot).
    Marker(usize),
    /// Fitted median line of fit `k`: EDP = a·IMᵇ (cloud plot).
    Median(usize),
    /// Dispersion band line of fit `k`: a·IMᵇ·exp(±β) (cloud plot).
    Band(usize),
    /// Horizontal capacity (limit-state) line (cloud plot).
    Capacity,
    /// Fragility curve of series `k`.
    Curve(usize),
    /// Empirical-CDF point of series `k` (fragility plot).
    Empirical(usize),
    /// Binary outcome (0/1) of series `k` (fragility plot).
    Outcome(usize),
    /// Profile polyline of series `k` (profile plot).
    Profile(usize),
    /// Dashed reference profile `k` (profile plot, e.g. the design values).
    Reference(usize),
    /// Legend swatch, frame or text.
    Legend,
}

impl Role {
    /// SVG class name.
    pub fn class(&self) -> &'static str {
        match self {
            Role::Background => "background",
            Role::Title => "title",
            Role::Frame => "frame",
            Role::Tick => "tick",
            Role::TickLabel => "tick-label",
            Role::AxisLabel => "axis-label",
            Role::Marker(_) => "marker",
            Role::Median(_) => "median",
            Role::Band(_) => "band",
            Role::Capacity => "capacity",
            Role::Curve(_) => "curve",
            Role::Empirical(_) => "empirical",
            Role::Outcome(_) => "outcome",
            Role::Profile(_) => "profile",
            Role::Reference(_) => "reference",
            Role::Legend => "legend",
        }
    }

    /// Series (or fit) index, if the role has one.
    pub fn series(&self) -> Option<usize> {
        match *self {
            Role::Marker(k) | Role::Median(k) | Role::Band(k) | Role::Curve(k) | Role::Empirical(k) | Role::Outcome(k) | Role::Profile(k) | Role::Reference(k) => Some(k),
            _ => None,
        }
    }
}

/// A shape with its meaning.
#[derive(Debug, Clone, PartialEq)]
pub struct Primitive {
    /// What it represents.
    pub role: Role,
    /// What is drawn.
    pub shape: Shape,
}

/// A linear or logarithmic map from data values to canvas coordinates (public counterpart of the
/// SVG helpers' axis, so that callers and tests can invert drawn coordinates).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisMap {
    /// Data value at `p0`.
    pub lo: f64,
    /// Data value at `p1`.
    pub hi: f64,
    /// Logarithmic mapping.
    pub log: bool,
    /// Canvas coordinate of `lo`.
    pub p0: f64,
    /// Canvas coordinate of `hi`.
    pub p1: f64,
}

impl AxisMap {
    /// Canvas coordinate of a data value.
    pub fn to_canvas(&self, v: f64) -> f64 {
        self.inner().map(v)
    }

    /// Data value at a canvas coordinate (inverse of [`AxisMap::to_canvas`]).
    pub fn to_data(&self, p: f64) -> f64 {
        let t = (p - self.p0) / (self.p1 - self.p0);
        if self.log {
            (self.lo.ln() + t * (self.hi.ln() - self.lo.ln())).exp()
        } else {
            self.lo + t * (self.hi - self.lo)
        }
    }

    pub(crate) fn inner(&self) -> Axis {
        Axis { lo: self.lo, hi: self.hi, log: self.log, p0: self.p0, p1: self.p1 }
    }
}

/// A complete figure: canvas size, the two axis maps and the primitives in drawing order.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// Title (also the SVG `<title>`).
    pub title: String,
    /// Canvas width.
    pub width: f64,
    /// Canvas height.
    pub height: f64,
    /// Horizontal data → canvas map.
    pub x_axis: AxisMap,
    /// Vertical data → canvas map.
    pub y_axis: AxisMap,
    /// Primitives, painted in order (later on top).
    pub primitives: Vec<Primitive>,
}

impl Scene {
    /// A blank scene on the standard canvas with white background and the title.
    pub(crate) fn new(title: &str, x_axis: AxisMap, y_axis: AxisMap) -> Self {
        let mut s = Self { title: title.to_string(), width: svg::WIDTH, height: svg::HEIGHT, x_axis, y_axis, primitives: Vec::new() };
        s.push(Role::Background, Shape::Rect { x: 0.0, y: 0.0, width: svg::WIDTH, height: svg::HEIGHT, fill: Some(Colour::WHITE), stroke: None });
        s.push(Role::Title, text(((svg::LEFT + svg::RIGHT) / 2.0, svg::TOP - 18.0), title, 16.0, Anchor::Middle));
        s
    }

    pub(crate) fn push(&mut self, role: Role, shape: Shape) {
        self.primitives.push(Primitive { role, shape });
    }

    /// The SVG document of the scene.
    pub fn to_svg(&self) -> String {
        svg::scene_to_svg(self)
    }

    /// The PNG image of the scene (`PNG_SCALE`× the canvas, RGBA 8-bit).
    pub fn to_png(&self) -> Result<Vec<u8>, crate::OutputError> {
        super::png::scene_to_png(self)
    }

    /// Frame, ticks, tick labels and axis labels (as the contour plots' axes).
    pub(crate) fn axes(&mut self, x_label: &str, y_label: &str) {
        let (xa, ya) = (self.x_axis, self.y_axis);
        self.push(Role::Frame, Shape::Rect { x: svg::LEFT, y: svg::TOP, width: svg::RIGHT - svg::LEFT, height: svg::BOTTOM - svg::TOP, fill: None, stroke: Some((Colour::BLACK, 1.0)) });
        for v in xa.inner().ticks() {
            let x = xa.to_canvas(v);
            self.push(Role::Tick, line((x, svg::BOTTOM), (x, svg::BOTTOM + 6.0), Colour::BLACK, 1.0));
            self.push(Role::TickLabel, text((x, svg::BOTTOM + 20.0), &svg::label(v), 12.0, Anchor::Middle));
        }
        self.push(Role::AxisLabel, text(((svg::LEFT + svg::RIGHT) / 2.0, svg::BOTTOM + 45.0), x_label, 14.0, Anchor::Middle));
        for v in ya.inner().ticks() {
            let y = ya.to_canvas(v);
            self.push(Role::Tick, line((svg::LEFT - 6.0, y), (svg::LEFT, y), Colour::BLACK, 1.0));
            self.push(Role::TickLabel, text((svg::LEFT - 9.0, y + 4.0), &svg::label(v), 12.0, Anchor::End));
        }
        let mut label = text((svg::LEFT - 55.0, (svg::TOP + svg::BOTTOM) / 2.0), y_label, 14.0, Anchor::Middle);
        if let Shape::Text { vertical, .. } = &mut label {
            *vertical = true;
        }
        self.push(Role::AxisLabel, label);
    }

    /// A marker of the given shape centred at `c` with "radius" `r`.
    pub(crate) fn marker(&mut self, role: Role, shape: MarkerShape, c: (f64, f64), r: f64, fill: Colour) {
        let (x, y) = c;
        let s = match shape {
            MarkerShape::Circle => Shape::Circle { centre: c, radius: r, fill },
            MarkerShape::Square => {
                let h = r * 0.886; // same area as the circle
                Shape::Polygon { points: vec![(x - h, y - h), (x + h, y - h), (x + h, y + h), (x - h, y + h)], fill }
            }
            MarkerShape::Triangle => {
                let h = r * 1.2;
                Shape::Polygon { points: vec![(x, y - h), (x + h * 0.866, y + h * 0.5), (x - h * 0.866, y + h * 0.5)], fill }
            }
            MarkerShape::Diamond => {
                let h = r * 1.25;
                Shape::Polygon { points: vec![(x, y - h), (x + h, y), (x, y + h), (x - h, y)], fill }
            }
        };
        self.push(role, s);
    }
}

/// A legend, stacked downwards at the right of the plot area.
pub(crate) struct Legend {
    y: f64,
}

/// What a legend entry shows left of its text.
pub(crate) enum Swatch {
    Marker(MarkerShape, Colour),
    Line(Colour, f64, Option<[f64; 2]>),
}

impl Legend {
    pub(crate) fn new() -> Self {
        Self { y: svg::TOP + 8.0 }
    }

    pub(crate) fn entry(&mut self, scene: &mut Scene, swatch: Swatch, label: &str) {
        let x0 = svg::RIGHT + 14.0;
        let yc = self.y;
        match swatch {
            Swatch::Marker(shape, colour) => scene.marker(Role::Legend, shape, (x0 + 11.0, yc), 4.0, colour),
            Swatch::Line(colour, width, dash) => scene.push(Role::Legend, Shape::Line { from: (x0, yc), to: (x0 + 22.0, yc), colour, width, dash }),
        }
        scene.push(Role::Legend, text((x0 + 28.0, yc + 4.0), label, 11.0, Anchor::Start));
        self.y += 18.0;
    }

    /// A text-only line under the previous entry (e.g. the fitted parameters).
    pub(crate) fn note(&mut self, scene: &mut Scene, label: &str) {
        let x0 = svg::RIGHT + 14.0;
        scene.push(Role::Legend, text((x0 + 28.0, self.y + 1.0), label, 10.0, Anchor::Start));
        self.y += 16.0;
    }
}

pub(crate) fn line(from: (f64, f64), to: (f64, f64), colour: Colour, width: f64) -> Shape {
    Shape::Line { from, to, colour, width, dash: None }
}

pub(crate) fn text(at: (f64, f64), s: &str, size: f64, anchor: Anchor) -> Shape {
    Shape::Text { at, text: s.to_string(), size, anchor, vertical: false, colour: Colour::BLACK }
}

/// A logarithmic data range `[lo, hi]` (both > 0) widened by 4 % of its span in log space on
/// each side (at least a factor 1.1), or by a factor 2 around a single value.
pub(crate) fn padded_log_range(lo: f64, hi: f64) -> (f64, f64) {
    if hi <= lo {
        return (lo / 2.0, hi * 2.0);
    }
    let pad = (hi / lo).powf(0.04).max(1.1);
    (lo / pad, hi * pad)
}

/// The four renderers every scene-based plot offers, as inherent methods on `$plot` (which
/// provides `fn scene(&self) -> Result<Scene, OutputError>`): `to_svg`, `to_png`, `write_svg`,
/// `write_png`. Each validates through `scene()` first; writes are atomic
/// ([`crate::write_atomic`]).
macro_rules! scene_renderers {
    ($plot:ident) => {
        impl $plot {
            /// The SVG document (validates first).
            pub fn to_svg(&self) -> Result<String, $crate::OutputError> {
                Ok(self.scene()?.to_svg())
            }

            /// The PNG image (validates first); `PNG_SCALE`× the SVG canvas, 8-bit RGBA.
            pub fn to_png(&self) -> Result<Vec<u8>, $crate::OutputError> {
                self.scene()?.to_png()
            }

            #[doc = concat!("Writes [`", stringify!($plot), "::to_svg`] to `path` atomically ([`crate::write_atomic`]).")]
            pub fn write_svg(&self, path: &::std::path::Path) -> Result<(), $crate::OutputError> {
                $crate::write_atomic(path, self.to_svg()?.as_bytes())
            }

            #[doc = concat!("Writes [`", stringify!($plot), "::to_png`] to `path` atomically ([`crate::write_atomic`]).")]
            pub fn write_png(&self, path: &::std::path::Path) -> Result<(), $crate::OutputError> {
                $crate::write_atomic(path, &self.to_png()?)
            }
        }
    };
}
pub(crate) use scene_renderers;
