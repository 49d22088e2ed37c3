//! A plan's paths read back into [`Path`]s: a PATH or a CANDIDATE as `veer plan` writes it
//! (docs/formats.md), for sampling a planned path outside the planner (the Python package's
//! `veer.sample`). Errors name the field, as a scenario's do.

use glam::DVec2;
use serde::Deserialize;

use super::{PathJson, SegmentJson};
use crate::scenario::ScenarioError;
use veer_core::avoid::{Rotation, Side};
use veer_core::geom::{angle, Pose, Turn};
use veer_core::path::{Arc, Line, Path, Segment};

/// How far (relative to the arc's size and place) an arc's `start` may lie off its circle: far
/// above the rounding of the written points (~10⁻¹⁵), far below any real disagreement.
const ON_CIRCLE_TOLERANCE: f64 = 1e-6;

/// A PATH, or a CANDIDATE: the PATH fields plus the side, rotation, obstacles passed and
/// clearance, which are read (so that a wrong type is named) and not used.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)]
struct PathOrCandidate {
    length: f64,
    word: String,
    segments: Vec<SegmentFields>,
    #[serde(default)]
    side: Option<Side>,
    #[serde(default)]
    rotation: Option<Rotation>,
    #[serde(default)]
    around: Option<Vec<String>>,
    #[serde(default)]
    min_clearance: Option<f64>,
}

/// A [`SegmentJson`] as read: every field of either kind in one plain struct. serde reads an
/// internally tagged enum from a buffer, and its errors then point past the whole segment;
/// read as a struct, an error points at the field, so it can be named (`segments[0].start[1]`).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SegmentFields {
    kind: Kind,
    #[serde(default)]
    center: Option<[f64; 2]>,
    #[serde(default)]
    radius: Option<f64>,
    #[serde(default)]
    turn: Option<Turn>,
    start: [f64; 2],
    end: [f64; 2],
    #[serde(default)]
    sweep_deg: Option<f64>,
    length: f64,
}

/// A segment's `kind`.
#[derive(Clone, Copy, Deserialize)]
#[serde(rename_all = "lowercase")]
enum Kind {
    Arc,
    Line,
}

impl SegmentFields {
    /// The segment, or the error naming the field of segment `i` that is missing or left over.
    fn into_json(self, i: usize) -> Result<SegmentJson, ScenarioError> {
        let arc_fields = [
            ("center", self.center.is_some()),
            ("radius", self.radius.is_some()),
            ("turn", self.turn.is_some()),
            ("sweep_deg", self.sweep_deg.is_some()),
        ];
        match (
            self.kind,
            self.center,
            self.radius,
            self.turn,
            self.sweep_deg,
        ) {
            (Kind::Arc, Some(center), Some(radius), Some(turn), Some(sweep_deg)) => {
                Ok(SegmentJson::Arc {
                    center,
                    radius,
                    turn,
                    start: self.start,
                    end: self.end,
                    sweep_deg,
                    length: self.length,
                })
            }
            (Kind::Arc, ..) => {
                let missing = arc_fields.iter().find(|f| !f.1).map_or("", |f| f.0);
                Err(ScenarioError::Invalid {
                    field: format!("segments[{i}]"),
                    reason: format!("missing field `{missing}` of an arc"),
                })
            }
            (Kind::Line, ..) => match arc_fields.iter().find(|f| f.1) {
                Some((extra, _)) => Err(ScenarioError::Invalid {
                    field: format!("segments[{i}].{extra}"),
                    reason: "a line has no such field (only `kind`, `start`, `end` and `length`)"
                        .into(),
                }),
                None => Ok(SegmentJson::Line {
                    start: self.start,
                    end: self.end,
                    length: self.length,
                }),
            },
        }
    }
}

/// Reads the PATH or CANDIDATE JSON `text` (e.g. a plan's `vehicles[0].direct`, one of its
/// `candidates`, or a `stretch.path`) back into the [`Path`] it describes ([`PathJson::to_path`]).
/// Errors name the field: `segments[1].radius: must be greater than 0, got -5`.
pub fn read_path(text: &str) -> Result<Path, ScenarioError> {
    let read: PathOrCandidate = serde_json::from_str(text).map_err(|e| ScenarioError::Parse {
        path: crate::json_path::at(text, e.line(), e.column(), e.classify()),
        message: e.to_string(),
    })?;
    let segments = read
        .segments
        .into_iter()
        .enumerate()
        .map(|(i, seg)| seg.into_json(i))
        .collect::<Result<_, _>>()?;
    PathJson {
        length: read.length,
        word: read.word,
        segments,
    }
    .to_path()
}

