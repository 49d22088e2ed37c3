//! A proof that no path joins two points: a ring of safety circles, each overlapping the next
//! and the last the first, that separates them.
//!
//! The segment between the centres of two overlapping circles lies inside their union: a point
//! at distance t from c₁ along it has t < r₁ or d − t < r₂, since d < r₁ + r₂. So the polygon of
//! a ring's centres lies inside the union of its circles, and where its winding numbers about
//! two points outside every circle differ, every curve from one to the other crosses it, and
//! enters a circle. Conversely, two points in different parts of the union's complement are
//! told apart by some cycle of the circles' overlap graph (the union has the loops of that
//! graph, its nerve), and the fundamental cycles of a spanning forest generate every cycle, with
//! winding numbers adding up: so checking those decides separation by overlapping circles.
//!
//! A UAV that cannot turn tightly enough may have no path even where no ring separates:
//! [`boxed_in`] proves that case where its tightest turns close a ring with the circles.

use glam::DVec2;

use super::Obstacles;
use crate::geom::Pose;

/// A ring of obstacles (indices, in order round it) whose safety circles each overlap the next
/// by more than twice `tol` (a path may come `tol` inside each), the last the first, and whose
/// centres' polygon winds round `a` and `b` a different number of times; the end it winds round
/// (`true`: `a`). `None` where no ring of overlapping circles separates them. `a` and `b` must
/// lie outside every circle.
pub fn separating_ring(
    obstacles: &Obstacles,
    a: DVec2,
    b: DVec2,
    tol: f64,
) -> Option<(Vec<usize>, bool)> {
    let circles = obstacles.circles();
    let n = circles.len();
    // The overlap graph, each edge the segment between the centres: it misses a and b (outside
    // both circles), so its angle seen from them is its winding about them.
    let mut edges = Edges::new(n);
    let mut near = Vec::new();
    for u in 0..n {
        let c = &circles[u];
        let reach = DVec2::splat(c.radius);
        near.clear();
        obstacles
            .grid()
            .any_in_box(c.center - reach, c.center + reach, |j| {
                near.push(j as usize);
                false
            });
        near.sort_unstable();
        near.dedup();
        for &v in &near {
            let cv = &circles[v];
            if v > u && c.center.distance(cv.center) < c.radius + cv.radius - 2.0 * tol {
                edges.add(u, v, &[c.center, cv.center], a, b);
            }
        }
    }
    let (ring, wa, _) = edges.cycle(|wa, wb| wa != wb)?;
    Some((ring, wa != 0.0))
}

/// A graph whose every edge is a polyline, with the angle it turns seen from two points
/// (they must not lie on it).
struct Edges(Vec<Vec<(usize, f64, f64)>>);

impl Edges {
    fn new(n: usize) -> Self {
        Edges((0..n).map(|_| Vec::new()).collect())
    }

    /// The edge u–v along `line`, turning about `a` and `b`.
    fn add(&mut self, u: usize, v: usize, line: &[DVec2], a: DVec2, b: DVec2) {
        // The angle a segment turns about q, in (−π, π]: its winding, as it misses q.
        let turn = |q: DVec2| {
            line.windows(2)
                .map(|s| {
                    let (x, y) = (s[0] - q, s[1] - q);
                    x.perp_dot(y).atan2(x.dot(y))
                })
                .sum::<f64>()
        };
        let (ta, tb) = (turn(a), turn(b));
        self.0[u].push((v, ta, tb));
        self.0[v].push((u, -ta, -tb));
    }

    /// A fundamental cycle of one breadth-first pass whose winding numbers about the two
    /// points `proves` accepts: its nodes in order, and those numbers. (Every cycle's windings
    /// are sums of these cycles'.)
    fn cycle(&self, proves: impl Fn(f64, f64) -> bool) -> Option<(Vec<usize>, f64, f64)> {
        let n = self.0.len();
        const NONE: usize = usize::MAX;
        let mut parent = vec![NONE; n];
        let mut depth = vec![0usize; n];
        // The winding about each point along the tree path from the root.
        let mut phi = vec![(0.0f64, 0.0f64); n];
        let mut seen = vec![false; n];
        // The breadth-first order: every node once, in the order it is reached.
        let mut queue = Vec::with_capacity(n);
        let mut next = 0;
        for root in 0..n {
            if seen[root] {
                continue;
            }
            seen[root] = true;
            queue.push(root);
            while let Some(&u) = queue.get(next) {
                next += 1;
                for &(v, ta, tb) in &self.0[u] {
                    if v == parent[u] {
                        continue;
                    }
                    if !seen[v] {
                        seen[v] = true;
                        parent[v] = u;
                        depth[v] = depth[u] + 1;
                        phi[v] = (phi[u].0 + ta, phi[u].1 + tb);
                        queue.push(v);
                        continue;
                    }
                    // A non-tree edge closes a fundamental cycle: u → v, then v up to the
                    // common ancestor and down to u. Its windings are whole turns, up to
                    // rounding.
                    let wa = ((phi[u].0 + ta - phi[v].0) / std::f64::consts::TAU).round();
                    let wb = ((phi[u].1 + tb - phi[v].1) / std::f64::consts::TAU).round();
                    if proves(wa, wb) {
                        return Some((cycle(&parent, &depth, u, v), wa, wb));
                    }
                }
            }
        }
        None
    }
}

