//! Simultaneous arrival (Tsourdos, White & Shanmugavel 2011, ch. 5, "coordinated arrival"):
//! the timed vehicles reach their goals at the same time T, on flyable paths that are safe from
//! the obstacles and from each other.
//!
//! 1. Each vehicle's shortest safe path at its top speed ([`crate::fleet`], in priority
//!    order) gives its earliest arrival; T is the latest of these, or the time asked for
//!    (refused if a vehicle cannot make it).
//! 2. Each vehicle then flies a path of length v·T for a speed v in its range, simplest
//!    first: the path as it is at v = L / T ([`Method::Speed`]); else, at the least speed, a
//!    Dubins leg of the path replaced by the Dubins path of the same word at a larger turn
//!    radius r ([`Method::Radius`]: the book's stretch, length(r) continuous within one word,
//!    r found by bracketing and bisection to the length); else k whole loiter turns of radius
//!    r ≥ ρ on a start turn circle, 2πrk = the length to add exactly ([`Method::Loiter`]);
//!    else a detour round a waypoint beside one of its lines ([`Method::Waypoint`], the offset
//!    found as the radius is: a straight path does not grow with the radius, and a loiter turn
//!    may be longer than the difference).
//! 3. Every stretched path is checked as any path in time: outside every static safety circle,
//!    outside the moving ones at every instant, and `separation` from the stretched flights of
//!    the vehicles before it; where a stretch conflicts the next one is tried, and where all
//!    do, the vehicle is planned again at its top speed round those flights and stretched
//!    once more. Else the vehicle's error says why each method failed.

use std::f64::consts::TAU;

use thiserror::Error;

use crate::avoid::dynamic::loiter_circles;
use crate::avoid::traffic::{Traffic, Who};
use crate::avoid::{AvoidError, Planner};
use crate::dubins::{self, DubinsPath, Word};
use crate::fleet::{self, Airspace, Fleet, FleetObstacle, FleetVehicle};
use crate::geom::{Pose, Turn};
use crate::path::{Path, Segment};

/// The most whole loiter turns of one stretch: beyond, the turns grow in radius instead.
pub const MAX_LOITER_TURNS: usize = 100;
/// The largest turn radius [`Method::Radius`] tries, in turn radii ρ.
pub const MAX_RADIUS_GROWTH: f64 = 1024.0;
/// Grid steps per doubling of the radius in [`grow_radius`]'s scan for a bracket.
const STEPS_PER_DOUBLING: f64 = 16.0;
/// Bisection steps of [`grow_radius`] (far more than the 52 that f64 needs on a bracket
/// within a factor 2^(1/16)).
const BISECTIONS: usize = 200;

/// One vehicle of the team.
#[derive(Clone, Debug, PartialEq)]
pub struct TeamVehicle {
    /// Start, goal and turn radius; `speed` is ignored (the range decides).
    pub vehicle: FleetVehicle,
    /// The least speed (m/s), > 0.
    pub min_speed: f64,
    /// The greatest speed (m/s), ≥ `min_speed`: its earliest arrival is at this speed.
    pub max_speed: f64,
}

/// How a path was made to last exactly T.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The path unchanged, flown at L / T.
    Speed,
    /// A Dubins leg flown at a larger turn radius.
    Radius,
    /// Whole loiter turns at the start.
    Loiter,
    /// A detour round a waypoint beside a line of the path.
    Waypoint,
}

impl Method {
    /// As written in the plan JSON.
    pub fn name(self) -> &'static str {
        match self {
            Method::Speed => "speed",
            Method::Radius => "radius",
            Method::Loiter => "loiter",
            Method::Waypoint => "waypoint",
        }
    }
}

