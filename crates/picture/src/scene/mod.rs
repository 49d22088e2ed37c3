//! The scene: a scenario and its plans turned into draw data, layer by layer (pure Rust, no GPU
//! types, tested natively). The renderer draws [`Scene::frame`]; the page places
//! [`Scene::labels`] as text.

pub mod grid;

use glam::DVec2;

use crate::camera::Camera;
use crate::draw::{DiscInstance, FrameData, Glyph, GlyphInstance, StrokeInstance, StrokeShape};
use crate::edit::{self, Target};
use crate::theme::{Srgba, Theme};
pub use grid::GridLabel;
use veer_core::avoid::{Chosen, Side, VehicleAvoidance};
use veer_core::geom::{Circle, Pose, Turn, TurnCircle};
use veer_core::path::{Arc, Path, Segment};
use veer_formats::scenario::{Scenario, Vehicle};
use veer_formats::timeline::{ApproachMark, Flown};

/// The layers of a scene, bottom to top. Every scene has all of them, in this order (some may
/// be empty), so each is one layer of the frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Layer {
    /// The grid lines.
    Grid,
    /// The obstacles, filled.
    Obstacles,
    /// Their safety circles, dashed rings.
    SafetyCircles,
    /// Turn circles and segment joins (shown on request).
    Construction,
    /// The direct Dubins path: thin, grey, dashed where it is unsafe.
    Direct,
    /// The left and right avoidance trajectories.
    Candidates,
    /// The chosen path, wider.
    Chosen,
    /// Start and goal poses as aircraft glyphs.
    Poses,
    /// Hover and selection rings.
    Highlights,
}

impl Layer {
    /// Every layer, bottom first.
    pub const ALL: [Layer; 9] = [
        Layer::Grid,
        Layer::Obstacles,
        Layer::SafetyCircles,
        Layer::Construction,
        Layer::Direct,
        Layer::Candidates,
        Layer::Chosen,
        Layer::Poses,
        Layer::Highlights,
    ];
}

/// Radius of a heading handle's knob, in CSS pixels.
pub const HANDLE_KNOB_PX: f64 = 5.0;

/// Which of a picture's layers are shown: the page's toggles, and `veer svg`'s flags (the canvas
/// and the figures take the same).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shown {
    /// The grid and its labels.
    pub grid: bool,
    /// The direct path (dashed where unsafe).
    pub direct: bool,
    /// The left candidate.
    pub left: bool,
    /// The right candidate.
    pub right: bool,
    /// The construction: turn circles, avoidance circles and the segment notes.
    pub construction: bool,
}

impl Default for Shown {
    /// All but the construction.
    fn default() -> Self {
        Self {
            grid: true,
            direct: true,
            left: true,
            right: true,
            construction: false,
        }
    }
}

/// What to show.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Which layers are shown (the page's toggles).
    pub shown: Shown,
    /// The chosen path emphasised (off while the Explain steps build the candidates).
    pub show_chosen: bool,
    /// How many segments of the left and of the right candidate to draw (the Explain steps
    /// build them segment by segment, of the first UAV: while some are held back, the other
    /// UAVs' candidates are not drawn); `usize::MAX`: all.
    pub reveal: [usize; 2],
    /// An obstacle to ring (the Explain step that shows where the direct path hits).
    pub emphasis: Option<usize>,
    /// What the pointer is over (a thin ring).
    pub hover: Option<Target>,
    /// What is selected (a bolder ring).
    pub selected: Option<Target>,
    /// A point of a path to mark (the profile plot's cursor), world metres.
    pub marker: Option<DVec2>,
    /// The timeline's time (s): obstacles are drawn where they are then, and each UAV with a
    /// speed where it is along its chosen path. `None`: the picture at time 0, without UAVs.
    pub time: Option<f64>,
    /// Physical pixels per CSS pixel: theme widths are CSS pixels.
    pub pixel_ratio: f32,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            shown: Shown::default(),
            show_chosen: true,
            reveal: [usize::MAX; 2],
            emphasis: None,
            hover: None,
            selected: None,
            marker: None,
            time: None,
            pixel_ratio: 1.0,
        }
    }
}

/// A construction note: text centred on a screen point (physical pixels, y down).
#[derive(Clone, Debug, PartialEq)]
pub struct Note {
    /// Where its centre is (physical pixels, y down).
    pub screen: DVec2,
    /// E.g. "L 78.5 m · 90°" (an arc) or "S 120.0 m".
    pub text: String,
}

/// How far a note's centre sits from its segment, in CSS pixels (beside the stroke, not on
/// it), plus [`NOTE_HALF_WIDTH_PX`] times the sideways part of the offset (a note is wider than
/// tall, e.g. "L 78.5 m").
pub const NOTE_OFFSET_PX: f64 = 14.0;
/// About half a note's width, in CSS pixels.
pub const NOTE_HALF_WIDTH_PX: f64 = 26.0;
/// Segments shorter than this on screen (CSS pixels) get no note: it would not fit beside them.
pub const NOTE_MIN_SEGMENT_PX: f64 = 44.0;

/// A built scene; reuse it across frames ([`build`] clears it and keeps the buffers).
#[derive(Clone, Debug, Default)]
pub struct Scene {
    /// What the renderer draws.
    pub frame: FrameData,
    /// The frame's layers, bottom first: always [`Layer::ALL`].
    pub layers: Vec<Layer>,
    /// The grid lines' labels (page text, not drawn by the renderer).
    pub labels: Vec<GridLabel>,
    /// The construction's notes: each segment of a chosen path, its letter and length.
    pub notes: Vec<Note>,
    /// Unsafe stretches of the current vehicle's direct path (scratch).
    spans: Vec<(f64, f64)>,
}

