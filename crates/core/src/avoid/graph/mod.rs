//! The many-obstacle planner: shortest paths over the tangent graph of oriented circles,
//! searched with A* (the generalisation of Tsourdos, White & Shanmugavel 2011, ch. 4, to any
//! number of obstacles).
//!
//! Nodes are the start's two turn circles, the goal's two, and every obstacle's avoidance
//! circle flown clockwise and counter-clockwise. An edge is a tangent line from one oriented
//! circle to another (geometry notes, "Tangent between two oriented circles") that enters no
//! safety circle; between two edges the path flies an arc of the circle, which must not enter a
//! safety circle either (each circle's blocked angle ranges are computed once, by
//! circle–circle intersection). A search state is "arrived on circle j by the tangent from
//! circle i": the entry point is fixed by (i, j), so the first time a state is taken from the
//! queue its cost is least. The straight distance from the entry point to the goal is an
//! admissible and consistent heuristic (every path is at least as long as the chord).
//!
//! Left and right of the first conflicting obstacle (centre c) are told apart by the winding
//! angle Δ of the path about c: with T the winding of the direct path before it enters and
//! after it leaves that safety circle, a path passing clockwise round c (left) has
//! Δ − T ∈ (−2π, 0) and one passing counter-clockwise (right) Δ − T ∈ (0, 2π). A state also
//! carries its winding class, so that one search finds the best path of each side.
//!
//! Edges are built lazily, the first time a circle is expanded. With up to
//! [`FULL_GRAPH_MAX`] obstacles every obstacle is a target of the tangents (the exact shortest
//! path over the graph); above that, only obstacles within a few grid cells of the circle are
//! (the spatial index prunes), which keeps the cost growing gently with the obstacle count.
//!
//! **In time** ([`Query::timed`]): the UAV flies at constant speed V, so a label of cost g
//! (metres flown) is reached at time g / V. When a label is taken from the queue, the arc
//! flown on its parent's circle, its tangent and (for a terminal) the final arc are checked
//! against the moving obstacles ([`super::traffic`]) over the time intervals the UAV spends on
//! them; a label that meets one is dropped (its state stays open, so a later arrival by
//! another route may still settle it) and the mover is recorded in [`Found::rejected`].
//! Obstacles with index ≥ [`Query::ghosts_from`] are *ghosts*: the safety circles of moving
//! obstacles where they were met, given to the search as circles to fly round (nodes and
//! tangent targets) but not as static blocks.

mod edges;
mod memo;
mod recent;
mod timed;

use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashSet};
use std::f64::consts::TAU;
use std::hash::{BuildHasherDefault, Hasher};

use glam::DVec2;

use super::collide::{self, Blocked};
use super::single;
use super::traffic::{TimedHit, Traffic};
use super::Obstacles;
use crate::geom::{angle, Circle, Pose, Turn, TurnCircle};
use crate::path::{Arc, Line, Segment};
use memo::Memo;
use recent::Recent;

/// Up to this many obstacles, every obstacle is a tangent target (the exact graph).
pub const FULL_GRAPH_MAX: usize = 200;
/// Above [`FULL_GRAPH_MAX`], tangent targets are the obstacles within this many grid cells
/// (plus the circle's radius) of the circle being expanded.
pub const WINDOW_CELLS: f64 = 3.0;
/// When the pruned search finds nothing, it is repeated over the whole graph for up to this
/// many obstacles; above, the planner reports [`crate::avoid::AvoidError::SearchLimit`].
pub const FALLBACK_MAX: usize = 2_000;
/// The search stops after this many steps (tangents computed plus states expanded).
pub const WORK_LIMIT: usize = 1_000_000;

const NONE: u32 = u32::MAX;

/// The moving obstacles of a timed search and the UAV's speed.
#[derive(Clone, Copy)]
pub struct Timed<'a> {
    /// The movers.
    pub traffic: &'a Traffic,
    /// The UAV's speed (m/s), > 0.
    pub speed: f64,
}

/// The most distinct movers recorded in [`Found::rejected`].
pub const MAX_REJECTED: usize = 16;

/// One query of the search.
pub struct Query<'a> {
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
    /// Centre of the first conflicting obstacle: the point whose sides are told apart.
    pub pivot: DVec2,
    /// T: the winding of the direct path about `pivot` outside that obstacle.
    pub t_ref: f64,
    /// Every obstacle a tangent target (else a window of the grid).
    pub full: bool,
    /// Obstacles from this index on are ghosts (nodes and targets, not blocks); the obstacle
    /// count for a static search.
    pub ghosts_from: usize,
    /// Moving obstacles to check each flown piece against in time (`None`: static search).
    pub timed: Option<Timed<'a>>,
}

