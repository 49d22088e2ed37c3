//! The shortest flyable path round the safety circles, beyond the book's construction.
//!
//! Between the points where a shortest path of bounded curvature touches the obstacles it is a
//! shortest free path, so one of the six Dubins words (Dubins 1957); where it touches a safety
//! circle it is tangent to it, so the pose there is fixed by one angle on the circle and a
//! sense of rotation round it: a **contact**. A circle no tighter than ρ may also be followed
//! for a stretch (Boissonnat & Lazard 1996; Jha, Chen & Shima 2020). A path is therefore a list
//! of contacts with the shortest *safe* Dubins word (of all six) from each pose to the next:
//!
//! - a **touching turn** is a contact flown on the turn toward the obstacle: where the safety
//!   circle (radius r) is tighter than ρ, that turn circle contains it and touches it, its
//!   centre at distance ρ − r from the obstacle's (the book's avoidance circle is the concentric
//!   one, ρ − r too wide);
//! - a **free turn** is an arc of a Dubins leg placed by the geometry alone (the middle arc of a
//!   CCC word, or the other turn circle of a pose when the usual one is blocked).
//!
//! Two steps:
//!
//! 1. [`Ctx::search`]: a graph over poses — start, goal, and contacts sampled every 2π/[`SAMPLES`]
//!    on the safety circles of the obstacles that matter ([`Ctx::relevant`]: those a path no
//!    longer than the best so far can touch, all up to [`MAX_RELEVANT`]; else the conflicts and
//!    those the other candidates go round, those near the start and goal, and in the static plan
//!    those deepest inside the ellipse of such paths; a contact inside another safety circle
//!    is left out, as no safe path passes there) — whose
//!    edges are the best safe Dubins leg between any two poses and, on a circle no tighter
//!    than ρ, the arc to the next sample. Lazy A*: an edge is computed only when its lower
//!    bound (the straight distance) reaches the front of the queue; what is left is estimated
//!    by the obstacle-free Dubins length to the goal; what one leg learns of the arcs from and
//!    into a pose (an arc holds every shorter one on the same circle from the same point)
//!    answers the others' safety tests there. States carry the winding
//!    class about the pivot, as in [`super::graph`], so that one search gives the best path on
//!    each side.
//! 2. [`Ctx::refine`]: the contact angles of a route are moved continuously, one at a time, by
//!    Brent's method in a bracket that shrinks as they settle (coordinate descent), to
//!    [`ANGLE_TOL`] for touching turns and [`FOLLOW_TOL`] on circles that are followed (whose
//!    tangents [`Ctx::path`] then makes exact), so that the answer is not quantised by the
//!    samples; only improvements are kept.
//!
//! Exact: every leg (closed-form Dubins words), its safety (analytic, [`super::collide`]) and
//! the length. Searched: which obstacles are touched, in which order, and at which angles (a
//! local optimum from the best sampled route).

use std::cell::{Cell, RefCell};
use std::collections::{BinaryHeap, HashMap};
use std::f64::consts::{FRAC_PI_2, TAU};
use std::hash::{BuildHasherDefault, Hash, Hasher};

use glam::DVec2;

use super::graph::KeyHasher;
use super::{collide, Obstacles};
use crate::dubins::{Dubins, DubinsPath, Word};
use crate::geom::{Circle, Pose, Turn, TurnCircle};
use crate::minimize::brent;
use crate::path::{Arc, Path, Segment};

/// Contacts sampled per safety circle and sense of rotation in the search.
pub const SAMPLES: usize = 24;
/// The most obstacles whose circles the search samples.
pub const MAX_RELEVANT: usize = 8;
/// The most Dubins legs one search computes.
pub const LEG_LIMIT: usize = 6_000;
/// Refinement stops when no point contact on a circle tighter than ρ moves by more than this
/// (radians): there the length is smooth in the angle, and this is far below 1e-9 m.
pub const ANGLE_TOL: f64 = 1e-9;
/// The same for the entry and exit on a circle that can be followed: there the optimum is a
/// tangent (a kink of the length), made exact afterwards by [`Ctx::path`]'s chain of circles.
pub const FOLLOW_TOL: f64 = 1e-5;
/// A sampled route is refined if it is at most this much (relative) longer than the best path
/// on its side so far: refinement moves each contact by less than a sample spacing.
pub const REFINE_MARGIN: f64 = 0.03;
/// Turns of a route shorter than this (radians) are left out of its chain of circles.
pub const SNAP: f64 = 1e-3;
/// The most coordinate-descent sweeps of one refinement.
const MAX_SWEEPS: usize = 60;

const NONE: u32 = u32::MAX;

/// Where a route touches a safety circle: flown in direction `turn` round obstacle `obstacle`
/// from travel angle `from` to `to` (polar angle σ·u for σ = `turn.sign()`; `to` = `from` for a
/// point contact; `to` > `from` follows the circle, only where it is no tighter than ρ).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// The obstacle.
    pub obstacle: usize,
    /// Right: clockwise round it (passing it on the left); Left: counter-clockwise.
    pub turn: Turn,
    /// Travel angle where the route reaches the circle.
    pub from: f64,
    /// Travel angle where it leaves (≥ `from`).
    pub to: f64,
}