/// A vehicle's path stretched to arrive at T.
#[derive(Clone, Debug, PartialEq)]
pub struct Stretch {
    /// How.
    pub method: Method,
    /// The length of the path before the stretch (m): its shortest safe path.
    pub unstretched_length: f64,
    /// The speed flown (m/s): `path.length() / T`.
    pub speed: f64,
    /// [`Method::Radius`]: the radius of the replaced leg's arcs; [`Method::Loiter`]: of the
    /// loiter turns; [`Method::Waypoint`]: of the detour's turns (ρ).
    pub radius: Option<f64>,
    /// [`Method::Loiter`]: the whole turns flown.
    pub turns: Option<usize>,
    /// [`Method::Loiter`]: the direction of the turns; [`Method::Waypoint`]: the side of the
    /// line the waypoint is on.
    pub turn: Option<Turn>,
    /// [`Method::Waypoint`]: where the detour passes, beside the line's midpoint with its
    /// heading.
    pub waypoint: Option<glam::DVec2>,
    /// [`Method::Radius`]: the segments of the unstretched path replaced, `first..end`, and
    /// the radii bracketing the solution within which the leg's word is unchanged and its
    /// length continuous.
    pub leg: Option<Leg>,
    /// The path flown.
    pub path: Path,
    /// Whether the unstretched path was planned again round the stretched flights before it
    /// (its first plan could not be stretched safely).
    pub replanned: bool,
    /// Where `path` passes the route's waypoints: the index of the segment after each (a
    /// stretch never replaces segments across one).
    pub stops: Vec<usize>,
}

/// The leg of a [`Method::Radius`] stretch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leg {
    /// The first segment replaced.
    pub first: usize,
    /// One past the last segment replaced.
    pub end: usize,
    /// The Dubins word of the leg.
    pub word: Word,
    /// Radii `[lo, hi]` between which the leg's length crosses the length wanted.
    pub bracket: [f64; 2],
}

/// The team planned to arrive together.
#[derive(Clone, Debug, PartialEq)]
pub struct Together {
    /// The arrival time T (s).
    pub time: f64,
    /// The time asked for, if any.
    pub requested: Option<f64>,
    /// The vehicle whose earliest arrival sets T (the latest of them; `None` without
    /// vehicles).
    pub latest: Option<usize>,
    /// Each vehicle's earliest arrival (s), at its top speed.
    pub earliest: Vec<f64>,
    /// Each vehicle's plan (of its unstretched path), with the closest approaches and
    /// residual conflicts of the stretched flights.
    pub fleet: Fleet,
    /// Each vehicle's stretch.
    pub stretches: Vec<Stretch>,
}

/// Why one way of stretching a path failed.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum Refusal {
    /// The path flown in T needs a speed below the range.
    #[error("flying the path in T needs {speed} m/s, below the least speed {min} m/s")]
    TooSlow {
        /// L / T (m/s).
        speed: f64,
        /// The least speed (m/s).
        min: f64,
    },
    /// No radius up to [`MAX_RADIUS_GROWTH`]·ρ gives the length on any leg.
    #[error("no turn radius up to {max_radius} m gives a leg of the length wanted")]
    NoRadius {
        /// The largest radius tried (m).
        max_radius: f64,
    },
    /// One loiter turn adds more than the speed range has room for.
    #[error("one loiter turn adds {turn_length} m, more than the {room} m the speed range leaves")]
    LoiterTooLong {
        /// 2πρ (m).
        turn_length: f64,
        /// max speed · T − L (m).
        room: f64,
    },
    /// No waypoint beside a line of the path gives the length.
    #[error("no waypoint beside a line of the path gives the length wanted")]
    NoDetour,
    /// The stretched path enters a static safety circle.
    #[error("the stretched path enters the safety circle of obstacle #{obstacle}")]
    Obstacle {
        /// The obstacle's input index.
        obstacle: usize,
    },
    /// The stretched flight meets a mover.
    #[error("the stretched flight meets {who:?} at t = {time} s")]
    Meets {
        /// The moving obstacle or earlier vehicle.
        who: Who,
        /// When it first comes inside its radius (s).
        time: f64,
    },
}

/// One stretch tried and refused.
#[derive(Clone, Debug, PartialEq)]
pub struct Attempt {
    /// The method.
    pub method: Method,
    /// Why it failed.
    pub refusal: Refusal,
}

