//! Vector figures: a scenario and its plans as an SVG document (pure Rust, no web or GPU types,
//! so the page can offer the same export as the `veer svg` command).
//!
//! The figure shows what the canvas shows ([`crate::scene`]), layer by layer in
//! [`Layer::ALL`] order, in the same [`Theme`] colours and widths; each layer is a `<g>` with
//! `data-layer`. Geometry is exact and checkable:
//!
//! - everything drawn in the world sits in one group, `<g id="world" transform="matrix(k 0 0
//!   -k tx ty)">`, whose coordinates are world metres (y up): the transform alone scales to
//!   pixels and flips y;
//! - an arc of a path is one elliptical-arc command `A r r 0 large-arc sweep x y` from its start
//!   to its end point (SVG 1.1 §8.3.8, endpoint parameterisation of §F.6.5), split in two only
//!   where that form cannot pin the circle down (see [`arc_pieces`]); a line is `L x y`;
//!   obstacles, safety rings and turn circles are `<circle>`s;
//! - numbers are written so that they read back as the same `f64` (shortest round-trip form);
//!   nothing non-finite is ever written: an element with a NaN or infinite number is left out;
//! - each path element names its vehicle and path: `data-vehicle="uav1"`, `data-path` one of
//!   `direct`, `left`, `right`, `chosen` (the chosen one also has `data-side`).
//!
//! Widths and dash lengths are theme pixels divided by the zoom, so the figure looks like the
//! canvas at the same size. The document states the result in words in `<title>` and `<desc>`
//! for screen readers.

use std::f64::consts::{PI, TAU};
use std::fmt::Write as _;

use glam::DVec2;

use crate::camera::Camera;
use crate::scene::{self, grid, Layer};
use crate::summary;
use crate::theme::{Srgba, Theme};
use veer_core::avoid::{Chosen, Side, VehicleAvoidance};
use veer_core::geom::{Circle, Turn};
use veer_core::path::{Arc, Path, Segment};
use veer_formats::scenario::ScenarioError;
use veer_formats::scenario::{Scenario, Vehicle};
use veer_formats::timeline::Flown;

/// Margin round the scene when the figure fits it (px), as the app's camera fit leaves.
pub const FIT_MARGIN_PX: f64 = 40.0;
/// Default output size (px), as `veer svg` writes it.
pub const DEFAULT_SIZE_PX: [u32; 2] = [900, 600];
/// How close (radians) a sweep may come to π or 2π before an arc is drawn in two pieces.
pub const SPLIT_EPS: f64 = 0.01;
/// Dash pattern of the construction circles (px).
pub const CONSTRUCTION_DASH_PX: [f64; 2] = [3.0, 3.0];
/// Dash pattern of the safety rings (px), as the canvas draws them.
pub const SAFETY_DASH_PX: [f64; 2] = [6.0, 4.0];
/// The aircraft glyph's outline in units of its length (x forward, y left): nose, left wing
/// tip, tail notch, right wing tip — the polygon of `shaders/glyph.wgsl`.
pub const AIRCRAFT_OUTLINE: [[f64; 2]; 4] = [[0.5, 0.0], [-0.5, 0.4], [-0.25, 0.0], [-0.5, -0.4]];

/// The world rectangle a figure shows (metres): lower-left and upper-right corners.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewBox {
    /// The lower-left corner.
    pub lo: DVec2,
    /// The upper-right corner.
    pub hi: DVec2,
}

/// The largest figure side (px) the CLI and the page accept.
pub const MAX_SIZE_PX: u32 = 100_000;

/// The view box `[x0, y0, x1, y1]` (world metres, lower-left then upper-right), checked: finite
/// numbers with x1 > x0 and y1 > y0.
pub fn view_box([x0, y0, x1, y1]: [f64; 4]) -> Result<ViewBox, String> {
    if ![x0, y0, x1, y1].iter().all(|v| v.is_finite()) {
        return Err(format!(
            "the view {x0},{y0},{x1},{y1} must be four finite numbers"
        ));
    }
    if !(x1 > x0 && y1 > y0) {
        return Err(format!(
            "the view {x0},{y0},{x1},{y1} must have x1 > x0 and y1 > y0"
        ));
    }
    Ok(ViewBox {
        lo: DVec2::new(x0, y0),
        hi: DVec2::new(x1, y1),
    })
}

/// What a figure shows, and how large.
#[derive(Clone, Debug, PartialEq)]
pub struct SvgOptions {
    /// Which layers are shown (the construction: the start and goal turn circles and the
    /// chosen path's segment joins).
    pub shown: scene::Shown,
    /// The world box to show, fitted inside the figure with its aspect kept (centred, no
    /// margin); `None` fits the whole scene with a [`FIT_MARGIN_PX`] margin.
    pub view: Option<ViewBox>,
    /// Output size in px (each at least 1).
    pub size_px: [u32; 2],
    /// The colours and widths it is drawn in.
    pub theme: Theme,
}