/// One planning query: the obstacles, the poses, ρ and the safety tolerance.
///
/// Contacts lie on the safety circles grown by half the tolerance, and every piece is checked
/// against the true circles with no tolerance: refinement drives a path onto its constraints,
/// and this keeps it outside every circle (rather than up to the tolerance inside).
#[derive(Clone, Copy)]
pub struct Ctx<'a> {
    /// The obstacles.
    pub obstacles: &'a Obstacles,
    /// Start pose.
    pub start: Pose,
    /// Goal pose.
    pub goal: Pose,
    /// Turn radius ρ.
    pub rho: f64,
    /// Safety tolerance (metres).
    pub tol: f64,
    /// Legs computed by an earlier search of the same plan round a subset of these circles.
    pub memo: Option<&'a RefCell<LegMemo>>,
}

/// The legs ([`Ctx::leg`]) of the searches of one plan whose circles only grow from search to
/// search (planning in time: the ghosts widened where movers blocked a route). A leg with no
/// safe word then has none later; one whose word is still safe keeps it, as the words shorter
/// than it were unsafe before and so are now. Keyed by the two poses' bits.
#[derive(Debug, Default)]
pub struct LegMemo {
    /// Each leg's word and parameters (small: a plan's memo stays in the allocator's pools).
    legs: HashMap<LegKey, Option<Kept>, BuildHasherDefault<KeyHasher>>,
}

impl LegMemo {
    /// Forgets every leg (before the first search of a plan).
    pub fn clear(&mut self) {
        self.legs.clear();
    }
}

/// A leg as the memo keeps it: its word and parameters.
type Kept = (Word, [f64; 3]);

/// A leg: its Dubins path and that path's segments.
type Leg = (DubinsPath, [Segment; 3]);

/// A leg's two poses, bit for bit, hashed as one word (SipHash over 48 bytes was a tenth of
/// the memo's gain).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct LegKey([u64; 6]);

impl Hash for LegKey {
    fn hash<H: Hasher>(&self, state: &mut H) {
        let z = self.0.iter().fold(0u64, |z, &x| {
            (z ^ x).wrapping_mul(0x9E37_79B9_7F4A_7C15).rotate_left(29)
        });
        state.write_u64(z);
    }
}

/// A route's best path on each side of the pivot (left: clockwise round it), as contacts.
#[derive(Debug, Default)]
pub struct Routes {
    /// Passing the pivot on the left, with its length.
    pub left: Option<(Vec<Contact>, f64)>,
    /// On the right.
    pub right: Option<(Vec<Contact>, f64)>,
    /// The search stopped at [`LEG_LIMIT`].
    pub limited: bool,
}

#[derive(Clone, Copy, Debug)]
struct Node {
    pose: Pose,
    /// The obstacle and sense of the contact (NONE: start or goal).
    obstacle: u32,
    turn: Turn,
    /// Travel angle of the sample.
    u: f64,
    /// The next sample on the same circle and sense, if the circle can be followed.
    next: u32,
}

#[derive(Clone, Copy, Debug)]
struct Label {
    node: u32,
    parent: u32,
    g: f64,
    /// Winding about the pivot so far.
    delta: f64,
}

/// A queue entry: label `label` (`node` = NONE), or the leg from label `label` to `node`, not
/// yet computed (`f` then its straight distance, or with `dubins` its shortest Dubins length
/// ignoring obstacles), as one ordered key (the queue is the search's hot data): the least `f`
/// first, then the latest label, then the least node. `f` ≥ 0 is never NaN, so its bits order
/// as the numbers do; a (label, node) pair is queued once, so the flag never decides.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Item(u128);

impl Item {
    fn new(f: f64, label: u32, node: u32, dubins: bool) -> Self {
        debug_assert!(f >= 0.0 && f.is_sign_positive());
        // NONE (a label) orders after every node, as u32::MAX did.
        let node = node & !(1 << 31);
        let low = (!node & !(1 << 31)) << 1 | u32::from(dubins);
        Item(u128::from(!f.to_bits()) << 64 | u128::from(label) << 32 | u128::from(low))
    }
    fn f(self) -> f64 {
        f64::from_bits(!((self.0 >> 64) as u64))
    }
    fn label(self) -> u32 {
        (self.0 >> 32) as u32
    }
    /// The leg's node, or NONE for a label.
    fn node(self) -> u32 {
        let node = !((self.0 as u32) >> 1) & !(1 << 31);
        if node == NONE >> 1 {
            NONE
        } else {
            node
        }
    }
    fn dubins(self) -> bool {
        self.0 & 1 == 1
    }
}

/// What is known of the arcs flown from (or into) one pose on one of its two turn circles:
/// an arc from the same pose on the same circle holds every shorter one, so every arc of
/// sweep ≤ `safe` is safe and every arc of sweep ≥ `unsafe_from` is not (radians at ρ). Exact
/// for arcs from a pose (each word builds its first arc from that pose); for arcs into one, up
/// to the rounding of where each word's last arc begins, as every path kept is checked whole
/// again ([`Ctx::path`], and the planner's own checks).
#[derive(Clone, Copy, Debug)]
struct Known {
    safe: f64,
    unsafe_from: f64,
}

impl Default for Known {
    fn default() -> Self {
        Known {
            safe: f64::NEG_INFINITY,
            unsafe_from: f64::INFINITY,
        }
    }
}

/// [`Known`] for one pose's two turn circles: [left, right].
type Ends = [Known; 2];

/// The slot of `Ends` for turn `t`.
fn side(t: Turn) -> usize {
    usize::from(t == Turn::Right)
}

