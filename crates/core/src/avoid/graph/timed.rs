//! The checks of a timed search: the pieces a label flies, against the moving obstacles over
//! the times the UAV spends on them.

use super::*;

impl Scratch {
    /// In a timed search: whether the pieces flown to reach label `idx` (the arc on the
    /// parent's circle, the tangent, and a terminal's final arc) keep clear of every mover at
    /// the times they are flown; the first mover met otherwise.
    pub(super) fn timed_clear(&self, q: &Query, t: &Timed, idx: usize) -> Result<(), TimedHit> {
        let l = self.labels[idx];
        if l.parent == NONE {
            return Ok(());
        }
        let p = self.labels[l.parent as usize];
        let e = self.edges[l.edge as usize];
        let pc = self.nodes[self.slot[p.node as usize] as usize].circle;
        let sweep = angle::turn_2pi(pc.turn.sign() * (e.leave - p.entry_angle));
        let mut pieces = [None; 3];
        if sweep > 0.0 {
            pieces[0] = Some(Segment::Arc(Arc {
                center: pc.center,
                radius: pc.radius,
                turn: pc.turn,
                start_angle: p.entry_angle,
                sweep,
            }));
        }
        pieces[1] = Some(Segment::Line(Line {
            start: e.start,
            end: e.end,
        }));
        if l.terminal && e.tail > 0.0 {
            let gc = self.nodes[self.slot[l.node as usize] as usize].circle;
            pieces[2] = Some(Segment::Arc(Arc {
                center: gc.center,
                radius: gc.radius,
                turn: gc.turn,
                start_angle: l.entry_angle,
                sweep: e.tail,
            }));
        }
        let mut s = p.g;
        for seg in pieces.iter().flatten() {
            t.traffic.segment_clear(seg, s / t.speed, t.speed, q.tol)?;
            s += seg.length();
        }
        Ok(())
    }

    /// [`Scratch::timed_clear`] for a timed search (always true for a static one), recording
    /// the mover of a dropped label.
    pub(super) fn timed_ok(&self, q: &Query, idx: usize, found: &mut Found) -> bool {
        let Some(t) = &q.timed else {
            return true;
        };
        match self.timed_clear(q, t, idx) {
            Ok(()) => true,
            Err(hit) => {
                if found.rejected.len() < MAX_REJECTED
                    && !found.rejected.iter().any(|r| r.mover == hit.mover)
                {
                    found.rejected.push(hit);
                }
                false
            }
        }
    }
}