impl Default for SvgOptions {
    fn default() -> Self {
        Self {
            shown: scene::Shown::default(),
            view: None,
            size_px: DEFAULT_SIZE_PX,
            theme: Theme::default(),
        }
    }
}

/// Validates and plans `scenario` (as [`veer_formats::plan::plan`] does, with the same errors) and
/// draws the figure: what `veer svg` writes. As the page, it draws the planner's first answer
/// ([`veer_formats::plan::drawn_plans`]: the book's construction) and over it, as the chosen path, the
/// shortest path `veer plan` reports ([`veer_formats::plan::best_plans`]).
/// A team arriving together is drawn flying its stretched paths ([`veer_formats::plan::drawn`]).
pub fn figure_for(scenario: &Scenario, options: &SvgOptions) -> Result<String, ScenarioError> {
    scenario.validate()?;
    Ok(figure_drawn(
        scenario,
        &veer_formats::plan::drawn(scenario)?,
        options,
    ))
}

/// The figure of what [`veer_formats::plan::drawn`] gives: [`figure_with_best`], each vehicle
/// of a team arriving together drawn along its stretched flight, what the stretch adds (a
/// loiter turn's circle, a leg's grown turns) round its circles dashed in the highlight colour,
/// as the canvas draws it ([`crate::scene::build_flown`]).
pub fn figure_drawn(
    scenario: &Scenario,
    drawn: &veer_formats::plan::Drawn,
    options: &SvgOptions,
) -> String {
    Figure::new(
        scenario,
        &drawn.plans,
        &drawn.best,
        &drawn.flown,
        drawn.together.as_ref(),
        options,
    )
    .document()
}

/// The figure of `scenario` with one plan per vehicle (`None` where planning failed outright,
/// as [`crate::scene::build`] takes them), as a complete SVG document ending in a newline.
pub fn figure(
    scenario: &Scenario,
    plans: &[Option<VehicleAvoidance>],
    options: &SvgOptions,
) -> String {
    figure_with_best(scenario, plans, &[], options)
}

/// [`figure`], with vehicle `i`'s chosen path taken from `best[i]` where that is given, as
/// [`crate::scene::build_with_best`] draws it: the chosen path, its turn circles and segment
/// notes, the turns it makes past the book's (touching and free turns) in the construction,
/// and its shortening said in `<desc>`.
pub fn figure_with_best(
    scenario: &Scenario,
    plans: &[Option<VehicleAvoidance>],
    best: &[Option<VehicleAvoidance>],
    options: &SvgOptions,
) -> String {
    Figure::new(scenario, plans, best, &[], None, options).document()
}

/// The camera the figure is seen through: the options' view box, or the scene fitted (the PNG
/// export sees the same, `veer_render::raster`).
pub fn camera(
    scenario: &Scenario,
    plans: &[Option<VehicleAvoidance>],
    best: &[Option<VehicleAvoidance>],
    options: &SvgOptions,
) -> Camera {
    camera_flown(scenario, plans, best, &[], options)
}

/// [`camera`], the fitted scene holding the stretched flights `flown` too.
pub fn camera_flown(
    scenario: &Scenario,
    plans: &[Option<VehicleAvoidance>],
    best: &[Option<VehicleAvoidance>],
    flown: &[Option<Flown>],
    options: &SvgOptions,
) -> Camera {
    let size = options.size_px.map(|v| v.max(1));
    match options.view {
        Some(v) if v.lo.is_finite() && v.hi.is_finite() => {
            Camera::fit(v.lo.min(v.hi), v.lo.max(v.hi), size, 0.0)
        }
        _ => {
            let (mut lo, mut hi) = scene::bounds(scenario, plans, best);
            for seg in flown.iter().flatten().flat_map(|f| f.path.segments()) {
                let (a, b) = seg.bounds();
                (lo, hi) = (lo.min(a), hi.max(b));
            }
            Camera::fit(lo, hi, size, FIT_MARGIN_PX)
        }
    }
}

/// The name of a layer as `data-layer` writes it.
pub fn layer_name(layer: Layer) -> &'static str {
    match layer {
        Layer::Grid => "grid",
        Layer::Obstacles => "obstacles",
        Layer::SafetyCircles => "safety-circles",
        Layer::Construction => "construction",
        Layer::Direct => "direct",
        Layer::Candidates => "candidates",
        Layer::Chosen => "chosen",
        Layer::Poses => "poses",
        Layer::Highlights => "highlights",
    }
}

// --- numbers and text ------------------------------------------------------------------------

/// `v` as SVG writes it: the shortest decimal that reads back as the same `f64` (exponent form
/// outside 1e-5..1e15, which SVG's number grammar allows), `0` for ±0; `None` for NaN or ±∞,
/// which SVG has no way to write.
pub fn number(v: f64) -> Option<String> {
    if !v.is_finite() {
        return None;
    }
    if v == 0.0 {
        return Some("0".into());
    }
    let a = v.abs();
    Some(if (1e-5..1e15).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    })
}