/// Whether `path`'s first arc (from the pose `from` knows) or its last (into the pose of
/// `into`) holds one found unsafe: the word is unsafe, without building it.
fn known_unsafe(path: &DubinsPath, from: &Ends, into: &Ends) -> bool {
    let (first, last) = path.word().ends();
    let [t, _, q] = path.params();
    t >= from[side(first)].unsafe_from || q >= into[side(last)].unsafe_from
}

/// The winding about `c` of some segments.
fn winding_of(segments: &[Segment], c: DVec2) -> f64 {
    segments
        .iter()
        .map(|s| collide::segment_winding(s, c))
        .sum()
}

impl Ctx<'_> {
    /// The circle contacts with obstacle `k` lie on: its safety circle grown by half the
    /// tolerance.
    fn circle(&self, k: usize) -> Circle {
        let c = self.obstacles.circles()[k];
        Circle::new(c.center, c.radius + 0.5 * self.tol)
    }

    /// Whether the contact circle of obstacle `k` can be followed (it is no tighter than ρ).
    pub fn followable(&self, k: usize) -> bool {
        self.circle(k).radius >= self.rho
    }

    /// Whether `p` lies inside a safety circle, by more than rounding: every path through it
    /// enters that circle (the search's contacts there are left out).
    fn inside_other(&self, p: DVec2) -> bool {
        let circles = self.obstacles.circles();
        self.obstacles.grid().any_in_box(p, p, |i| {
            let c = &circles[i as usize];
            let margin = 1e-9 * (1.0 + c.radius + c.center.abs().max_element());
            (p - c.center).length() < c.radius - margin
        })
    }

    /// The pose of a contact at travel angle `u` on obstacle `k`'s safety circle flown `turn`.
    fn contact_pose(&self, k: usize, turn: Turn, u: f64) -> Pose {
        let c = self.circle(k);
        let angle = turn.sign() * u;
        Pose::new(c.point_at(angle), angle + turn.sign() * FRAC_PI_2)
    }

    /// The arc that follows obstacle `k`'s safety circle from travel angle `from` to `to`.
    fn follow(&self, k: usize, turn: Turn, from: f64, to: f64) -> Arc {
        let c = self.circle(k);
        Arc {
            center: c.center,
            radius: c.radius,
            turn,
            start_angle: turn.sign() * from,
            sweep: to - from,
        }
    }

    /// The shortest safe Dubins path from `a` to `b` (every word tried, shortest first): its
    /// length and segments.
    fn leg(&self, a: Pose, b: Pose) -> Option<(f64, [Segment; 3])> {
        self.leg_path(a, b).map(|(p, s)| (p.length(), s))
    }

    /// [`Ctx::leg`] as a Dubins path and its segments, from what is known of no other leg.
    fn leg_path(&self, a: Pose, b: Pose) -> Option<Leg> {
        self.new_leg(a, b, &mut Ends::default(), &mut Ends::default())
    }

    /// [`Ctx::leg`] between two sampled poses of the search, what is known of their end arcs
    /// (`from`: arcs from `a`, `into`: arcs into `b`) used and kept, and from the memo where an
    /// earlier search has it (only the search's: refinement's poses are new each time, and
    /// keeping them cost more than the memo saved).
    fn searched_leg(&self, a: Pose, b: Pose, from: &mut Ends, into: &mut Ends) -> Option<Leg> {
        let Some(memo) = self.memo else {
            return self.new_leg(a, b, from, into);
        };
        let key = LegKey(
            [
                a.position.x,
                a.position.y,
                a.heading,
                b.position.x,
                b.position.y,
                b.heading,
            ]
            .map(f64::to_bits),
        );
        let known = memo.borrow().legs.get(&key).copied();
        match known {
            Some(None) => return None,
            Some(Some((word, params))) => {
                let path = DubinsPath::from_parts(a, self.rho, word, params);
                let segments = path.segments();
                if self.safe_word(&path, &segments, from, into) {
                    return Some((path, segments));
                }
            }
            None => {}
        }
        let leg = self.new_leg(a, b, from, into);
        let kept = leg.map(|(p, _)| (p.word(), p.params()));
        memo.borrow_mut().legs.insert(key, kept);
        leg
    }

    /// [`Ctx::leg_path`], computed: the shortest of the six words that is safe.
    ///
    /// Words are tried shortest first. One whose first arc is found unsafe blocks every longer
    /// first arc on the same turn circle from `a` (it contains that arc), and one whose last
    /// arc is unsafe every longer last arc into `b` on the same circle: those words are passed
    /// over without being built. `from` and `into` keep what is learnt of the arcs from `a`
    /// and into `b`, for every leg of the search from or to the same pose.
    fn new_leg(&self, a: Pose, b: Pose, from: &mut Ends, into: &mut Ends) -> Option<Leg> {
        let dubins = Dubins::new(a, b, self.rho).ok()?;
        // Usually the shortest word is safe: found without computing the others.
        let shortest = dubins.shortest();
        if !known_unsafe(&shortest, from, into) {
            let segments = shortest.segments();
            if self.safe_word(&shortest, &segments, from, into) {
                return Some((shortest, segments));
            }
        }
        let mut words = dubins.all();
        if let Some(i) = Word::ALL.iter().position(|&w| w == shortest.word()) {
            words[i] = None;
        }
        loop {
            let mut best: Option<(usize, f64)> = None;
            for (i, w) in words.iter().enumerate() {
                if let Some(w) = w {
                    let len = w.length();
                    if best.is_none_or(|(_, l)| len < l) {
                        best = Some((i, len));
                    }
                }
            }
            let (i, _) = best?;
            let path = words[i].take()?;
            if known_unsafe(&path, from, into) {
                continue;
            }
            let segments = path.segments();
            if self.safe_word(&path, &segments, from, into) {
                return Some((path, segments));
            }
        }
    }

    /// Whether `path` (its `segments`) enters no safety circle, in order, its first and last
    /// arcs answered from `from` and `into` where they know them, and what is found kept there.
    fn safe_word(
        &self,
        path: &DubinsPath,
        segments: &[Segment; 3],
        from: &mut Ends,
        into: &mut Ends,
    ) -> bool {
        let (first, last) = path.word().ends();
        let [t, _, q] = path.params();
        for (i, seg) in segments.iter().enumerate() {
            if !(seg.length() > 0.0) {
                continue;
            }
            let end = match i {
                0 => Some((&mut from[side(first)], t)),
                2 => Some((&mut into[side(last)], q)),
                _ => None,
            };
            match end {
                Some((k, x)) if x <= k.safe => {}
                Some((k, x)) => {
                    if self.obstacles.segments_safe(&[*seg], 0.0) {
                        k.safe = k.safe.max(x);
                    } else {
                        k.unsafe_from = k.unsafe_from.min(x);
                        return false;
                    }
                }
                None if self.obstacles.segments_safe(&[*seg], 0.0) => {}
                None => return false,
            }
        }
        true
    }

    /// Whether the segments of positive length enter no safety circle (no tolerance).
    fn safe(&self, segments: &[Segment]) -> bool {
        segments
            .iter()
            .all(|s| !(s.length() > 0.0) || self.obstacles.segments_safe(&[*s], 0.0))
    }

    /// The poses a route passes through: start, each contact's entry and exit, goal.
    fn poses<'r>(&'r self, route: &'r [Contact]) -> impl Iterator<Item = (Pose, Pose)> + 'r {
        let entries = route
            .iter()
            .map(|c| self.entry(c))
            .chain(std::iter::once(self.goal));
        let exits = std::iter::once(self.start).chain(route.iter().map(|c| self.exit(c)));
        exits.zip(entries)
    }

    /// The path of `route`: its chain of circles ([`Ctx::chain`]) flown with exact tangents
    /// where that is safe and no longer (to the tolerance), else its legs and followed arcs as
    /// computed, zero-length pieces left out; `None` where a leg has no safe word or a followed
    /// arc is unsafe or not flyable.
    pub fn path(&self, route: &[Contact]) -> Option<Path> {
        let legs: Vec<DubinsPath> = self
            .poses(route)
            .map(|(a, b)| self.leg_path(a, b).map(|(p, _)| p))
            .collect::<Option<_>>()?;
        let flown = self.legs(route, &legs)?;
        let chained = super::single::chain(self.start, self.goal, &self.chain(route, &legs))
            .filter(|p| {
                p.length() <= flown.length() + self.tol && self.joined(p) && self.safe(p.segments())
            });
        Some(chained.unwrap_or(flown))
    }

    /// For a route on circles no tighter than ρ alone: the shortest safe path of tangents
    /// from either start turn circle through the followed circles to either goal turn circle
    /// (the tangent graph's kind of path, exact), if one exists. Where it is no longer than the
    /// sampled route, refinement could only move the contacts to its tangent points.
    pub fn tangent_path(&self, route: &[Contact]) -> Option<Path> {
        if !route.iter().all(|c| self.followable(c.obstacle)) {
            return None;
        }
        let mut circles: Vec<TurnCircle> = Vec::with_capacity(route.len() + 2);
        let mut best: Option<Path> = None;
        for ts in [Turn::Left, Turn::Right] {
            for tg in [Turn::Left, Turn::Right] {
                circles.clear();
                circles.push(TurnCircle::of_pose(&self.start, self.rho, ts));
                for c in route {
                    let o = self.circle(c.obstacle);
                    circles.push(TurnCircle::new(o.center, o.radius, c.turn));
                }
                circles.push(TurnCircle::of_pose(&self.goal, self.rho, tg));
                let Some(p) = super::single::chain(self.start, self.goal, &circles) else {
                    continue;
                };
                if best.as_ref().is_none_or(|b| p.length() < b.length())
                    && self.joined(&p)
                    && self.safe(p.segments())
                {
                    best = Some(p);
                }
            }
        }
        best
    }

    /// The circles `route` flies, in order, for [`super::single::chain`]: each leg's turn
    /// circles, and for a contact on a circle that can be followed that circle itself (in place
    /// of the legs' turns toward it there: such a turn, tighter than the circle, would be
    /// inside it). Turns of less than [`SNAP`] radians are left out (so that a tangent the
    /// refinement reached to within its tolerance becomes exact), and a turn circle that goes
    /// on past a contact on the same circle is one.
    /// `legs` are the route's legs, one per pair of [`Ctx::poses`].
    fn chain(&self, route: &[Contact], legs: &[DubinsPath]) -> Vec<TurnCircle> {
        let mut out: Vec<TurnCircle> = Vec::with_capacity(3 * route.len() + 3);
        for (i, (leg, (a, b))) in legs.iter().zip(self.poses(route)).enumerate() {
            let [t, p, q] = leg.params();
            let (first, last) = leg.word().ends();
            let before = i.checked_sub(1).map(|j| route[j]);
            let after = route.get(i);
            let mut circles: [(Option<TurnCircle>, bool); 3] = [(None, false); 3];
            // First turn: the start circle is kept; after a contact, left out when tiny or
            // when it turns toward a circle that is followed instead.
            let c0 = TurnCircle::of_pose(&a, self.rho, first);
            let drop0 = match before {
                None => false,
                Some(c) => t < SNAP || (self.followable(c.obstacle) && first == c.turn),
            };
            circles[0] = (Some(c0), drop0);
            if leg.word().is_ccc() {
                let mid = leg.segments()[1];
                if let Segment::Arc(m) = mid {
                    circles[1] = (Some(TurnCircle::new(m.center, m.radius, m.turn)), p < SNAP);
                }
            }
            let c2 = TurnCircle::of_pose(&b, self.rho, last);
            let drop2 = match after {
                None => false,
                Some(c) => q < SNAP || (self.followable(c.obstacle) && last == c.turn),
            };
            circles[2] = (Some(c2), drop2);
            for (c, drop) in circles {
                let Some(c) = c else { continue };
                if drop || out.last().is_some_and(|l| self.same_circle(l, &c)) {
                    continue;
                }
                out.push(c);
            }
            if let Some(c) = after {
                if self.followable(c.obstacle) {
                    let o = self.circle(c.obstacle);
                    out.push(TurnCircle::new(o.center, o.radius, c.turn));
                }
            }
        }
        out
    }

    /// Whether two turn circles are one, to the tolerance (same sense).
    fn same_circle(&self, a: &TurnCircle, b: &TurnCircle) -> bool {
        a.turn == b.turn
            && (a.center - b.center).length() <= self.tol
            && (a.radius - b.radius).abs() <= self.tol
    }

    /// Whether `path` is G1 to rounding: no gap over the tolerance, no heading jump over
    /// 1e-9 rad (a tangent of nearly touching circles, micrometres long, has a heading that
    /// rounding sets; there the legs are flown as the Dubins words give them).
    fn joined(&self, path: &Path) -> bool {
        let mut heading = self.start.heading;
        let mut at = self.start.position;
        for seg in path.segments() {
            let h = seg.pose_at(0.0, heading).heading;
            if (seg.start() - at).length() > self.tol
                || crate::geom::angle::diff(h, heading).abs() > 1e-9
            {
                return false;
            }
            heading = seg.pose_at(seg.length(), heading).heading;
            at = seg.end();
        }
        true
    }

    /// The path of `route` flown as its `legs` (one per pair of [`Ctx::poses`]) and followed
    /// arcs, zero-length pieces and lines within the tolerance left out; `None` where it is
    /// unsafe.
    fn legs(&self, route: &[Contact], legs: &[DubinsPath]) -> Option<Path> {
        let mut segments: Vec<Segment> = Vec::with_capacity(4 * route.len() + 3);
        let circle = |a: &Arc| TurnCircle::new(a.center, a.radius, a.turn);
        // An arc that goes on, past a contact, on the circle of the arc before is one arc.
        let mut push = |seg: Segment| {
            if let (Some(Segment::Arc(prev)), Segment::Arc(a)) = (segments.last_mut(), seg) {
                if self.same_circle(&circle(prev), &circle(&a)) {
                    prev.sweep += a.sweep;
                    return;
                }
            }
            segments.push(seg);
        };
        for (i, leg) in legs.iter().enumerate() {
            for seg in leg.segments() {
                // A line no longer than the tolerance goes: its heading, read back from its
                // ends, is rounding (10⁻⁷ rad for 10⁻⁸ m), and the gap it leaves is allowed.
                let micro = matches!(seg, Segment::Line(_)) && seg.length() <= self.tol;
                if seg.length() > 0.0 && !micro {
                    push(seg);
                }
            }
            if let Some(c) = route.get(i) {
                if c.to > c.from {
                    if !self.followable(c.obstacle) {
                        return None;
                    }
                    push(Segment::Arc(self.follow(c.obstacle, c.turn, c.from, c.to)));
                }
            }
        }
        let path = Path::new(self.start, segments);
        self.safe(path.segments()).then_some(path)
    }

    /// The obstacles whose circles the search samples: those a path no longer than `bound` can
    /// touch (a point of the circle within the ellipse |p − s| + |p − g| ≤ `bound`, as informed
    /// sampling prunes: Gammell, Srinivasa & Barfoot 2014), all of them up to [`MAX_RELEVANT`];
    /// else the `first` ones given (conflicts, obstacles other candidates go round), those
    /// nearest the start and the goal, then (where `fill`) those deepest inside the ellipse.
    pub fn relevant(&self, first: &[usize], bound: f64, fill: bool) -> Vec<usize> {
        let circles = self.obstacles.circles();
        let (s, g) = (self.start.position, self.goal.position);
        // How far past the straightest path round its nearest point a circle lies (≤ 0 on the
        // line s–g); it can be touched within `bound` only if this leaves room.
        let detour = |k: usize| {
            let c = &circles[k];
            (c.center - s).length() + (c.center - g).length() - 2.0 * (c.radius + self.tol)
        };
        let within: Vec<usize> = (0..circles.len())
            .filter(|&k| !(detour(k) > bound))
            .collect();
        if within.len() <= MAX_RELEVANT {
            return within;
        }
        let mut out: Vec<usize> = Vec::with_capacity(MAX_RELEVANT);
        let mut take = |k: usize| {
            if out.len() < MAX_RELEVANT && !out.contains(&k) && !(detour(k) > bound) {
                out.push(k);
            }
        };
        for &k in first {
            take(k);
        }
        // Obstacles whose safety circle comes within 2ρ of the start or the goal, nearest first.
        let reach = 2.0 * self.rho;
        let mut near: Vec<(f64, usize)> = Vec::new();
        for p in [s, g] {
            self.obstacles.grid().any_in_box(
                p - DVec2::splat(reach),
                p + DVec2::splat(reach),
                |i| {
                    let c = &circles[i as usize];
                    let d = (c.center - p).length() - c.radius;
                    if d < reach {
                        near.push((d, i as usize));
                    }
                    false
                },
            );
        }
        near.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (_, k) in near {
            take(k);
        }
        if fill {
            let mut rest: Vec<(f64, usize)> = within.iter().map(|&k| (detour(k), k)).collect();
            rest.sort_by(|a, b| a.0.total_cmp(&b.0));
            for (_, k) in rest {
                take(k);
            }
        }
        out
    }

    /// The best sampled route on each side of `pivot` (left iff its winding Δ about the pivot
    /// has Δ − `t_ref` < 0, as in [`super::side_of`]), over contacts on the `relevant`
    /// obstacles' circles.
    ///
    /// Paths longer than `bound` are not wanted: the search stops when the queue's least
    /// lower bound passes it.
    pub fn search(&self, relevant: &[usize], pivot: DVec2, t_ref: f64, bound: f64) -> Routes {
        let mut nodes: Vec<Node> = Vec::with_capacity(2 + 2 * SAMPLES * relevant.len());
        for pose in [self.start, self.goal] {
            nodes.push(Node {
                pose,
                obstacle: NONE,
                turn: Turn::Left,
                u: 0.0,
                next: NONE,
            });
        }
        let step = TAU / SAMPLES as f64;
        for &k in relevant {
            for turn in [Turn::Right, Turn::Left] {
                // The node of each sample, NONE where the contact lies inside another circle:
                // no safe path passes there, so neither a leg nor an arc to it is built.
                let mut index = [NONE; SAMPLES];
                for (j, slot) in index.iter_mut().enumerate() {
                    let u = j as f64 * step;
                    let pose = self.contact_pose(k, turn, u);
                    if self.inside_other(pose.position) {
                        continue;
                    }
                    *slot = nodes.len() as u32;
                    nodes.push(Node {
                        pose,
                        obstacle: k as u32,
                        turn,
                        u,
                        next: NONE,
                    });
                }
                if self.followable(k) {
                    for j in 0..SAMPLES {
                        let (here, next) = (index[j], index[(j + 1) % SAMPLES]);
                        if here != NONE && next != NONE {
                            nodes[here as usize].next = next;
                        }
                    }
                }
            }
        }
        let goal = self.goal.position;
        // The estimate of what is left from a pose: its Dubins length to the goal, obstacles
        // ignored. A lower bound of any path on, and consistent (a leg is no shorter than the
        // Dubins path between its poses, and Dubins lengths obey the triangle inequality), so
        // A* stays exact; far tighter than the straight distance where the goal's heading is
        // not on the way.
        let h = |pose: Pose| {
            Dubins::new(pose, self.goal, self.rho)
                .map_or((goal - pose.position).length(), |d| d.shortest().length())
        };
        // Per node, side by side for the expansion loop: position, estimate to the goal, and
        // its settled winding classes as bits (classes −2..=1 as bits 0..=3).
        let positions: Vec<DVec2> = nodes.iter().map(|n| n.pose.position).collect();
        let to_goal: Vec<f64> = nodes.iter().map(|n| h(n.pose)).collect();
        let mut settled = vec![0u8; nodes.len()];
        // What is known of the arcs from and into each node's pose.
        let mut from_ends = vec![Ends::default(); nodes.len()];
        let mut into_ends = vec![Ends::default(); nodes.len()];
        let mut labels: Vec<Label> = vec![Label {
            node: 0,
            parent: NONE,
            g: 0.0,
            delta: 0.0,
        }];
        let mut heap = BinaryHeap::new();
        heap.push(Item::new(to_goal[0], 0, NONE, false));
        let mut found: [Option<u32>; 2] = [None, None];
        let mut legs = 0usize;
        let mut routes = Routes::default();
        while let Some(item) = heap.pop() {
            let (f, label, node) = (item.f(), item.label(), item.node());
            if f > bound {
                break;
            }
            if node != NONE && !item.dubins() {
                // A leg known by its straight distance: queue it again by its length ignoring
                // obstacles (cheap, no safety test), a tighter lower bound.
                let from = labels[label as usize];
                let to = nodes[node as usize];
                let Ok(d) = Dubins::new(nodes[from.node as usize].pose, to.pose, self.rho) else {
                    continue;
                };
                let f = from.g + d.lower_bound() + to_goal[node as usize];
                if f <= bound {
                    heap.push(Item::new(f, label, node, true));
                }
                continue;
            }
            if node != NONE {
                // A leg not yet computed: compute it, and queue the label it gives.
                legs += 1;
                if legs > LEG_LIMIT {
                    routes.limited = true;
                    break;
                }
                let from = labels[label as usize];
                let to = nodes[node as usize];
                let Some((path, segs)) = self.searched_leg(
                    nodes[from.node as usize].pose,
                    to.pose,
                    &mut from_ends[from.node as usize],
                    &mut into_ends[node as usize],
                ) else {
                    continue;
                };
                let len = path.length();
                labels.push(Label {
                    node,
                    parent: label,
                    g: from.g + len,
                    delta: from.delta + winding_of(&segs, pivot),
                });
                let f = from.g + len + to_goal[node as usize];
                heap.push(Item::new(f, (labels.len() - 1) as u32, NONE, false));
                continue;
            }
            let l = labels[label as usize];
            let here = nodes[l.node as usize];
            if l.node == 1 {
                let k = usize::from(!(l.delta - t_ref < 0.0));
                if found[k].is_none() {
                    found[k] = Some(label);
                    if found[0].is_some() && found[1].is_some() {
                        break;
                    }
                }
                continue;
            }
            let class =
                ((l.delta + collide::chord_winding(here.pose.position, goal, pivot) - t_ref) / TAU)
                    .floor();
            if !(-2.0..=1.0).contains(&class) {
                continue;
            }
            let bit = 1u8 << (class + 2.0) as u32;
            if settled[l.node as usize] & bit != 0 {
                continue;
            }
            settled[l.node as usize] |= bit;
            // Follow the circle to the next sample.
            if here.next != NONE {
                let k = here.obstacle as usize;
                let arc = self.follow(k, here.turn, here.u, here.u + step);
                if self.safe(&[Segment::Arc(arc)]) {
                    labels.push(Label {
                        node: here.next,
                        parent: label,
                        g: l.g + arc.length(),
                        delta: l.delta + winding_of(&[Segment::Arc(arc)], pivot),
                    });
                    let f = l.g + arc.length() + to_goal[here.next as usize];
                    heap.push(Item::new(f, (labels.len() - 1) as u32, NONE, false));
                }
            }
            // Legs to every other pose (not to the start, not back onto the same circle, not
            // to one settled in every winding class), unless already past the bound. Most are:
            // a squared test rejects those first, without a square root, with a slack far above
            // the rounding of `f`, so that what it keeps is decided on `f` as computed.
            let from = here.pose.position;
            let slack = bound - l.g + 1e-9 * bound.abs();
            for v in 1..nodes.len() {
                if (here.obstacle != NONE && nodes[v].obstacle == here.obstacle)
                    || settled[v] == 0b1111
                {
                    continue;
                }
                let p = positions[v];
                let room = slack - to_goal[v];
                if room < 0.0 || (p - from).length_squared() > room * room {
                    continue;
                }
                let f = l.g + (p - from).length() + to_goal[v];
                if f <= bound {
                    heap.push(Item::new(f, label, v as u32, false));
                }
            }
        }
        let route_of = |end: u32| {
            let mut idx = end;
            let mut chain: Vec<(Node, bool)> = Vec::new();
            loop {
                let l = labels[idx as usize];
                if l.parent == NONE {
                    break;
                }
                let p = labels[l.parent as usize];
                // A step along a circle: parent on the same circle and sense, this its next.
                let n = nodes[l.node as usize];
                let pn = nodes[p.node as usize];
                chain.push((n, pn.next == l.node && pn.obstacle == n.obstacle));
                idx = l.parent;
            }
            chain.reverse();
            let mut route: Vec<Contact> = Vec::new();
            for (n, followed) in chain {
                if n.obstacle == NONE {
                    continue;
                }
                match route.last_mut() {
                    Some(c) if followed => c.to += step,
                    _ => route.push(Contact {
                        obstacle: n.obstacle as usize,
                        turn: n.turn,
                        from: n.u,
                        to: n.u,
                    }),
                }
            }
            (route, labels[end as usize].g)
        };
        routes.left = found[0].map(&route_of);
        routes.right = found[1].map(route_of);
        routes
    }

    /// `route` with its contact angles moved to shorten it, and its length: coordinate descent,
    /// each angle in turn minimised by Brent's method (golden section with parabolic steps)
    /// over a bracket that shrinks as the angles settle, until no angle moves by more than
    /// [`ANGLE_TOL`]. Only the two legs next to the angle moved are recomputed. Never longer
    /// than `route`; +∞ if `route` is infeasible and no nearby route is feasible.
    pub fn refine(&self, route: &[Contact]) -> (Vec<Contact>, f64) {
        let mut route = route.to_vec();
        let n = route.len();
        // legs[i]: the leg into contact i (legs[n]: into the goal); follows[i]: contact i's arc.
        let mut legs: Vec<f64> = self
            .poses(&route)
            .map(|(a, b)| self.leg(a, b).map_or(f64::INFINITY, |(l, _)| l))
            .collect();
        let mut follows: Vec<f64> = route.iter().map(|c| self.follow_length(c)).collect();
        let total = |legs: &[f64], follows: &[f64]| -> f64 {
            legs.iter().sum::<f64>() + follows.iter().sum::<f64>()
        };
        let mut best = total(&legs, &follows);
        // Parameters: per contact, its angle (0; a point contact), or on a circle that can be
        // followed its entry (1) and exit (2); each with its bracket half-width.
        let mut params: Vec<(usize, u8, f64)> = Vec::with_capacity(2 * n);
        for (i, c) in route.iter().enumerate() {
            let h = TAU / SAMPLES as f64;
            if self.followable(c.obstacle) {
                // A tangent point lies within half a sample spacing of the nearest sample.
                params.push((i, 1, 0.5 * h));
                params.push((i, 2, 0.5 * h));
            } else {
                params.push((i, 0, h));
            }
        }
        for _ in 0..MAX_SWEEPS {
            let mut moved_most: f64 = 0.0;
            for p in &mut params {
                let (i, which, h) = *p;
                let c = route[i];
                let x0 = if which == 2 { c.to } else { c.from };
                let (lo, hi) = match which {
                    0 => (x0 - h, x0 + h),
                    1 => (x0 - h, c.to.min(x0 + h)),
                    _ => (c.from.max(x0 - h), x0 + h),
                };
                let tol = if which == 0 { ANGLE_TOL } else { FOLLOW_TOL };
                if !(hi - lo > tol) {
                    continue;
                }
                let before = route.get(i.wrapping_sub(1)).copied();
                let after = route.get(i + 1).copied();
                // The length with contact i moved: its legs and its arc recomputed. Moving a
                // followed arc's exit keeps the leg into it, moving its entry the leg out; the
                // legs' other ends stay put, and what is learnt of their arcs is kept.
                let from = before.map_or(self.start, |b| self.exit(&b));
                let to = after.map_or(self.goal, |a| self.entry(&a));
                let (from_known, into_known) =
                    (Cell::new(Ends::default()), Cell::new(Ends::default()));
                let (into, out) = (legs[i], legs[i + 1]);
                let parts = |x: f64| -> (Contact, f64, f64, f64) {
                    let m = moved(c, which, x);
                    let length = |leg: Option<Leg>| leg.map_or(f64::INFINITY, |(p, _)| p.length());
                    let l0 = if which == 2 {
                        into
                    } else {
                        let mut known = from_known.get();
                        let l =
                            self.new_leg(from, self.entry(&m), &mut known, &mut Ends::default());
                        from_known.set(known);
                        length(l)
                    };
                    let l1 = if which == 1 {
                        out
                    } else {
                        let mut known = into_known.get();
                        let l = self.new_leg(self.exit(&m), to, &mut Ends::default(), &mut known);
                        into_known.set(known);
                        length(l)
                    };
                    (m, l0, l1, self.follow_length(&m))
                };
                let rest = best - legs[i] - legs[i + 1] - follows[i];
                // The parts of the best point so far, kept: Brent's answer is that point.
                let kept = Cell::new((f64::NAN, best, None));
                let f = |x: f64| {
                    let part = parts(x);
                    let fx = rest + part.1 + part.2 + part.3;
                    if fx <= kept.get().1 {
                        kept.set((x, fx, Some(part)));
                    }
                    fx
                };
                let (x, fx) = brent(f, lo, hi, x0, best, 0.25 * tol);
                if fx < best {
                    let (m, l0, l1, a) = match kept.get() {
                        (k, _, Some(part)) if k == x => part,
                        _ => parts(x),
                    };
                    route[i] = m;
                    (legs[i], legs[i + 1], follows[i]) = (l0, l1, a);
                    best = total(&legs, &follows);
                    moved_most = moved_most.max((x - x0).abs() / tol);
                    // A minimum at the bracket's edge may lie beyond it: keep the width there.
                    p.2 = if (x - x0).abs() > 0.8 * h {
                        h
                    } else {
                        (4.0 * (x - x0).abs()).max(tol)
                    };
                } else {
                    p.2 = (0.1 * h).max(0.5 * tol);
                }
            }
            // Every angle moved by less than its tolerance, or one angle alone, minimised.
            if moved_most <= 1.0 || params.len() == 1 {
                break;
            }
        }
        (route, best)
    }

    /// The pose where the route reaches contact `c`.
    fn entry(&self, c: &Contact) -> Pose {
        self.contact_pose(c.obstacle, c.turn, c.from)
    }

    /// The pose where the route leaves contact `c`.
    fn exit(&self, c: &Contact) -> Pose {
        self.contact_pose(c.obstacle, c.turn, c.to)
    }

    /// The length of contact `c`'s followed arc (0 for a point contact), +∞ where it is unsafe
    /// or the circle is tighter than ρ.
    fn follow_length(&self, c: &Contact) -> f64 {
        if !(c.to > c.from) {
            return 0.0;
        }
        let arc = self.follow(c.obstacle, c.turn, c.from, c.to);
        if self.followable(c.obstacle) && self.safe(&[Segment::Arc(arc)]) {
            arc.length()
        } else {
            f64::INFINITY
        }
    }

    /// A route of contacts read off `path`: each arc flown on an obstacle's avoidance circle
    /// (concentric with its safety circle, as the book's construction and the tangent graph fly
    /// them) becomes a contact — the arc itself where the safety circle is that circle, else a
    /// point contact at the arc's middle.
    pub fn route_of(&self, path: &Path, around: &[usize]) -> Vec<Contact> {
        let mut route = Vec::new();
        for seg in path.segments() {
            let Segment::Arc(a) = seg else { continue };
            let Some(&k) = around.iter().find(|&&k| {
                let c = self.circle(k);
                (c.center - a.center).length() <= self.tol && a.radius >= c.radius - self.tol
            }) else {
                continue;
            };
            let sigma = a.turn.sign();
            let from = sigma * a.start_angle;
            let c = if self.followable(k) {
                Contact {
                    obstacle: k,
                    turn: a.turn,
                    from,
                    to: from + a.sweep,
                }
            } else {
                let mid = from + 0.5 * a.sweep;
                Contact {
                    obstacle: k,
                    turn: a.turn,
                    from: mid,
                    to: mid,
                }
            };
            route.push(c);
        }
        route
    }
}

/// Contact `c` with parameter `which` set to `x`: 0 moves the whole contact (entry at `x`), 1
/// its entry, 2 its exit (each kept on its side of the other).
fn moved(mut c: Contact, which: u8, x: f64) -> Contact {
    match which {
        0 => {
            c.to += x - c.from;
            c.from = x;
        }
        1 => c.from = x.min(c.to),
        _ => c.to = x.max(c.from),
    }
    c
}
