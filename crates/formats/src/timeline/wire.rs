//! A [`Timeline`] as a flat list of numbers, for the page: the planning in time runs in its own
//! wasm, loaded when a scene needs it (the app's download budget has no room for it), and hands
//! its result to the app as a `Float64Array`. [`decode`] checks every count and code, so a
//! damaged list gives a [`WireError`], never a panic.
//!
//! Layout (version [`VERSION`]): `VERSION, duration, vehicles, vehicle…, marks, mark…`, where a
//! vehicle is `0, error` or `1, avoidance`; an avoidance is `path, hits, (obstacle, s_enter,
//! s_exit)…, conflicts, obstacle…, candidates, (side, min_clearance, around, obstacle…, path)…,
//! chosen` with `chosen` 0 direct, 1 left, 2 right or 3 followed by an error; a path is `x, y,
//! heading, segments, segment…` with a segment `0, x0, y0, x1, y1` (line) or `1, cx, cy,
//! radius, σ, start_angle, sweep` (arc); a mark is `ux, uy, ox, oy, radius, caused_detour`.
//! An error is four numbers: a code, an index and two values (see `push_error`); a ring that
//! encloses an end (code 10) is followed by its count and its obstacles.

use glam::DVec2;
use thiserror::Error;

use super::ApproachMark;
use super::Timeline;
use veer_core::avoid::{AvoidError, TimedError};
use veer_core::avoid::{Candidate, Chosen, Hit, Side, VehicleAvoidance};
use veer_core::geom::GeomError;
use veer_core::geom::{Pose, Turn};
use veer_core::path::{Arc, Line, Path, Segment};

/// The layout's version, its first number.
pub const VERSION: f64 = 1.0;

/// A list that is not a timeline of this version (damaged, cut short, or of another version).
#[derive(Clone, Copy, Debug, Error, PartialEq, Eq)]
#[error("the plan in time could not be read (a damaged list, or one of another version)")]
pub struct WireError;

/// What the app draws of a timeline.
#[derive(Clone, Debug, PartialEq)]
pub struct Decoded {
    /// Each vehicle's avoidance (without its `timed` part, which the app does not need).
    pub plans: Vec<Result<VehicleAvoidance, AvoidError>>,
    /// The closest approaches to mark ([`super::Timeline::marks`]).
    pub marks: Vec<ApproachMark>,
    /// How long the timeline runs (s): the latest arrival.
    pub duration: f64,
}

/// `timeline` with `marks` (see [`Timeline::marks`]) as a list of numbers.
pub fn encode(timeline: &Timeline, marks: &[ApproachMark]) -> Vec<f64> {
    let mut out = vec![VERSION, timeline.duration, timeline.plans.len() as f64];
    for plan in &timeline.plans {
        match plan {
            Err(e) => {
                out.push(0.0);
                push_error(&mut out, e);
            }
            Ok(a) => {
                out.push(1.0);
                push_avoidance(&mut out, a);
            }
        }
    }
    out.push(marks.len() as f64);
    for m in marks {
        out.extend([m.uav.x, m.uav.y, m.other.x, m.other.y, m.radius]);
        out.push(f64::from(u8::from(m.caused_detour)));
    }
    out
}

fn push_avoidance(out: &mut Vec<f64>, a: &VehicleAvoidance) {
    push_path(out, &a.direct);
    out.push(a.hits.len() as f64);
    for h in &a.hits {
        out.extend([h.obstacle as f64, h.s_enter, h.s_exit]);
    }
    out.push(a.conflicts.len() as f64);
    out.extend(a.conflicts.iter().map(|&o| o as f64));
    out.push(a.candidates.len() as f64);
    for c in &a.candidates {
        out.push(f64::from(u8::from(c.side == Side::Right)));
        out.push(c.min_clearance);
        out.push(c.around.len() as f64);
        out.extend(c.around.iter().map(|&o| o as f64));
        push_path(out, &c.path);
    }
    match &a.chosen {
        Ok(Chosen::Direct) => out.push(0.0),
        Ok(Chosen::Left) => out.push(1.0),
        Ok(Chosen::Right) => out.push(2.0),
        Err(e) => {
            out.push(3.0);
            push_error(out, e);
        }
    }
}

fn push_path(out: &mut Vec<f64>, path: &Path) {
    let start = path.start();
    out.extend([start.position.x, start.position.y, start.heading]);
    out.push(path.segments().len() as f64);
    for seg in path.segments() {
        match seg {
            Segment::Line(l) => out.extend([0.0, l.start.x, l.start.y, l.end.x, l.end.y]),
            Segment::Arc(a) => out.extend([
                1.0,
                a.center.x,
                a.center.y,
                a.radius,
                a.turn.sign(),
                a.start_angle,
                a.sweep,
            ]),
        }
    }
}

