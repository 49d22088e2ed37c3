//! Explain: how the first UAV's path is built, one step at a time, written from the plan's own
//! structure (pure). Each arc is told by its geometry what it is — a turn on the start's or
//! the goal's circle, a grown turn circle (Tsourdos, White & Shanmugavel 2011, §4.4), an arc of
//! an obstacle's avoidance circle (§4.3), a turn touching a safety circle, a loiter circle, a
//! free turn — and each tangent whether it is inner or outer with its centre distance; the
//! captions' numbers come from that geometry (`tests/explain.rs` checks every one of them
//! against the plan). For a scene in time the steps say when and where the direct path would
//! meet a mover and set the timeline to that instant.
//!
//! The page's extras wasm returns these steps (`crates/extras`); `www/explain.js` shows them.

use glam::DVec2;
use serde::Serialize;

use crate::summary::{self, list, Shorter, TurnKind};
use veer_core::avoid::AvoidError;
use veer_core::avoid::{dynamic, Candidate, Chosen, Obstacles, Side, VehicleAvoidance};
use veer_core::geom::{Turn, TurnCircle};
use veer_core::path::{Arc, Path, Segment};
use veer_formats::scenario::{Scenario, Vehicle};
use veer_formats::timeline::Timeline;

/// Which of the page's layers a step shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Layers {
    /// The direct path.
    pub direct: bool,
    /// The left candidate.
    pub left: bool,
    /// The right candidate.
    pub right: bool,
    /// The construction (turn and avoidance circles, tangent points).
    pub construction: bool,
    /// The chosen path, emphasised.
    pub chosen: bool,
}

impl Layers {
    /// Every layer shown.
    pub const ALL: Layers = Layers {
        direct: true,
        left: true,
        right: true,
        construction: true,
        chosen: true,
    };
}

/// What a step is about: what `tests/explain.rs` checks its numbers against.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum About {
    /// There is no UAV.
    Nothing,
    /// The direct Dubins path (or route).
    Direct,
    /// Where the direct path first meets obstacle `obstacle` (input index).
    Meets {
        /// The obstacle.
        obstacle: usize,
    },
    /// The direct path is safe, or there is no plan.
    Outcome,
    /// Segment `index` (from 0) of the candidate on `side`.
    Segment {
        /// `"left"` or `"right"`.
        side: &'static str,
        /// The segment.
        index: usize,
    },
    /// There is no safe candidate on `side`.
    NoSide {
        /// `"left"` or `"right"`.
        side: &'static str,
    },
    /// Which candidate is flown.
    Choice,
    /// The shortest path, where it is shorter than the candidates.
    Shorter,
    /// How the path is lengthened to arrive with the team at T.
    Together,
}

/// One step of Explain.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Step {
    /// Its heading, a few words.
    pub title: String,
    /// What it says, with the numbers of the plan.
    pub caption: String,
    /// The formula involved, with this step's numbers filled in.
    pub formula: String,
    /// The layers it shows.
    pub layers: Layers,
    /// How many segments of the left and of the right candidate are drawn (−1: all).
    pub reveal: [i32; 2],
    /// The obstacle ringed (input index), or −1.
    pub emphasis: i32,
    /// The instant the timeline shows (s), for a step about time.
    pub time: Option<f64>,
    /// The world rectangle `[x0, y0, x1, y1]` of the step's geometry, for the view to show.
    pub focus: Option<[f64; 4]>,
    /// For the direct path: all six Dubins words between the poses, each with its length
    /// (`None`: no such path), the shortest marked.
    pub words: Vec<WordLength>,
    /// Points of the step's geometry to label on the picture (world metres): the centres
    /// and tangent points a caption speaks of (`c₁`, `T₁`, …).
    pub marks: Vec<Mark>,
    /// Circles of the step to draw on the picture, `[x, y, radius]` world metres: an arc's own
    /// circle (a grown turn circle, which the construction layer does not draw, among them).
    pub circles: Vec<[f64; 3]>,
    /// What it is about.
    pub about: About,
}

/// A labelled point of a step's geometry.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Mark {
    /// Where it is (world metres).
    pub x: f64,
    /// See [`Mark::x`].
    pub y: f64,
    /// E.g. `"c₁"`, `"T₂"`, `"o1 at t = 15.0 s"`.
    pub label: String,
}

impl Mark {
    fn at(p: DVec2, label: impl Into<String>) -> Self {
        Self {
            x: p.x,
            y: p.y,
            label: label.into(),
        }
    }
}

/// One Dubins word between the poses, for the direct path's table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WordLength {
    /// `"LSL"` … `"LRL"`.
    pub word: &'static str,
    /// Metres, or `None` where no path of that word exists.
    pub length: Option<f64>,
    /// Whether it is the shortest of the six (the direct path).
    pub shortest: bool,
    /// Its path sampled every 1/48 of its length, `[x, y]` world metres, for the page to
    /// draw on request (empty without a path).
    pub points: Vec<[f64; 2]>,
}

/// `x` to `digits` decimals, never "-0.0".
fn num(x: f64, digits: usize) -> String {
    let s = format!("{x:.digits$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_owned()
    } else {
        s
    }
}

/// Metres (or seconds) to 0.1.
fn m(x: f64) -> String {
    num(x, 1)
}

/// What a segment of a path is, in the construction's terms.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Piece {
    /// A turn on one of the start's (`goal == false`) or the goal's turn circles of radius ρ.
    End { goal: bool },
    /// A turn on the start's or goal's turn circle grown to enclose obstacle `k`'s safety circle.
    Grown { goal: bool, k: Option<usize> },
    /// Full loiter circles on the start's turn circle.
    Loiter,
    /// Round obstacle `k`'s centre (its avoidance circle).
    Round(usize),
    /// Round where moving obstacle `k` will be at time `t` (its ghost circle, concentric).
    Ghost { k: usize, t: f64 },
    /// Round a circle holding moving obstacle `k`'s safety circle from `t0` to `t1` (a ghost
    /// widened to where the mover blocked a route).
    Widened { k: usize, t0: f64, t1: f64 },
    /// A turn of radius ρ touching moving obstacle `k`'s safety circle where it is at `t`.
    TouchesGhost { k: usize, t: f64 },
    /// A turn of radius ρ whose circle holds obstacle `k`'s safety circle and touches it.
    Touches(usize),
    /// A turn of radius ρ meeting obstacle `k`'s safety circle at one point otherwise.
    Meets(usize),
    /// A turn no obstacle and no pose places.
    Free,
    /// A line between two arcs.
    Tangent,
    /// A line with a pose at one end.
    Straight,
}