impl Scene {
    /// The instance ranges (discs, strokes, glyphs) of `layer`.
    pub fn ranges(&self, layer: Layer) -> crate::draw::LayerRanges {
        let i = self.layers.iter().position(|l| *l == layer).unwrap_or(0);
        self.frame.layers().nth(i).unwrap_or([0..0, 0..0, 0..0])
    }

    /// The strokes of `layer`.
    pub fn strokes(&self, layer: Layer) -> &[StrokeInstance] {
        let [_, s, _] = self.ranges(layer);
        &self.frame.strokes[s.start as usize..s.end as usize]
    }

    /// The discs of `layer`.
    pub fn discs(&self, layer: Layer) -> &[DiscInstance] {
        let [d, _, _] = self.ranges(layer);
        &self.frame.discs[d.start as usize..d.end as usize]
    }

    /// The glyphs of `layer`.
    pub fn glyphs(&self, layer: Layer) -> &[GlyphInstance] {
        let [_, _, g] = self.ranges(layer);
        &self.frame.glyphs[g.start as usize..g.end as usize]
    }
}

/// A stroke style: colour, half width and dash pattern in physical pixels.
#[derive(Clone, Copy, Debug)]
struct Style {
    color: Srgba,
    half_width_px: f32,
    dash_px: [f32; 2],
}

fn f32s(p: DVec2) -> [f32; 2] {
    p.as_vec2().to_array()
}

/// The box a view of the scene fits (the app's "fit" and the figures' default view): the
/// poses with a turn radius round them, the safety circles, and every point of the direct
/// paths, the candidates and the chosen paths of `best` ([`Segment::bounds`]: arcs included),
/// so that no path leaves the view. Non-finite values are left out; ±100 m when there is
/// nothing (finite) to show.
pub fn bounds(
    scenario: &Scenario,
    plans: &[Option<VehicleAvoidance>],
    best: &[Option<VehicleAvoidance>],
) -> (DVec2, DVec2) {
    let mut lo = DVec2::splat(f64::INFINITY);
    let mut hi = DVec2::splat(f64::NEG_INFINITY);
    let mut add = |a: DVec2, b: DVec2| {
        if a.is_finite() && b.is_finite() {
            (lo, hi) = (lo.min(a), hi.max(b));
        }
    };
    for v in &scenario.vehicles {
        let r = DVec2::splat(v.turn_radius);
        for p in [v.start.to_pose().position, v.goal.to_pose().position] {
            add(p - r, p + r);
        }
    }
    for o in &scenario.obstacles {
        let r = DVec2::splat(o.safety_radius());
        add(o.center() - r, o.center() + r);
    }
    let best = best
        .iter()
        .flatten()
        .filter_map(VehicleAvoidance::chosen_path);
    let paths = plans
        .iter()
        .flatten()
        .flat_map(|p| std::iter::once(&p.direct).chain(p.candidates.iter().map(|c| &c.path)))
        .chain(best);
    for seg in paths.flat_map(Path::segments) {
        let (a, b) = seg.bounds();
        add(a, b);
    }
    if lo.is_finite() && hi.is_finite() {
        (lo, hi)
    } else {
        (DVec2::splat(-100.0), DVec2::splat(100.0))
    }
}

/// Appends the part of `path` between arc lengths `from` and `to` as strokes.
fn push_path(out: &mut Vec<StrokeInstance>, path: &Path, from: f64, to: f64, style: Style) {
    for (s, _, piece) in path.pieces(from, to) {
        let shape = match piece {
            Segment::Line(l) => StrokeShape::Line {
                start: f32s(l.start),
                end: f32s(l.end),
            },
            Segment::Arc(arc) => StrokeShape::Arc {
                center: f32s(arc.center),
                radius: arc.radius as f32,
                start_angle: arc.start_angle as f32,
                sweep: (arc.turn.sign() * arc.sweep) as f32,
            },
        };
        out.push(StrokeInstance {
            shape,
            half_width_px: style.half_width_px,
            dash_px: style.dash_px[0],
            gap_px: style.dash_px[1],
            s0: s as f32,
            color: style.color,
        });
    }
}

fn line(a: DVec2, b: DVec2, style: Style) -> StrokeInstance {
    StrokeInstance {
        shape: StrokeShape::Line {
            start: f32s(a),
            end: f32s(b),
        },
        half_width_px: style.half_width_px,
        dash_px: style.dash_px[0],
        gap_px: style.dash_px[1],
        s0: 0.0,
        color: style.color,
    }
}

fn full_circle(center: DVec2, radius: f64, style: Style) -> StrokeInstance {
    StrokeInstance {
        shape: StrokeShape::Arc {
            center: f32s(center),
            radius: radius as f32,
            start_angle: 0.0,
            sweep: std::f32::consts::TAU,
        },
        half_width_px: style.half_width_px,
        dash_px: style.dash_px[0],
        gap_px: style.dash_px[1],
        s0: 0.0,
        color: style.color,
    }
}

/// Whether `options` show the candidate on `side`.
fn shows(options: &Options, side: Side) -> bool {
    match side {
        Side::Left => options.shown.left,
        Side::Right => options.shown.right,
    }
}