/// Why the team cannot arrive together. Vehicles and obstacles are input indices;
/// [`ArrivalError::describe`] names them.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ArrivalError {
    /// The obstacles cannot be planned with.
    #[error(transparent)]
    Avoid(#[from] AvoidError),
    /// A vehicle has no path at all.
    #[error("vehicle #{vehicle} has no path, so the vehicles cannot arrive together: {error}")]
    NoPath {
        /// The vehicle.
        vehicle: usize,
        /// Why (obstacles by input index).
        error: AvoidError,
    },
    /// The time asked for is earlier than a vehicle can arrive.
    #[error(
        "vehicle #{vehicle} cannot arrive by {requested} s: its shortest safe path ({length} m) \
         at its top speed {speed} m/s arrives at {earliest} s at the earliest"
    )]
    TooEarly {
        /// The vehicle.
        vehicle: usize,
        /// The time asked for (s).
        requested: f64,
        /// Its earliest arrival (s).
        earliest: f64,
        /// The length of its shortest safe path (m).
        length: f64,
        /// Its top speed (m/s).
        speed: f64,
    },
    /// No stretch of a vehicle's path is safe.
    #[error("vehicle #{vehicle} cannot arrive at {time} s: {}", list(.attempts, |w| format!("{w:?}")))]
    NoStretch {
        /// The vehicle.
        vehicle: usize,
        /// T (s).
        time: f64,
        /// Each stretch tried, in order.
        attempts: Vec<Attempt>,
    },
}

/// The attempts in words, the first of each method, with `who` naming movers.
fn list(attempts: &[Attempt], who: impl Fn(Who) -> String) -> String {
    let mut parts = Vec::new();
    for m in [
        Method::Speed,
        Method::Radius,
        Method::Loiter,
        Method::Waypoint,
    ] {
        let of: Vec<&Attempt> = attempts.iter().filter(|a| a.method == m).collect();
        let Some(first) = of.first() else { continue };
        let why = match &first.refusal {
            Refusal::Obstacle { obstacle } => format!(
                "the stretched path enters the safety circle of {}",
                who(Who::Obstacle(*obstacle))
            ),
            Refusal::Meets { who: w, time } => match w {
                Who::Obstacle(_) => {
                    format!("the stretched flight meets {} at t = {time} s", who(*w))
                }
                Who::Vehicle(_) => format!(
                    "the stretched flight comes within min_separation of {} at t = {time} s",
                    who(*w)
                ),
            },
            r => r.to_string(),
        };
        let more = match of.len() {
            1 => String::new(),
            n => format!(" (and {} more tried)", n - 1),
        };
        parts.push(format!("{}: {why}{more}", m.name()));
    }
    parts.join("; ")
}

impl ArrivalError {
    /// The message with vehicles named by `vehicle` and obstacles by `obstacle` (input
    /// indices).
    pub fn describe(
        &self,
        vehicle: impl Fn(usize) -> String,
        obstacle: impl Fn(usize) -> String,
    ) -> String {
        let who = |w: Who| match w {
            Who::Obstacle(j) => format!("obstacle {}", obstacle(j)),
            Who::Vehicle(i) => format!("vehicle {}", vehicle(i)),
        };
        match self {
            ArrivalError::Avoid(e) => e.describe(&obstacle),
            ArrivalError::NoPath { vehicle: i, error } => format!(
                "vehicle {} has no path, so the vehicles cannot arrive together: {}",
                vehicle(*i),
                error.describe(&obstacle)
            ),
            ArrivalError::TooEarly {
                vehicle: i,
                requested,
                earliest,
                length,
                speed,
            } => format!(
                "vehicle {} cannot arrive by {requested} s: its shortest safe path ({length} m) at \
                 its top speed {speed} m/s arrives at {earliest} s at the earliest",
                vehicle(*i)
            ),
            ArrivalError::NoStretch {
                vehicle: i,
                time,
                attempts,
            } => format!(
                "vehicle {} cannot arrive at {time} s: no stretch of its path is safe: {}",
                vehicle(*i),
                list(attempts, who)
            ),
        }
    }
}