/// What the search found: for each side the circles of the best path (start circle first,
/// goal circle last) and the obstacle of each circle in between.
#[derive(Debug, Default)]
pub struct Found {
    /// Best path passing the pivot clockwise (left): circles, obstacles.
    pub left: Option<(Vec<TurnCircle>, Vec<usize>)>,
    /// Best path passing the pivot counter-clockwise (right).
    pub right: Option<(Vec<TurnCircle>, Vec<usize>)>,
    /// The search stopped at [`WORK_LIMIT`].
    pub limited: bool,
    /// In a timed search: the movers that labels were dropped for, each with the first time
    /// one was met (at most [`MAX_REJECTED`], in the order first met).
    pub rejected: Vec<TimedHit>,
}

#[derive(Clone, Copy, Debug)]
struct Node {
    circle: TurnCircle,
    /// Obstacle of the circle, or NONE for start and goal circles.
    obstacle: u32,
    /// Blocked angle ranges (mid, half): `ranges[r0..r1]`.
    r0: u32,
    r1: u32,
    dead: bool,
    /// Out-edges `edges[e0..e1]`, built on first expansion.
    e0: u32,
    e1: u32,
    built: bool,
}

#[derive(Clone, Copy, Debug)]
struct Edge {
    to: u32,
    /// Polar angle of the tangent's start on the source circle.
    leave: f64,
    start: DVec2,
    end: DVec2,
    length: f64,
    /// For an edge into a goal circle: the final arc's sweep (else NaN).
    tail: f64,
}

#[derive(Clone, Copy, Debug)]
struct Label {
    node: u32,
    parent: u32,
    /// Edge that led here (NONE for a start).
    edge: u32,
    g: f64,
    entry: DVec2,
    entry_angle: f64,
    /// Winding about the pivot so far (filled in when taken from the queue).
    delta: f64,
    terminal: bool,
}

#[derive(Clone, Copy, Debug)]
struct Item {
    f: f64,
    label: u32,
}

impl PartialEq for Item {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        // Min-heap on f; ties to the later label (deeper), which finishes sooner.
        o.f.total_cmp(&self.f).then(self.label.cmp(&o.label))
    }
}

/// A deterministic hash for keys no one picks to collide: a multiplicative mix for the
/// planner's u64 state keys, FNV-1a for bytes (a scenario's ids, checked unique). Without
/// std's `RandomState`, whose SipHash and seeding the page's wasm would otherwise carry.
#[derive(Default, Clone, Copy)]
pub struct KeyHasher(u64);

impl Hasher for KeyHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        }
    }
    fn write_u64(&mut self, x: u64) {
        let z = (x ^ (x >> 31)).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        self.0 = z ^ (z >> 29);
    }
    fn finish(&self) -> u64 {
        self.0
    }
}

/// Buffers of the search, reused from one query to the next.
#[derive(Default)]
pub struct Scratch {
    labels: Vec<Label>,
    heap: BinaryHeap<Item>,
    settled: HashSet<u64, BuildHasherDefault<KeyHasher>>,
    slot: Vec<u32>,
    nodes: Vec<Node>,
    ranges: Vec<(f64, f64)>,
    edges: Vec<Edge>,
    ids: Vec<u32>,
    /// The safety circles shrunk by the query's tolerance, for the tangent tests.
    shrunk: Vec<Shrunk>,
    /// The previous search's tangent tries, for the next replan.
    memo: Memo,
}

/// A safety circle shrunk by the tolerance, as the tangent test wants it: centre and squared
/// radius, −1 where the shrunk radius is not positive (no point is strictly inside). Computed
/// once per query rather than in each of a plan's ~10⁵ tests.
#[derive(Clone, Copy, Debug)]
struct Shrunk {
    center: DVec2,
    r2: f64,
}

impl Shrunk {
    fn new(c: &Circle, tol: f64) -> Self {
        let r = c.radius - tol;
        Shrunk {
            center: c.center,
            r2: if r > 0.0 { r * r } else { -1.0 },
        }
    }
}