/// The ends of an arrowhead's two barbs at `tip`: `back` (pointing away from the tip, its
/// length the barbs') turned ±0.45 rad (26°).
pub fn arrow_barbs(tip: DVec2, back: DVec2) -> [DVec2; 2] {
    // cos and sin of 0.45 rad.
    let (cos, sin) = (0.900_447_102_352_677, 0.434_965_534_111_230_2);
    let barb =
        |sin: f64| tip + DVec2::new(back.x * cos - back.y * sin, back.x * sin + back.y * cos);
    [barb(sin), barb(-sin)]
}

/// Two strokes from `tip`: an arrowhead ([`arrow_barbs`]).
fn arrow_head(out: &mut Vec<StrokeInstance>, tip: DVec2, back: DVec2, style: Style) {
    let [a, b] = arrow_barbs(tip, back);
    out.push(line(tip, a, style));
    out.push(line(tip, b, style));
}

/// The turn circles of a vehicle's start and goal, both ways, each with whether `chosen` flies
/// it (its first or last segment is an arc on it): what the construction shows, on the canvas
/// and in the figure. Items: ("start" or "goal", the circle, flown).
pub fn turn_circles(v: &Vehicle, chosen: Option<&Path>) -> [(&'static str, TurnCircle, bool); 4] {
    let segs = chosen.map_or(&[][..], Path::segments);
    let circle = |which, pose: Pose, end: Option<&Segment>, turn| {
        let flown = matches!(end, Some(Segment::Arc(a)) if a.turn == turn);
        (
            which,
            TurnCircle::of_pose(&pose, v.turn_radius, turn),
            flown,
        )
    };
    let (start, goal) = (v.start.to_pose(), v.goal.to_pose());
    [
        circle("start", start, segs.first(), Turn::Left),
        circle("start", start, segs.first(), Turn::Right),
        circle("goal", goal, segs.last(), Turn::Left),
        circle("goal", goal, segs.last(), Turn::Right),
    ]
}

/// The arcs of a candidate round avoidance circles: every arc but its first and last segment.
pub fn avoidance_arcs(path: &Path) -> impl Iterator<Item = &Arc> {
    let segs = path.segments();
    let inner = segs.get(1..segs.len().saturating_sub(1)).unwrap_or(&[]);
    inner.iter().filter_map(|seg| match seg {
        Segment::Arc(a) => Some(a),
        Segment::Line(_) => None,
    })
}

/// The circles of the arcs a stretch adds to a path to make it last the team's T (a loiter
/// turn's circle, a leg's turns at a grown radius): those of `flown`'s arcs that are on none of
/// `unstretched`'s circles (to 10⁻⁶ m), each once.
pub fn stretched_circles(flown: &Path, unstretched: Option<&Path>) -> Vec<Circle> {
    let arcs = |p: &Path| -> Vec<Circle> {
        p.segments()
            .iter()
            .filter_map(|seg| match seg {
                Segment::Arc(a) if a.sweep > 0.0 => Some(Circle::new(a.center, a.radius)),
                _ => None,
            })
            .collect()
    };
    let same = |a: &Circle, b: &Circle| {
        (a.center - b.center).length() <= 1e-6 && (a.radius - b.radius).abs() <= 1e-6
    };
    let before = unstretched.map(arcs).unwrap_or_default();
    let mut out: Vec<Circle> = Vec::new();
    for c in arcs(flown) {
        if !before.iter().any(|b| same(b, &c)) && !out.iter().any(|o| same(o, &c)) {
            out.push(c);
        }
    }
    out
}

/// The arrow showing the sense of rotation on avoidance arc `a`: its tip at the arc's middle,
/// pointing along the flight, and its barbs' ends, 8 px long at `metres_per_px`.
pub fn rotation_arrow(a: &Arc, metres_per_px: f64) -> (DVec2, [DVec2; 2]) {
    let mid = a.pose_at(a.length() / 2.0);
    let back = -mid.direction() * 8.0 * metres_per_px;
    (mid.position, arrow_barbs(mid.position, back))
}

/// The note of `seg` at `metres_per_px`: where it goes (world), beside the segment's middle,
/// outside an arc (away from its centre) or left of a line, clear of the stroke
/// ([`NOTE_OFFSET_PX`], [`NOTE_HALF_WIDTH_PX`]), and its letter and length; `None` for a segment
/// shorter on screen than [`NOTE_MIN_SEGMENT_PX`].
pub fn segment_note(seg: &Segment, metres_per_px: f64) -> Option<(DVec2, String)> {
    let len = seg.length();
    if len < NOTE_MIN_SEGMENT_PX * metres_per_px {
        return None;
    }
    let (mid, side) = match seg {
        Segment::Arc(a) => {
            let p = a.pose_at(len / 2.0).position;
            (p, (p - a.center).normalize_or_zero())
        }
        Segment::Line(l) => (
            (l.start + l.end) / 2.0,
            (l.end - l.start).normalize_or_zero().perp(),
        ),
    };
    let offset = NOTE_OFFSET_PX + NOTE_HALF_WIDTH_PX * side.x.abs();
    // An arc's sweep α too, in whole degrees (issue 14: the number a lecture reads off).
    let text = match seg {
        Segment::Arc(a) => format!("{} {len:.1} m · {:.0}°", seg.letter(), a.sweep.to_degrees()),
        Segment::Line(_) => format!("{} {len:.1} m", seg.letter()),
    };
    Some((mid + side * offset * metres_per_px, text))
}

/// Notes the first `first` segments of `path` ([`segment_note`]).
fn note_segments(
    out: &mut Vec<Note>,
    path: &Path,
    first: usize,
    camera: &Camera,
    pixel_ratio: f64,
) {
    let metres_per_px = pixel_ratio / camera.pixels_per_metre;
    for seg in path.segments().iter().take(first) {
        if let Some((at, text)) = segment_note(seg, metres_per_px) {
            out.push(Note {
                screen: camera.world_to_screen(at),
                text,
            });
        }
    }
}

/// Merges the (enter, exit) arc-length intervals of `avoidance`'s hits into `out`, sorted:
/// where its direct path is inside safety circles (drawn dashed here and in the SVG figure).
pub(crate) fn unsafe_spans(avoidance: &VehicleAvoidance, out: &mut Vec<(f64, f64)>) {
    out.clear();
    out.extend(avoidance.hits.iter().map(|h| (h.s_enter, h.s_exit)));
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut merged = 0;
    for i in 0..out.len() {
        if merged > 0 && out[i].0 <= out[merged - 1].1 {
            out[merged - 1].1 = out[merged - 1].1.max(out[i].1);
        } else {
            out[merged] = out[i];
            merged += 1;
        }
    }
    out.truncate(merged);
}

/// Vehicle `i`'s path drawn as the chosen one, and which it is: the chosen path of `best[i]`
/// where given, else of its plan (see [`build_with_best`]).
pub fn shown_chosen<'a>(
    best: &'a [Option<VehicleAvoidance>],
    i: usize,
    plan: &'a Option<VehicleAvoidance>,
) -> Option<(Chosen, &'a Path)> {
    let of = |p: &'a VehicleAvoidance| Some((*p.chosen.as_ref().ok()?, p.chosen_path()?));
    best.get(i)
        .and_then(Option::as_ref)
        .and_then(of)
        .or_else(|| plan.as_ref().and_then(of))
}