/// Context of one vehicle's explanation.
struct Ctx<'a> {
    scenario: &'a Scenario,
    v: &'a Vehicle,
    /// Ghost circles of the plan in time (movers' safety circles frozen where they were met).
    ghosts: Vec<veer_core::geom::Circle>,
    loiters: usize,
    speed: Option<f64>,
    /// The team arrives together: the path flown is this one lengthened (the last step).
    together: bool,
}

impl Ctx<'_> {
    fn name(&self, k: usize) -> String {
        self.scenario.obstacle_name(k)
    }

    fn piece(&self, path: &Path, i: usize) -> Piece {
        let segs = path.segments();
        match &segs[i] {
            Segment::Line(_) => {
                let arc = |j: Option<usize>| {
                    j.and_then(|j| segs.get(j))
                        .is_some_and(|s| matches!(s, Segment::Arc(_)))
                };
                if arc(i.checked_sub(1)) && arc(Some(i + 1)) {
                    Piece::Tangent
                } else {
                    Piece::Straight
                }
            }
            Segment::Arc(a) => self.arc_piece(a, i, segs),
        }
    }

    /// Where moving obstacle `k`'s centre passes through `c` (to a relative 10⁻⁷), the time.
    fn on_track(&self, k: usize, c: DVec2) -> Option<f64> {
        let o = &self.scenario.obstacles[k];
        let v = o.velocity();
        let t = (c - o.center()).dot(v) / v.length_squared();
        let at = o.center_at(t);
        let tol = 1e-7 * at.abs().max_element().max(o.safety_radius()).max(1.0);
        (o.is_moving() && t >= -tol && at.distance(c) <= tol).then_some(t.max(0.0))
    }

    /// An arc round a moving obstacle's ghost circle: concentric with it (`Ghost`), round a
    /// widened ghost (`Widened`), or touching it (`TouchesGhost`).
    fn round_mover(&self, a: &Arc) -> Option<Piece> {
        let rho = self.v.turn_radius;
        let moving = || {
            (0..self.scenario.obstacles.len()).filter(|&k| self.scenario.obstacles[k].is_moving())
        };
        for k in moving() {
            let r = self.scenario.obstacles[k].safety_radius();
            let Some(t) = self.on_track(k, a.center) else {
                continue;
            };
            let tol = 1e-7 * a.center.abs().max_element().max(a.radius).max(1.0);
            if (a.radius - r.max(rho)).abs() <= tol {
                return Some(Piece::Ghost { k, t });
            }
            if a.radius > r.max(rho) {
                let w = (a.radius - r) / self.scenario.obstacles[k].velocity().length();
                return Some(Piece::Widened {
                    k,
                    t0: (t - w).max(0.0),
                    t1: t + w,
                });
            }
        }
        for g in &self.ghosts {
            let (c, r) = (g.center, g.radius);
            let tol = 1e-7 * c.abs().max_element().max(r).max(rho).max(1.0);
            let d = a.center.distance(c);
            let touching =
                (r < rho && (d - (rho - r)).abs() <= tol) || (d - (rho + r)).abs() <= tol;
            if !touching || (a.radius - rho).abs() > tol {
                continue;
            }
            if let Some((k, t)) = moving().find_map(|k| Some((k, self.on_track(k, c)?))) {
                return Some(Piece::TouchesGhost { k, t });
            }
        }
        None
    }

    fn arc_piece(&self, a: &Arc, i: usize, segs: &[Segment]) -> Piece {
        let rho = self.v.turn_radius;
        let kind = summary::turn_kind(self.scenario, self.v, a);
        let full = a.sweep >= std::f64::consts::TAU * (1.0 - 1e-9);
        if kind == TurnKind::Start && full && self.loiters > 0 && i < self.loiters {
            return Piece::Loiter;
        }
        match kind {
            TurnKind::Start => return Piece::End { goal: false },
            TurnKind::Goal => return Piece::End { goal: true },
            TurnKind::Round(k) => return Piece::Round(k),
            _ => {}
        }
        let eps = 1e-7 * a.center.abs().max_element().max(a.radius).max(1.0);
        // A grown turn circle: tangent to the start (first arc) or goal (last arc) pose.
        for (goal, pose, at) in [
            (false, self.v.start.to_pose(), 0),
            (true, self.v.goal.to_pose(), segs.len() - 1),
        ] {
            if i != at || a.radius <= rho + eps {
                continue;
            }
            let c = TurnCircle::of_pose(&pose, a.radius, a.turn);
            if c.center.distance(a.center) <= eps {
                // The safety circle it was grown to hold: the tightest held.
                let k = self
                    .scenario
                    .obstacles
                    .iter()
                    .enumerate()
                    .map(|(k, o)| (k, a.center.distance(o.center()) + o.safety_radius()))
                    .filter(|&(_, reach)| reach <= a.radius + eps)
                    .max_by(|x, y| x.1.total_cmp(&y.1))
                    .map(|(k, _)| k);
                return Piece::Grown { goal, k };
            }
        }
        if let Some(p) = self.round_mover(a) {
            return p;
        }
        match kind {
            TurnKind::Touches(k) => Piece::Touches(k),
            TurnKind::Meets(k) => Piece::Meets(k),
            _ => Piece::Free,
        }
    }

    /// "from t = 1.0 s to t = 2.0 s" along `path` for segment `i` (scenes in time).
    fn when(&self, path: &Path, i: usize) -> String {
        let Some(speed) = self.speed else {
            return String::new();
        };
        let s0: f64 = path.segments()[..i].iter().map(Segment::length).sum();
        let s1 = s0 + path.segments()[i].length();
        format!(", from t = {} s to t = {} s", m(s0 / speed), m(s1 / speed))
    }

    /// The caption and formula of segment `i` of `path`.
    fn segment(&self, path: &Path, i: usize) -> (String, String) {
        let rho = self.v.turn_radius;
        let segs = path.segments();
        let when = self.when(path, i);
        let piece = self.piece(path, i);
        let seg = &segs[i];
        let Segment::Arc(a) = seg else {
            let len = seg.length();
            if piece == Piece::Straight {
                return (
                    format!("A straight segment, {} m{when}.", m(len)),
                    String::new(),
                );
            }
            let (Some(Segment::Arc(p)), Some(Segment::Arc(n))) =
                (i.checked_sub(1).and_then(|j| segs.get(j)), segs.get(i + 1))
            else {
                return (
                    format!("A straight segment, {} m{when}.", m(len)),
                    String::new(),
                );
            };
            let same = p.turn == n.turn;
            let d = p.center.distance(n.center);
            let (r1, r2) = (m(p.radius), m(n.radius));
            let caption = format!(
                "A tangent: the straight line from T₁ on the circle before (centre c₁, r₁ = {r1} m) to T₂ on the circle after (centre c₂, r₂ = {r2} m), touching both, {} m long{when}. They turn {}; their centres are d = |c₁c₂| = {} m apart.",
                m(len),
                if same { "the same way, so it is an outer tangent" } else { "opposite ways, so it is an inner tangent" },
                m(d),
            );
            let formula = if same {
                format!(
                    "L = √(d² − (r₁ − r₂)²) = √({}² − ({r1} − {r2})²) = {} m",
                    m(d),
                    m(len)
                )
            } else {
                format!(
                    "L = √(d² − (r₁ + r₂)²) = √({}² − ({r1} + {r2})²) = {} m",
                    m(d),
                    m(len)
                )
            };
            return (caption, formula);
        };
        let turn = match a.turn {
            Turn::Left => "left (counter-clockwise)",
            Turn::Right => "right (clockwise)",
        };
        let deg = num(a.sweep.to_degrees(), 1);
        // More than a whole turn: the loop is a wait (in a plan in time, it lets a mover pass).
        let loop_note = if a.sweep > std::f64::consts::TAU * (1.0 + 1e-9) && piece != Piece::Loiter
        {
            let wait = match self.speed {
                Some(v) => format!(
                    ", {} s at {} m/s",
                    m(a.radius * std::f64::consts::TAU / v),
                    m(v)
                ),
                None => String::new(),
            };
            let loops = match a.whole_loops() {
                1 => "one loop".to_owned(),
                n => format!("{n} loops"),
            };
            format!(
                " — more than a whole turn: {loops} of 2πR = {} m{wait} more than the turn needs",
                m(a.radius * std::f64::consts::TAU)
            )
        } else {
            String::new()
        };
        let sweep = format!(
            "turning {turn} through α = {deg}°, {} m{when}{loop_note}",
            m(a.length())
        );
        let arc_formula = |r: &str| {
            format!(
                "arc length = {r}·α = {} × {} = {} m",
                m(a.radius),
                num(a.sweep, 3),
                m(a.length())
            )
        };
        match piece {
            Piece::End { goal: false } => (
                format!("The start arc: on the start's turn circle (radius ρ = {} m), {sweep}.", m(rho)),
                arc_formula("ρ"),
            ),
            Piece::End { goal: true } => (
                format!(
                    "The final arc: on the goal's turn circle (radius ρ = {} m), {sweep}, arriving at the goal's heading.",
                    m(rho)
                ),
                arc_formula("ρ"),
            ),
            Piece::Grown { goal, k } => {
                let end = if goal { "goal" } else { "start" };
                let why = match k {
                    Some(k) => {
                        let o = &self.scenario.obstacles[k];
                        format!(
                            " {}'s safety circle ({} m) lies across the {end}'s own turn circle (ρ = {} m), so the {end} turn is grown until its circle holds {}'s safety circle:",
                            self.name(k),
                            m(o.safety_radius()),
                            m(rho),
                            self.name(k)
                        )
                    }
                    None => format!(" The {end}'s turn circle (ρ = {} m) is grown:", m(rho)),
                };
                (
                    format!(
                        "The {} arc, on a grown turn circle.{why} radius {} m (larger than ρ, so still flyable), {sweep}.",
                        if goal { "final" } else { "start" },
                        m(a.radius)
                    ),
                    format!("R ≥ ρ, circle tangent to the {end} pose; {}", arc_formula("R")),
                )
            }
            Piece::Loiter => (
                format!(
                    "A loiter circle: one whole turn on the start's turn circle (2πρ = {} m, {} s at {} m/s), to arrive later, after the mover has passed{when}.",
                    m(a.length()),
                    m(a.length() / self.speed.unwrap_or(f64::INFINITY)),
                    m(self.speed.unwrap_or(0.0)),
                ),
                format!("delay = 2πρ / V = {} / {} = {} s", m(a.length()), m(self.speed.unwrap_or(0.0)), m(a.length() / self.speed.unwrap_or(f64::INFINITY))),
            ),
            Piece::Round(k) => {
                let o = &self.scenario.obstacles[k];
                let (r, margin, safe) = (o.radius, o.margin, o.safety_radius());
                let radius = if safe >= rho * (1.0 - 1e-9) {
                    format!("radius {} m: its safety circle, r + margin = {} + {} m, no tighter than the UAV turns", m(a.radius), m(r), m(margin))
                } else {
                    format!(
                        "radius ρ = {} m: its safety circle ({} m) is tighter than the UAV can turn, so the book circles its centre at ρ",
                        m(a.radius),
                        m(safe)
                    )
                };
                (
                    format!("Round {}: an arc of its avoidance circle, centred on {} ({radius}), {sweep}.", self.name(k), self.name(k)),
                    format!(
                        "R = max(r + margin, ρ) = max({} + {}, {}) = {} m; {}",
                        m(r),
                        m(margin),
                        m(rho),
                        m(a.radius),
                        arc_formula("R")
                    ),
                )
            }
            Piece::Ghost { k, t } => {
                let o = &self.scenario.obstacles[k];
                (
                    format!(
                        "Round {} where it will be at t = {} s (its ghost circle, {} m): an arc of radius {} m, {sweep}.",
                        self.name(k),
                        m(t),
                        m(o.safety_radius()),
                        m(a.radius)
                    ),
                    arc_formula("R"),
                )
            }
            Piece::Widened { k, t0, t1 } => {
                let o = &self.scenario.obstacles[k];
                (
                    format!(
                        "Round where {} passes: an arc of radius {} m round a circle that holds {}'s safety circle ({} m) wherever it is from t = {} s to t = {} s (a ghost circle widened along its track), {sweep}.",
                        self.name(k),
                        m(a.radius),
                        self.name(k),
                        m(o.safety_radius()),
                        m(t0),
                        m(t1)
                    ),
                    format!(
                        "R = r + margin + ½·|v|·(t₁ − t₀) = {} + {} × {} = {} m; {}",
                        m(o.safety_radius()),
                        m(o.velocity().length()),
                        m(0.5 * (t1 - t0)),
                        m(a.radius),
                        arc_formula("R")
                    ),
                )
            }
            Piece::TouchesGhost { k, t } => {
                let o = &self.scenario.obstacles[k];
                (
                    format!(
                        "A turn of radius ρ = {} m touching {}'s safety circle ({} m) where it will be at t = {} s (its ghost circle), {sweep}.",
                        m(rho),
                        self.name(k),
                        m(o.safety_radius()),
                        m(t)
                    ),
                    arc_formula("ρ"),
                )
            }
            Piece::Touches(k) => {
                let o = &self.scenario.obstacles[k];
                (
                    format!(
                        "A touching turn: a circle of radius ρ = {} m that holds {}'s safety circle ({} m) and touches it, its centre ρ − r = {} m from {}'s; {sweep}.",
                        m(rho),
                        self.name(k),
                        m(o.safety_radius()),
                        m(a.center.distance(o.center())),
                        self.name(k)
                    ),
                    format!("|c_turn − c_obstacle| = ρ − r = {} − {} = {} m", m(rho), m(o.safety_radius()), m(a.center.distance(o.center()))),
                )
            }
            Piece::Meets(k) => {
                let o = &self.scenario.obstacles[k];
                (
                    format!(
                        "A turn of radius {} m that touches {}'s safety circle ({} m) at one point, its centre {} m from {}'s; {sweep}.",
                        m(a.radius),
                        self.name(k),
                        m(o.safety_radius()),
                        m(a.center.distance(o.center())),
                        self.name(k)
                    ),
                    arc_formula("ρ"),
                )
            }
            Piece::Free if self.speed.is_some() => (
                format!(
                    "A free turn of radius {} m: no static obstacle, no pose and no ghost circle of a single instant places it (the search in time may have turned round a ghost widened over a stretch of a mover's track); {sweep}.",
                    m(a.radius)
                ),
                arc_formula("R"),
            ),
            Piece::Free => (
                format!(
                    "A free turn of radius {} m: no obstacle and no pose places it; it is where the shortest way turns; {sweep}.",
                    m(a.radius)
                ),
                arc_formula("R"),
            ),
            Piece::Tangent | Piece::Straight => (format!("An arc, {sweep}."), arc_formula("R")),
        }
    }

    /// The obstacle a segment is about, for the ring.
    fn segment_obstacle(&self, path: &Path, i: usize) -> Option<usize> {
        match self.piece(path, i) {
            Piece::Round(k)
            | Piece::Touches(k)
            | Piece::Meets(k)
            | Piece::Ghost { k, .. }
            | Piece::Widened { k, .. }
            | Piece::TouchesGhost { k, .. } => Some(k),
            Piece::Grown { k, .. } => k,
            _ => None,
        }
    }

    /// Why `c` is not the book's five-segment path round `conflict` (empty where it is one).
    fn shape(&self, c: &Candidate, conflict: usize, obstacles: Option<&Obstacles>) -> String {
        let pieces: Vec<Piece> = (0..c.path.segments().len())
            .map(|i| self.piece(&c.path, i))
            .collect();
        let arcs: Vec<Piece> = pieces
            .iter()
            .copied()
            .filter(|p| !matches!(p, Piece::Tangent | Piece::Straight))
            .collect();
        let book = arcs.iter().all(|p| match p {
            Piece::End { .. } | Piece::Grown { .. } => true,
            Piece::Round(k) | Piece::Ghost { k, .. } => *k == conflict,
            _ => false,
        }) && arcs
            .iter()
            .filter(|p| matches!(p, Piece::Round(_) | Piece::Ghost { .. }))
            .count()
            <= 1;
        if book {
            return String::new();
        }
        let Some(obstacles) = obstacles else {
            return " It is not the book's five-segment shape: it was found by the search round the obstacles and the movers' ghost circles.".to_owned();
        };
        let rho = self.v.turn_radius;
        let (start, goal) = (self.v.start.to_pose(), self.v.goal.to_pose());
        let safety = obstacles.circles()[conflict];
        let avoid = veer_core::avoid::single::avoidance_circle(&safety, rho, c.side.turn());
        let tol = obstacles.tolerance(&start, &goal, rho);
        let five: Vec<Path> =
            veer_core::avoid::single::five_segment(start, goal, rho, &avoid).collect();
        let name = self.name(conflict);
        if five.is_empty() {
            return format!(
                " It is not the book's five-segment shape: no tangent joins the start's and the goal's turn circles to {name}'s avoidance circle on this side (the circles overlap), so it comes from the tangent graph."
            );
        }
        let safe = five
            .iter()
            .filter(|p| obstacles.is_safe(p, tol))
            .map(Path::length)
            .fold(f64::INFINITY, f64::min);
        if safe.is_finite() {
            return format!(
                " It is not the book's five-segment shape: the tangent graph found it {} m shorter than the best five-segment path round {name} on this side ({} m).",
                m(safe - c.path.length()),
                m(safe)
            );
        }
        let blockers: Vec<usize> = five
            .iter()
            .flat_map(|p| obstacles.hits(p, tol))
            .map(|h| h.obstacle)
            .fold(Vec::new(), |mut v, k| {
                if !v.contains(&k) {
                    v.push(k);
                }
                v
            });
        format!(
            " It is not the book's five-segment shape: every five-segment path round {name} on this side enters a safety circle ({}), so it comes from the tangent graph round several obstacles.",
            list(blockers.iter().map(|&k| self.name(k)))
        )
    }
}