/// The names [`AvoidError::BadObstacle`] gives its field, by code.
const BAD_FIELDS: [&str; 3] = ["x", "y", "safety radius"];

/// An error as four numbers: a code, an index and two values. Geometric errors cannot come from
/// a valid scenario; one is carried as a non-finite value of the plan.
fn push_error(out: &mut Vec<f64>, e: &AvoidError) {
    let (code, index, a, b) = match e {
        AvoidError::StartInside {
            obstacle,
            distance,
            safety_radius,
        } => (1, *obstacle, *distance, *safety_radius),
        AvoidError::GoalInside {
            obstacle,
            distance,
            safety_radius,
        } => (2, *obstacle, *distance, *safety_radius),
        AvoidError::NoSafePath { obstacle } => (3, *obstacle, 0.0, 0.0),
        AvoidError::SearchLimit { obstacle, limit } => (4, *obstacle, *limit as f64, 0.0),
        AvoidError::Timed(TimedError::StartInside {
            mover,
            distance,
            radius,
        }) => (5, *mover, *distance, *radius),
        AvoidError::Timed(TimedError::NoSafePath { mover, time }) => (6, *mover, *time, 0.0),
        AvoidError::TooManyObstacles { count, max } => (7, *count, *max as f64, 0.0),
        AvoidError::BadObstacle {
            index,
            field,
            value,
        } => {
            let code = BAD_FIELDS.iter().position(|f| f == field).unwrap_or(2);
            (8, *index, code as f64, *value)
        }
        AvoidError::Geom(_) => (9, 0, f64::NAN, 0.0),
        AvoidError::Enclosed { end, ring, turns } => {
            let at_goal = f64::from(u8::from(*end == "goal"));
            out.extend([
                10.0,
                0.0,
                at_goal,
                f64::from(u8::from(*turns)),
                ring.len() as f64,
            ]);
            out.extend(ring.iter().map(|&i| i as f64));
            return;
        }
        #[cfg(feature = "route")]
        AvoidError::WaypointInside {
            waypoint,
            obstacle,
            distance,
            safety_radius,
        } => {
            out.extend([11.0, *obstacle as f64, *distance, *safety_radius]);
            out.push(*waypoint as f64);
            return;
        }
        #[cfg(feature = "route")]
        AvoidError::Leg { leg, error } => {
            out.extend([12.0, *leg as f64, 0.0, 0.0]);
            push_error(out, error);
            return;
        }
    };
    out.extend([f64::from(code), index as f64, a, b]);
}

/// Reads a list [`encode`] wrote.
pub fn decode(list: &[f64]) -> Result<Decoded, WireError> {
    let mut r = Reader { list, at: 0 };
    read(&mut r).filter(|_| r.at == list.len()).ok_or(WireError)
}

fn read(r: &mut Reader<'_>) -> Option<Decoded> {
    if r.num()? != VERSION {
        return None;
    }
    let duration = r.num().filter(|d| d.is_finite() && *d >= 0.0)?;
    let n = r.count()?;
    let mut plans = Vec::with_capacity(n);
    for _ in 0..n {
        plans.push(match r.num()? {
            0.0 => Err(r.error()?),
            1.0 => Ok(r.avoidance()?),
            _ => return None,
        });
    }
    let n = r.count()?;
    let mut marks = Vec::with_capacity(n);
    for _ in 0..n {
        let [ux, uy, ox, oy, radius, flag] = r.take()?;
        marks.push(ApproachMark {
            uav: DVec2::new(ux, uy),
            other: DVec2::new(ox, oy),
            radius,
            caused_detour: flag != 0.0,
        });
    }
    Some(Decoded {
        plans,
        marks,
        duration,
    })
}