/// Vehicle `i`'s path drawn as the chosen one: the path it flies to arrive with the team
/// (`flown[i]`, on the side its plan chose) where it is stretched, else [`shown_chosen`]; the
/// canvas's and the figure's.
pub fn flown_chosen<'a>(
    best: &'a [Option<VehicleAvoidance>],
    flown: &'a [Option<Flown>],
    i: usize,
    plan: &'a Option<VehicleAvoidance>,
) -> Option<(Chosen, &'a Path)> {
    let (chosen, path) = shown_chosen(best, i, plan)?;
    match flown.get(i) {
        Some(Some(f)) => Some((chosen, &f.path)),
        _ => Some((chosen, path)),
    }
}

/// [`flown_chosen`] of the scene `cx` draws.
fn drawn_chosen<'a>(
    cx: &Ctx<'a>,
    i: usize,
    plan: &'a Option<VehicleAvoidance>,
) -> Option<(Chosen, &'a Path)> {
    flown_chosen(cx.best, cx.flown, i, plan)
}

/// Vehicle `i`'s path from `best[i]` where it is shorter than its plan's chosen path (or its
/// plan has none): the shortest path's turns past the book's, which the construction draws.
pub fn shorter_chosen<'a>(
    best: &'a [Option<VehicleAvoidance>],
    i: usize,
    plan: &'a Option<VehicleAvoidance>,
) -> Option<&'a Path> {
    let first = plan.as_ref().and_then(VehicleAvoidance::chosen_path);
    let path = best.get(i)?.as_ref()?.chosen_path()?;
    first
        .is_none_or(|f| path.length() < f.length())
        .then_some(path)
}

/// Builds the scene of `scenario` with one plan per vehicle (`None` where planning failed
/// outright), seen through `camera`.
pub fn build(
    scene: &mut Scene,
    scenario: &Scenario,
    plans: &[Option<VehicleAvoidance>],
    camera: &Camera,
    theme: &Theme,
    options: &Options,
) {
    build_with_best(scene, scenario, plans, &[], camera, theme, options);
}

/// [`build`], with vehicle `i`'s chosen path taken from `best[i]` where that is given (its plan
/// as `veer plan` plans it, with the shortest paths, which the page gets after the first
/// answer; see [`crate::summary::shorter_each`]): drawn as the chosen path, its turns in the
/// construction, while `plans` keep their candidates (the book's construction).
pub fn build_with_best(
    scene: &mut Scene,
    scenario: &Scenario,
    plans: &[Option<VehicleAvoidance>],
    best: &[Option<VehicleAvoidance>],
    camera: &Camera,
    theme: &Theme,
    options: &Options,
) {
    build_flown(scene, scenario, plans, best, &[], camera, theme, options);
}

/// [`build_with_best`], and for a team arriving together vehicle `i`'s chosen path drawn as
/// `flown[i]` where that is given ([`flown_chosen`]): the path it flies stretched to arrive at
/// the team's time, and the UAV along it at that speed, while `plans` keep their candidates
/// and their unstretched choice. What the canvas and `veer png` draw.
#[allow(clippy::too_many_arguments)]
pub fn build_flown(
    scene: &mut Scene,
    scenario: &Scenario,
    plans: &[Option<VehicleAvoidance>],
    best: &[Option<VehicleAvoidance>],
    flown: &[Option<Flown>],
    camera: &Camera,
    theme: &Theme,
    options: &Options,
) {
    build_from(
        scene,
        &Ctx::new(scenario, plans, best, flown, camera, theme, options),
    );
}