/// The world box of segment `seg` with its circle (an arc's whole circle), `None` for nothing.
fn segment_box(seg: &Segment) -> (DVec2, DVec2) {
    match seg {
        Segment::Line(l) => (l.start.min(l.end), l.start.max(l.end)),
        Segment::Arc(a) => (a.center - a.radius, a.center + a.radius),
    }
}

fn padded(lo: DVec2, hi: DVec2) -> [f64; 4] {
    let pad = 0.15 * (hi - lo).max_element().max(1.0);
    [lo.x - pad, lo.y - pad, hi.x + pad, hi.y + pad]
}

/// "a left turn of 30.0°, a straight of 400.0 m and a right turn of 60.0°", with "no turn is
/// needed at the start/goal" for zero-length end arcs.
fn in_words(path: &Path) -> (String, Vec<String>) {
    let segs = path.segments();
    let mut parts = Vec::new();
    let mut none = Vec::new();
    let tiny = 1e-9 * path.length().max(1.0);
    for (i, seg) in segs.iter().enumerate() {
        match seg {
            Segment::Line(l) => parts.push(format!("a straight of {} m", m(l.length()))),
            Segment::Arc(a) if a.length() <= tiny => {
                if i == 0 {
                    none.push("no turn is needed at the start".to_owned());
                } else if i + 1 == segs.len() {
                    none.push("no turn is needed at the goal".to_owned());
                }
            }
            Segment::Arc(a) => parts.push(format!(
                "a {} turn of {}°",
                if a.turn == Turn::Left {
                    "left"
                } else {
                    "right"
                },
                num(a.sweep.to_degrees(), 1)
            )),
        }
    }
    (list(parts.into_iter()), none)
}

