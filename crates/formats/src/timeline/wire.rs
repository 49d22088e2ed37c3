//! A [`Timeline`] as a flat list of numbers, for the page: the planning in time runs in its own
//! wasm, loaded when a scene needs it (the app's download budget has no room for it), and hands
//! its result to the app as a `Float64Array`. [`decode`] checks every count and code, so a
//! damaged list gives a [`WireError`], never a panic.
//!
//! Layout (version [`VERSION`]): `VERSION, duration, vehicles, vehicle…, marks, mark…`, where a
//! vehicle is `0, error` or `1, avoidance, flown` with `flown` `0`, or `1, speed, path` where
//! the team arrives together (the stretched path flown at that speed); an avoidance is `path, hits, (obstacle, s_enter,
//! s_exit)…, conflicts, obstacle…, candidates, (side, min_clearance, around, obstacle…, path)…,
//! chosen` with `chosen` 0 direct, 1 left, 2 right or 3 followed by an error; a path is `x, y,
//! heading, segments, segment…` with a segment `0, x0, y0, x1, y1` (line) or `1, cx, cy,
//! radius, σ, start_angle, sweep` (arc); a mark is `ux, uy, ox, oy, radius, caused_detour`.
//! An error is four numbers: a code, an index and two values (see `push_error`); a ring that
//! encloses an end (code 10) is followed by its count and its obstacles.

use glam::DVec2;
use thiserror::Error;

use super::ApproachMark;
use super::{Flown, Timeline};
use veer_core::avoid::{AvoidError, TimedError};
use veer_core::avoid::{Candidate, Chosen, Hit, Side, VehicleAvoidance};
use veer_core::geom::GeomError;
use veer_core::geom::{Pose, Turn};
use veer_core::path::{Arc, Line, Path, Segment};

/// The layout's version, its first number.
pub const VERSION: f64 = 2.0;

/// A list that is not a timeline of this version (damaged, cut short, or of another version).
#[derive(Clone, Copy, Debug, Error, PartialEq, Eq)]
#[error("the plan in time could not be read (a damaged list, or one of another version)")]
pub struct WireError;

/// What the app draws of a timeline.
#[derive(Clone, Debug, PartialEq)]
pub struct Decoded {
    /// Each vehicle's avoidance (without its `timed` part, which the app does not need).
    pub plans: Vec<Result<VehicleAvoidance, AvoidError>>,
    /// Each vehicle's stretched flight, where the team arrives together ([`Flown`]).
    pub flown: Vec<Option<Flown>>,
    /// The closest approaches to mark ([`super::Timeline::marks`]).
    pub marks: Vec<ApproachMark>,
    /// How long the timeline runs (s): the latest arrival.
    pub duration: f64,
}

