//! Dubins paths: the shortest paths of bounded curvature between two poses (Dubins 1957).
//!
//! The shortest path is one of six words, LSL, LSR, RSL, RSR, RLR or LRL: arcs of the minimum
//! turn radius ρ (L, R) joined by a straight line (S) or by a third arc. Each word is computed in
//! closed form from the turn circles of the two poses, as in Shkel & Lumelsky 2001 and
//! AndrewWalker's Dubins-Curves, but in the start's coordinates scaled by 1/ρ (no rotation into
//! the frame of the start–goal line) and with the guards that make it robust where those are
//! not:
//!
//! - a turn within [`crate::geom::angle::LOOP_EPS`] of 2π is no turn (no spurious full loop when re-planning
//!   from a point of a path: Dubins-Curves#15, pydubins PR #11);
//! - circles that touch or coincide to within rounding are taken to touch or coincide exactly,
//!   like OMPL's `DubinsStateSpace` clamping tiny negative discriminants to 0;
//! - the CCC middle arc is the long way round, 2π − γ (ompl#123).
//!
//! Coincident poses give the zero-length path.

mod math;

use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::fmt;
use std::str::FromStr;

use glam::DVec2;

use crate::geom::GeomError;
use crate::geom::{angle::turn_2pi, Pose, Turn};
use crate::path::{Arc, Line, Path, Segment};
use math::{approx_angle, atan2, fast_wrap, left, min, upper, wrap_near};

/// Circles (of radius 1 after scaling by 1/ρ) whose centres are closer than this coincide.
const COINCIDENT_EPS: f64 = 1e-10;
/// Inner-tangent circles with d² − 4 within this of 0 touch (their tangent has length 0).
const TOUCH_EPS: f64 = 1e-12;
/// CCC outer circles with d² − 16 within this of 0 are exactly 4 radii apart.
const CCC_EPS: f64 = 1e-11;

/// One of the six Dubins words.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Word {
    /// Left, straight, left.
    Lsl,
    /// Left, straight, right.
    Lsr,
    /// Right, straight, left.
    Rsl,
    /// Right, straight, right.
    Rsr,
    /// Right, left, right.
    Rlr,
    /// Left, right, left.
    Lrl,
}

impl Word {
    /// All six, in the order [`Dubins::shortest`] breaks ties in (that of Dubins-Curves).
    pub const ALL: [Word; 6] = [
        Word::Lsl,
        Word::Lsr,
        Word::Rsl,
        Word::Rsr,
        Word::Rlr,
        Word::Lrl,
    ];

    /// The word as written, e.g. `"LSR"`.
    pub const fn as_str(self) -> &'static str {
        match self {
            Word::Lsl => "LSL",
            Word::Lsr => "LSR",
            Word::Rsl => "RSL",
            Word::Rsr => "RSR",
            Word::Rlr => "RLR",
            Word::Lrl => "LRL",
        }
    }

    /// The first and the last turn.
    pub const fn ends(self) -> (Turn, Turn) {
        match self {
            Word::Lsl | Word::Lrl => (Turn::Left, Turn::Left),
            Word::Lsr => (Turn::Left, Turn::Right),
            Word::Rsl => (Turn::Right, Turn::Left),
            Word::Rsr | Word::Rlr => (Turn::Right, Turn::Right),
        }
    }

    /// Whether the middle segment is an arc (RLR, LRL) rather than a line.
    pub const fn is_ccc(self) -> bool {
        matches!(self, Word::Rlr | Word::Lrl)
    }
}

impl fmt::Display for Word {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for Word {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Word::ALL
            .into_iter()
            .find(|w| w.as_str().eq_ignore_ascii_case(s))
            .ok_or_else(|| format!("not a Dubins word: {s:?}"))
    }
}

/// A Dubins path: a word and the angles (or, for the line, the length) of its three segments,
/// in units of the turn radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DubinsPath {
    start: Pose,
    radius: f64,
    word: Word,
    params: [f64; 3],
}

impl DubinsPath {
    /// The path of `word` with parameters `params` from `start` (as [`DubinsPath::word`] and
    /// [`DubinsPath::params`] give them back): a path kept in that form, made again.
    pub(crate) fn from_parts(start: Pose, radius: f64, word: Word, params: [f64; 3]) -> Self {
        DubinsPath {
            start,
            radius,
            word,
            params,
        }
    }

    /// The word.
    pub fn word(&self) -> Word {
        self.word
    }

    /// The start pose.
    pub fn start(&self) -> Pose {
        self.start
    }