/// The steps explaining vehicle 0 of `scenario` (valid), as the page shows it: of a static
/// scene the first answer (`first`, the book's construction and the tangent graph, which the
/// page draws) and `shorter` (where the shortest path is shorter); of a scene in time its plan
/// in time (`timeline`).
pub fn steps(scenario: &Scenario, timeline: &Timeline) -> Vec<Step> {
    let mut steps = construction_steps(scenario, timeline);
    steps.extend(together_steps(scenario, timeline));
    steps
}

/// The last steps of a team arriving together: how T is found (each UAV's earliest arrival at
/// its top speed; the latest, or the time asked for, sets T), then for each UAV how its path
/// is lengthened to last T and by how much, with the numbers of the plan (`timeline.together`).
fn together_steps(scenario: &Scenario, timeline: &Timeline) -> Vec<Step> {
    let Some(together) = timeline.together.as_ref() else {
        return Vec::new();
    };
    let t = together.time;
    let step = |title: String, caption: String, formula: String| Step {
        title,
        caption,
        formula,
        layers: Layers::ALL,
        reveal: [-1, -1],
        emphasis: -1,
        time: Some(t),
        focus: None,
        words: Vec::new(),
        marks: Vec::new(),
        circles: Vec::new(),
        about: About::Together,
    };
    let team: Vec<&Vehicle> = scenario.vehicles.iter().collect();
    let earliest: Vec<String> = team
        .iter()
        .zip(&together.stretches)
        .zip(&together.earliest)
        .map(|((v, s), &e)| {
            let top = v.speeds().map_or(s.speed, |(_, max)| max);
            format!(
                "{} {} m at {} m/s by t = {} s",
                v.id,
                m(s.unstretched_length),
                num(top, 2),
                m(e)
            )
        })
        .collect();
    let (why, formula) = match (together.requested, together.latest) {
        (Some(r), _) => (
            format!(
                "T is the time asked for, {} s, no earlier than any of them",
                m(r)
            ),
            format!("T = {} s (asked for)", m(t)),
        ),
        (None, Some(k)) => (
            format!(
                "the latest, {}'s, sets T = {} s: the others must take as long",
                team.get(k).map_or("?", |v| v.id.as_str()),
                m(t)
            ),
            format!("T = max of the earliest arrivals = {} s", m(t)),
        ),
        (None, None) => (format!("T = {} s", m(t)), format!("T = {} s", m(t))),
    };
    let mut steps = vec![step(
        "Arriving together: the time T".into(),
        format!(
            "Each UAV's shortest safe path, flown at its top speed, gives its earliest arrival: {}. {why}.",
            list(earliest.into_iter())
        ),
        formula,
    )];
    for (v, s) in team.iter().zip(&together.stretches) {
        let how = summary::stretch_how(s, v);
        let flown = s.path.length();
        steps.push(step(
            format!("Arriving together: {}", v.id),
            format!(
                "{}'s shortest safe path is {} m. To last T = {} s {how}: {} m, {} m longer, flown at {} m/s. Drawn wide is the path flown.",
                v.id,
                m(s.unstretched_length),
                m(t),
                m(flown),
                m(flown - s.unstretched_length),
                num(s.speed, 2)
            ),
            format!("L = v·T: {} m = {} m/s × {} s", m(flown), num(s.speed, 2), m(t)),
        ));
    }
    steps
}