/// The cycle the tree (`parent`, `depth`) closes with the edge u–v: u, up to the common
/// ancestor of u and v, down to v.
fn cycle(parent: &[usize], depth: &[usize], u: usize, v: usize) -> Vec<usize> {
    let (mut x, mut y) = (u, v);
    let (mut up, mut down) = (vec![x], vec![y]);
    while depth[x] > depth[y] {
        x = parent[x];
        up.push(x);
    }
    while depth[y] > depth[x] {
        y = parent[y];
        down.push(y);
    }
    while x != y {
        x = parent[x];
        y = parent[y];
        up.push(x);
        down.push(y);
    }
    down.pop();
    up.extend(down.into_iter().rev());
    up
}

/// The most circles near a pose that [`boxed_in`] looks at (beyond them it proves nothing).
pub const BOXED_MAX: usize = 256;

/// A proof that no path of turn radius ≥ `rho` leaves `pose` and reaches `other` (or, for a
/// goal, reaches it: pass the goal pose turned round, and the start as `other`), where no ring
/// separates them: the obstacles, in order, of a chain of safety circles that closes a ring
/// with the pose's own turn circles. `None` where none is found (which proves nothing).
///
/// Two facts about a path x(s) of curvature ≤ 1/ρ leaving p, both from Schur's comparison
/// theorem (Schur 1921; a curve bent no more than a circular arc of the same length ≤ πρ has a chord at
/// least as long as the arc's):
/// 1. |x(s) − p| ≥ 2ρ·sin(s/2ρ) for s ≤ πρ: it is 2ρ from p by s = πρ, and never back at p
///    before;
/// 2. for s ≤ πρ it is outside both open turn circles D_L, D_R of radius ρ tangent at p: put
///    before it the arc of D_L's circle of length πρ − s that ends at p; the whole curve is
///    no more bent than a half circle, so its chord is ≥ 2ρ, yet a point inside D_L is closer
///    than 2ρ to every point of D_L's circle.
///
/// So until it first gets 2ρ from p (at s* ≤ πρ) a path avoids a polygon drawn inside the
/// open disks D_L, D_R and safety circles (shrunk by `tol`), within 2ρ of p, through p where
/// D_L and D_R touch: its winding number about the path's first points (the cusp in front of
/// p, where it starts between D_L and D_R) is its winding number at x(s*), outside the
/// polygon's hull: 0. A polygon whose winding number about the cusp is not 0 therefore stops
/// every path that gets 2ρ away; and every other path, where `other` is farther, or inside D_L
/// or D_R, or wound round a different number of times than the cusp. Such polygons are cycles of the overlap graph of the disks cut to 2ρ
/// about p (each node a point inside its disk, each edge a point inside the overlap), and the
/// fundamental cycles of one breadth-first pass are checked.
pub fn boxed_in(
    obstacles: &Obstacles,
    pose: Pose,
    other: DVec2,
    rho: f64,
    tol: f64,
) -> Option<Vec<usize>> {
    let p = pose.position;
    let reach = 2.0 * rho;
    if !(reach.is_finite() && reach > 0.0) || other == p {
        return None;
    }
    let (ahead, left) = (pose.direction(), pose.left());
    // Nodes: D_L, D_R, then the shrunk safety circles that reach within 2ρ of p.
    let mut disks = vec![
        (p + rho * left, rho, usize::MAX),
        (p - rho * left, rho, usize::MAX),
    ];
    let mut clear = rho;
    // Only when no path was found: a scan of every circle is cheap enough, and small.
    for (j, c) in obstacles.circles().iter().enumerate() {
        let r = c.radius - tol;
        let d = c.center.distance(p);
        if r > 0.0 && d - r < reach {
            if disks.len() >= BOXED_MAX + 2 {
                return None;
            }
            clear = clear.min(d - r);
            disks.push((c.center, r, j));
        }
    }
    // p must be strictly outside every circle, for the cusp's first points to be outside too.
    if !(clear > 0.0) {
        return None;
    }
    let cusp = p + 0.5 * clear * ahead;
    // Where `other` is inside D_L or D_R, or 2ρ or more from p, a path reaches it only after s*.
    let in_turn = disks[..2].iter().any(|&(c, r, _)| c.distance(other) < r);
    let far = in_turn || other.distance(p) >= reach;
    // A point inside each node's disk and within 2ρ of p (D_L's and D_R's centres).
    let inside =
        |q: DVec2, (c, r, _): (DVec2, f64, usize)| q.distance(c) < r && q.distance(p) < reach;
    let points: Vec<Option<DVec2>> = disks
        .iter()
        .enumerate()
        .map(|(k, &(c, r, j))| {
            if k < 2 {
                return Some(c);
            }
            let d = c.distance(p);
            let a = 0.5 * ((d - r).max(0.0) + reach.min(d + r));
            let q = p + (c - p) * (a / d);
            inside(q, (c, r, j)).then_some(q)
        })
        .collect();
    // The overlap graph cut to 2ρ about p, each edge from a node's point through a point of
    // the overlap to the other's; windings about the cusp and `other` (0 where it is far).
    let n = disks.len();
    let mut edges = Edges::new(n);
    let far_or = |q: DVec2| if far { cusp } else { q };
    // D_L and D_R touch at p: their edge runs from one centre through p to the other.
    edges.add(0, 1, &[disks[0].0, p, disks[1].0], cusp, far_or(other));
    for u in 0..n {
        let Some(pu) = points[u] else { continue };
        for v in (u + 1).max(2)..n {
            let Some(pv) = points[v] else { continue };
            if let Some(w) = meeting_point(disks[u], disks[v], p, reach) {
                edges.add(u, v, &[pu, w, pv], cusp, far_or(other));
            }
        }
    }
    let (ring, ..) = edges.cycle(|wc, wo| wc != 0.0 && (far || wc != wo))?;
    // Named along the chain: from just after a turn circle round to the other.
    let len = ring.len();
    let from = (0..len).find(|&i| ring[i] < 2 && ring[(i + 1) % len] >= 2);
    let from = from.map_or(0, |i| i + 1);
    Some(
        (from..from + len)
            .map(|i| ring[i % len])
            .filter_map(|k| (k >= 2).then_some(disks[k].2))
            .collect(),
    )
}