/// Every layer of the scene `cx` describes, in [`Layer::ALL`]'s order.
fn build_from(scene: &mut Scene, cx: &Ctx<'_>) {
    let theme = cx.theme;
    scene.frame.clear();
    scene.layers.clear();
    scene.labels.clear();
    scene.notes.clear();
    scene.frame.background = Some(theme.background);
    for (k, layer) in Layer::ALL.into_iter().enumerate() {
        if k > 0 {
            scene.frame.new_layer();
        }
        scene.layers.push(layer);
        let draw = match layer {
            Layer::Grid => grid_layer,
            Layer::Obstacles => obstacles_layer,
            Layer::SafetyCircles => safety_circles_layer,
            Layer::Construction => construction_layer,
            Layer::Direct => direct_layer,
            Layer::Candidates => candidates_layer,
            Layer::Chosen => chosen_layer,
            Layer::Poses => poses_layer,
            Layer::Highlights => highlights_layer,
        };
        draw(cx, scene);
    }
}

/// What every layer of one [`build_with_best`] reads.
#[derive(Clone, Copy)]
struct Ctx<'a> {
    scenario: &'a Scenario,
    plans: &'a [Option<VehicleAvoidance>],
    best: &'a [Option<VehicleAvoidance>],
    /// Each vehicle's stretched flight, where the team arrives together.
    flown: &'a [Option<Flown>],
    camera: &'a Camera,
    theme: &'a Theme,
    options: &'a Options,
    /// Physical pixels per CSS pixel.
    px: f32,
    /// The time shown (s).
    t: f64,
    /// A path's half width (physical pixels).
    width: f32,
    /// World metres per CSS pixel.
    metres_per_css_px: f64,
}

impl<'a> Ctx<'a> {
    #[allow(clippy::too_many_arguments)] // one per input of the scene, as the builders take them
    fn new(
        scenario: &'a Scenario,
        plans: &'a [Option<VehicleAvoidance>],
        best: &'a [Option<VehicleAvoidance>],
        flown: &'a [Option<Flown>],
        camera: &'a Camera,
        theme: &'a Theme,
        options: &'a Options,
    ) -> Self {
        let px = options.pixel_ratio;
        Self {
            scenario,
            plans,
            best,
            flown,
            camera,
            theme,
            options,
            px,
            t: options.time.unwrap_or(0.0),
            width: theme.path_half_width_px * px,
            metres_per_css_px: f64::from(px) / camera.pixels_per_metre,
        }
    }
}

/// Vehicle k's style for a path on `side`, `scale` times a path's width: its own colour after
/// the first (left solid, right dashed).
fn side_style(cx: &Ctx<'_>, k: usize, side: Side, scale: f32) -> Style {
    let (theme, px) = (cx.theme, cx.px);
    match side {
        Side::Left => Style {
            color: theme.vehicle(k).unwrap_or(theme.left_path),
            half_width_px: cx.width * scale,
            dash_px: [0.0; 2],
        },
        Side::Right => Style {
            color: theme.vehicle(k).unwrap_or(theme.right_path),
            half_width_px: cx.width * scale,
            dash_px: theme.right_dash_px.map(|d| d * px),
        },
    }
}

/// The grid lines (and their labels), every [`grid::spacing`] metres.
fn grid_layer(cx: &Ctx<'_>, scene: &mut Scene) {
    let Ctx {
        camera,
        theme,
        options,
        px,
        ..
    } = *cx;
    let frame = &mut scene.frame;
    if options.shown.grid {
        let step = grid::spacing(
            camera.pixels_per_metre,
            grid::MIN_SPACING_PX * f64::from(px),
        );
        let (lo, hi) = camera.visible();
        let style = Style {
            color: theme.grid,
            half_width_px: theme.thin_half_px * px,
            dash_px: [0.0; 2],
        };
        for x in grid::lines(lo.x, hi.x, step) {
            frame
                .strokes
                .push(line(DVec2::new(x, lo.y), DVec2::new(x, hi.y), style));
        }
        for y in grid::lines(lo.y, hi.y, step) {
            frame
                .strokes
                .push(line(DVec2::new(lo.x, y), DVec2::new(hi.x, y), style));
        }
        grid::labels(camera, step, &mut scene.labels);
    }
}

/// The obstacles, where they are at the time shown.
fn obstacles_layer(cx: &Ctx<'_>, scene: &mut Scene) {
    let Ctx {
        scenario, theme, t, ..
    } = *cx;
    let frame = &mut scene.frame;
    for o in &scenario.obstacles {
        frame.discs.push(DiscInstance {
            center: f32s(o.center_at(t)),
            radius: o.radius as f32,
            stroke_px: 0.0,
            fill: theme.obstacle_fill,
            stroke: theme.obstacle_fill,
        });
    }
}

/// Their safety circles (lighter, dashed rings).
fn safety_circles_layer(cx: &Ctx<'_>, scene: &mut Scene) {
    let Ctx {
        scenario,
        theme,
        px,
        t,
        ..
    } = *cx;
    let frame = &mut scene.frame;
    let ring = Style {
        color: theme.safety_ring,
        half_width_px: 0.5 * theme.safety_ring_px * px,
        dash_px: theme.safety_dash_px.map(|d| d * px),
    };
    for o in &scenario.obstacles {
        frame
            .strokes
            .push(full_circle(o.center_at(t), o.safety_radius(), ring));
    }
}