/// The steps of the first UAV's construction (see [`steps`]), up to the path chosen.
fn construction_steps(scenario: &Scenario, timeline: &Timeline) -> Vec<Step> {
    let base = Layers {
        direct: true,
        left: false,
        right: false,
        construction: true,
        chosen: false,
    };
    let nothing = || Step {
        title: "Nothing to explain".into(),
        caption: "There is no UAV to plan.".into(),
        formula: String::new(),
        layers: base,
        reveal: [0, 0],
        emphasis: -1,
        time: None,
        focus: None,
        words: Vec::new(),
        marks: Vec::new(),
        circles: Vec::new(),
        about: About::Nothing,
    };
    let Some(v) = scenario.vehicles.first() else {
        return vec![nothing()];
    };
    let timed = veer_formats::timeline::is_timed(scenario);
    let obstacles = veer_formats::plan::static_obstacles(scenario).ok();
    let whole = veer_formats::plan::planned_whole(scenario);
    let (drawn, shorter): (Result<VehicleAvoidance, AvoidError>, Option<Shorter>) = if whole {
        let Some(p) = timeline.plans.first() else {
            return vec![nothing()];
        };
        (p.clone(), None)
    } else {
        let Some(obstacles) = &obstacles else {
            return vec![nothing()];
        };
        let first = veer_formats::plan::static_plans(scenario, obstacles).swap_remove(0);
        let shorter = match timeline.plans.first() {
            Some(Ok(best)) => summary::shorter(scenario, 0, first.as_ref(), best, obstacles),
            _ => None,
        };
        (first, shorter)
    };
    let t = drawn.as_ref().ok().and_then(|a| a.timed.as_ref());
    let ghosts = t
        .map(|t| t.ghosts.iter().map(|g| g.circle).collect())
        .unwrap_or_default();
    let ctx = Ctx {
        scenario,
        v,
        ghosts,
        loiters: t.map_or(0, |t| t.loiters),
        speed: if timed { v.speed } else { None },
        together: timeline.together.is_some(),
    };
    let summary = summary::vehicle(
        scenario,
        0,
        drawn.as_ref(),
        obstacles.as_ref().unwrap_or(&Obstacles::default()),
    );
    let mut steps = Vec::new();
    let plan = match &drawn {
        Ok(p) => p,
        Err(_) => {
            steps.push(Step {
                title: "No path".into(),
                caption: summary.reason,
                formula: String::new(),
                layers: base,
                reveal: [0, 0],
                emphasis: -1,
                time: None,
                focus: None,
                words: Vec::new(),
                marks: Vec::new(),
                circles: Vec::new(),
                about: About::Outcome,
            });
            return steps;
        }
    };
    steps.push(direct_step(&ctx, plan, base));
    let conflict = plan.conflicts.first().copied();
    let (Some(conflict), false) = (
        conflict,
        plan.candidates.is_empty() && plan.chosen == Ok(Chosen::Direct),
    ) else {
        steps.push(Step {
            title: if plan.chosen.is_ok() {
                "No detour needed"
            } else {
                "No path"
            }
            .into(),
            caption: summary.reason,
            formula: String::new(),
            layers: Layers {
                chosen: true,
                ..base
            },
            reveal: [-1, -1],
            emphasis: -1,
            time: None,
            focus: None,
            words: Vec::new(),
            marks: Vec::new(),
            circles: Vec::new(),
            about: About::Outcome,
        });
        if let Some(s) = &shorter {
            steps.push(shorter_step(&ctx, s));
        }
        return steps;
    };
    steps.push(meets_step(&ctx, plan, conflict, base));
    let name = ctx.name(conflict);
    for side in Side::BOTH {
        let layers = Layers {
            left: true,
            right: side == Side::Right,
            ..base
        };
        let reveal = |k: i32| if side == Side::Left { [k, 0] } else { [-1, k] };
        let Some(c) = plan.candidate(side) else {
            steps.push(Step {
                title: format!("No {} path", side.name()),
                caption: format!("No safe path passes {name} on its {}.", side.name()),
                formula: String::new(),
                layers,
                reveal: reveal(-1),
                emphasis: conflict as i32,
                time: None,
                focus: None,
                words: Vec::new(),
                marks: Vec::new(),
                circles: Vec::new(),
                about: About::NoSide { side: side.name() },
            });
            continue;
        };
        let marked = marked(scenario, c);
        let n = c.path.segments().len();
        let shape = ctx.shape(c, conflict, if timed { None } else { obstacles.as_ref() });
        for i in 0..n {
            let (caption, formula) = ctx.segment(&c.path, i);
            let lead = if i == 0 {
                format!(
                    "Passing {name} on its {} ({marked}, {} m in all).{shape} ",
                    side.name(),
                    m(c.path.length())
                )
            } else {
                String::new()
            };
            let seg = &c.path.segments()[i];
            let (mut lo, mut hi) = segment_box(seg);
            let emph = ctx.segment_obstacle(&c.path, i);
            if let Some(k) = emph {
                let o = &scenario.obstacles[k];
                lo = lo.min(o.center() - o.safety_radius());
                hi = hi.max(o.center() + o.safety_radius());
            }
            steps.push(Step {
                title: format!("The {} path, segment {} of {n}", side.name(), i + 1),
                caption: format!("{lead}{caption}"),
                formula,
                layers,
                reveal: reveal(i as i32 + 1),
                emphasis: emph.unwrap_or(conflict) as i32,
                time: None,
                focus: Some(padded(lo, hi)),
                words: Vec::new(),
                marks: segment_marks(&c.path, i),
                circles: match seg {
                    Segment::Arc(a) => vec![[a.center.x, a.center.y, a.radius]],
                    Segment::Line(_) => Vec::new(),
                },
                about: About::Segment {
                    side: side.name(),
                    index: i,
                },
            });
        }
    }
    steps.push(choice_step(&ctx, plan, shorter.is_some()));
    if let Some(s) = &shorter {
        steps.push(shorter_step(&ctx, s));
    }
    steps
}

