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
//! (A UAV that cannot turn tightly enough may have no path even where no ring separates: that
//! case is not decided here.)

use glam::DVec2;

use super::Obstacles;

/// A ring of obstacles (indices, in order round it) whose safety circles each overlap the next
/// by more than `tol`, the last the first, and whose centres' polygon winds round `a` and `b`
/// a different number of times; the end it winds round (`true`: `a`). `None` where no ring of
/// overlapping circles separates them. `a` and `b` must lie outside every circle.
pub fn separating_ring(
    obstacles: &Obstacles,
    a: DVec2,
    b: DVec2,
    tol: f64,
) -> Option<(Vec<usize>, bool)> {
    let circles = obstacles.circles();
    let n = circles.len();
    // The angle turned about p going from centre i to centre j, in (−π, π]: the segment between
    // overlapping circles misses p (p is outside both), so this is its winding about p.
    let turn = |p: DVec2, i: usize, j: usize| {
        let (u, v) = (circles[i].center - p, circles[j].center - p);
        u.perp_dot(v).atan2(u.dot(v))
    };
    let overlap = |i: usize, j: usize| {
        let (ci, cj) = (&circles[i], &circles[j]);
        ci.center.distance(cj.center) < ci.radius + cj.radius - tol
    };
    const NONE: usize = usize::MAX;
    let mut parent = vec![NONE; n];
    let mut depth = vec![0usize; n];
    // The winding about a and about b along the tree path from the root.
    let mut phi = vec![(0.0f64, 0.0f64); n];
    let mut seen = vec![false; n];
    let mut queue = std::collections::VecDeque::new();
    let mut near = Vec::new();
    for root in 0..n {
        if seen[root] {
            continue;
        }
        seen[root] = true;
        queue.push_back(root);
        while let Some(u) = queue.pop_front() {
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
                if v == u || v == parent[u] || !overlap(u, v) {
                    continue;
                }
                let step = (turn(a, u, v), turn(b, u, v));
                if !seen[v] {
                    seen[v] = true;
                    parent[v] = u;
                    depth[v] = depth[u] + 1;
                    phi[v] = (phi[u].0 + step.0, phi[u].1 + step.1);
                    queue.push_back(v);
                    continue;
                }
                // A non-tree edge closes a fundamental cycle: u → v, then v up to the common
                // ancestor and down to u. Its windings are whole turns, up to rounding.
                let wa = ((phi[u].0 + step.0 - phi[v].0) / std::f64::consts::TAU).round();
                let wb = ((phi[u].1 + step.1 - phi[v].1) / std::f64::consts::TAU).round();
                if wa != wb {
                    return Some((cycle(&parent, &depth, u, v), wa != 0.0));
                }
            }
        }
    }
    None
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