impl Scratch {
    /// Node id of obstacle `i` flown `turn`: 2i (clockwise) or 2i + 1.
    fn obstacle_node(i: usize, turn: Turn) -> u32 {
        (2 * i + usize::from(turn == Turn::Left)) as u32
    }

    fn circle_of(q: &Query, id: u32) -> (TurnCircle, u32) {
        let n = q.obstacles.len() as u32;
        let turn = |bit: u32| if bit == 1 { Turn::Left } else { Turn::Right };
        if id < 2 * n {
            let o = q.obstacles.circles()[(id / 2) as usize];
            (
                super::single::avoidance_circle(&o, q.rho, turn(id % 2)),
                id / 2,
            )
        } else {
            let k = id - 2 * n;
            let pose = if k < 2 { &q.start } else { &q.goal };
            let t = if k.is_multiple_of(2) {
                Turn::Left
            } else {
                Turn::Right
            };
            (TurnCircle::of_pose(pose, q.rho, t), NONE)
        }
    }

    /// The node record of `id`, built (circle and blocked ranges) on first use.
    fn node(&mut self, q: &Query, id: u32) -> usize {
        let s = self.slot[id as usize];
        if s != NONE {
            return s as usize;
        }
        let (circle, obstacle) = Self::circle_of(q, id);
        let r0 = self.ranges.len() as u32;
        let mut dead = false;
        self.ids.clear();
        let lo = circle.center - circle.radius;
        let hi = circle.center + circle.radius;
        let ids = &mut self.ids;
        let ghosts = q.ghosts_from;
        q.obstacles.grid().any_in_box(lo, hi, |i| {
            if i != obstacle && (i as usize) < ghosts {
                ids.push(i);
            }
            false
        });
        self.ids.sort_unstable();
        self.ids.dedup();
        for &i in &self.ids {
            match collide::blocked(
                circle.center,
                circle.radius,
                &q.obstacles.circles()[i as usize],
                q.tol,
            ) {
                Blocked::None => {}
                Blocked::All => dead = true,
                Blocked::Range { mid, half } => self.ranges.push((mid, half)),
            }
        }
        let k = self.nodes.len();
        self.nodes.push(Node {
            circle,
            obstacle,
            r0,
            r1: self.ranges.len() as u32,
            dead,
            e0: 0,
            e1: 0,
            built: false,
        });
        self.slot[id as usize] = k as u32;
        k
    }

    fn push(&mut self, label: Label, h: f64) {
        let idx = self.labels.len() as u32;
        self.labels.push(label);
        self.heap.push(Item {
            f: label.g + h,
            label: idx,
        });
    }

    /// The winding of label `idx` about the pivot: its parent's, plus the arc flown on the
    /// parent's circle, the tangent, and (for a terminal) the final arc.
    fn winding(&self, q: &Query, idx: usize) -> f64 {
        let l = self.labels[idx];
        if l.parent == NONE {
            return 0.0;
        }
        let p = self.labels[l.parent as usize];
        let e = self.edges[l.edge as usize];
        let pc = self.nodes[self.slot[p.node as usize] as usize].circle;
        let sweep = angle::turn_2pi(pc.turn.sign() * (e.leave - p.entry_angle));
        let mut d = p.delta
            + collide::arc_winding(pc.center, pc.radius, pc.turn, p.entry_angle, sweep, q.pivot)
            + collide::chord_winding(e.start, e.end, q.pivot);
        if l.terminal {
            let gc = self.nodes[self.slot[l.node as usize] as usize].circle;
            d += collide::arc_winding(
                gc.center,
                gc.radius,
                gc.turn,
                l.entry_angle,
                e.tail,
                q.pivot,
            );
        }
        d
    }

    fn path_of(&self, mut idx: usize) -> (Vec<TurnCircle>, Vec<usize>) {
        let mut circles = Vec::new();
        let mut around = Vec::new();
        loop {
            let l = self.labels[idx];
            let node = self.nodes[self.slot[l.node as usize] as usize];
            circles.push(node.circle);
            if node.obstacle != NONE {
                around.push(node.obstacle as usize);
            }
            if l.parent == NONE {
                break;
            }
            idx = l.parent as usize;
        }
        circles.reverse();
        around.reverse();
        (circles, around)
    }

    /// Runs the search: the best path on each side of the pivot.
    pub fn search(&mut self, q: &Query) -> Found {
        if q.timed.is_some() {
            self.search_in::<true>(q)
        } else {
            self.search_in::<false>(q)
        }
    }