/// The candidate's word with its arcs round obstacles' centres in brackets.
fn marked(scenario: &Scenario, c: &Candidate) -> String {
    let centres: Vec<DVec2> = c
        .around
        .iter()
        .filter_map(|&i| scenario.obstacles.get(i).map(|o| o.center()))
        .collect();
    summary::marked_word(&c.path, &centres)
}

fn direct_step(ctx: &Ctx, plan: &VehicleAvoidance, base: Layers) -> Step {
    let rho = ctx.v.turn_radius;
    let d = &plan.direct;
    let (words, none) = in_words(d);
    let none = if none.is_empty() {
        String::new()
    } else {
        format!(" ({})", none.join("; "))
    };
    let stops = ctx.v.waypoints().len();
    let caption = if stops > 0 {
        format!(
            "The direct route through {stops} waypoint{}: each leg is the shortest Dubins path for a UAV that turns no tighter than ρ = {} m, the headings at the waypoints chosen to make the whole route shortest. It is {} m ({}).",
            if stops == 1 { "" } else { "s" },
            m(rho),
            m(d.length()),
            d.word()
        )
    } else {
        format!(
            "The shortest path for a UAV that turns no tighter than ρ = {} m is a Dubins path: an arc on one of the start's two turn circles, a tangent (or a third arc), and an arc on one of the goal's. Here it is {words}{none} ({}), {} m. The turn circles are drawn thin; the ones it flies, thicker.",
            m(rho),
            d.word(),
            m(d.length())
        )
    };
    let terms: Vec<String> = d
        .segments()
        .iter()
        .map(|s| match s {
            Segment::Arc(a) => format!("{} × {}", m(a.radius), num(a.sweep, 3)),
            Segment::Line(l) => m(l.length()),
        })
        .collect();
    let symbolic: Vec<String> = d
        .segments()
        .iter()
        .scan((0, 0), |(arcs, lines), s| {
            Some(match s {
                Segment::Arc(_) => {
                    *arcs += 1;
                    format!("ρ·α{}", sub(*arcs))
                }
                Segment::Line(_) => {
                    *lines += 1;
                    "d".to_owned()
                }
            })
        })
        .collect();
    let formula = if stops > 0 {
        format!("L = Σ legs = {} m", m(d.length()))
    } else {
        format!(
            "L = {} = {} = {} m",
            symbolic.join(" + "),
            terms.join(" + "),
            m(d.length())
        )
    };
    Step {
        title: "The direct Dubins path".into(),
        caption,
        formula,
        layers: base,
        reveal: [0, 0],
        emphasis: -1,
        time: None,
        focus: None,
        words: if stops > 0 {
            Vec::new()
        } else {
            all_words(ctx.v)
        },
        marks: Vec::new(),
        circles: Vec::new(),
        about: About::Direct,
    }
}

