//! The few circles that blocked the latest tangents from one circle, tried first.

use super::NONE;

/// The circles that blocked the latest tangents from one circle, latest first (NONE: empty):
/// the first ones [`Scratch::line_blocker`] tries.
#[derive(Clone, Copy)]
pub(super) struct Recent([u32; RECENT]);

/// How many blockers [`Recent`] keeps.
pub(super) const RECENT: usize = 4;

impl Default for Recent {
    fn default() -> Self {
        Recent([NONE; RECENT])
    }
}

impl Recent {
    /// Whether a listed circle passes `test` (tried latest first); the first that does moves to
    /// the front.
    pub(super) fn any(&mut self, mut test: impl FnMut(u32) -> bool) -> bool {
        for k in 0..RECENT {
            let i = self.0[k];
            if i != NONE && test(i) {
                self.move_to_front(k, i);
                return true;
            }
        }
        false
    }

    /// Puts `i` (not yet listed) first, dropping the oldest.
    pub(super) fn push(&mut self, i: u32) {
        self.move_to_front(RECENT - 1, i);
    }

    /// Shifts entries `0..k` one place back over entry `k` and puts `i` first (a plain loop:
    /// `rotate_right` would bring the slice rotation code into the wasm).
    pub(super) fn move_to_front(&mut self, k: usize, i: u32) {
        for j in (0..k).rev() {
            self.0[j + 1] = self.0[j];
        }
        self.0[0] = i;
    }
}