/// `timeline` with `marks` (see [`Timeline::marks`]) as a list of numbers.
pub fn encode(timeline: &Timeline, marks: &[ApproachMark]) -> Vec<f64> {
    let mut out = vec![VERSION, timeline.duration, timeline.plans.len() as f64];
    for (plan, flight) in timeline.plans.iter().zip(&timeline.flights) {
        match plan {
            Err(e) => {
                out.push(0.0);
                push_error(&mut out, e);
            }
            Ok(a) => {
                out.push(1.0);
                push_avoidance(&mut out, a);
                match &flight.flown {
                    None => out.push(0.0),
                    Some(f) => {
                        out.extend([1.0, f.speed]);
                        push_path(&mut out, &f.path);
                    }
                }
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

/// The wire code of each kind of [`AvoidError`]: the one place they are numbered. [`Code::of`]
/// matches every variant (a new one does not compile without a code), and [`Reader::error`]
/// every code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
enum Code {
    StartInside = 1,
    GoalInside = 2,
    NoSafePath = 3,
    SearchLimit = 4,
    TimedStartInside = 5,
    TimedNoSafePath = 6,
    TooManyObstacles = 7,
    BadObstacle = 8,
    Geom = 9,
    Enclosed = 10,
    WaypointInside = 11,
    Leg = 12,
}

impl Code {
    /// Every code, in order.
    const ALL: [Code; 12] = [
        Code::StartInside,
        Code::GoalInside,
        Code::NoSafePath,
        Code::SearchLimit,
        Code::TimedStartInside,
        Code::TimedNoSafePath,
        Code::TooManyObstacles,
        Code::BadObstacle,
        Code::Geom,
        Code::Enclosed,
        Code::WaypointInside,
        Code::Leg,
    ];

    /// The code of `e`'s kind.
    fn of(e: &AvoidError) -> Code {
        match e {
            AvoidError::StartInside { .. } => Code::StartInside,
            AvoidError::GoalInside { .. } => Code::GoalInside,
            AvoidError::NoSafePath { .. } => Code::NoSafePath,
            AvoidError::SearchLimit { .. } => Code::SearchLimit,
            AvoidError::Timed(TimedError::StartInside { .. }) => Code::TimedStartInside,
            AvoidError::Timed(TimedError::NoSafePath { .. }) => Code::TimedNoSafePath,
            AvoidError::TooManyObstacles { .. } => Code::TooManyObstacles,
            AvoidError::BadObstacle { .. } => Code::BadObstacle,
            AvoidError::Geom(_) => Code::Geom,
            AvoidError::Enclosed { .. } => Code::Enclosed,
            AvoidError::WaypointInside { .. } => Code::WaypointInside,
            AvoidError::Leg { .. } => Code::Leg,
        }
    }

    /// The code written as `x`, if it is one.
    fn read(x: f64) -> Option<Code> {
        Code::ALL.into_iter().find(|&c| f64::from(c as u8) == x)
    }
}

/// An error as four numbers: a code, an index and two values. Geometric errors cannot come from
/// a valid scenario; one is carried as a non-finite value of the plan.
fn push_error(out: &mut Vec<f64>, e: &AvoidError) {
    let code = f64::from(Code::of(e) as u8);
    let (index, a, b) = match e {
        AvoidError::StartInside {
            obstacle,
            distance,
            safety_radius,
        } => (*obstacle, *distance, *safety_radius),
        AvoidError::GoalInside {
            obstacle,
            distance,
            safety_radius,
        } => (*obstacle, *distance, *safety_radius),
        AvoidError::NoSafePath { obstacle } => (*obstacle, 0.0, 0.0),
        AvoidError::SearchLimit { obstacle, limit } => (*obstacle, *limit as f64, 0.0),
        AvoidError::Timed(TimedError::StartInside {
            mover,
            distance,
            radius,
        }) => (*mover, *distance, *radius),
        AvoidError::Timed(TimedError::NoSafePath { mover, time }) => (*mover, *time, 0.0),
        AvoidError::TooManyObstacles { count, max } => (*count, *max as f64, 0.0),
        AvoidError::BadObstacle {
            index,
            field,
            value,
        } => {
            let field = BAD_FIELDS.iter().position(|f| f == field).unwrap_or(2);
            (*index, field as f64, *value)
        }
        AvoidError::Geom(_) => (0, f64::NAN, 0.0),
        AvoidError::Enclosed { end, ring, turns } => {
            let at_goal = f64::from(u8::from(*end == "goal"));
            out.extend([code, 0.0, at_goal, f64::from(u8::from(*turns))]);
            out.push(ring.len() as f64);
            out.extend(ring.iter().map(|&i| i as f64));
            return;
        }
        AvoidError::WaypointInside {
            waypoint,
            obstacle,
            distance,
            safety_radius,
        } => {
            out.extend([code, *obstacle as f64, *distance, *safety_radius]);
            out.push(*waypoint as f64);
            return;
        }
        AvoidError::Leg { leg, error } => {
            out.extend([code, *leg as f64, 0.0, 0.0]);
            push_error(out, error);
            return;
        }
    };
    out.extend([code, index as f64, a, b]);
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
    let mut flown = Vec::with_capacity(n);
    for _ in 0..n {
        match r.num()? {
            0.0 => {
                plans.push(Err(r.error()?));
                flown.push(None);
            }
            1.0 => {
                plans.push(Ok(r.avoidance()?));
                flown.push(match r.num()? {
                    0.0 => None,
                    1.0 => {
                        let speed = r.num().filter(|v| v.is_finite() && *v > 0.0)?;
                        Some(Flown {
                            speed,
                            path: r.path()?,
                        })
                    }
                    _ => return None,
                });
            }
            _ => return None,
        }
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
        flown,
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
        Some(match Code::read(code)? {
            Code::StartInside => AvoidError::StartInside {
                obstacle: i,
                distance: a,
                safety_radius: b,
            },
            Code::GoalInside => AvoidError::GoalInside {
                obstacle: i,
                distance: a,
                safety_radius: b,
            },
            Code::NoSafePath => AvoidError::NoSafePath { obstacle: i },
            Code::SearchLimit => AvoidError::SearchLimit {
                obstacle: i,
                limit: Self::index(a)?,
            },
            Code::TimedStartInside => AvoidError::Timed(TimedError::StartInside {
                mover: i,
                distance: a,
                radius: b,
            }),
            Code::TimedNoSafePath => {
                AvoidError::Timed(TimedError::NoSafePath { mover: i, time: a })
            }
            Code::TooManyObstacles => AvoidError::TooManyObstacles {
                count: i,
                max: Self::index(a)?,
            },
            Code::BadObstacle => AvoidError::BadObstacle {
                index: i,
                field: BAD_FIELDS.get(Self::index(a)?)?,
                value: b,
            },
            Code::Enclosed => AvoidError::Enclosed {
                end: if a != 0.0 { "goal" } else { "start" },
                ring: self.indices()?,
                turns: b != 0.0,
            },
            Code::WaypointInside => AvoidError::WaypointInside {
                obstacle: i,
                distance: a,
                safety_radius: b,
                waypoint: Self::index(self.num()?)?,
            },
            // One level: a leg's error is never a leg's (and the list cannot nest deeply).
            Code::Leg if self.list.get(self.at) != Some(&code) => AvoidError::Leg {
                leg: i,
                error: Box::new(self.error()?),
            },
            Code::Geom => AvoidError::Geom(GeomError::NonFinite {
                name: "plan",
                part: "value",
                value: a,
            }),
            Code::Leg => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One error of each kind, as the planner reports them.
    fn samples() -> Vec<AvoidError> {
        let mut v = vec![
            AvoidError::StartInside {
                obstacle: 2,
                distance: 3.5,
                safety_radius: 10.0,
            },
            AvoidError::GoalInside {
                obstacle: 0,
                distance: 0.25,
                safety_radius: 7.0,
            },
            AvoidError::NoSafePath { obstacle: 4 },
            AvoidError::SearchLimit {
                obstacle: 1,
                limit: 5000,
            },
            AvoidError::Timed(TimedError::StartInside {
                mover: 3,
                distance: 1.5,
                radius: 40.0,
            }),
            AvoidError::Timed(TimedError::NoSafePath {
                mover: 1,
                time: 12.5,
            }),
            AvoidError::TooManyObstacles {
                count: 3000,
                max: 2000,
            },
            AvoidError::BadObstacle {
                index: 5,
                field: "safety radius",
                value: -1.0,
            },
            AvoidError::Geom(GeomError::NonFinite {
                name: "plan",
                part: "value",
                value: f64::INFINITY,
            }),
            AvoidError::Enclosed {
                end: "goal",
                ring: vec![3, 1, 4],
                turns: true,
            },
        ];
        v.extend([
            AvoidError::WaypointInside {
                waypoint: 2,
                obstacle: 6,
                distance: 4.0,
                safety_radius: 9.0,
            },
            AvoidError::Leg {
                leg: 1,
                error: Box::new(AvoidError::NoSafePath { obstacle: 0 }),
            },
        ]);
        v
    }

    #[test]
    fn every_code_is_read_back_as_itself_and_numbered_once() {
        for (k, c) in Code::ALL.into_iter().enumerate() {
            assert_eq!(c as u8, k as u8 + 1, "codes run 1, 2, … in ALL's order");
            assert_eq!(Code::read(f64::from(c as u8)), Some(c));
        }
        assert_eq!(Code::read(0.0), None);
        assert_eq!(Code::read(13.0), None);
        assert_eq!(Code::read(1.5), None);
    }

    #[test]
    fn every_kind_of_error_round_trips() {
        let samples = samples();
        let mut seen: Vec<Code> = samples.iter().map(Code::of).collect();
        seen.dedup();
        assert_eq!(seen, Code::ALL, "a sample of every code");
        for e in &samples {
            let mut list = Vec::new();
            push_error(&mut list, e);
            let mut r = Reader { list: &list, at: 0 };
            let back = r.error();
            if let AvoidError::Geom(_) = e {
                // Carried as a non-finite value of the plan, not in its own words.
                assert!(matches!(back, Some(AvoidError::Geom(_))), "{back:?}");
            } else {
                assert_eq!(back.as_ref(), Some(e), "{list:?}");
            }
            assert_eq!(r.at, list.len(), "{e:?} read whole");
            // Cut short anywhere, it is refused.
            for n in 0..list.len() {
                let mut r = Reader {
                    list: &list[..n],
                    at: 0,
                };
                assert_eq!(r.error(), None, "{e:?} cut to {n}");
            }
        }
    }
}