/// The points segment `i` of `path` is built on, labelled as its caption names them: a
/// tangent's centres c₁, c₂ (of the circles before and after) and its tangent points T₁, T₂;
/// an arc's centre c.
fn segment_marks(path: &Path, i: usize) -> Vec<Mark> {
    let segs = path.segments();
    match &segs[i] {
        Segment::Line(l) => {
            let arc = |j: Option<usize>| match j.and_then(|j| segs.get(j)) {
                Some(Segment::Arc(a)) => Some(a.center),
                _ => None,
            };
            let mut marks = vec![Mark::at(l.start, "T₁"), Mark::at(l.end, "T₂")];
            if let (Some(c1), Some(c2)) = (arc(i.checked_sub(1)), arc(Some(i + 1))) {
                marks.extend([Mark::at(c1, "c₁"), Mark::at(c2, "c₂")]);
            }
            marks
        }
        Segment::Arc(a) => vec![Mark::at(a.center, "c")],
    }
}

/// The least distance from `path` to obstacle `o`'s safety circle where it is at time 0.
fn clearance_at_rest(path: &Path, o: &veer_formats::scenario::Obstacle) -> f64 {
    path.segments()
        .iter()
        .map(|s| veer_core::avoid::collide::distance_to_segment(s, o.center()))
        .fold(f64::INFINITY, f64::min)
        - o.safety_radius()
}

/// All six Dubins words between `v`'s poses ([`veer_core::dubins::Dubins::all`]), the shortest
/// marked (the first of equals, as [`veer_core::dubins::Dubins::shortest`] breaks ties).
fn all_words(v: &Vehicle) -> Vec<WordLength> {
    let Ok(d) = veer_core::dubins::Dubins::new(v.start.to_pose(), v.goal.to_pose(), v.turn_radius)
    else {
        return Vec::new();
    };
    let shortest = d.shortest().word();
    veer_core::dubins::Word::ALL
        .into_iter()
        .zip(d.all())
        .map(|(word, p)| WordLength {
            word: word.as_str(),
            length: p.map(|p| p.length()),
            shortest: word == shortest,
            points: p.map_or_else(Vec::new, |p| {
                let path = p.to_path();
                (0..=48)
                    .map(|i| {
                        path.pose_at(path.length() * f64::from(i) / 48.0)
                            .position
                            .to_array()
                    })
                    .collect()
            }),
        })
        .collect()
}

/// ₁, ₂, ₃ …
fn sub(n: usize) -> String {
    n.to_string()
        .chars()
        .map(|c| char::from_u32(0x2080 + c.to_digit(10).unwrap_or(0)).unwrap_or(c))
        .collect()
}