/// Relative slack for comparing speeds and times computed two ways (rounding only).
const SLACK: f64 = 1e-12;

/// The tolerance (m) to which a stretched length hits its target: 10⁻⁹ m, or a few units in
/// the last place of a longer length.
pub fn length_tolerance(target: f64) -> f64 {
    1e-9_f64.max(8.0 * f64::EPSILON * target)
}

/// Plans `team` round `obstacles` to arrive together (see the module docs), the vehicles
/// `separation` apart, at `requested` if given (> 0) else as early as all can.
pub fn plan_together(
    obstacles: &[FleetObstacle],
    team: &[TeamVehicle],
    separation: f64,
    requested: Option<f64>,
) -> Result<Together, ArrivalError> {
    // 1. Earliest arrivals: each shortest safe path at its top speed.
    let fastest: Vec<FleetVehicle> = team
        .iter()
        .map(|t| FleetVehicle {
            speed: Some(t.max_speed),
            ..t.vehicle.clone()
        })
        .collect();
    let first = fleet::plan_fleet(obstacles, &fastest, separation)?;
    let mut earliest = Vec::with_capacity(team.len());
    for (i, e) in first.vehicles.iter().enumerate() {
        let Some(path) = e.path() else {
            let error = match e.input_indexed(&first.static_index) {
                Ok(a) => a.chosen.err(),
                Err(err) => Some(err),
            };
            // A vehicle without a path has an error, in `avoidance` or in `chosen`.
            let error = error.unwrap_or(AvoidError::NoSafePath { obstacle: 0 });
            return Err(ArrivalError::NoPath { vehicle: i, error });
        };
        earliest.push(path.length() / team[i].max_speed);
    }
    let latest = (0..team.len()).reduce(|a, b| if earliest[b] > earliest[a] { b } else { a });
    let time = match requested {
        Some(t) => {
            if let Some(i) = (0..team.len()).find(|&i| t < earliest[i]) {
                return Err(ArrivalError::TooEarly {
                    vehicle: i,
                    requested: t,
                    earliest: earliest[i],
                    length: earliest[i] * team[i].max_speed,
                    speed: team[i].max_speed,
                });
            }
            t
        }
        None => latest.map_or(0.0, |i| earliest[i]),
    };
    // 2–3. Stretch each, in priority order, round the stretched flights before it.
    let air = Airspace::new(obstacles)?;
    let mut planner = Planner::new();
    let mut entries = first.vehicles.clone();
    let mut stretches: Vec<Stretch> = Vec::with_capacity(team.len());
    for (k, t) in team.iter().enumerate() {
        let mut traffic = air.movers.clone();
        let mut movers = air.movers_who.clone();
        if separation > 0.0 {
            for (i, s) in stretches.iter().enumerate() {
                traffic.add_flight(Who::Vehicle(i), &s.path, s.speed, separation);
                movers.push(Who::Vehicle(i));
            }
        }
        let check = Check {
            air: &air,
            traffic: &traffic,
            movers: &movers,
            tol: air
                .fixed
                .tolerance(&t.vehicle.start, &t.vehicle.goal, t.vehicle.rho),
        };
        let path = entries[k]
            .path()
            .cloned()
            .unwrap_or_else(|| Path::new(t.vehicle.start, Vec::new()));
        let mut attempts = Vec::new();
        let stops: Vec<usize> = entries[k].stops.iter().map(|s| s.segment).collect();
        let mut found = stretch(&path, &stops, t, time, &check, &mut attempts);
        if found.is_none() && movers.len() > air.movers_who.len() {
            // Planned again round the stretched flights (its first plan was round the
            // earlier vehicles' unstretched flights), at the top speed.
            let (again, again_stops) =
                t.vehicle
                    .plan_timed(&mut planner, &air.fixed, &traffic, t.max_speed);
            if let Ok(a) = again {
                if let Some(p) = a
                    .chosen_path()
                    .filter(|p| p.length() <= t.max_speed * time * (1.0 + SLACK))
                {
                    let p = p.clone();
                    let stops: Vec<usize> = again_stops.iter().map(|s| s.segment).collect();
                    found = stretch(&p, &stops, t, time, &check, &mut attempts).map(|mut s| {
                        s.replanned = true;
                        s
                    });
                    if found.is_some() {
                        entries[k].avoidance = Ok(a);
                        entries[k].movers = movers.clone();
                        entries[k].ignores_vehicles = false;
                        entries[k].stops = again_stops;
                    }
                }
            }
        }
        match found {
            Some(s) => stretches.push(s),
            None => {
                return Err(ArrivalError::NoStretch {
                    vehicle: k,
                    time,
                    attempts,
                })
            }
        }
    }
    let flights: Vec<Option<(&Path, f64)>> =
        stretches.iter().map(|s| Some((&s.path, s.speed))).collect();
    let rhos: Vec<f64> = team.iter().map(|t| t.vehicle.rho).collect();
    for (e, (list, residual)) in entries
        .iter_mut()
        .zip(fleet::approaches(obstacles, &flights, &rhos, separation))
    {
        e.approaches = list;
        e.residual = residual;
    }
    Ok(Together {
        time,
        requested,
        latest,
        earliest,
        fleet: Fleet {
            vehicles: entries,
            static_index: first.static_index,
        },
        stretches,
    })
}