struct Reader<'a> {
    list: &'a [f64],
    at: usize,
}

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> Option<[f64; N]> {
        let out = self.list.get(self.at..self.at + N)?.try_into().ok()?;
        self.at += N;
        Some(out)
    }

    fn num(&mut self) -> Option<f64> {
        self.take::<1>().map(|[x]| x)
    }

    /// A count or index: a whole number no larger than the list (so a damaged count cannot
    /// ask for a huge allocation).
    fn count(&mut self) -> Option<usize> {
        self.num()
            .filter(|x| *x >= 0.0 && x.fract() == 0.0 && *x <= self.list.len() as f64)
            .map(|x| x as usize)
    }

    /// An obstacle, mover or step index: a whole number.
    fn index(x: f64) -> Option<usize> {
        (x >= 0.0 && x.fract() == 0.0 && x < 1e9).then_some(x as usize)
    }

    fn indices(&mut self) -> Option<Vec<usize>> {
        let n = self.count()?;
        (0..n).map(|_| self.num().and_then(Self::index)).collect()
    }

    fn path(&mut self) -> Option<Path> {
        let [x, y, heading] = self.take()?;
        let n = self.count()?;
        let mut segments = Vec::with_capacity(n);
        for _ in 0..n {
            segments.push(match self.num()? {
                0.0 => {
                    let [x0, y0, x1, y1] = self.take()?;
                    Segment::Line(Line {
                        start: DVec2::new(x0, y0),
                        end: DVec2::new(x1, y1),
                    })
                }
                1.0 => {
                    let [cx, cy, radius, sign, start_angle, sweep] = self.take()?;
                    Segment::Arc(Arc {
                        center: DVec2::new(cx, cy),
                        radius,
                        turn: if sign > 0.0 { Turn::Left } else { Turn::Right },
                        start_angle,
                        sweep,
                    })
                }
                _ => return None,
            });
        }
        Some(Path::new(Pose::new(DVec2::new(x, y), heading), segments))
    }

    fn avoidance(&mut self) -> Option<VehicleAvoidance> {
        let direct = self.path()?;
        let n = self.count()?;
        let mut hits = Vec::with_capacity(n);
        for _ in 0..n {
            let [obstacle, s_enter, s_exit] = self.take()?;
            hits.push(Hit {
                obstacle: Self::index(obstacle)?,
                s_enter,
                s_exit,
            });
        }
        let conflicts = self.indices()?;
        let n = self.count()?;
        let mut candidates = Vec::with_capacity(n);
        for _ in 0..n {
            let [right, min_clearance] = self.take()?;
            let side = if right != 0.0 {
                Side::Right
            } else {
                Side::Left
            };
            candidates.push(Candidate {
                side,
                rotation: side.rotation(),
                around: self.indices()?,
                path: self.path()?,
                min_clearance,
            });
        }
        let chosen = match self.num()? {
            0.0 => Ok(Chosen::Direct),
            1.0 => Ok(Chosen::Left),
            2.0 => Ok(Chosen::Right),
            3.0 => Err(self.error()?),
            _ => return None,
        };
        Some(VehicleAvoidance {
            direct,
            hits,
            conflicts,
            candidates,
            chosen,
            timed: None,
        })
    }

    fn error(&mut self) -> Option<AvoidError> {
        let [code, index, a, b] = self.take()?;
        let i = Self::index(index)?;
        Some(match code {
            1.0 => AvoidError::StartInside {
                obstacle: i,
                distance: a,
                safety_radius: b,
            },
            2.0 => AvoidError::GoalInside {
                obstacle: i,
                distance: a,
                safety_radius: b,
            },
            3.0 => AvoidError::NoSafePath { obstacle: i },
            4.0 => AvoidError::SearchLimit {
                obstacle: i,
                limit: Self::index(a)?,
            },
            5.0 => AvoidError::Timed(TimedError::StartInside {
                mover: i,
                distance: a,
                radius: b,
            }),
            6.0 => AvoidError::Timed(TimedError::NoSafePath { mover: i, time: a }),
            7.0 => AvoidError::TooManyObstacles {
                count: i,
                max: Self::index(a)?,
            },
            8.0 => AvoidError::BadObstacle {
                index: i,
                field: BAD_FIELDS.get(Self::index(a)?)?,
                value: b,
            },
            10.0 => AvoidError::Enclosed {
                end: if a != 0.0 { "goal" } else { "start" },
                ring: self.indices()?,
                turns: b != 0.0,
            },
            #[cfg(feature = "route")]
            11.0 => AvoidError::WaypointInside {
                obstacle: i,
                distance: a,
                safety_radius: b,
                waypoint: Self::index(self.num()?)?,
            },
            // One level: a leg's error is never a leg's (and the list cannot nest deeply).
            #[cfg(feature = "route")]
            12.0 if self.list.get(self.at) != Some(&12.0) => AvoidError::Leg {
                leg: i,
                error: Box::new(self.error()?),
            },
            9.0 => AvoidError::Geom(GeomError::NonFinite {
                name: "plan",
                part: "value",
                value: a,
            }),
            _ => return None,
        })
    }
}