fn meets_step(ctx: &Ctx, plan: &VehicleAvoidance, k: usize, base: Layers) -> Step {
    let o = &ctx.scenario.obstacles[k];
    let name = ctx.name(k);
    let t = plan.timed.as_ref();
    let moving = t.is_some_and(|t| matches!(t.first, Some(dynamic::Conflict::Mover(_))));
    let others = plan.conflicts.len().saturating_sub(1);
    let more = match others {
        0 => String::new(),
        1 => " It meets one more obstacle later; the candidates go round that too.".to_owned(),
        n => format!(" It meets {n} more obstacles later; the candidates go round those too."),
    };
    if let (true, Some(t), Some(speed)) = (moving, t, ctx.speed) {
        let time = t.first_time.unwrap_or(0.0);
        let uav = plan.direct.pose_at(time * speed).position;
        let at = o.center_at(time);
        let rest = clearance_at_rest(&plan.direct, o);
        let rest = if rest > 0.0 {
            format!(" At rest the direct path passes {} m clear of {name}'s safety circle: the conflict is in time.", m(rest))
        } else {
            String::new()
        };
        return Step {
            title: format!("When it meets {name}"),
            caption: format!(
                "Flown at {} m/s, the direct path would enter {name}'s safety circle ({} m round it as it moves) at t = {} s, at ({}, {}), with {name} at ({}, {}). The timeline shows that instant: {name} there, and the UAV where it really flies, on its detour.{rest} The UAV must avoid {name} in time: on its left, or on its right, or by arriving later.{more}",
                m(speed),
                m(o.safety_radius()),
                m(time),
                m(uav.x),
                m(uav.y),
                m(at.x),
                m(at.y),
            ),
            formula: format!("first t with |p(V·t) − c(t)| = r + margin = {} m", m(o.safety_radius())),
            layers: base,
            reveal: [0, 0],
            emphasis: k as i32,
            time: Some(time),
            focus: Some(padded(uav.min(at) - o.safety_radius(), uav.max(at) + o.safety_radius())),
            words: Vec::new(),
            marks: vec![
                Mark::at(uav, "on the direct path then"),
                Mark::at(at, format!("{name} then")),
            ],
            circles: vec![[at.x, at.y, o.safety_radius()]],
            about: About::Meets { obstacle: k },
        };
    }
    let hit = plan.hits.iter().find(|h| h.obstacle == k);
    let span = hit.map_or_else(String::new, |h| {
        format!(
            " It is inside from {} m to {} m along the path.",
            m(h.s_enter),
            m(h.s_exit)
        )
    });
    let when = match (t.and_then(|t| t.first_time), ctx.speed) {
        (Some(time), Some(_)) => format!(
            " Flown in time, it reaches that circle at t = {} s.",
            m(time)
        ),
        _ => String::new(),
    };
    Step {
        title: format!("Where it meets {name}"),
        caption: format!(
            "The direct path enters {name}'s safety circle (radius r + margin = {} + {} = {} m), dashed where it is inside.{span}{when} The UAV must go round {name}: on its left, or on its right.{more}",
            m(o.radius),
            m(o.margin),
            m(o.safety_radius())
        ),
        formula: format!("unsafe where |p(s) − c| < r + margin = {} m", m(o.safety_radius())),
        layers: base,
        reveal: [0, 0],
        emphasis: k as i32,
        time: None,
        focus: None,
        words: Vec::new(),
        marks: Vec::new(),
 circles: Vec::new(),
        about: About::Meets { obstacle: k },
    }
}

fn choice_step(ctx: &Ctx, plan: &VehicleAvoidance, shorter: bool) -> Step {
    let len = |s: Side| plan.candidate(s).map(|c| c.path.length());
    let (l, r) = (len(Side::Left), len(Side::Right));
    let caption = match (&plan.chosen, l, r) {
        (Ok(Chosen::Left | Chosen::Right), Some(l), Some(r)) => {
            let chosen = if plan.chosen == Ok(Chosen::Left) {
                Side::Left
            } else {
                Side::Right
            };
            let (a, b) = if chosen == Side::Left { (l, r) } else { (r, l) };
            if m(a) == m(b) {
                format!(
                    "Both sides are equally long ({} m to 0.1 m); the {} is taken.",
                    m(a),
                    chosen.name()
                )
            } else {
                format!(
                    "The {} path ({} m) is {} m shorter than the {} ({} m), so it is flown.",
                    chosen.name(),
                    m(a),
                    m(b - a),
                    if chosen == Side::Left {
                        "right"
                    } else {
                        "left"
                    },
                    m(b)
                )
            }
        }
        (Ok(Chosen::Left), Some(l), None) => format!(
            "Only the left side has a safe path ({} m): it is flown.",
            m(l)
        ),
        (Ok(Chosen::Right), None, Some(r)) => format!(
            "Only the right side has a safe path ({} m): it is flown.",
            m(r)
        ),
        (Ok(Chosen::Direct), ..) => "The direct path is flown: it is safe.".to_owned(),
        (Err(e), ..) => format!("No path is flown: {}", e.describe(|i| ctx.name(i))),
        _ => String::new(),
    };
    let arrival = match (plan.chosen_path(), ctx.speed) {
        _ if ctx.together => {
            " To arrive with the team it flies that path lengthened, drawn wide: the last step."
                .to_owned()
        }
        (Some(p), Some(speed)) => format!(" It arrives at t = {} s.", m(p.length() / speed)),
        _ => String::new(),
    };
    let more = if shorter {
        " A shorter path still is flown, drawn wide: the next step."
    } else {
        ""
    };
    Step {
        title: "The choice".into(),
        caption: format!("{caption}{arrival}{more}"),
        formula: "the shorter safe candidate is flown".into(),
        layers: Layers::ALL,
        reveal: [-1, -1],
        emphasis: -1,
        time: None,
        focus: None,
        words: Vec::new(),
        marks: Vec::new(),
        circles: Vec::new(),
        about: About::Choice,
    }
}

fn shorter_step(ctx: &Ctx, s: &Shorter) -> Step {
    let rho = ctx.v.turn_radius;
    let touching = if s.touches.is_empty() {
        String::new()
    } else {
        format!(
            " Where a safety circle is tighter than the UAV can turn (r < ρ), the book flies a circle of radius ρ round the obstacle's centre; the path may instead turn on any circle of radius ρ that touches the safety circle, its centre ρ − r from the obstacle's (ρ = {} m). Of that family, one per contact angle, the shortest path's turn touches {}.",
            m(rho),
            list(s.touches.iter().map(|&k| ctx.name(k)))
        )
    };
    let free = match s.free_turns {
        0 => String::new(),
        1 => " It also turns once where no obstacle and no pose sets the turn (a free turn)."
            .to_owned(),
        n => format!(
            " It also turns {n} times where no obstacle and no pose sets the turn (a free turn)."
        ),
    };
    Step {
        title: "Shorter still".into(),
        caption: format!(
            "{}{touching}{free} Drawn wide is this path, the one flown; the book's left and right paths stay drawn thin.",
            s.sentence
        ),
        formula: if s.touches.is_empty() {
            "L = Σ ρ·αᵢ + Σ dⱼ, shortest over the contacts".into()
        } else {
            "|c_turn − c_obstacle| = ρ − r".into()
        },
        layers: Layers::ALL,
        reveal: [-1, -1],
        emphasis: -1,
        time: None,
        focus: None,
        words: Vec::new(),
        marks: Vec::new(),
 circles: Vec::new(),
        about: About::Shorter,
    }
}
