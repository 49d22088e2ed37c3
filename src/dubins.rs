//! Dubins paths: the shortest paths of bounded curvature between two poses (Dubins 1957).
//!
//! The shortest path is one of six words, LSL, LSR, RSL, RSR, RLR or LRL: arcs of the minimum
//! turn radius ρ (L, R) joined by a straight line (S) or by a third arc. Each word is computed in
//! closed form from the turn circles of the two poses, as in Shkel & Lumelsky 2001 and
//! AndrewWalker's Dubins-Curves, but in the start's coordinates scaled by 1/ρ (no rotation into
//! the frame of the start–goal line) and with the guards that make it robust where those are
//! not:
//!
//! - a turn within [`angle::LOOP_EPS`] of 2π is no turn (no spurious full loop when re-planning
//!   from a point of a path: Dubins-Curves#15, pydubins PR #11);
//! - circles that touch or coincide to within rounding are taken to touch or coincide exactly,
//!   like OMPL's `DubinsStateSpace` clamping tiny negative discriminants to 0;
//! - the CCC middle arc is the long way round, 2π − γ (ompl#123).
//!
//! Coincident poses give the zero-length path.

use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::fmt;
use std::str::FromStr;

use glam::DVec2;

use crate::error::GeomError;
use crate::geom::{angle::turn_2pi, Pose, Turn};
use crate::path::{Arc, Line, Path, Segment};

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
        let [t, p, q] = self.params;
        let rho = self.radius;
        let (first, last) = self.word.ends();
        let a = Arc::from_pose(&self.start, rho, first, t);
        let pose1 = a.end_pose();
        let (middle, pose2): (Segment, Pose) = if self.word.is_ccc() {
            let m = Arc::from_pose(&pose1, rho, first.opposite(), p);
            (m.into(), m.end_pose())
        } else {
            let m = Line::from_pose(&pose1, p * rho);
            (m.into(), Pose::new(m.end, pose1.heading))
        };
        let c = Arc::from_pose(&pose2, rho, last, q);
        Path::new(self.start, vec![a.into(), middle, c.into()])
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
    pub fn new(start: Pose, goal: Pose, radius: f64) -> Result<Self, GeomError> {
        if start.is_finite() && goal.is_finite() && radius.is_finite() && radius > 0.0 {
            let x = (goal.position - start.position) / radius;
            if x.is_finite() {
                return Ok(Self {
                    start,
                    goal,
                    radius,
                    x,
                    n0: start.left(),
                    n1: goal.left(),
                });
            }
        }
        // Slow path: say what is wrong.
        let start = start.check_finite("start")?;
        let goal = goal.check_finite("goal")?;
        if !radius.is_finite() {
            return Err(GeomError::NonFinite {
                name: "turn radius",
                part: "value",
                value: radius,
            });
        }
        if radius <= 0.0 {
            return Err(GeomError::NotPositive {
                name: "turn radius",
                value: radius,
            });
        }
        let x = (goal.position - start.position) / radius;
        if !x.is_finite() {
            return Err(GeomError::NonFinite {
                name: "distance / turn radius",
                part: "value",
                value: x.length(),
            });
        }
        Ok(Self {
            start,
            goal,
            radius,
            x,
            n0: start.left(),
            n1: goal.left(),
        })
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
        let params = match word {
            Word::Lsl => self.csc(1.0, 1.0),
            Word::Lsr => self.csc(1.0, -1.0),
            Word::Rsl => self.csc(-1.0, 1.0),
            Word::Rsr => self.csc(-1.0, -1.0),
            Word::Rlr => self.ccc(-1.0).map(|c| self.ccc_params(c)),
            Word::Lrl => self.ccc(1.0).map(|c| self.ccc_params(c)),
        }?;
        Some(self.path(word, params))
    }

    /// All six words, `None` where a word has no path.
    pub fn all(&self) -> [Option<DubinsPath>; 6] {
        Word::ALL.map(|w| self.word(w))
    }

    /// The shortest path; ties go to the earlier word in [`Word::ALL`].
    ///
    /// Skips words that cannot win: a CSC word is at least as long as its line, a CCC word at
    /// least as long as its middle arc (≥ πρ; 0 only for coincident outer circles, where LSL or
    /// RSR is just as short and wins the tie), so those bounds are checked before any
    /// trigonometry.
    pub fn shortest(&self) -> DubinsPath {
        let mut best_len = f64::INFINITY;
        let mut best = (Word::Lsl, [0.0; 3]);
        for (word, s1, s2) in [
            (Word::Lsl, 1.0, 1.0),
            (Word::Lsr, 1.0, -1.0),
            (Word::Rsl, -1.0, 1.0),
            (Word::Rsr, -1.0, -1.0),
        ] {
            let Some(line) = self.csc_line(s1, s2) else {
                continue;
            };
            if line.length >= best_len {
                continue;
            }
            let p = self.csc_angles(s1, s2, line);
            let len = p[0] + p[1] + p[2];
            if len < best_len {
                best_len = len;
                best = (word, p);
            }
        }
        if best_len > PI {
            for (word, s) in [(Word::Rlr, -1.0), (Word::Lrl, 1.0)] {
                if let Some(c) = self.ccc(s) {
                    if c.middle < best_len {
                        let p = self.ccc_params(c);
                        let len = p[0] + p[1] + p[2];
                        if len < best_len {
                            best_len = len;
                            best = (word, p);
                        }
                    }
                }
            }
        }
        self.path(best.0, best.1)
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
        if s1 == s2 {
            if d2 < COINCIDENT_EPS * COINCIDENT_EPS {
                // The same circle: the path is one arc, the "line" has no direction.
                return Some(CscLine {
                    d,
                    k: 0.0,
                    length: 0.0,
                    coincident: true,
                });
            }
            return Some(CscLine {
                d,
                k: 0.0,
                length: d2.sqrt(),
                coincident: false,
            });
        }
        let l2 = d2 - 4.0;
        if l2 < -TOUCH_EPS {
            return None;
        }
        Some(CscLine {
            d,
            k: s2 - s1,
            length: if l2 > TOUCH_EPS { l2.sqrt() } else { 0.0 },
            coincident: false,
        })
    }

    /// The turns of a CSC word: with θ the heading of the line (∠D − atan2(k, L), computed as
    /// the angle of D rotated by −atan2(k, L)), t = mod2π(σ₁(θ − ψ₀)), q = mod2π(σ₂(ψ₁ − θ)).
    #[inline]
    fn csc_angles(&self, s1: f64, s2: f64, line: CscLine) -> [f64; 3] {
        let psi0 = self.start.heading;
        let theta = if line.coincident {
            psi0
        } else {
            let (d, k, l) = (line.d, line.k, line.length);
            (l * d.y - k * d.x).atan2(l * d.x + k * d.y)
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
        let ang = c.d.y.atan2(c.d.x);
        [
            turn_2pi(c.s * (ang - psi0) + PI - c.half),
            c.middle,
            turn_2pi(c.s * (psi1 - ang) + PI - c.half),
        ]
    }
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
