//! Editing a scenario by hand (pure Rust, no web types): what the pointer can grab
//! ([`hit`]), dragging it ([`drag`]), the keyboard's and panel's edits ([`ops`]), and undo/redo
//! ([`history`]). The web layer only turns events into these calls.

pub mod drag;
pub mod history;
pub mod hit;
pub mod ops;

pub use drag::Drag;
pub use history::History;
pub use hit::{heading_handle, hit, HEADING_HANDLE_PX};

/// Something the user can grab or select.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    /// An obstacle's body: dragging moves it.
    Obstacle(usize),
    /// An obstacle's safety-circle edge: dragging resizes its margin.
    ObstacleEdge(usize),
    /// A vehicle's start pose: dragging moves it.
    Start(usize),
    /// A vehicle's goal pose.
    Goal(usize),
    /// The heading handle of a start pose: dragging rotates it.
    StartHeading(usize),
    /// The heading handle of a goal pose.
    GoalHeading(usize),
}

impl Target {
    /// The object a handle belongs to (an edge → its obstacle, a heading handle → its pose), so
    /// that selection and keyboard edits act on the whole object.
    pub fn object(self) -> Target {
        match self {
            Target::ObstacleEdge(i) => Target::Obstacle(i),
            Target::StartHeading(i) => Target::Start(i),
            Target::GoalHeading(i) => Target::Goal(i),
            t => t,
        }
    }

    /// Whether the target still exists in `scenario`.
    pub fn exists_in(self, scenario: &crate::scenario::Scenario) -> bool {
        match self.object() {
            Target::Obstacle(i) => i < scenario.obstacles.len(),
            Target::Start(i) | Target::Goal(i) => i < scenario.vehicles.len(),
            _ => false,
        }
    }

    /// Machine-readable kind for the page: `"obstacle"`, `"edge"`, `"start"`, `"goal"`,
    /// `"start-heading"`, `"goal-heading"`.
    pub fn kind(self) -> &'static str {
        match self {
            Target::Obstacle(_) => "obstacle",
            Target::ObstacleEdge(_) => "edge",
            Target::Start(_) => "start",
            Target::Goal(_) => "goal",
            Target::StartHeading(_) => "start-heading",
            Target::GoalHeading(_) => "goal-heading",
        }
    }

    /// The index of its obstacle or vehicle.
    pub fn index(self) -> usize {
        match self {
            Target::Obstacle(i)
            | Target::ObstacleEdge(i)
            | Target::Start(i)
            | Target::Goal(i)
            | Target::StartHeading(i)
            | Target::GoalHeading(i) => i,
        }
    }
}

/// The resolution edits round to: the largest power of ten not above one CSS pixel in metres,
/// so that dragged values are as precise as the pointer and short when written in a link.
pub fn quantum(metres_per_css_px: f64) -> f64 {
    if !(metres_per_css_px.is_finite() && metres_per_css_px > 0.0) {
        return 1e-3;
    }
    10f64.powf(metres_per_css_px.log10().floor()).clamp(1e-6, 1e6)
}

/// `value` rounded to a multiple of `q` (written back exactly by the shortest float form).
pub fn round_to(value: f64, q: f64) -> f64 {
    let r = (value / q).round() * q;
    // Rounding error can leave 12.300000000000001; re-round through the decimal digits of q.
    let digits = (-q.log10()).ceil().max(0.0) as i32;
    let scale = 10f64.powi(digits);
    if digits > 0 && digits < 15 {
        (r * scale).round() / scale
    } else {
        r
    }
}

/// A heading in degrees, normalised to [0, 360) and rounded to 0.1°.
pub fn round_heading(deg: f64) -> f64 {
    let d = round_to(deg.rem_euclid(360.0), 0.1);
    if d >= 360.0 {
        0.0
    } else {
        d
    }
}