    /// The turn radius ρ.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The three segments in units of ρ: (t, p, q) = first turn (rad), middle line length / ρ
    /// or middle turn (rad), last turn (rad).
    pub fn params(&self) -> [f64; 3] {
        self.params
    }

    /// The lengths of the three segments (metres): ρ·(t, p, q).
    pub fn segment_lengths(&self) -> [f64; 3] {
        self.params.map(|x| x * self.radius)
    }

    /// Total length ρ(t + p + q).
    pub fn length(&self) -> f64 {
        (self.params[0] + self.params[1] + self.params[2]) * self.radius
    }

    /// The path as three segments (some possibly of zero length), flown from the start.
    pub fn to_path(&self) -> Path {
        Path::new(self.start, self.segments().to_vec())
    }

    /// The three segments of [`DubinsPath::to_path`], without the allocation.
    pub fn segments(&self) -> [Segment; 3] {
        let [t, p, q] = self.params;
        let rho = self.radius;
        let (first, last) = self.word.ends();
        let a = Arc::from_pose(&self.start, rho, first, t);
        let pose1 = a.end_pose();
        // A CSC word's line and last arc share their pose's direction: made once.
        let (middle, pose2, dir2): (Segment, Pose, DVec2) = if self.word.is_ccc() {
            let m = Arc::from_pose(&pose1, rho, first.opposite(), p);
            let pose2 = m.end_pose();
            (m.into(), pose2, pose2.direction())
        } else {
            let dir = pose1.direction();
            let m = Line::from_pose_along(&pose1, dir, p * rho);
            (m.into(), Pose::new(m.end, pose1.heading), dir)
        };
        let c = Arc::from_pose_along(&pose2, dir2, rho, last, q);
        [a.into(), middle, c.into()]
    }

    /// The pose at the end (the goal, up to rounding).
    pub fn end_pose(&self) -> Pose {
        self.to_path().end_pose()
    }
}

/// A Dubins query, start → goal with turn radius ρ, with the terms shared by all words
/// computed once.
///
/// Works in the start's position scaled by 1/ρ: the goal is at X = (q₁ − q₀)/ρ, and the turn
/// circle centres (radius 1) are σ·n₀ and X + σ·n₁ with n = (−sin ψ, cos ψ).
#[derive(Clone, Copy, Debug)]
pub struct Dubins {
    start: Pose,
    goal: Pose,
    radius: f64,
    x: DVec2,
    n0: DVec2,
    n1: DVec2,
}

impl Dubins {
    /// Sets up the query; errors on non-finite input, ρ ≤ 0, or a distance so large relative
    /// to ρ that it overflows.
    ///
    /// Inlined with feature `force-inline`, as natively (at opt-level "z" it would otherwise be
    /// a call returning the query through memory, 2–3 % of a `shortest` query); left to the
    /// size-optimising inliner in the wasm builds.
    #[cfg_attr(feature = "force-inline", inline(always))]
    pub fn new(start: Pose, goal: Pose, radius: f64) -> Result<Self, GeomError> {
        // Five tests rather than nine: once ρ is finite, a finite X implies finite positions
        // (an infinite or NaN coordinate makes X infinite or NaN).
        let x = (goal.position - start.position) / radius;
        let finite = x.x.is_finite() & x.y.is_finite() & radius.is_finite();
        if finite & start.heading.is_finite() & goal.heading.is_finite() & (radius > 0.0) {
            return Ok(Self {
                start,
                goal,
                radius,
                x,
                n0: left(start.heading),
                n1: left(goal.heading),
            });
        }
        Err(Self::invalid(start, goal, radius, x))
    }

    /// What is wrong with a query that [`Dubins::new`] refuses (out of line: it is rare).
    #[cold]
    fn invalid(start: Pose, goal: Pose, radius: f64, x: DVec2) -> GeomError {
        if let Err(e) = start.check_finite("start") {
            return e;
        }
        if let Err(e) = goal.check_finite("goal") {
            return e;
        }
        if !radius.is_finite() {
            return GeomError::NonFinite {
                name: "turn radius",
                part: "value",
                value: radius,
            };
        }
        if radius <= 0.0 {
            return GeomError::NotPositive {
                name: "turn radius",
                value: radius,
            };
        }
        // Everything else is finite and ρ > 0, so it is X that overflowed.
        GeomError::NonFinite {
            name: "distance / turn radius",
            part: "value",
            value: x.length(),
        }
    }