/// What a stretched flight is checked against.
struct Check<'a> {
    air: &'a Airspace,
    traffic: &'a Traffic,
    movers: &'a [Who],
    tol: f64,
}

impl Check<'_> {
    /// Whether `path` flown at `speed` from t = 0 stays outside every static safety circle and
    /// every mover's radius at every instant; the first conflict otherwise.
    fn clear(&self, path: &Path, speed: f64) -> Result<(), Refusal> {
        if let Some(h) = self.air.fixed.hits(path, self.tol).first() {
            return Err(Refusal::Obstacle {
                obstacle: self.air.static_index[h.obstacle],
            });
        }
        match self.traffic.path_first_hit(path, speed, self.tol) {
            Some(h) => Err(Refusal::Meets {
                who: self.movers[h.mover],
                time: h.time,
            }),
            None => Ok(()),
        }
    }
}

/// The simplest safe stretch of `path` to last `time` for `t` (speed, radius, loiter), the
/// refused ones added to `attempts`; `stops` are the segment indices after the route's
/// waypoints, which a stretch keeps.
fn stretch(
    path: &Path,
    stops: &[usize],
    t: &TeamVehicle,
    time: f64,
    check: &Check,
    attempts: &mut Vec<Attempt>,
) -> Option<Stretch> {
    let length = path.length();
    let rho = t.vehicle.rho;
    let base = Stretch {
        method: Method::Speed,
        unstretched_length: length,
        speed: length / time,
        radius: None,
        turns: None,
        turn: None,
        waypoint: None,
        leg: None,
        path: path.clone(),
        replanned: false,
        stops: stops.to_vec(),
    };
    let mut refused = |method, refusal| attempts.push(Attempt { method, refusal });
    let slowest = t.min_speed * time;
    if length >= slowest * (1.0 - SLACK) {
        match check.clear(path, base.speed) {
            Ok(()) => return Some(base),
            Err(r) => refused(Method::Speed, r),
        }
    } else {
        refused(
            Method::Speed,
            Refusal::TooSlow {
                speed: length / time,
                min: t.min_speed,
            },
        );
    }
    // Stretch to the least speed: the least length added. Where the path is long enough
    // but unsafe, a longer leg at r ≥ ρ is not found by the radius (nothing to add): only
    // the loiter turns (flown faster) move its timing.
    let target = slowest.max(length);
    let grows = target - length > length_tolerance(target);
    let mut any_leg = false;
    let within = |&(first, end): &(usize, usize)| !stops.iter().any(|&b| first < b && b < end);
    for (first, end) in legs(path.segments().len())
        .into_iter()
        .filter(|_| grows)
        .filter(within)
    {
        let segs = path.segments();
        let from = pose_before(path, first);
        let to = pose_before(path, end);
        let rest: f64 = segs[..first]
            .iter()
            .chain(&segs[end..])
            .map(Segment::length)
            .sum();
        let Some((leg_path, leg)) = grow_radius(from, to, rho, target - rest) else {
            continue;
        };
        any_leg = true;
        let mut segments: Vec<Segment> = segs[..first].to_vec();
        segments.extend(leg_path.segments());
        segments.extend_from_slice(&segs[end..]);
        let stretched = Path::new(path.start(), segments);
        let speed = stretched.length() / time;
        match check.clear(&stretched, speed) {
            Ok(()) => {
                // The leg's three segments replace `end − first`.
                let stops = shifted(stops, end, 3 + first, end);
                return Some(Stretch {
                    method: Method::Radius,
                    speed,
                    radius: Some(leg_path.radius()),
                    leg: Some(Leg { first, end, ..leg }),
                    path: stretched,
                    stops,
                    ..base
                });
            }
            Err(r) => refused(Method::Radius, r),
        }
    }
    if grows && !any_leg {
        refused(
            Method::Radius,
            Refusal::NoRadius {
                max_radius: MAX_RADIUS_GROWTH * rho,
            },
        );
    }
    let room = t.max_speed * time - length;
    match loiter_turns(target - length, room, rho) {
        None => refused(
            Method::Loiter,
            Refusal::LoiterTooLong {
                turn_length: TAU * rho,
                room,
            },
        ),
        Some((turns, radius)) => {
            // The side the path turns to first, then the other.
            let first_turn = path.segments().iter().find_map(|s| match s {
                Segment::Arc(a) if a.sweep > 0.0 => Some(a.turn),
                _ => None,
            });
            let sides = match first_turn {
                Some(Turn::Right) => [Turn::Right, Turn::Left],
                _ => [Turn::Left, Turn::Right],
            };
            for turn in sides {
                let mut segments = loiter_circles(path.start(), radius, turn, turns);
                segments.extend_from_slice(path.segments());
                let stretched = Path::new(path.start(), segments);
                let speed = stretched.length() / time;
                match check.clear(&stretched, speed) {
                    Ok(()) => {
                        return Some(Stretch {
                            method: Method::Loiter,
                            speed,
                            radius: Some(radius),
                            turns: Some(turns),
                            turn: Some(turn),
                            path: stretched,
                            stops: shifted(stops, 0, 2 * turns, 0),
                            ..base
                        });
                    }
                    Err(r) => refused(Method::Loiter, r),
                }
            }
        }
    }
    if !grows {
        return None;
    }
    // A waypoint beside one of the path's lines, the longest first, left then right.
    let segs = path.segments();
    let mut lines: Vec<(usize, f64)> = segs
        .iter()
        .enumerate()
        .filter(|(_, s)| matches!(s, Segment::Line(_)) && s.length() > 0.0)
        .map(|(i, s)| (i, s.length()))
        .collect();
    lines.sort_by(|a, b| b.1.total_cmp(&a.1));
    let mut any_detour = false;
    for (i, ell) in lines {
        for side in [Turn::Left, Turn::Right] {
            let Some((legs, w)) =
                detour(pose_before(path, i), ell, rho, side, ell + target - length)
            else {
                continue;
            };
            any_detour = true;
            let mut segments: Vec<Segment> = segs[..i].to_vec();
            segments.extend(legs[0].segments());
            segments.extend(legs[1].segments());
            segments.extend_from_slice(&segs[i + 1..]);
            let stretched = Path::new(path.start(), segments);
            let speed = stretched.length() / time;
            match check.clear(&stretched, speed) {
                Ok(()) => {
                    // Two Dubins legs (six segments) replace line `i`.
                    return Some(Stretch {
                        method: Method::Waypoint,
                        speed,
                        radius: Some(rho),
                        turn: Some(side),
                        waypoint: Some(w.position),
                        path: stretched,
                        stops: shifted(stops, i + 1, i + 6, i + 1),
                        ..base
                    });
                }
                Err(r) => refused(Method::Waypoint, r),
            }
        }
    }
    if !any_detour {
        refused(Method::Waypoint, Refusal::NoDetour);
    }
    None
}