/// `x y` of a point, or `None` if it is not finite.
fn point(p: DVec2) -> Option<String> {
    Some(format!("{} {}", number(p.x)?, number(p.y)?))
}

/// `s` escaped for an XML attribute or text; characters XML 1.0 cannot hold become U+FFFD.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' | '\n' | '\r' => out.push(c),
            c if (c as u32) < 0x20 || c == '\u{fffe}' || c == '\u{ffff}' => out.push('\u{fffd}'),
            c => out.push(c),
        }
    }
    out
}

// --- path data -------------------------------------------------------------------------------

/// The sweeps an arc of sweep `s` is drawn in, in order, adding up to `s`.
///
/// One piece wherever the endpoint form of §F.6.5 determines the circle well. Two where it does
/// not: near 2π the end points nearly coincide (and at 2π exactly the arc would be dropped,
/// §F.5), so the centre's direction is lost; near π the chord is nearly a diameter, so the
/// centre's offset is the square root of a difference of nearly equal numbers (F.6.5.2) and the
/// radius correction of F.6.6 may kick in. A third of the sweep then its remaining two thirds
/// are both well away from π and 2π. Depth-limited, so that an absurd sweep (the planner's
/// are below 2π) still gives a bounded number of pieces.
pub fn arc_pieces(s: f64) -> Vec<f64> {
    fn split(s: f64, depth: u32, out: &mut Vec<f64>) {
        let ill = s >= TAU - SPLIT_EPS || (s - PI).abs() < SPLIT_EPS;
        if ill && depth > 0 {
            split(s / 3.0, depth - 1, out);
            split(s - s / 3.0, depth - 1, out);
        } else {
            out.push(s);
        }
    }
    let mut out = Vec::new();
    split(s, 4, &mut out);
    out
}

/// The arc commands of `arc` from its start point (the current point) to its end point.
///
/// `A r r 0 large-arc sweep x y` (§F.6.2): a circle has rx = ry = r and no rotation; the
/// large-arc flag is 1 for a piece over π; the sweep flag is 1 for the "positive-angle"
/// direction, from +x towards +y of the user space, which inside the world group is world y
/// up: counter-clockwise, a left turn.
fn arc_data(arc: &Arc, out: &mut String) -> Option<()> {
    let sign = arc.turn.sign();
    let sweep_flag = u8::from(arc.turn == Turn::Left);
    let r = number(arc.radius)?;
    let circle = Circle::new(arc.center, arc.radius);
    let pieces = arc_pieces(arc.sweep);
    let mut turned = 0.0;
    for (i, piece) in pieces.iter().enumerate() {
        turned += piece;
        let to = if i + 1 == pieces.len() {
            arc.end()
        } else {
            circle.point_at(arc.start_angle + sign * turned)
        };
        let large = u8::from(*piece > PI);
        write!(out, " A {r} {r} 0 {large} {sweep_flag} {}", point(to)?).ok()?;
    }
    Some(())
}

/// SVG path data of `path`: `M` at its start, then one command (or two, see [`arc_pieces`])
/// per segment of non-zero length; each starts where the previous one ended, as the segments
/// join. `None` when nothing would be drawn (no segment of non-zero length) or a number is not
/// finite.
pub fn path_data(path: &Path) -> Option<String> {
    let drawn = || path.segments().iter().filter(|s| s.length() > 0.0);
    let first = drawn().next()?;
    let mut out = format!("M {}", point(first.start())?);
    for seg in drawn() {
        match seg {
            Segment::Line(l) => write!(out, " L {}", point(l.end)?).ok()?,
            Segment::Arc(a) => arc_data(a, &mut out)?,
        }
    }
    Some(out)
}

/// The direct path cut into stretches, each with whether it is unsafe, in flight order.
fn direct_stretches(plan: &VehicleAvoidance) -> Vec<(Path, bool)> {
    let mut out = Vec::new();
    let mut s = 0.0;
    let mut spans = Vec::new();
    crate::scene::unsafe_spans(plan, &mut spans);
    for (a, b) in spans {
        out.push((plan.direct.part(s, a), false));
        out.push((plan.direct.part(a, b), true));
        s = b;
    }
    out.push((plan.direct.part(s, f64::INFINITY), false));
    out
}

// --- the document ----------------------------------------------------------------------------

/// A stroke: colour, width and dash pattern in px.
#[derive(Clone, Copy, Debug)]
struct Stroke {
    color: Srgba,
    width_px: f64,
    dash_px: Option<[f64; 2]>,
}