    /// The start pose.
    pub fn start(&self) -> Pose {
        self.start
    }

    /// The goal pose.
    pub fn goal(&self) -> Pose {
        self.goal
    }

    /// The turn radius ρ.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The path of word `word`, or `None` where that word has no path (an inner tangent
    /// between overlapping circles; a CCC word for circles more than 4ρ apart).
    pub fn word(&self, word: Word) -> Option<DubinsPath> {
        Some(self.path(word, self.word_params(word)?))
    }

    /// All six words, `None` where a word has no path.
    pub fn all(&self) -> [Option<DubinsPath>; 6] {
        Word::ALL.map(|w| self.word(w))
    }

    /// A lower bound of the shortest path's length, without computing it: the least of
    /// `Dubins::bounds`' lower bounds (no `atan2`). A search's cheap estimate of a leg.
    pub fn lower_bound(&self) -> f64 {
        let lb = self.bounds().lb;
        lb.into_iter().fold(f64::INFINITY, f64::min) * self.radius
    }

    /// The shortest path; ties go to the earlier word in [`Word::ALL`].
    ///
    /// The same answer as the minimum over [`Dubins::all`], with as little trigonometry as
    /// possible: `Dubins::bounds` brackets every word's length without `atan2`, and only the
    /// words whose lower bound does not exceed the least upper bound are computed exactly
    /// (almost always just one: the shortest).
    pub fn shortest(&self) -> DubinsPath {
        const S1: [f64; 4] = [1.0, 1.0, -1.0, -1.0];
        const S2: [f64; 4] = [1.0, -1.0, 1.0, -1.0];
        let Bounds { lb, ub, lines } = self.bounds();
        // The least upper bound, and its word (a tree of selects, first index on ties).
        let pick = |(i, a): (usize, f64), (j, b): (usize, f64)| if b < a { (j, b) } else { (i, a) };
        let (bi, bound) = pick(
            pick(pick((0, ub[0]), (1, ub[1])), pick((2, ub[2]), (3, ub[3]))),
            pick((4, ub[4]), (5, ub[5])),
        );
        // The words that may be as short as the bound, `bi` included (its lower bound is at
        // most its upper bound), counted without a loop.
        let u = |i: usize| usize::from(lb[i] <= bound);
        let candidates = u(0) + u(1) + u(2) + u(3) + u(4) + u(5);
        if candidates == 1 && bound < f64::INFINITY {
            let word = Word::ALL[bi];
            if bi < 4 {
                // The line is the one `csc_line` gives, so this is exactly `self.word(word)`.
                return self.path(word, self.csc_angles(S1[bi], S2[bi], lines[bi]));
            }
            if let Some(p) = self.word_params(word) {
                return self.path(word, p);
            }
        }
        // Near ties: the exact minimum over the words that may win.
        let mut bound = bound;
        let mut best_len = f64::INFINITY;
        let mut best = (Word::Lsl, [0.0; 3]);
        for (i, word) in Word::ALL.into_iter().enumerate() {
            if lb[i] > bound {
                continue;
            }
            let Some(p) = self.word_params(word) else {
                continue;
            };
            let len = p[0] + p[1] + p[2];
            if len < best_len {
                best_len = len;
                best = (word, p);
                bound = min(bound, len);
            }
        }
        self.path(best.0, best.1)
    }

