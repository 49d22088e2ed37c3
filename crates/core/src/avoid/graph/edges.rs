//! The tangent graph's edges, built lazily when a circle is expanded: each tangent to another
//! oriented circle that enters no safety circle, and the arcs flown between them.

use super::*;

impl Scratch {
    pub(super) fn arc_free(&self, node: &Node, from_angle: f64, sweep: f64) -> bool {
        if node.dead {
            return false;
        }
        self.ranges[node.r0 as usize..node.r1 as usize]
            .iter()
            .all(|&(mid, half)| {
                !collide::arc_meets_range(from_angle, sweep, node.circle.turn, mid, half)
            })
    }

    /// Whether the segment from `a` along `d` (|d|² = `len2` > 0) comes strictly inside a
    /// safety circle shrunk by the tolerance (`c`). The same test as
    /// `collide::line_span(..).is_some()`, with no square root: the segment meets the open disc
    /// iff its nearest point to the centre is strictly inside (then a stretch of positive length
    /// is inside).
    #[inline]
    pub(super) fn enters(a: DVec2, d: DVec2, len2: f64, c: &Shrunk) -> bool {
        let m = c.center - a;
        let t = (m.dot(d) / len2).clamp(0.0, 1.0);
        (m - d * t).length_squared() < c.r2
    }

    /// Whether tangent a→b stays out of every safety circle (shrunk by the tolerance:
    /// `shrunk`) but the two it joins (`skip`): [`NONE`] if so, else a circle it enters. Tries
    /// the circles that blocked this node's latest tangents first (`recent`): most tangents are
    /// blocked, mostly by the same few neighbours of the circle they leave, and one test is far
    /// cheaper than setting up the grid walk. A circle that blocks is on the walk too, so the
    /// answer is the walk's; a new blocker goes to the front.
    pub(super) fn line_blocker(
        q: &Query,
        shrunk: &[Shrunk],
        a: DVec2,
        b: DVec2,
        skip: [u32; 2],
        recent: &mut Recent,
    ) -> u32 {
        let d = b - a;
        let len2 = d.length_squared();
        if !(len2 > 0.0) {
            return NONE;
        }
        let mut blocker = NONE;
        if recent.any(|i| {
            blocker = i;
            i != skip[1] && Self::enters(a, d, len2, &shrunk[i as usize])
        }) {
            return blocker;
        }
        blocker = NONE;
        q.obstacles.grid().any_on_segment(a, b, |i| {
            if i == skip[0] || i == skip[1] || (i as usize) >= q.ghosts_from {
                return false;
            }
            let hit = Self::enters(a, d, len2, &shrunk[i as usize]);
            if hit {
                blocker = i;
            }
            hit
        });
        if blocker != NONE {
            recent.push(blocker);
        }
        blocker
    }

    /// Tries the tangent from `from` to obstacle `i` flown `turn`: the circle that blocks it,
    /// or [`NONE`] (then it is pushed to `edges`, if it exists).
    pub(super) fn try_tangent(
        q: &Query,
        shrunk: &[Shrunk],
        from: &Node,
        (i, turn): (u32, Turn),
        recent: &mut Recent,
        edges: &mut Vec<Edge>,
    ) -> u32 {
        let circle = single::avoidance_circle(&q.obstacles.circles()[i as usize], q.rho, turn);
        let Some(t) = crate::geom::leg(&from.circle, &circle) else {
            return NONE;
        };
        let blocker = Self::line_blocker(q, shrunk, t.start, t.end, [from.obstacle, i], recent);
        if blocker == NONE {
            edges.push(Edge {
                to: Self::obstacle_node(i as usize, turn),
                leave: from.circle.circle().angle_of(t.start),
                start: t.start,
                end: t.end,
                length: t.length,
                tail: f64::NAN,
            });
        }
        blocker
    }

    /// Builds the out-edges of node record `k` (node id `id`); returns the work done.
    pub(super) fn build_edges(&mut self, q: &Query, k: usize, id: u32) -> usize {
        let n = q.obstacles.len();
        let from = self.nodes[k];
        let mut work = 0;
        // Targets: obstacles (all, or a window of the grid), then the goal circles.
        self.ids.clear();
        if q.full || n <= FULL_GRAPH_MAX {
            self.ids.extend(0..n as u32);
        } else {
            let w = WINDOW_CELLS * q.obstacles.grid().cell_size() + from.circle.radius;
            let ids = &mut self.ids;
            q.obstacles
                .grid()
                .any_in_box(from.circle.center - w, from.circle.center + w, |i| {
                    ids.push(i);
                    false
                });
            self.ids.sort_unstable();
            self.ids.dedup();
        }
        let e0 = self.edges.len() as u32;
        let mut recent = Recent::default();
        let targets = std::mem::take(&mut self.ids);
        let mut old = self.memo.recorded(id, from.obstacle);
        let first = self.memo.next();
        for &i in &targets {
            if i == from.obstacle {
                continue;
            }
            // Not `for turn in [Right, Left]`: the size-optimised wasm calls the array
            // iterator's `next` out of line, twice per tangent.
            for k in 0..2u8 {
                let turn = if k == 0 { Turn::Right } else { Turn::Left };
                work += 1;
                let was = old.next().map_or(NONE, |r| self.memo.old[r]);
                let blocker = if self.memo.stands(was, i) {
                    was
                } else {
                    let (shrunk, edges) = (&self.shrunk, &mut self.edges);
                    Self::try_tangent(q, shrunk, &from, (i, turn), &mut recent, edges)
                };
                self.memo.record(blocker);
            }
        }
        self.memo.close(id, first);
        self.ids = targets;
        let goal_angle_of = |c: &TurnCircle| c.angle_for_heading(q.goal.heading);
        for g in 0..2u32 {
            work += 1;
            let id = 2 * n as u32 + 2 + g;
            let gk = self.node(q, id);
            let goal_node = self.nodes[gk];
            let Some(t) = crate::geom::leg(&from.circle, &goal_node.circle) else {
                continue;
            };
            if Self::line_blocker(
                q,
                &self.shrunk,
                t.start,
                t.end,
                [from.obstacle, NONE],
                &mut recent,
            ) != NONE
            {
                continue;
            }
            let entry = goal_node.circle.circle().angle_of(t.end);
            let sweep = angle::turn_2pi(
                goal_node.circle.turn.sign() * (goal_angle_of(&goal_node.circle) - entry),
            );
            if !self.arc_free(&goal_node, entry, sweep) {
                continue;
            }
            self.edges.push(Edge {
                to: id,
                leave: from.circle.circle().angle_of(t.start),
                start: t.start,
                end: t.end,
                length: t.length,
                tail: sweep,
            });
        }
        let node = &mut self.nodes[k];
        node.e0 = e0;
        node.e1 = self.edges.len() as u32;
        node.built = true;
        work
    }
}