/// One figure being written.
struct Figure<'a> {
    scenario: &'a Scenario,
    plans: &'a [Option<VehicleAvoidance>],
    /// Shortest plans whose chosen paths are drawn instead (see [`figure_with_best`]).
    best: &'a [Option<VehicleAvoidance>],
    /// A team arriving together: each vehicle's stretched flight, drawn as its chosen path.
    flown: &'a [Option<Flown>],
    /// A team arriving together: how (said in `<desc>`).
    together: Option<&'a veer_core::arrival::Together>,
    options: &'a SvgOptions,
    theme: &'a Theme,
    camera: Camera,
    /// World metres per px: px widths × this are world widths.
    metres_per_px: f64,
}

impl<'a> Figure<'a> {
    /// The figure of these plans, seen through [`camera_flown`]'s camera.
    fn new(
        scenario: &'a Scenario,
        plans: &'a [Option<VehicleAvoidance>],
        best: &'a [Option<VehicleAvoidance>],
        flown: &'a [Option<Flown>],
        together: Option<&'a veer_core::arrival::Together>,
        options: &'a SvgOptions,
    ) -> Self {
        let camera = camera_flown(scenario, plans, best, flown, options);
        Figure {
            scenario,
            plans,
            best,
            flown,
            together,
            options,
            theme: &options.theme,
            camera,
            metres_per_px: 1.0 / camera.pixels_per_metre,
        }
    }
}

/// `fill` and `fill-opacity` of a colour (SVG 1.1 has no `#rrggbbaa`).
fn paint(name: &str, c: Srgba) -> String {
    let [r, g, b, a] = c.0;
    let mut out = format!(" {name}=\"#{r:02x}{g:02x}{b:02x}\"");
    if a != 255 {
        let _ = write!(out, " {name}-opacity=\"{}\"", f64::from(a) / 255.0);
    }
    out
}