    /// Lower and upper bounds of the six words' lengths t + p + q (units of ρ, in
    /// [`Word::ALL`] order; ∞ for a word with no path, or no cheap upper bound), without
    /// `atan2`, `asin` or `acos`. The first and last turns of a word add up, modulo 2π, to
    /// something known from the headings (Shkel & Lumelsky 2001, §3), so one angle per word
    /// is enough:
    ///
    /// - LSL, RSR: t + q = δ or δ + 2π, δ = mod2π(σ(ψ₁ − ψ₀)); it is δ + 2π iff the turn t from
    ///   ψ₀ to the line's direction D exceeds δ, which sign tests decide. So the length is
    ///   known to rounding ([`EXACT_ERR`]). Where D is within [`ALIGN_EPS`] of the start or
    ///   goal heading, or the headings are that close (turns near 0 ≡ 2π, which the exact code
    ///   snaps), or the circles coincide, only the lower bound p is given.
    /// - LSR, RSL: t from [`approx_angle`], q = mod2π(t − δ).
    /// - RLR, LRL: the middle arc 2π − γ ≥ π(2 − d/4) (γ/2 = asin(d/4) ≤ πd/8) usually rules
    ///   them out; otherwise γ/2 = ∠(√(16 − d²), d) and t from [`approx_angle`], p = 2π − γ,
    ///   q = mod2π(δ − γ − t).
    ///
    /// An approximate turn within 1.5 times its error of 0 or 2π gives only a lower bound.
    /// The circles' D are computed exactly as in `csc_line` and `ccc`, so that existence and
    /// coincidence agree with the exact code.
    #[inline]
    fn bounds(&self) -> Bounds {
        let (x, n0, n1) = (self.x, self.n0, self.n1);
        let h0 = DVec2::new(n0.y, -n0.x);
        // The goal heading in the start's frame, and δ for σ = +1 and σ = −1.
        let e = DVec2::new(n0.dot(n1), n0.perp_dot(n1));
        let raw = self.goal.heading - self.start.heading;
        let (dl, dr) = (fast_wrap(raw), fast_wrap(-raw));
        let (lsl, lsl_line) = same_side_bounds(x + n1 - n0, h0, e, 1.0, dl);
        let (rsr, rsr_line) = same_side_bounds(x - n1 + n0, h0, e, -1.0, dr);
        let (lsr, lsr_line) = opposite_side_bounds(x - n1 - n0, h0, 1.0, dl);
        let (rsl, rsl_line) = opposite_side_bounds(x + n1 + n0, h0, -1.0, dr);
        let csc_best = min(min(lsl.1, rsr.1), min(lsr.1, rsl.1));
        let lrl = ccc_bounds(lsl_line, h0, 1.0, dl, lsl.0, csc_best);
        let rlr = ccc_bounds(rsr_line, h0, -1.0, dr, rsr.0, csc_best);
        Bounds {
            lb: [lsl.0, lsr.0, rsl.0, rsr.0, rlr.0, lrl.0],
            ub: [lsl.1, lsr.1, rsl.1, rsr.1, rlr.1, lrl.1],
            lines: [lsl_line, lsr_line, rsl_line, rsr_line],
        }
    }

    /// The parameters (t, p, q) of word `word`, `None` where it has no path.
    #[inline]
    fn word_params(&self, word: Word) -> Option<[f64; 3]> {
        // (σ₁, σ₂) in `Word::ALL` order; a CCC word's outer circles turn σ₁.
        const SIGNS: [(f64, f64); 6] = [
            (1.0, 1.0),
            (1.0, -1.0),
            (-1.0, 1.0),
            (-1.0, -1.0),
            (-1.0, -1.0),
            (1.0, 1.0),
        ];
        let (s1, s2) = SIGNS[word as usize];
        if word.is_ccc() {
            self.ccc(s1).map(|c| self.ccc_params(c))
        } else {
            self.csc(s1, s2)
        }
    }

    fn path(&self, word: Word, params: [f64; 3]) -> DubinsPath {
        DubinsPath {
            start: self.start,
            radius: self.radius,
            word,
            params,
        }
    }

    /// CSC word with turn signs σ₁, σ₂: (t, p, q).
    fn csc(&self, s1: f64, s2: f64) -> Option<[f64; 3]> {
        self.csc_line(s1, s2)
            .map(|line| self.csc_angles(s1, s2, line))
    }

    /// The tangent of a CSC word, from circle σ₁n₀ to circle X + σ₂n₁, before any
    /// trigonometry: D = c₂ − c₁, k = σ₂ − σ₁, L = √(d² − k²) (geometry notes, "Tangent between
    /// two oriented circles"; for k = 0 this is Shkel & Lumelsky's p² for LSL/RSR, for k = ±2
    /// theirs for LSR/RSL).
    #[inline]
    fn csc_line(&self, s1: f64, s2: f64) -> Option<CscLine> {
        let d = self.x + s2 * self.n1 - s1 * self.n0;
        let d2 = d.length_squared();
        let k = s2 - s1;
        let l2 = d2 - k * k;
        if l2 < -TOUCH_EPS {
            // Inner tangents of overlapping circles (k ≠ 0; for k = 0, l2 = d² ≥ 0).
            return None;
        }
        // The same circle (k = 0 only): the path is one arc, the "line" has no direction.
        let coincident = (k == 0.0) & (d2 < COINCIDENT_EPS * COINCIDENT_EPS);
        let length = if coincident {
            0.0
        } else if (k == 0.0) | (l2 > TOUCH_EPS) {
            l2.sqrt()
        } else {
            // Touching circles (k ≠ 0): the tangent has length 0.
            0.0
        };
        Some(CscLine {
            d,
            k,
            length,
            coincident,
        })
    }