impl PathJson {
    /// The path its segments describe, flown from the first one's start: an arc from its
    /// `center`, `radius`, `turn`, `start` point and `sweep_deg`; a line from `start` to `end`.
    /// The rest (`length`, `word`, the segments' `length` and the arcs' `end`) follows from these
    /// and is not read. The segments are taken as given (a plan's join with G1 continuity).
    /// Errors name the field: no segments, a radius ≤ 0, a negative sweep, an arc's start off
    /// its circle.
    pub fn to_path(&self) -> Result<Path, ScenarioError> {
        let mut segments = Vec::with_capacity(self.segments.len());
        for (i, seg) in self.segments.iter().enumerate() {
            segments.push(segment(seg, &|f: &str| format!("segments[{i}].{f}"))?);
        }
        let Some(first) = segments.first() else {
            return Err(ScenarioError::Invalid {
                field: "segments".into(),
                reason: "a path needs at least one segment".into(),
            });
        };
        // A zero-length line has no heading of its own: it flies on with the next segment's.
        let heading = segments.iter().find_map(start_heading).unwrap_or_default();
        Ok(Path::new(Pose::new(first.start(), heading), segments))
    }
}

/// The heading at the start of `seg`, `None` for a zero-length line.
fn start_heading(seg: &Segment) -> Option<f64> {
    match seg {
        Segment::Arc(a) => Some(a.start_pose().heading),
        Segment::Line(l) => l.heading(),
    }
}

/// One segment, checked; `at` names its fields.
fn segment(seg: &SegmentJson, at: &dyn Fn(&str) -> String) -> Result<Segment, ScenarioError> {
    let invalid = |field: &str, reason: String| ScenarioError::Invalid {
        field: at(field),
        reason,
    };
    // JSON has no NaN or infinity, but a PathJson made in code may.
    let finite = |field: &str, values: &[f64]| match values.iter().find(|v| !v.is_finite()) {
        Some(v) => Err(invalid(field, format!("must be a finite number, got {v}"))),
        None => Ok(()),
    };
    match *seg {
        SegmentJson::Line { start, end, .. } => {
            finite("start", &start)?;
            finite("end", &end)?;
            Ok(Line {
                start: DVec2::from(start),
                end: DVec2::from(end),
            }
            .into())
        }
        SegmentJson::Arc {
            center,
            radius,
            turn,
            start,
            sweep_deg,
            ..
        } => {
            finite("center", &center)?;
            finite("radius", &[radius])?;
            finite("start", &start)?;
            finite("sweep_deg", &[sweep_deg])?;
            if radius <= 0.0 {
                return Err(invalid(
                    "radius",
                    format!("must be greater than 0, got {radius}"),
                ));
            }
            if sweep_deg < 0.0 {
                return Err(invalid(
                    "sweep_deg",
                    format!("must be at least 0, got {sweep_deg}"),
                ));
            }
            let (center, start) = (DVec2::from(center), DVec2::from(start));
            let off = start - center;
            let scale = radius.max(center.abs().max_element()).max(1.0);
            if (off.length() - radius).abs() > ON_CIRCLE_TOLERANCE * scale {
                return Err(invalid(
                    "start",
                    format!(
                        "must lie on the arc's circle: it is {} m from the centre, the radius is {radius} m",
                        off.length()
                    ),
                ));
            }
            let sweep = sweep_deg.to_radians();
            if !(radius * sweep).is_finite() {
                return Err(invalid(
                    "sweep_deg",
                    format!("gives an arc too long, radius {radius} m × {sweep_deg}°"),
                ));
            }
            Ok(Arc {
                center,
                radius,
                turn,
                start_angle: angle::wrap_2pi(off.y.atan2(off.x)),
                sweep,
            }
            .into())
        }
    }
}
