//! The replay memo of the static search: what blocked the tangents tried from each node, kept
//! for the next search of the same query (a drag changes one circle).

use super::{Query, NONE};
use crate::geom::Circle;

/// The most obstacles changed between two static searches for [`Memo`] to replay the first
/// one's tries (a drag moves one).
const MEMO_MAX_CHANGED: usize = 4;

/// What blocked the tangents tried from each node in the latest static search over every
/// obstacle, kept for the next one: the web app replans on every pointer move, and a drag
/// changes one circle, while most tangents are blocked, each by a circle that stays. In a
/// search of the same query (ρ, tolerance, start, goal and obstacle count, bit for bit), a
/// tangent between two unchanged circles that an unchanged circle blocked is blocked again
/// (it enters that circle, which the grid walk finds): the same answer as trying it afresh,
/// without the walk. The others are tried afresh, so edges come out as before, in order.
#[derive(Default)]
pub(super) struct Memo {
    /// ρ, tolerance, start and goal as bits, and the circles: what the recorded tries were
    /// made with.
    head: [u64; 8],
    circles: Vec<Circle>,
    /// The obstacles changed since the previous search (the first `changes`), when
    /// [`Memo::replay`].
    changed: [u32; MEMO_MAX_CHANGED],
    changes: usize,
    /// The previous search's tries may be replayed.
    replay: bool,
    /// The running search records its tries.
    recording: bool,
    /// The previous search's record: each node id's range of tries at entries 2·id and
    /// 2·id + 1 (NONE: not built), then each try's blocker ([`NONE`]: none).
    pub(super) old: Vec<u32>,
    /// The running search's.
    new: Vec<u32>,
}

/// A circle's centre and radius as bits (a change of sign of a zero is a change).
fn bits(c: &Circle) -> [u64; 3] {
    [
        c.center.x.to_bits(),
        c.center.y.to_bits(),
        c.radius.to_bits(),
    ]
}

impl Memo {
    /// Starts a search: what it may replay and whether it records (`cacheable`: a static
    /// search with every obstacle a target and none a ghost).
    pub(super) fn begin(&mut self, q: &Query, cacheable: bool) {
        std::mem::swap(&mut self.old, &mut self.new);
        let (s, g) = (q.start, q.goal);
        let head = [
            q.rho.to_bits(),
            q.tol.to_bits(),
            s.position.x.to_bits(),
            s.position.y.to_bits(),
            s.heading.to_bits(),
            g.position.x.to_bits(),
            g.position.y.to_bits(),
            g.heading.to_bits(),
        ];
        let circles = q.obstacles.circles();
        let mut replay = self.recording && self.head == head && self.circles.len() == circles.len();
        self.head = head;
        self.changes = 0;
        for (i, (was, now)) in self.circles.iter().zip(circles).enumerate() {
            if replay && bits(was) != bits(now) {
                replay = self.changes < MEMO_MAX_CHANGED;
                if replay {
                    self.changed[self.changes] = i as u32;
                    self.changes += 1;
                }
            }
        }
        self.replay = replay;
        self.circles.clear();
        self.circles.extend_from_slice(circles);
        self.recording = cacheable;
        self.new.clear();
        if cacheable {
            self.new.resize(2 * (2 * circles.len() + 4), NONE);
        }
    }

    /// Indices in `old` of the previous search's tries from node `id` (of obstacle
    /// `obstacle`), if they may be replayed.
    pub(super) fn recorded(&self, id: u32, obstacle: u32) -> std::ops::Range<usize> {
        let k = 2 * id as usize;
        match self.old.get(k..k + 2) {
            Some(&[a, b]) if self.replay && a != NONE && !self.has_changed(obstacle) => {
                a as usize..b as usize
            }
            _ => 0..0,
        }
    }

    /// Whether a replayed try to obstacle `to` that `blocker` blocked is still blocked.
    pub(super) fn stands(&self, blocker: u32, to: u32) -> bool {
        blocker != NONE && !self.has_changed(blocker) && !self.has_changed(to)
    }

    /// Whether obstacle `i` changed since the previous search (a plain loop: the few entries do
    /// not need `<[u32]>::contains`'s chunked search, 1 KB of wasm).
    #[allow(clippy::manual_contains)]
    pub(super) fn has_changed(&self, i: u32) -> bool {
        self.changed[..self.changes].iter().any(|&m| m == i)
    }

    /// Records the blocker of a try of the running search.
    pub(super) fn record(&mut self, blocker: u32) {
        if self.recording {
            self.new.push(blocker);
        }
    }

    /// The index the next recorded try gets.
    pub(super) fn next(&self) -> u32 {
        self.new.len() as u32
    }

    /// Closes the tries of node `id`, recorded from index `first` on.
    pub(super) fn close(&mut self, id: u32, first: u32) {
        if self.recording {
            let k = 2 * id as usize;
            self.new[k] = first;
            self.new[k + 1] = self.next();
        }
    }
}