    /// The turns of a CSC word: with θ the heading of the line (∠D − atan2(k, L), computed as
    /// the angle of D rotated by −atan2(k, L)), t = mod2π(σ₁(θ − ψ₀)), q = mod2π(σ₂(ψ₁ − θ)).
    #[cfg_attr(feature = "force-inline", inline(always))]
    #[cfg_attr(not(feature = "force-inline"), inline)]
    fn csc_angles(&self, s1: f64, s2: f64, line: CscLine) -> [f64; 3] {
        let psi0 = self.start.heading;
        let theta = if line.coincident {
            psi0
        } else {
            let (d, k, l) = (line.d, line.k, line.length);
            atan2(l * d.y - k * d.x, l * d.x + k * d.y)
        };
        [
            turn_2pi(s1 * (theta - psi0)),
            line.length,
            turn_2pi(s2 * (self.goal.heading - theta)),
        ]
    }

    /// CCC word whose outer circles turn σ = `s`: the circles c₁ = σn₀ and c₂ = X + σn₁ must be
    /// at most 4 apart; the middle circle touches both, on the side of c₁→c₂ towards which σ
    /// turns. With D = c₂ − c₁ and γ/2 = asin(|D|/4) (γ: the angle at the middle circle's
    /// centre, cos γ = 1 − |D|²/8, Shkel & Lumelsky's c), the middle arc is the long way,
    /// p = 2π − γ (ompl#123), t = mod2π(σ(∠D − ψ₀) + π − γ/2), q = mod2π(σ(ψ₁ − ∠D) + π − γ/2).
    ///
    /// Coincident outer circles are the exception: there a middle arc of 2π is a full loop, and
    /// the shortest CCC path is the middle circle touching at the start, p = 0.
    ///
    /// Returns the middle arc first, so that [`Dubins::shortest`] can skip the rest when p
    /// alone is too long.
    #[inline]
    fn ccc(&self, s: f64) -> Option<Ccc> {
        // Computed exactly as `csc_line` computes LSL's/RSR's D, so both agree on coincidence.
        let d = self.x + s * self.n1 - s * self.n0;
        let d2 = d.length_squared();
        if d2 > 16.0 + CCC_EPS {
            return None;
        }
        if d2 < COINCIDENT_EPS * COINCIDENT_EPS {
            return Some(Ccc {
                s,
                d,
                half: PI,
                middle: 0.0,
            });
        }
        let half = if d2 >= 16.0 - CCC_EPS {
            FRAC_PI_2
        } else {
            (0.25 * d2.sqrt()).asin()
        };
        Some(Ccc {
            s,
            d,
            half,
            middle: TAU - 2.0 * half,
        })
    }

    #[inline]
    fn ccc_params(&self, c: Ccc) -> [f64; 3] {
        let (psi0, psi1) = (self.start.heading, self.goal.heading);
        if c.middle == 0.0 {
            return [0.0, 0.0, turn_2pi(c.s * (psi1 - psi0))];
        }
        let ang = atan2(c.d.y, c.d.x);
        [
            turn_2pi(c.s * (ang - psi0) + PI - c.half),
            c.middle,
            turn_2pi(c.s * (psi1 - ang) + PI - c.half),
        ]
    }
}

/// [`Dubins::shortest`] uses only a bound for LSL/RSR where the line is within this angle (rad)
/// of the start or goal heading, or the two headings are within it of each other: there the
/// exact turns may be snapped from 2π to 0, and sign tests may round either way.
const ALIGN_EPS: f64 = 1e-7;
/// The error allowed for an LSL/RSR length known to rounding (units of ρ); pessimistic, so
/// that near ties both words are computed exactly.
const EXACT_ERR: f64 = 1e-9;
/// A bound on the error of [`approx_angle`] (its polynomial's is 1e-5, plus rounding).
const APPROX_ERR: f64 = 2e-5;

