//! Undo and redo: whole-scenario snapshots (a scenario is small next to what a frame draws,
//! and a snapshot restores it exactly).

use veer_formats::scenario::Scenario;

/// How many edits can be undone.
pub const DEPTH: usize = 200;

/// The undo and redo stacks.
#[derive(Clone, Debug, Default)]
pub struct History {
    undo: Vec<Scenario>,
    redo: Vec<Scenario>,
}

impl History {
    /// Records that the scenario was `before` until an edit; clears the redo stack. An edit that
    /// changed nothing should not be recorded (see [`History::record_if_changed`]).
    pub fn record(&mut self, before: Scenario) {
        if self.undo.len() == DEPTH {
            self.undo.remove(0);
        }
        self.undo.push(before);
        self.redo.clear();
    }

    /// Records `before` if it differs from `now`; returns whether it did.
    pub fn record_if_changed(&mut self, before: &Scenario, now: &Scenario) -> bool {
        let changed = before != now;
        if changed {
            self.record(before.clone());
        }
        changed
    }

    /// Steps back: returns the scenario to restore, keeping `current` for redo.
    pub fn undo(&mut self, current: &Scenario) -> Option<Scenario> {
        let previous = self.undo.pop()?;
        self.redo.push(current.clone());
        Some(previous)
    }

    /// Steps forward again after an undo.
    pub fn redo(&mut self, current: &Scenario) -> Option<Scenario> {
        let next = self.redo.pop()?;
        self.undo.push(current.clone());
        Some(next)
    }

    /// Whether there is an edit to undo.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// Whether there is an undone edit to redo.
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }
}