/// Construction: both turn circles of each start and goal pose (the ones the chosen path
/// flies wider); for each candidate its avoidance circles (dashed), the sense it turns round
/// each (an arrowhead on the arc), and its tangent points; the chosen path's segments noted.
fn construction_layer(cx: &Ctx<'_>, scene: &mut Scene) {
    let Ctx {
        scenario,
        plans,
        best,
        camera,
        theme,
        options,
        px,
        ..
    } = *cx;
    let frame = &mut scene.frame;
    if options.shown.construction {
        let thin = Style {
            color: theme.construction,
            half_width_px: theme.thin_half_px * px,
            dash_px: [0.0; 2],
        };
        let used = Style {
            half_width_px: theme.bold_half_px * px,
            ..thin
        };
        for (i, (v, plan)) in scenario.vehicles.iter().zip(plans).enumerate() {
            let chosen = drawn_chosen(cx, i, plan).map(|(_, p)| p);
            for (_, c, flown) in &turn_circles(v, chosen) {
                let style = if *flown { used } else { thin };
                frame.strokes.push(full_circle(c.center, c.radius, style));
            }
        }
        let dashed = Style {
            dash_px: theme.construction_dash_px.map(|d| d * px),
            ..thin
        };
        let dot = theme.tangent_dot_px * px / camera.pixels_per_metre as f32;
        let metres_per_px = f64::from(px) / camera.pixels_per_metre;
        for (i, plan) in plans.iter().enumerate() {
            // Each candidate's avoidance circles, and (while the chosen path is shown) the
            // shortest path's turns past its first arc: touching and free turns.
            let candidates = plan.iter().flat_map(|p| &p.candidates).map(|c| &c.path);
            let shorter = shorter_chosen(best, i, plan).filter(|_| options.show_chosen);
            for path in candidates.chain(shorter) {
                for a in avoidance_arcs(path) {
                    frame.strokes.push(full_circle(a.center, a.radius, dashed));
                    let (tip, [p, q]) = rotation_arrow(a, metres_per_px);
                    frame.strokes.push(line(tip, p, used));
                    frame.strokes.push(line(tip, q, used));
                }
                for seg in path.segments() {
                    frame.discs.push(DiscInstance {
                        center: f32s(seg.start()),
                        radius: dot,
                        stroke_px: 0.0,
                        fill: theme.construction,
                        stroke: theme.construction,
                    });
                }
            }
            // A team arriving together: what the stretch adds (a loiter turn, a leg's grown
            // turns), round its full circles in the highlight colour.
            if let Some(Some(f)) = cx.flown.get(i) {
                let unstretched = plan.as_ref().and_then(VehicleAvoidance::chosen_path);
                let stretch = Style {
                    color: theme.highlight,
                    ..dashed
                };
                for c in stretched_circles(&f.path, unstretched) {
                    frame.strokes.push(full_circle(c.center, c.radius, stretch));
                }
            }
            // Notes on what is drawn: the chosen path, or (while the Explain steps hold the
            // choice back) the candidates' segments shown so far.
            if options.show_chosen {
                if let Some((_, path)) = drawn_chosen(cx, i, plan) {
                    note_segments(&mut scene.notes, path, usize::MAX, camera, f64::from(px));
                }
            } else if let Some(plan) = plan {
                for c in plan.candidates.iter().filter(|c| shows(options, c.side)) {
                    let n = options.reveal[usize::from(c.side == Side::Right)];
                    note_segments(&mut scene.notes, &c.path, n, camera, f64::from(px));
                }
            }
        }
    }
}

/// Direct paths: solid where safe, dashed where they cut a safety circle.
fn direct_layer(cx: &Ctx<'_>, scene: &mut Scene) {
    let Ctx {
        plans,
        theme,
        options,
        px,
        width,
        ..
    } = *cx;
    let frame = &mut scene.frame;
    if options.shown.direct {
        for plan in plans.iter().flatten() {
            unsafe_spans(plan, &mut scene.spans);
            let solid = Style {
                color: theme.direct_path,
                half_width_px: theme.direct_scale * width,
                dash_px: [0.0; 2],
            };
            let dashed = Style {
                dash_px: theme.unsafe_dash_px.map(|d| d * px),
                ..solid
            };
            let mut s = 0.0;
            for &(a, b) in &scene.spans {
                push_path(&mut frame.strokes, &plan.direct, s, a, solid);
                push_path(&mut frame.strokes, &plan.direct, a, b, dashed);
                s = b;
            }
            push_path(&mut frame.strokes, &plan.direct, s, f64::INFINITY, solid);
        }
    }
}

/// The left and right candidates; vehicle k's in its own colour after the first (left solid,
/// right dashed).
fn candidates_layer(cx: &Ctx<'_>, scene: &mut Scene) {
    let Ctx { plans, options, .. } = *cx;
    let frame = &mut scene.frame;
    let revealing = options.reveal != [usize::MAX; 2];
    for (k, plan) in plans.iter().enumerate() {
        let Some(plan) = plan else { continue };
        if revealing && k > 0 {
            continue;
        }
        for c in &plan.candidates {
            if shows(options, c.side) {
                let segments = options.reveal[usize::from(c.side == Side::Right)];
                let to = if segments >= c.path.segments().len() {
                    f64::INFINITY
                } else {
                    c.path.segments()[..segments]
                        .iter()
                        .map(Segment::length)
                        .sum()
                };
                if segments > 0 {
                    push_path(
                        &mut frame.strokes,
                        &c.path,
                        0.0,
                        to,
                        side_style(cx, k, c.side, 1.0),
                    );
                }
            }
        }
    }
}