/// Bounds of the length of LSL (σ = 1) or RSR (σ = −1), whose circles are D = X + σ(n₁ − n₀)
/// apart, δ = mod2π(σ(ψ₁ − ψ₀)): see [`Dubins::bounds`]. Also returns |D|.
#[cfg_attr(feature = "force-inline", inline(always))]
fn same_side_bounds(d: DVec2, h0: DVec2, e: DVec2, s: f64, delta: f64) -> ((f64, f64), CscLine) {
    let d2 = d.length_squared();
    let p = d2.sqrt();
    let coincident = d2 < COINCIDENT_EPS * COINCIDENT_EPS;
    // As `csc_line` makes it.
    let line = CscLine {
        d,
        k: 0.0,
        length: if coincident { 0.0 } else { p },
        coincident,
    };
    // D in the start's frame, mirrored for σ = −1: its angle is the first turn t; that of
    // `es` is δ.
    let a = DVec2::new(h0.dot(d), s * h0.perp_dot(d));
    let es = DVec2::new(e.x, s * e.y);
    let cross = es.perp_dot(a);
    let tol = ALIGN_EPS * p;
    let unsure = coincident
        | ((a.y.abs() <= tol) & (a.x > 0.0))
        | ((cross.abs() <= tol) & (es.dot(a) > 0.0))
        | ((es.y.abs() <= ALIGN_EPS) & (es.x > 0.0));
    // t > δ: both in the same half-plane and D anticlockwise of `es`, or D in the lower half
    // and `es` in the upper one.
    let (ua, ue) = (upper(a), upper(es));
    let wraps = if ua == ue { cross > 0.0 } else { ue };
    let len = p + delta + TAU * f64::from(u8::from(wraps));
    let b = if unsure {
        (p - EXACT_ERR, f64::INFINITY)
    } else {
        (len - EXACT_ERR, len + EXACT_ERR)
    };
    (b, line)
}

/// Bounds of the length of LSR (σ₁ = 1) or RSL (σ₁ = −1), whose circles are D = X − σ₁(n₁ + n₀)
/// apart, δ = mod2π(σ₁(ψ₁ − ψ₀)): see [`Dubins::bounds`].
#[cfg_attr(feature = "force-inline", inline(always))]
fn opposite_side_bounds(d: DVec2, h0: DVec2, s1: f64, delta: f64) -> ((f64, f64), CscLine) {
    const E: f64 = APPROX_ERR;
    let l2 = d.length_squared() - 4.0;
    // The line as `csc_line` makes it (k = σ₂ − σ₁ = −2σ₁), and its direction as
    // `csc_angles` computes it (up to rounding).
    let k = -2.0 * s1;
    let line = CscLine {
        d,
        k,
        length: if l2 > TOUCH_EPS { l2.sqrt() } else { 0.0 },
        coincident: false,
    };
    let l = line.length;
    // u = l·D − k·perp(D) in the start's frame (mirrored for σ₁ = −1), where rotating D does
    // not wait for the square root.
    let (a, b) = (h0.dot(d), h0.perp_dot(d));
    let t = approx_angle(l * a + k * b, s1 * (l * b - k * a));
    let q = wrap_near(t - delta);
    let edge = 1.5 * E;
    let sure = (t > edge) & (t < TAU - edge) & (q > edge) & (q < TAU - edge);
    let len = l + t + q;
    let b = if l2 < -TOUCH_EPS {
        (f64::INFINITY, f64::INFINITY)
    } else if sure {
        (len - 2.0 * E, len + 2.0 * E)
    } else {
        (l, f64::INFINITY)
    };
    (b, line)
}

/// Bounds of the length of LRL (σ = 1) or RLR (σ = −1), whose outer circles are those of LSL or
/// RSR: `twin` that word's line (D, p = |D|), δ as for it, `twin_lb` its lower bound. Only where the middle
/// arc's bound does not rule the word out against `best` (the least upper bound of the CSC
/// words) is more computed: see [`Dubins::bounds`].
#[cfg_attr(feature = "force-inline", inline(always))]
fn ccc_bounds(twin: CscLine, h0: DVec2, s: f64, delta: f64, twin_lb: f64, best: f64) -> (f64, f64) {
    const E: f64 = APPROX_ERR;
    let d = twin.d;
    let d2 = d.length_squared();
    if d2 > 16.0 + CCC_EPS {
        return (f64::INFINITY, f64::INFINITY);
    }
    if d2 < COINCIDENT_EPS * COINCIDENT_EPS {
        // The same one arc as the twin, which wins the tie.
        return (twin_lb, f64::INFINITY);
    }
    let p = twin.length;
    let middle_lb = PI * (2.0 - 0.25 * p);
    if middle_lb > best {
        return (middle_lb, f64::INFINITY);
    }
    // γ/2 = asin(d/4) = ∠(√(16 − d²), d). Errors: γ/2 E, t 2E, p 2E, q 2E.
    let a = DVec2::new(h0.dot(d), s * h0.perp_dot(d));
    let f = approx_angle(a.x, a.y);
    let half = approx_angle(if d2 < 16.0 { (16.0 - d2).sqrt() } else { 0.0 }, p);
    let t = wrap_near(f + PI - half);
    let q = wrap_near(delta - PI - half - f);
    let middle = TAU - 2.0 * half;
    let edge = 3.0 * E;
    let sure = (t > edge) & (t < TAU - edge) & (q > edge) & (q < TAU - edge);
    let len = middle + t + q;
    if sure {
        (len - 6.0 * E, len + 6.0 * E)
    } else {
        (middle - 2.0 * E, f64::INFINITY)
    }
}