impl Figure<'_> {
    fn document(&self) -> String {
        let [w, h] = self.options.size_px.map(|v| v.max(1));
        let mut out = String::new();
        out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        let _ = writeln!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{w}\" \
             height=\"{h}\" viewBox=\"0 0 {w} {h}\" role=\"img\" aria-labelledby=\"title desc\">"
        );
        let _ = writeln!(out, "<title id=\"title\">{}</title>", escape(&self.title()));
        let _ = writeln!(
            out,
            "<desc id=\"desc\">{}</desc>",
            escape(&self.description())
        );
        let _ = writeln!(
            out,
            "<rect id=\"background\" x=\"0\" y=\"0\" width=\"{w}\" height=\"{h}\"{}/>",
            paint("fill", self.theme.background)
        );
        let _ = writeln!(out, "<g id=\"world\" transform=\"{}\">", self.transform());
        for layer in Layer::ALL {
            let name = layer_name(layer);
            let _ = writeln!(out, "<g id=\"layer-{name}\" data-layer=\"{name}\">");
            for element in self.layer(layer) {
                out.push_str(&element);
                out.push('\n');
            }
            out.push_str("</g>\n");
        }
        out.push_str("</g>\n</svg>\n");
        out
    }

    /// World metres → px (y down): `matrix(k 0 0 -k tx ty)`, as [`Camera::world_to_screen`].
    fn transform(&self) -> String {
        let k = self.camera.pixels_per_metre;
        let origin = self.camera.world_to_screen(DVec2::ZERO);
        let n = |v: f64| number(v).unwrap_or_else(|| "0".into());
        format!(
            "matrix({} 0 0 {} {} {})",
            n(k),
            n(-k),
            n(origin.x),
            n(origin.y)
        )
    }

    fn layer(&self, layer: Layer) -> Vec<String> {
        let o = self.options;
        match layer {
            Layer::Grid if o.shown.grid => self.grid(),
            Layer::Obstacles => self.obstacles(),
            Layer::SafetyCircles => self.safety_circles(),
            Layer::Construction if o.shown.construction => self.construction(),
            Layer::Direct if o.shown.direct => self.direct(),
            Layer::Candidates => self.candidates(),
            Layer::Chosen => self.chosen(),
            Layer::Poses => self.poses(),
            _ => Vec::new(),
        }
    }

    /// The stroke attributes of `s`, in world units.
    fn stroke(&self, s: Stroke) -> String {
        let width = number(s.width_px * self.metres_per_px).unwrap_or_else(|| "1".into());
        let mut out = format!(
            " fill=\"none\"{} stroke-width=\"{width}\" stroke-linejoin=\"round\"",
            paint("stroke", s.color)
        );
        match s.dash_px.and_then(|[d, g]| {
            Some((
                number(d * self.metres_per_px)?,
                number(g * self.metres_per_px)?,
            ))
        }) {
            Some((d, g)) => {
                let _ = write!(out, " stroke-linecap=\"butt\" stroke-dasharray=\"{d} {g}\"");
            }
            None => out.push_str(" stroke-linecap=\"round\""),
        }
        out
    }

    /// A `<path>` of `path` with `attrs` and `stroke`, or `None` when nothing would be drawn.
    fn path_element(&self, path: &Path, attrs: &str, stroke: Stroke) -> Option<String> {
        let d = path_data(path)?;
        Some(format!("<path{attrs} d=\"{d}\"{}/>", self.stroke(stroke)))
    }

    fn circle(&self, c: DVec2, r: f64, attrs: &str, style: &str) -> Option<String> {
        Some(format!(
            "<circle{attrs} cx=\"{}\" cy=\"{}\" r=\"{}\"{style}/>",
            number(c.x)?,
            number(c.y)?,
            number(r)?
        ))
    }

    fn grid(&self) -> Vec<String> {
        let step = grid::spacing(self.camera.pixels_per_metre, grid::MIN_SPACING_PX);
        let (lo, hi) = self.camera.visible();
        let mut d = String::new();
        for x in grid::lines(lo.x, hi.x, step) {
            let (a, b) = (DVec2::new(x, lo.y), DVec2::new(x, hi.y));
            if let (Some(a), Some(b)) = (point(a), point(b)) {
                let _ = write!(d, "M {a} L {b} ");
            }
        }
        for y in grid::lines(lo.y, hi.y, step) {
            let (a, b) = (DVec2::new(lo.x, y), DVec2::new(hi.x, y));
            if let (Some(a), Some(b)) = (point(a), point(b)) {
                let _ = write!(d, "M {a} L {b} ");
            }
        }
        if d.is_empty() {
            return Vec::new();
        }
        let stroke = Stroke {
            color: self.theme.grid,
            width_px: 1.0,
            dash_px: None,
        };
        vec![format!(
            "<path class=\"grid\" data-step=\"{}\" d=\"{}\"{}/>",
            number(step).unwrap_or_default(),
            d.trim_end(),
            self.stroke(stroke)
        )]
    }

    fn obstacles(&self) -> Vec<String> {
        let fill = paint("fill", self.theme.obstacle_fill);
        self.scenario
            .obstacles
            .iter()
            .filter_map(|o| {
                let attrs = format!(" class=\"obstacle\" data-obstacle=\"{}\"", escape(&o.id));
                self.circle(o.center(), o.radius, &attrs, &fill)
            })
            .collect()
    }

    fn safety_circles(&self) -> Vec<String> {
        let style = self.stroke(Stroke {
            color: self.theme.safety_ring,
            width_px: f64::from(self.theme.safety_ring_px),
            dash_px: Some(SAFETY_DASH_PX),
        });
        self.scenario
            .obstacles
            .iter()
            .filter_map(|o| {
                let attrs = format!(" class=\"safety\" data-obstacle=\"{}\"", escape(&o.id));
                self.circle(o.center(), o.safety_radius(), &attrs, &style)
            })
            .collect()
    }

    /// Both turn circles of each start and goal pose (dashed; the flown ones wider), dots at
    /// the chosen path's segment joins, each candidate's avoidance circles, rotation arrows and
    /// tangent points, and the chosen path's segment notes.
    fn construction(&self) -> Vec<String> {
        let style = self.stroke(Stroke {
            color: self.theme.construction,
            width_px: 1.0,
            dash_px: Some(CONSTRUCTION_DASH_PX),
        });
        // The circles the chosen path turns on at either end, wider (as on the canvas).
        let flown = self.stroke(Stroke {
            color: self.theme.construction,
            width_px: 2.5,
            dash_px: Some(CONSTRUCTION_DASH_PX),
        });
        let mut out = Vec::new();
        for (i, v) in self.scenario.vehicles.iter().enumerate() {
            let chosen = self.shown(i).map(|(_, p)| p);
            for (which, c, used) in scene::turn_circles(v, chosen) {
                let attrs = format!(
                    " class=\"turn-circle\" data-vehicle=\"{}\" data-pose=\"{which}\" \
                     data-turn=\"{}\"{}",
                    escape(&v.id),
                    c.turn.letter(),
                    if used { " data-flown=\"true\"" } else { "" }
                );
                let style = if used { &flown } else { &style };
                out.extend(self.circle(c.center, c.radius, &attrs, style));
            }
        }
        let dot = paint("fill", self.theme.construction);
        let stretch = self.stroke(Stroke {
            color: self.theme.highlight,
            width_px: 1.5,
            dash_px: Some(CONSTRUCTION_DASH_PX),
        });
        for (i, v) in self.scenario.vehicles.iter().enumerate() {
            let chosen = self.shown(i).map(|(_, p)| p);
            for seg in chosen.into_iter().flat_map(Path::segments) {
                let attrs = format!(" class=\"join\" data-vehicle=\"{}\"", escape(&v.id));
                out.extend(self.circle(seg.start(), 3.0 * self.metres_per_px, &attrs, &dot));
            }
            let plan = self.plans.get(i).unwrap_or(&None);
            let shorter = scene::shorter_chosen(self.best, i, plan);
            out.extend(self.avoidance(v, plan.as_ref(), shorter));
            // What a stretch adds, round its circles in the highlight colour.
            if let Some(Some(f)) = self.flown.get(i) {
                let unstretched = plan.as_ref().and_then(VehicleAvoidance::chosen_path);
                let attrs = format!(" class=\"stretch\" data-vehicle=\"{}\"", escape(&v.id));
                for c in scene::stretched_circles(&f.path, unstretched) {
                    out.extend(self.circle(c.center, c.radius, &attrs, &stretch));
                }
            }
            out.extend(chosen.map(|p| self.notes(p)).unwrap_or_default());
        }
        out
    }

    /// Vehicle `i`'s path drawn as the chosen one, and which it is ([`scene::flown_chosen`]).
    fn shown(&self, i: usize) -> Option<(Chosen, &Path)> {
        scene::flown_chosen(self.best, self.flown, i, self.plans.get(i)?)
    }

    /// As on the canvas: each candidate's avoidance circles (the arcs between its first and
    /// last segment, as whole circles), an arrowhead on each such arc for the sense of rotation,
    /// and its tangent points; the same for the `shorter` chosen path (`data-side="chosen"`: its
    /// touching and free turns).
    fn avoidance(
        &self,
        v: &Vehicle,
        plan: Option<&VehicleAvoidance>,
        shorter: Option<&Path>,
    ) -> Vec<String> {
        let thin = Stroke {
            color: self.theme.construction,
            width_px: 1.0,
            dash_px: Some(CONSTRUCTION_DASH_PX),
        };
        let solid = self.stroke(Stroke {
            dash_px: None,
            width_px: 2.5,
            ..thin
        });
        let dashed = self.stroke(thin);
        let dot = paint("fill", self.theme.construction);
        let mut out = Vec::new();
        let candidates = plan.into_iter().flat_map(|p| &p.candidates);
        let paths = candidates.map(|c| (c.side.name(), &c.path));
        for (side, path) in paths.chain(shorter.map(|p| ("chosen", p))) {
            let attrs = |class: &str| {
                format!(
                    " class=\"{class}\" data-vehicle=\"{}\" data-side=\"{side}\"",
                    escape(&v.id),
                )
            };
            for seg in path.segments() {
                out.extend(self.circle(
                    seg.start(),
                    3.0 * self.metres_per_px,
                    &attrs("tangent-point"),
                    &dot,
                ));
            }
            for a in scene::avoidance_arcs(path) {
                out.extend(self.circle(a.center, a.radius, &attrs("avoidance"), &dashed));
                let (tip, [p, q]) = scene::rotation_arrow(a, self.metres_per_px);
                if let (Some(p), Some(q), Some(t)) = (point(p), point(q), point(tip)) {
                    out.push(format!(
                        "<path{} d=\"M {p} L {t} L {q}\"{solid}/>",
                        attrs("rotation")
                    ));
                }
            }
        }
        out
    }

    /// The chosen path's segments, each its letter and length beside its middle, where it is
    /// long enough in the figure (as the canvas notes them): upright text, so each is placed
    /// with its own transform out of the world's flipped one.
    fn notes(&self, path: &Path) -> Vec<String> {
        let ink = paint("fill", self.theme.chosen_direct);
        let size = number(11.0 * self.metres_per_px).unwrap_or_else(|| "1".into());
        let mut out = Vec::new();
        for seg in path.segments() {
            let Some((at, text)) = scene::segment_note(seg, self.metres_per_px) else {
                continue;
            };
            let Some(at) = point(at) else {
                continue;
            };
            out.push(format!(
                "<text class=\"note\" transform=\"translate({at}) scale(1 -1)\" font-size=\"{size}\" \
                 font-family=\"system-ui, sans-serif\" text-anchor=\"middle\" \
                 dominant-baseline=\"central\"{ink}>{}</text>",
                escape(&text)
            ));
        }
        out
    }

    /// Each vehicle with a plan, with its index.
    fn vehicle_plans(&self) -> impl Iterator<Item = (usize, &Vehicle, &VehicleAvoidance)> {
        self.scenario
            .vehicles
            .iter()
            .zip(self.plans)
            .enumerate()
            .filter_map(|(i, (v, p))| Some((i, v, p.as_ref()?)))
    }

    fn path_width(&self) -> f64 {
        2.0 * f64::from(self.theme.path_half_width_px)
    }

    /// Each direct path in stretches: solid where safe, dashed where it is inside a safety
    /// circle, as the canvas draws it; together they are the whole path.
    fn direct(&self) -> Vec<String> {
        let solid = Stroke {
            color: self.theme.direct_path,
            width_px: 0.75 * self.path_width(),
            dash_px: None,
        };
        let dashed = Stroke {
            dash_px: Some(self.theme.unsafe_dash_px.map(f64::from)),
            ..solid
        };
        let mut out = Vec::new();
        for (_, v, plan) in self.vehicle_plans() {
            for (part, is_unsafe) in direct_stretches(plan) {
                let (span, stroke) = if is_unsafe {
                    ("unsafe", dashed)
                } else {
                    ("safe", solid)
                };
                let attrs = format!(
                    " class=\"path direct {span}\" data-vehicle=\"{}\" data-path=\"direct\" \
                     data-span=\"{span}\"",
                    escape(&v.id)
                );
                out.extend(self.path_element(&part, &attrs, stroke));
            }
        }
        out
    }

    /// Vehicle `k`'s stroke on `side`: its own colour after the first (left solid, right
    /// dashed), as the canvas draws it.
    fn side_stroke(&self, k: usize, side: Side, scale: f64) -> Stroke {
        let width_px = self.path_width() * scale;
        let own = self.theme.vehicle(k);
        match side {
            Side::Left => Stroke {
                color: own.unwrap_or(self.theme.left_path),
                width_px,
                dash_px: None,
            },
            Side::Right => Stroke {
                color: own.unwrap_or(self.theme.right_path),
                width_px,
                dash_px: Some(self.theme.right_dash_px.map(f64::from)),
            },
        }
    }

    fn candidates(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (k, v, plan) in self.vehicle_plans() {
            for c in &plan.candidates {
                let shown = match c.side {
                    Side::Left => self.options.shown.left,
                    Side::Right => self.options.shown.right,
                };
                if !shown {
                    continue;
                }
                let name = c.side.name();
                let attrs = format!(
                    " class=\"path {name}\" data-vehicle=\"{}\" data-path=\"{name}\"",
                    escape(&v.id)
                );
                out.extend(self.path_element(&c.path, &attrs, self.side_stroke(k, c.side, 1.0)));
            }
        }
        out
    }

    /// The path each vehicle flies, wider and solid, in its side's colour (the chosen-direct
    /// ink when no detour is needed).
    fn chosen(&self) -> Vec<String> {
        let scale = f64::from(self.theme.chosen_scale);
        let mut out = Vec::new();
        for (i, v) in self.scenario.vehicles.iter().enumerate() {
            let Some((chosen, path)) = self.shown(i) else {
                continue;
            };
            let stroke = match chosen {
                Chosen::Direct => Stroke {
                    color: self.theme.vehicle(i).unwrap_or(self.theme.chosen_direct),
                    width_px: self.path_width() * scale,
                    dash_px: None,
                },
                Chosen::Left => self.side_stroke(i, Side::Left, scale),
                Chosen::Right => self.side_stroke(i, Side::Right, scale),
            };
            let side = chosen.name();
            let attrs = format!(
                " class=\"path chosen\" data-vehicle=\"{}\" data-path=\"chosen\" \
                 data-side=\"{side}\"",
                escape(&v.id)
            );
            out.extend(self.path_element(
                path,
                &attrs,
                Stroke {
                    dash_px: None,
                    ..stroke
                },
            ));
        }
        out
    }

    /// Start (filled) and goal (outlined) aircraft glyphs, rotated to their headings.
    fn poses(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (k, v) in self.scenario.vehicles.iter().enumerate() {
            let own = self.theme.vehicle(k);
            let start = paint("fill", own.unwrap_or(self.theme.start));
            let goal = format!(
                " fill=\"none\"{} stroke-width=\"{}\" stroke-linejoin=\"round\"",
                paint("stroke", own.unwrap_or(self.theme.goal)),
                number(2.0 * self.metres_per_px).unwrap_or_else(|| "1".into())
            );
            for (which, pose, style) in [
                ("start", v.start.to_pose(), start),
                ("goal", v.goal.to_pose(), goal),
            ] {
                let attrs = format!(
                    " class=\"pose {which}\" data-vehicle=\"{}\" data-pose=\"{which}\"",
                    escape(&v.id)
                );
                out.extend(self.glyph(pose.position, pose.heading, &attrs, &style));
            }
            // A route's waypoints: rings, with a stem along a given heading.
            let r = f64::from(self.theme.pose_marker_px) * self.metres_per_px;
            let line = format!(
                "{} stroke-width=\"{}\"",
                paint("stroke", self.theme.goal),
                number(1.5 * self.metres_per_px).unwrap_or_else(|| "1".into())
            );
            let ring = format!("{}{line}", paint("fill", self.theme.background));
            for (k, w) in v.waypoints().iter().enumerate() {
                let at = DVec2::new(w.x, w.y);
                let attrs = format!(
                    " class=\"pose waypoint\" data-vehicle=\"{}\" data-waypoint=\"{k}\"",
                    escape(&v.id)
                );
                if let Some(h) = w.heading {
                    let tip = at + self.theme.waypoint_stem * r * DVec2::from_angle(h.to_radians());
                    if let (Some(a), Some(b)) = (point(at), point(tip)) {
                        out.push(format!("<path{attrs} d=\"M{a}L{b}\" fill=\"none\"{line}/>"));
                    }
                }
                out.extend(self.circle(at, r, &attrs, &ring));
            }
        }
        out
    }

    /// [`AIRCRAFT_OUTLINE`], `theme.pose_glyph_px` long, at `at` pointing along `heading`.
    fn glyph(&self, at: DVec2, heading: f64, attrs: &str, style: &str) -> Option<String> {
        let size = f64::from(self.theme.pose_glyph_px) * self.metres_per_px;
        let (sin, cos) = heading.sin_cos();
        let mut points = Vec::with_capacity(AIRCRAFT_OUTLINE.len());
        for [x, y] in AIRCRAFT_OUTLINE {
            let local = DVec2::new(x, y) * size;
            let p = at + DVec2::new(cos * local.x - sin * local.y, sin * local.x + cos * local.y);
            points.push(format!("{},{}", number(p.x)?, number(p.y)?));
        }
        Some(format!(
            "<polygon{attrs} points=\"{}\"{style}/>",
            points.join(" ")
        ))
    }

    fn title(&self) -> String {
        let n = self.scenario.vehicles.len();
        let m = self.scenario.obstacles.len();
        let plural = |k: usize, word: &str| {
            if k == 1 {
                format!("1 {word}")
            } else {
                format!("{k} {word}s")
            }
        };
        format!(
            "veer: Dubins paths of {} round {}",
            plural(n, "vehicle"),
            plural(m, "obstacle")
        )
    }

    /// One sentence or two per vehicle: which path it flies, its word and length, and why.
    fn description(&self) -> String {
        let obstacles = veer_formats::plan::static_obstacles(self.scenario).unwrap_or_default();
        let mut lines = Vec::new();
        for (i, v) in self.scenario.vehicles.iter().enumerate() {
            let best = self.best.get(i).and_then(Option::as_ref);
            let Some(plan) = self.plans.get(i).and_then(Option::as_ref).or(best) else {
                lines.push(format!(
                    "{}: no plan (its start, goal or turn radius cannot be planned with).",
                    v.id
                ));
                continue;
            };
            let s = summary::vehicle(self.scenario, i, Ok(plan), &obstacles);
            let flown = s.paths.iter().find(|p| p.chosen);
            let shorter =
                best.and_then(|b| summary::shorter(self.scenario, i, Ok(plan), b, &obstacles));
            lines.push(match (flown, shorter) {
                (Some(p), Some(shorter)) => format!(
                    "{}: the book's construction gives the {} path ({}, {:.1} m). {} {} {} \
                     flies that path.",
                    s.id, p.name, p.word, p.length, s.reason, shorter.sentence, s.id
                ),
                // Arriving together, it flies that path stretched (said below).
                (Some(p), None) if self.together.is_some() => format!(
                    "{} plans the {} path ({}, {:.1} m). {}",
                    s.id, p.name, p.word, p.length, s.reason
                ),
                (Some(p), None) => format!(
                    "{} flies the {} path ({}, {:.1} m). {}",
                    s.id, p.name, p.word, p.length, s.reason
                ),
                (None, _) => s.reason,
            });
        }
        if let Some(t) = self.together {
            lines.push(summary::arrival(self.scenario, t));
        }
        if lines.is_empty() {
            lines.push("No vehicles.".into());
        }
        lines.join(" ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_exactly_and_are_never_non_finite() {
        for v in [
            1.0,
            -2.5,
            0.1,
            1e-7,
            3.061616997868383e-15,
            1e300,
            123456.789,
            -1e20,
        ] {
            let s = number(v).unwrap();
            assert_eq!(s.parse::<f64>().unwrap(), v, "{s}");
        }
        assert_eq!(number(-0.0).as_deref(), Some("0"));
        assert_eq!(number(400.0).as_deref(), Some("400"));
        for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(number(v), None);
        }
    }

    #[test]
    fn arcs_are_one_piece_unless_near_a_half_or_a_whole_turn() {
        for s in [0.0, 1e-9, 1.0, PI - 0.1, PI + 0.1, 5.0, TAU - 0.1] {
            assert_eq!(arc_pieces(s), vec![s]);
        }
        for s in [PI, PI - 0.005, TAU, TAU - 0.005] {
            let p = arc_pieces(s);
            assert_eq!(p.len(), 2, "{s}: {p:?}");
            assert!((p.iter().sum::<f64>() - s).abs() < 1e-12);
        }
        // An absurd sweep still gives a bounded number of pieces.
        assert!(arc_pieces(1e9).len() <= 16);
    }

    #[test]
    fn escaping_keeps_xml_well_formed() {
        assert_eq!(escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&apos;");
        assert_eq!(escape("x\u{1}y"), "x\u{fffd}y");
    }
}