/// The chosen path, emphasised: wider, solid, in its side's colour (the direct path's ink
/// when no detour is needed).
fn chosen_layer(cx: &Ctx<'_>, scene: &mut Scene) {
    let Ctx {
        plans,
        theme,
        options,
        width,
        ..
    } = *cx;
    let frame = &mut scene.frame;
    for (i, plan) in plans.iter().enumerate().filter(|_| options.show_chosen) {
        let chosen = drawn_chosen(cx, i, plan);
        let Some((chosen, path)) = chosen else {
            continue;
        };
        let style = match chosen {
            Chosen::Direct => Style {
                color: theme.vehicle(i).unwrap_or(theme.chosen_direct),
                half_width_px: width * theme.chosen_scale,
                dash_px: [0.0; 2],
            },
            Chosen::Left => side_style(cx, i, Side::Left, theme.chosen_scale),
            Chosen::Right => side_style(cx, i, Side::Right, theme.chosen_scale),
        };
        let style = Style {
            dash_px: [0.0; 2],
            ..style
        };
        push_path(&mut frame.strokes, path, 0.0, f64::INFINITY, style);
    }
}

/// A heading handle: a thin stem from `from` (dashed by `dash_px`) ending in a knob at `knob`.
fn heading_knob(
    cx: &Ctx<'_>,
    frame: &mut FrameData,
    from: DVec2,
    knob: DVec2,
    color: Srgba,
    dash_px: [f32; 2],
) {
    let (theme, px) = (cx.theme, cx.px);
    let stem = Style {
        color: color.with_alpha(theme.stem_alpha),
        half_width_px: theme.stem_half_px * px,
        dash_px,
    };
    frame.strokes.push(line(from, knob, stem));
    frame.discs.push(DiscInstance {
        center: f32s(knob),
        radius: (HANDLE_KNOB_PX * cx.metres_per_css_px) as f32,
        stroke_px: theme.knob_stroke_px * px,
        fill: theme.background,
        stroke: color,
    });
}

/// Poses, each with its heading handle: a thin stem ending in a knob to drag round; a route's
/// waypoints; moving obstacles' velocity arrows, to the knob that sets the velocity; and at the
/// timeline's time each UAV with a speed where it is.
fn poses_layer(cx: &Ctx<'_>, scene: &mut Scene) {
    let Ctx {
        scenario,
        plans,
        theme,
        options,
        px,
        t,
        metres_per_css_px,
        ..
    } = *cx;
    let frame = &mut scene.frame;
    for (k, v) in scenario.vehicles.iter().enumerate() {
        let own = theme.vehicle(k);
        for (pose, glyph, color) in [
            (
                v.start.to_pose(),
                Glyph::Aircraft,
                own.unwrap_or(theme.start),
            ),
            (
                v.goal.to_pose(),
                Glyph::AircraftOutline,
                own.unwrap_or(theme.goal),
            ),
        ] {
            let knob = edit::heading_handle(pose, metres_per_css_px);
            heading_knob(cx, frame, pose.position, knob, color, [0.0; 2]);
            frame.glyphs.push(GlyphInstance {
                glyph,
                center: f32s(pose.position),
                heading: pose.heading as f32,
                size_px: theme.pose_glyph_px * px,
                color,
            });
        }
        // A route's waypoints: rings, each with its heading knob, on a stem where the heading
        // is given, dashed where the route chose it (a free waypoint: the knob gives it one).
        let r = f64::from(theme.pose_marker_px) * metres_per_css_px;
        let color = own.unwrap_or(theme.goal);
        let plan = plans.get(k).and_then(Option::as_ref);
        for (j, w) in v.waypoints.iter().enumerate() {
            let at = DVec2::new(w.x, w.y);
            if let Some(knob) = edit::waypoint_handle(v, plan, j, metres_per_css_px) {
                let dash_px = if w.heading.is_some() {
                    [0.0; 2]
                } else {
                    theme.construction_dash_px.map(|d| d * px)
                };
                heading_knob(cx, frame, at, knob, color, dash_px);
            }
            frame.discs.push(DiscInstance {
                center: f32s(at),
                radius: r as f32,
                stroke_px: theme.knob_stroke_px * px,
                fill: theme.background,
                stroke: color,
            });
        }
    }

    // Moving obstacles' velocity arrows, to the knob that sets the velocity.
    let arrow = Style {
        color: theme.velocity,
        half_width_px: theme.stem_half_px * px,
        dash_px: [0.0; 2],
    };
    for o in scenario.obstacles.iter().filter(|o| o.is_moving()) {
        let (from, tip) = (o.center_at(t), edit::velocity_handle(o, t));
        frame.strokes.push(line(from, tip, arrow));
        let back =
            (from - tip).normalize_or_zero() * f64::from(theme.arrow_barb_px) * metres_per_css_px;
        arrow_head(&mut frame.strokes, tip, back, arrow);
        frame.discs.push(DiscInstance {
            center: f32s(tip),
            radius: (HANDLE_KNOB_PX * metres_per_css_px) as f32,
            stroke_px: theme.knob_stroke_px * px,
            fill: theme.background,
            stroke: theme.velocity,
        });
    }
    // Each UAV with a speed where it is at the timeline's time (at the goal once arrived).
    if let Some(t) = options.time {
        for (k, (v, plan)) in scenario.vehicles.iter().zip(plans).enumerate() {
            let (path, speed) = match cx.flown.get(k) {
                Some(Some(f)) => (Some(&f.path), Some(f.speed)),
                _ => (plan.as_ref().and_then(|p| p.chosen_path()), v.speed),
            };
            if let (Some(path), Some(speed)) = (path, speed) {
                let pose = path.pose_at((speed * t).clamp(0.0, path.length()));
                frame.glyphs.push(GlyphInstance {
                    glyph: Glyph::Aircraft,
                    center: f32s(pose.position),
                    heading: pose.heading as f32,
                    size_px: theme.pose_glyph_px * px,
                    color: theme.vehicle(k).unwrap_or(theme.uav),
                });
            }
        }
    }
}