/// `stops` after segments up to `from` were replaced: a stop at `from` or later moves by
/// `to − was` (`was` the old index where the new segments end at `to`).
fn shifted(stops: &[usize], from: usize, to: usize, was: usize) -> Vec<usize> {
    stops
        .iter()
        .map(|&b| if b >= from { b + to - was } else { b })
        .collect()
}

/// The legs `first..end` of a path of `n` segments that [`Method::Radius`] may replace,
/// simplest result first: the whole path, then ever shorter prefixes and suffixes (at least
/// two segments each), a prefix before the suffix of the same size.
fn legs(n: usize) -> Vec<(usize, usize)> {
    let mut out = vec![(0, n)];
    for m in (2..n).rev() {
        out.push((0, m));
        out.push((n - m, n));
    }
    out
}

/// The pose where segment `i` of `path` starts (the end pose for `i` = the segment count).
fn pose_before(path: &Path, i: usize) -> Pose {
    Path::new(path.start(), path.segments()[..i].to_vec()).end_pose()
}

/// A Dubins path from `from` to `to` at the least radius r ≥ ρ (up to
/// [`MAX_RADIUS_GROWTH`]·ρ) where the length of its word rises through `want`, to
/// [`length_tolerance`]; with the word and the bracketing radii. The word of the shortest path
/// at ρ is tried first, then the others, shortest at ρ first. `None` where no word gives
/// `want` (e.g. a straight path, whose length does not grow with the radius, and whose other
/// words are already longer).
///
/// The length of one word is continuous in r while the word exists and none of its turns
/// wraps through 0 ≡ 2π; the scan steps r by 2^(1/16) and bisects each step across which the
/// length rises through `want`, accepting a root only where the length meets `want` (a jump
/// is not a root).
pub fn grow_radius(from: Pose, to: Pose, rho: f64, want: f64) -> Option<(DubinsPath, Leg)> {
    if !(want.is_finite() && want >= 0.0) {
        return None;
    }
    let at_rho = dubins::Dubins::new(from, to, rho).ok()?;
    let shortest = at_rho.shortest().word();
    let mut words: Vec<(f64, Word)> = at_rho
        .all()
        .iter()
        .flatten()
        .map(|p| (p.length(), p.word()))
        .collect();
    words.sort_by(|a, b| {
        (a.1 != shortest)
            .cmp(&(b.1 != shortest))
            .then(a.0.total_cmp(&b.0))
    });
    words
        .into_iter()
        .find_map(|(_, word)| grow_word(from, to, rho, want, word))
}