/// What [`Dubins::bounds`] finds: lower and upper bounds of each word's length (units of ρ,
/// [`Word::ALL`] order), and the lines of the CSC words, as `csc_line` gives them (where they
/// exist).
struct Bounds {
    lb: [f64; 6],
    ub: [f64; 6],
    lines: [CscLine; 4],
}

/// A CCC word before its angles: outer turn sign, D = c₂ − c₁, γ/2 and the middle arc.
#[derive(Clone, Copy)]
struct Ccc {
    s: f64,
    d: DVec2,
    half: f64,
    middle: f64,
}

#[derive(Clone, Copy)]
struct CscLine {
    d: DVec2,
    k: f64,
    length: f64,
    coincident: bool,
}

/// The shortest Dubins path from `start` to `goal` with turn radius `radius`.
pub fn shortest(start: Pose, goal: Pose, radius: f64) -> Result<DubinsPath, GeomError> {
    Ok(Dubins::new(start, goal, radius)?.shortest())
}

/// The Dubins path of one word, `Ok(None)` where that word has no path.
pub fn word(
    start: Pose,
    goal: Pose,
    radius: f64,
    word: Word,
) -> Result<Option<DubinsPath>, GeomError> {
    Ok(Dubins::new(start, goal, radius)?.word(word))
}

#[cfg(test)]
mod tests {
    use super::math::sin_cos;
    use super::*;

    /// Uniform in [lo, hi).
    fn uniform(g: &mut crate::random::SplitMix64, lo: f64, hi: f64) -> f64 {
        g.range(lo, hi)
    }

    #[test]
    fn approx_angle_is_within_its_error_bound() {
        let mut worst: f64 = 0.0;
        let n = 1_000_000;
        for i in 0..n {
            let a = TAU * i as f64 / n as f64;
            for r in [1e-3, 1.0, 1e6] {
                let (x, y) = (r * a.cos(), r * a.sin());
                let exact = wrap_2pi_of(y.atan2(x));
                let err = (approx_angle(x, y) - exact).abs();
                // The seam at 0 ≡ 2π: either side is within the bound of the other.
                worst = worst.max(err.min((err - TAU).abs()));
            }
        }
        assert!(worst <= 1.2e-5, "{worst:e}");
        assert!(1.5 * worst < APPROX_ERR);
        assert_eq!(approx_angle(0.0, 0.0), 0.0);
    }

    fn wrap_2pi_of(a: f64) -> f64 {
        if a < 0.0 {
            a + TAU
        } else {
            a
        }
    }

    #[test]
    fn sin_cos_is_within_an_ulp_of_std() {
        let mut s = crate::random::SplitMix64::new(1);
        let mut worst: f64 = 0.0;
        for i in 0..1_000_000 {
            let x = match i % 4 {
                0 => uniform(&mut s, -7.0, 7.0),
                1 => uniform(&mut s, -1e5, 1e5),
                // Near multiples of π/2, where the reduction cancels.
                2 => {
                    (uniform(&mut s, -60.0, 60.0)).round() * FRAC_PI_2
                        + uniform(&mut s, -1e-9, 1e-9)
                }
                _ => uniform(&mut s, -1e-300, 1e-300),
            };
            let (a, b) = sin_cos(x);
            let (c, d) = x.sin_cos();
            worst = worst.max((a - c).abs()).max((b - d).abs());
        }
        assert!(worst <= f64::EPSILON / 2.0, "{worst:e}");
        // Beyond 1e5, std itself.
        assert_eq!(sin_cos(3e7), 3e7f64.sin_cos());
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }

    #[test]
    fn atan2_is_within_an_ulp_of_std() {
        let mut s = crate::random::SplitMix64::new(3);
        let mut worst: f64 = 0.0;
        for i in 0..2_000_000 {
            let (x, y) = match i % 4 {
                0 => (uniform(&mut s, -1.0, 1.0), uniform(&mut s, -1.0, 1.0)),
                // Wide range of magnitudes and ratios.
                1 => {
                    let e =
                        |s: &mut crate::random::SplitMix64| 10f64.powf(uniform(s, -300.0, 299.0));
                    let sign = |s: &mut crate::random::SplitMix64| {
                        if uniform(s, 0.0, 1.0) < 0.5 {
                            -1.0
                        } else {
                            1.0
                        }
                    };
                    (sign(&mut s) * e(&mut s), sign(&mut s) * e(&mut s))
                }
                // Near the octant and reduction boundaries: |y| ≈ |x|, |y| ≈ 7/16 |x|, axes.
                2 => {
                    let x = uniform(&mut s, -10.0, 10.0);
                    let k = [1.0, -1.0, 0.4375, -0.4375, 1.0 / 0.4375, 0.0, 1e-9, 1e9];
                    let k = k[(i / 4) % k.len()];
                    (x, x * k * (1.0 + uniform(&mut s, -1e-12, 1e-12)))
                }
                _ => {
                    let a = uniform(&mut s, -TAU, TAU);
                    (a.cos(), a.sin())
                }
            };
            let (ours, std) = (atan2(y, x), y.atan2(x));
            let ulp = std.abs().next_up() - std.abs();
            worst = worst.max((ours - std).abs() / ulp);
        }
        assert!(worst <= 1.0, "{worst} ulp");
        // Signed zeros, axes and the special values, as std.
        for (y, x) in [
            (0.0, 0.0),
            (-0.0, 0.0),
            (0.0, -0.0),
            (-0.0, -0.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (0.0, 1.0),
            (-0.0, 1.0),
            (1.0, 0.0),
            (-1.0, -0.0),
            (f64::INFINITY, f64::INFINITY),
            (-f64::INFINITY, 1.0),
            (1.0, -f64::INFINITY),
            (f64::MAX, f64::MAX),
            (1e-310, -1e-310),
            (5e-324, 1.0),
        ] {
            assert_eq!(
                atan2(y, x).to_bits(),
                y.atan2(x).to_bits(),
                "atan2({y}, {x})"
            );
        }
        assert!(atan2(f64::NAN, 1.0).is_nan() && atan2(1.0, f64::NAN).is_nan());
    }

    #[test]
    fn bounds_bracket_every_word() {
        let mut s = crate::random::SplitMix64::new(7);
        for i in 0..200_000 {
            let rho = uniform(&mut s, 0.5, 50.0);
            let start = Pose::from_xy(
                uniform(&mut s, -100.0, 100.0),
                uniform(&mut s, -100.0, 100.0),
                uniform(&mut s, -TAU, 2.0 * TAU),
            );
            let far = if i % 2 == 0 { 3.0 } else { 12.0 };
            let goal = Pose::from_xy(
                start.position.x + uniform(&mut s, -far, far) * rho,
                start.position.y + uniform(&mut s, -far, far) * rho,
                uniform(&mut s, 0.0, TAU),
            );
            if i % 3 == 0 {
                // Re-plan: the start moved onto its own shortest path.
                let path = Dubins::new(start, goal, rho).unwrap().shortest().to_path();
                let at = path.segments()[0].length();
                let d = Dubins::new(path.pose_at(at), goal, rho).unwrap();
                check(&d);
            }
            check(&Dubins::new(start, goal, rho).unwrap());
        }

        fn check(d: &Dubins) {
            let b = d.bounds();
            for (i, p) in d.all().iter().enumerate() {
                match p {
                    Some(p) => {
                        let len: f64 = p.params().iter().sum();
                        assert!(
                            b.lb[i] <= len && len <= b.ub[i],
                            "{d:?} {:?}: {} ≤ {len} ≤ {}",
                            p.word(),
                            b.lb[i],
                            b.ub[i]
                        );
                    }
                    None => assert_eq!(b.ub[i], f64::INFINITY, "{d:?} {:?}", Word::ALL[i]),
                }
            }
            // Where a bound is finite it is close to the length: the bounds are there to choose.
            for i in 0..6 {
                if b.ub[i] < f64::INFINITY {
                    assert!(b.ub[i] - b.lb[i] < 13.0 * APPROX_ERR, "{d:?} {i}");
                }
            }
            // So the least of them bounds the shortest path (a search's estimate must not
            // exceed it; where some words have only a loose bound, it may be well below).
            assert!(d.lower_bound() <= d.shortest().length(), "{d:?}");
        }
    }
}