/// Highlights: a ring round what the pointer is over, a bolder one round the selection.
fn highlights_layer(cx: &Ctx<'_>, scene: &mut Scene) {
    let Ctx {
        scenario,
        plans,
        camera,
        theme,
        options,
        px,
        t,
        metres_per_css_px,
        ..
    } = *cx;
    let frame = &mut scene.frame;
    let emphasis = options.emphasis.map(Target::Obstacle);
    for (target, ring_px) in [
        (options.hover, theme.hover_ring_px),
        (options.selected, theme.selected_ring_px),
        (emphasis, theme.selected_ring_px),
    ] {
        let Some(target) = target else { continue };
        let pose_of = |i: usize, start: bool| {
            scenario
                .vehicles
                .get(i)
                .map(|v| if start { v.start } else { v.goal }.to_pose())
        };
        let glyph_r = f64::from(theme.pose_glyph_px * px) * 0.75 / camera.pixels_per_metre;
        let knob_r = HANDLE_KNOB_PX * metres_per_css_px;
        let waypoint_r = f64::from(theme.pose_marker_px) * metres_per_css_px;
        let (center, radius) = match target {
            Target::Obstacle(i) | Target::ObstacleEdge(i) => match scenario.obstacles.get(i) {
                Some(o) => (o.center_at(t), o.safety_radius()),
                None => continue,
            },
            Target::Velocity(i) => match scenario.obstacles.get(i) {
                Some(o) => (edit::velocity_handle(o, t), knob_r),
                None => continue,
            },
            Target::Start(i) | Target::Goal(i) => {
                match pose_of(i, matches!(target, Target::Start(_))) {
                    Some(p) => (p.position, glyph_r),
                    None => continue,
                }
            }
            Target::StartHeading(i) | Target::GoalHeading(i) => {
                match pose_of(i, matches!(target, Target::StartHeading(_))) {
                    Some(p) => (edit::heading_handle(p, metres_per_css_px), knob_r),
                    None => continue,
                }
            }
            Target::Waypoint(i, k) => {
                match scenario.vehicles.get(i).and_then(|v| v.waypoints.get(k)) {
                    Some(w) => (DVec2::new(w.x, w.y), waypoint_r),
                    None => continue,
                }
            }
            Target::WaypointHeading(i, k) => {
                let plan = plans.get(i).and_then(Option::as_ref);
                let knob = scenario
                    .vehicles
                    .get(i)
                    .and_then(|v| edit::waypoint_handle(v, plan, k, metres_per_css_px));
                match knob {
                    Some(at) => (at, knob_r),
                    None => continue,
                }
            }
        };
        frame.discs.push(DiscInstance {
            center: f32s(center),
            radius: radius as f32 + theme.ring_gap_px * px / camera.pixels_per_metre as f32,
            stroke_px: ring_px * px,
            fill: theme.highlight.with_alpha(0),
            stroke: theme.highlight,
        });
    }
    if let Some(p) = options.marker {
        frame.discs.push(DiscInstance {
            center: f32s(p),
            radius: (HANDLE_KNOB_PX * metres_per_css_px) as f32,
            stroke_px: theme.marker_ring_px * px,
            fill: theme.background,
            stroke: theme.highlight,
        });
    }
}

/// Appends `marks` to a scene [`build`] made (into its top layer, the highlights): each the
/// other object's predicted safety circle at the closest approach (a faint ghost), a dot where
/// the UAV is then, and the line between them.
pub fn mark_approaches(
    scene: &mut Scene,
    marks: &[ApproachMark],
    camera: &Camera,
    theme: &Theme,
    options: &Options,
) {
    let px = options.pixel_ratio;
    let dot = theme.approach_dot_px * px / camera.pixels_per_metre as f32;
    for m in marks {
        let color = if m.caused_detour {
            theme.highlight
        } else {
            theme.approach
        };
        let thin = Style {
            color,
            half_width_px: if m.caused_detour {
                theme.bold_half_px
            } else {
                theme.stem_half_px
            } * px,
            dash_px: theme.approach_dash_px.map(|d| d * px),
        };
        scene.frame.strokes.push(full_circle(
            m.other,
            m.radius,
            Style {
                color: color.with_alpha(theme.ghost_alpha),
                ..thin
            },
        ));
        scene.frame.strokes.push(line(m.uav, m.other, thin));
        for p in [m.uav, m.other] {
            scene.frame.discs.push(DiscInstance {
                center: f32s(p),
                radius: dot,
                stroke_px: 0.0,
                fill: color,
                stroke: color,
            });
        }
    }
}