    /// [`Scratch::search`] for a static query (`q.timed` is ignored): without the timed checks
    /// compiled in, so that a build that never plans in time (the web app) does not carry them.
    pub fn search_static(&mut self, q: &Query) -> Found {
        self.search_in::<false>(q)
    }

    /// The search, with the checks against moving obstacles when `TIMED` (and `q.timed` set).
    fn search_in<const TIMED: bool>(&mut self, q: &Query) -> Found {
        let n = q.obstacles.len();
        self.labels.clear();
        self.heap.clear();
        self.settled.clear();
        self.nodes.clear();
        self.ranges.clear();
        self.slot.clear();
        self.slot.resize(2 * n + 4, NONE);
        self.shrunk.clear();
        let shrunk = q.obstacles.circles().iter().map(|c| Shrunk::new(c, q.tol));
        self.shrunk.extend(shrunk);
        let all_targets = q.full || n <= FULL_GRAPH_MAX;
        let cacheable = !TIMED && q.ghosts_from == n && all_targets;
        self.edges.clear();
        self.memo.begin(q, cacheable);
        let goal = q.goal.position;
        for s in 0..2u32 {
            let id = 2 * n as u32 + s;
            let k = self.node(q, id);
            let c = self.nodes[k].circle;
            self.push(
                Label {
                    node: id,
                    parent: NONE,
                    edge: NONE,
                    g: 0.0,
                    entry: q.start.position,
                    entry_angle: c.angle_for_heading(q.start.heading),
                    delta: 0.0,
                    terminal: false,
                },
                (goal - q.start.position).length(),
            );
        }
        let mut found = Found::default();
        let mut work = 0usize;
        while let Some(Item { label: idx, .. }) = self.heap.pop() {
            work += 1;
            if work > WORK_LIMIT {
                found.limited = true;
                break;
            }
            let idx = idx as usize;
            let delta = self.winding(q, idx);
            self.labels[idx].delta = delta;
            let l = self.labels[idx];
            if l.terminal {
                let left = delta - q.t_ref < 0.0;
                let open = if left {
                    found.left.is_none()
                } else {
                    found.right.is_none()
                };
                if open && TIMED && !self.timed_ok(q, idx, &mut found) {
                    continue;
                }
                let slot = if left {
                    &mut found.left
                } else {
                    &mut found.right
                };
                if slot.is_none() {
                    *slot = Some(self.path_of(idx));
                    if found.left.is_some() && found.right.is_some() {
                        break;
                    }
                }
                continue;
            }
            // Winding class, estimated by closing the path with the chord to the goal.
            let class =
                ((delta + collide::chord_winding(l.entry, goal, q.pivot) - q.t_ref) / TAU).floor();
            if !(-2.0..=1.0).contains(&class) {
                continue;
            }
            let from = if l.parent == NONE {
                NONE
            } else {
                self.labels[l.parent as usize].node
            };
            let key = (l.node as u64)
                | ((from as u64 & 0x1F_FFFF) << 21)
                | (((class + 2.0) as u64) << 42);
            if TIMED && q.timed.is_some() {
                if self.settled.contains(&key) || !self.timed_ok(q, idx, &mut found) {
                    continue;
                }
                self.settled.insert(key);
            } else if !self.settled.insert(key) {
                continue;
            }
            let k = self.node(q, l.node);
            if !self.nodes[k].built {
                work += self.build_edges(q, k, l.node);
            }
            let node = self.nodes[k];
            if node.dead {
                continue;
            }
            for e in node.e0..node.e1 {
                let edge = self.edges[e as usize];
                let sweep = angle::turn_2pi(node.circle.turn.sign() * (edge.leave - l.entry_angle));
                if !self.arc_free(&node, l.entry_angle, sweep) {
                    continue;
                }
                let mut g = l.g + node.circle.radius * sweep + edge.length;
                let terminal = !edge.tail.is_nan();
                let (to_circle, _) = Self::circle_of(q, edge.to);
                if terminal {
                    g += to_circle.radius * edge.tail;
                }
                let h = if terminal {
                    0.0
                } else {
                    (goal - edge.end).length()
                };
                self.push(
                    Label {
                        node: edge.to,
                        parent: idx as u32,
                        edge: e,
                        g,
                        entry: edge.end,
                        entry_angle: to_circle.circle().angle_of(edge.end),
                        delta: 0.0,
                        terminal,
                    },
                    h,
                );
            }
        }
        found
    }
}