/// A point inside both open disks and closer than `reach` to `p`, if one is found: the point
/// of their overlap nearest `p`, moved a little toward the overlap's middle (every candidate
/// checked, so a `Some` is always such a point).
fn meeting_point(
    (cu, ru, _): (DVec2, f64, usize),
    (cv, rv, _): (DVec2, f64, usize),
    p: DVec2,
    reach: f64,
) -> Option<DVec2> {
    let d = cu.distance(cv);
    if !(d < ru + rv) {
        return None;
    }
    let dir = if d > 0.0 { (cv - cu) / d } else { DVec2::X };
    // The middle of the overlap along the line of centres.
    let (lo, hi) = ((d - rv).max(-ru), ru.min(d + rv));
    let middle = cu + dir * (0.5 * (lo + hi));
    // The overlap's point nearest p: on one circle inside the other, or a corner.
    let mut near: Option<DVec2> = None;
    let mut keep = |q: DVec2| {
        if near.is_none_or(|n| q.distance(p) < n.distance(p)) {
            near = Some(q);
        }
    };
    for ((c, r), (c2, r2)) in [((cu, ru), (cv, rv)), ((cv, rv), (cu, ru))] {
        let to = p - c;
        if to.length() > 0.0 {
            let q = c + to * (r / to.length());
            if q.distance(c2) <= r2 {
                keep(q);
            }
        }
    }
    if d > 0.0 {
        let a = (d * d + ru * ru - rv * rv) / (2.0 * d);
        let h2 = ru * ru - a * a;
        if h2 >= 0.0 {
            let (base, off) = (cu + dir * a, dir.perp() * h2.sqrt());
            keep(base + off);
            keep(base - off);
        }
    }
    let near = near.unwrap_or(middle);
    [1e-3, 1e-2, 0.1, 0.5, 1.0].into_iter().find_map(|t| {
        let w = near + (middle - near) * t;
        (w.distance(cu) < ru && w.distance(cv) < rv && w.distance(p) < reach).then_some(w)
    })
}