/// [`grow_radius`] for one word.
fn grow_word(from: Pose, to: Pose, rho: f64, want: f64, word: Word) -> Option<(DubinsPath, Leg)> {
    let len = |r: f64| {
        let p = dubins::word(from, to, r, word).ok().flatten()?;
        Some((p.length(), p))
    };
    let step = 2f64.powf(1.0 / STEPS_PER_DOUBLING);
    let steps = (MAX_RADIUS_GROWTH.log2() * STEPS_PER_DOUBLING).round() as i32;
    let grid = (0..=steps).map(|i| rho * step.powi(i));
    let (bracket, p) = solve(&len, grid, want)?;
    let leg = Leg {
        first: 0,
        end: 0,
        word,
        bracket,
    };
    Some((p, leg))
}

/// The first root of `f(x).0 = want` along `grid` (increasing x): the first step across which
/// the value rises through `want`, bisected to the resolution of f64, accepted where the value
/// meets `want` to [`length_tolerance`] (a jump is not a root); with the step's ends.
fn solve<P: Copy>(
    f: &impl Fn(f64) -> Option<(f64, P)>,
    mut grid: impl Iterator<Item = f64>,
    want: f64,
) -> Option<([f64; 2], P)> {
    let tol = length_tolerance(want);
    let mut lo = grid.next()?;
    let mut lo_val = f(lo);
    for hi in grid {
        let hi_val = f(hi);
        if let (Some(a), Some(b)) = (lo_val, hi_val) {
            if a.0 <= want && want <= b.0 {
                if let Some(p) = bisect(f, (lo, a), (hi, b), want, tol) {
                    return Some(([lo, hi], p));
                }
            }
        }
        lo = hi;
        lo_val = hi_val;
    }
    None
}

/// Bisection of `f(x).0 − want` on `[a, b]` (≤ 0 at a, ≥ 0 at b): the payload whose value is
/// nearest `want`, if within `tol`.
fn bisect<P: Copy>(
    f: &impl Fn(f64) -> Option<(f64, P)>,
    (mut a, mut fa): (f64, (f64, P)),
    (mut b, mut fb): (f64, (f64, P)),
    want: f64,
    tol: f64,
) -> Option<P> {
    for _ in 0..BISECTIONS {
        let m = 0.5 * (a + b);
        if !(m > a && m < b) {
            break;
        }
        let fm = f(m)?;
        if fm.0 <= want {
            (a, fa) = (m, fm);
        } else {
            (b, fb) = (m, fm);
        }
    }
    let best = if want - fa.0 <= fb.0 - want { fa } else { fb };
    ((best.0 - want).abs() <= tol).then_some(best.1)
}

/// Grid steps of [`detour`]'s scan of the waypoint's offset.
const OFFSET_STEPS: usize = 128;

/// A detour round a waypoint replacing line `line` (from pose `a`, of length ℓ) so that it
/// is `want` long: the waypoint W beside the line's midpoint at offset h to the `side`, with
/// the line's heading, flown to and from by S-shaped Dubins paths at ρ (LSR then RSL to the
/// left, RSL then LSR to the right), whose length grows from ℓ at h = 0; h found as in
/// [`grow_radius`] on a grid of ℓ/128 up to ℓ. The two legs and W.
pub fn detour(
    a: Pose,
    length: f64,
    rho: f64,
    side: Turn,
    want: f64,
) -> Option<([DubinsPath; 2], Pose)> {
    let (w1, w2) = match side {
        Turn::Left => (Word::Lsr, Word::Rsl),
        Turn::Right => (Word::Rsl, Word::Lsr),
    };
    let b = Pose::new(a.position + length * a.direction(), a.heading);
    let mid = a.position + 0.5 * length * a.direction();
    let at = |h: f64| Pose::new(mid + side.sign() * h * a.left(), a.heading);
    let len = |h: f64| {
        let w = at(h);
        let p = dubins::word(a, w, rho, w1).ok().flatten()?;
        let q = dubins::word(w, b, rho, w2).ok().flatten()?;
        Some((p.length() + q.length(), [p, q]))
    };
    let grid = (0..=OFFSET_STEPS).map(|k| length * k as f64 / OFFSET_STEPS as f64);
    let (_, legs) = solve(&len, grid, want)?;
    // The waypoint is where the legs meet.
    Some((legs, legs[0].end_pose()))
}

/// Loiter turns adding `add` m (≥ 0) of path within `room` m (what the top speed allows):
/// k = ⌊add / 2πρ⌋ whole turns (at most [`MAX_LOITER_TURNS`]) of radius r = add / 2πk ≥ ρ,
/// exact; for `add` < 2πρ one turn of radius ρ if `room` takes it (flown faster). `None`
/// where it does not.
pub fn loiter_turns(add: f64, room: f64, rho: f64) -> Option<(usize, f64)> {
    let turn = TAU * rho;
    let k = (add / turn).floor();
    if k >= 1.0 {
        let k = (k as usize).min(MAX_LOITER_TURNS);
        return Some((k, add / (TAU * k as f64)));
    }
    (turn <= room * (1.0 + SLACK)).then_some((1, rho))
}
