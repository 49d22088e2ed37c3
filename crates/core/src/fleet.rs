//! Several UAVs sharing the airspace: prioritized planning in time.
//!
//! Vehicles are planned in priority order (the order given). A vehicle with a speed is planned
//! in time ([`Planner::plan_timed`]) round the static obstacles, the moving obstacles (centre
//! p0 + v·t) and the vehicles planned before it, each flying its chosen path from t = 0 and to
//! be kept `separation` away from while it flies (after arriving it has left the airspace).
//! If that finds no path but one exists round the obstacles alone, that one is flown and the
//! vehicles it comes too close to are reported as residual conflicts ([`FleetEntry::residual`];
//! they are reported on both vehicles of the pair).
//!
//! A vehicle without a speed cannot be timed: it is planned as before, round every obstacle
//! at its position at time 0 ([`Planner::plan`]), and it is not traffic for the others.
//!
//! For every timed vehicle with a path, [`FleetEntry::approaches`] gives the closest approach
//! to every moving obstacle and every other timed vehicle, and to every static obstacle that
//! the path comes within the turn radius ρ of its safety circle ([`crate::timed`]: exact for
//! lines, proven to [`APPROACH_TOL`] where an arc is involved).

use glam::DVec2;

use crate::avoid::traffic::{closest_pieces, Flown, Traffic, Who};
use crate::avoid::{collide, AvoidError, Obstacles, Planner, VehicleAvoidance};
use crate::geom::{Circle, Pose};
use crate::path::Path;
use crate::route;
use crate::route::{Stop, Waypoint};
use crate::timed::{self, Approach, Piece};

/// The distance tolerance (m) of reported closest approaches that involve an arc.
pub const APPROACH_TOL: f64 = 1e-6;

/// One vehicle to plan.
#[derive(Clone, Debug, PartialEq)]
pub struct FleetVehicle {
    /// Start pose (at t = 0).
    pub start: Pose,
    /// Goal pose.
    pub goal: Pose,
    /// Turn radius ρ.
    pub rho: f64,
    /// Airspeed (m/s); `None`: not timed.
    pub speed: Option<f64>,
    /// The waypoints of its route, in order ([`crate::route`]); empty: a single leg.
    pub waypoints: Vec<Waypoint>,
}

impl FleetVehicle {
    /// Plans it round the static `obstacles` alone (not timed): the route through its
    /// waypoints ([`route::plan_round`]) or one leg ([`Planner::plan`]), with the stops.
    pub(crate) fn plan_static(
        &self,
        planner: &mut Planner,
        obstacles: &Obstacles,
    ) -> (Result<VehicleAvoidance, AvoidError>, Vec<Stop>) {
        if !self.waypoints.is_empty() {
            let (start, goal, rho) = (self.start, self.goal, self.rho);
            let w = &self.waypoints;
            return split(route::plan_round(
                planner,
                obstacles,
                start,
                w,
                goal,
                rho,
                Planner::plan,
            ));
        }
        (
            planner.plan(obstacles, self.start, self.goal, self.rho),
            Vec::new(),
        )
    }

    /// Plans it in time at `speed` round the static `obstacles` and the `traffic`: the route
    /// ([`route::plan_in_time`]) or one leg ([`Planner::plan_timed`]), with the stops.
    pub(crate) fn plan_timed(
        &self,
        planner: &mut Planner,
        obstacles: &Obstacles,
        traffic: &Traffic,
        speed: f64,
    ) -> (Result<VehicleAvoidance, AvoidError>, Vec<Stop>) {
        let (start, goal, rho) = (self.start, self.goal, self.rho);
        if !self.waypoints.is_empty() {
            let w = &self.waypoints;
            return split(route::plan_in_time(
                planner, obstacles, traffic, start, w, goal, rho, speed,
            ));
        }
        (
            planner.plan_timed(obstacles, traffic, start, goal, rho, speed),
            Vec::new(),
        )
    }
}

/// A route's plan as the avoidance and the stops apart.
fn split(
    plan: Result<route::RoutePlan, AvoidError>,
) -> (Result<VehicleAvoidance, AvoidError>, Vec<Stop>) {
    match plan {
        Ok(p) => (Ok(p.avoidance), p.stops),
        Err(e) => (Err(e), Vec::new()),
    }
}

/// One obstacle: its safety circle at time 0 and its velocity (zero: static).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FleetObstacle {
    /// Safety circle (centre at t = 0, radius + margin).
    pub circle: Circle,
    /// Velocity (m/s).
    pub velocity: DVec2,
}

/// A closest approach of a vehicle's chosen path to another object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closest {
    /// The other object (obstacle or vehicle, by its index in the input).
    pub who: Who,
    /// When, how close, and where both are.
    pub approach: Approach,
    /// `approach.distance` − the safety radius (obstacle) or the separation (vehicle).
    pub clearance: f64,
}

/// The result of one vehicle.
#[derive(Clone, Debug, PartialEq)]
pub struct FleetEntry {
    /// The avoidance result, or why the direct path could not be computed.
    pub avoidance: Result<VehicleAvoidance, AvoidError>,
    /// Whether it was planned in time (it has a speed).
    pub timed: bool,
    /// Who each mover of the traffic it was planned against is (indices in
    /// [`crate::avoid::dynamic::TimedAvoidance`] and [`AvoidError`] refer to this list).
    pub movers: Vec<Who>,
    /// Closest approaches of the chosen path, ordered by time (empty when not timed or no
    /// path).
    pub approaches: Vec<Closest>,
    /// Other vehicles the chosen path comes closer to than the separation.
    pub residual: Vec<Closest>,
    /// The chosen path ignores the other vehicles (none was found that keeps clear of them).
    pub ignores_vehicles: bool,
    /// Where the chosen path passes the route's waypoints (empty without waypoints).
    pub stops: Vec<Stop>,
}

impl FleetEntry {
    /// The chosen path, if any.
    pub fn path(&self) -> Option<&Path> {
        self.avoidance.as_ref().ok().and_then(|a| a.chosen_path())
    }

    /// The avoidance with every obstacle index in the input's numbering, so that it reads like
    /// a static plan (the page's summary and drawing): static obstacle `k` of a timed plan is
    /// `static_index[k]`, a ghost of a moving obstacle is that obstacle (a vehicle's ghost is
    /// left out of `around`), and a moving obstacle met first heads `conflicts`.
    pub fn input_indexed(&self, static_index: &[usize]) -> Result<VehicleAvoidance, AvoidError> {
        if !self.timed {
            return self.avoidance.clone();
        }
        let fixed = |k: usize| static_index.get(k).copied().unwrap_or(k);
        let moving = |m: usize| match self.movers.get(m) {
            Some(Who::Obstacle(j)) => Some(*j),
            _ => None,
        };
        let mut a = match &self.avoidance {
            Ok(a) => a.clone(),
            Err(e) => return Err(input_indexed_error(e, fixed, moving)),
        };
        let n_static = static_index.len();
        for h in &mut a.hits {
            h.obstacle = fixed(h.obstacle);
        }
        for o in &mut a.conflicts {
            *o = fixed(*o);
        }
        if let Some(t) = &a.timed {
            if let Some(crate::avoid::dynamic::Conflict::Mover(m)) = t.first {
                if let Some(j) = moving(m) {
                    a.conflicts.retain(|&o| o != j);
                    a.conflicts.insert(0, j);
                }
            }
            for c in &mut a.candidates {
                c.around = c
                    .around
                    .iter()
                    .filter_map(|&i| match t.ghost_mover(i, n_static) {
                        Some(m) => moving(m),
                        None => Some(fixed(i)),
                    })
                    .collect();
            }
        }
        if let Err(e) = &a.chosen {
            a.chosen = Err(input_indexed_error(e, fixed, moving));
        }
        Ok(a)
    }
}

/// `e` with static obstacle indices mapped by `fixed`, and a moving obstacle (mover index `m`,
/// `moving(m)` its input index) named as that obstacle.
fn input_indexed_error(
    e: &AvoidError,
    fixed: impl Fn(usize) -> usize,
    moving: impl Fn(usize) -> Option<usize>,
) -> AvoidError {
    use crate::avoid::TimedError;
    let mut e = e.clone();
    match &mut e {
        AvoidError::BadObstacle { index: i, .. }
        | AvoidError::StartInside { obstacle: i, .. }
        | AvoidError::GoalInside { obstacle: i, .. }
        | AvoidError::NoSafePath { obstacle: i }
        | AvoidError::SearchLimit { obstacle: i, .. } => *i = fixed(*i),
        AvoidError::WaypointInside { obstacle: i, .. } => *i = fixed(*i),
        AvoidError::Leg { error, .. } => {
            let inner = input_indexed_error(error, fixed, moving);
            **error = inner;
        }
        AvoidError::Timed(TimedError::StartInside {
            mover,
            distance,
            radius,
        }) => {
            if let Some(j) = moving(*mover) {
                return AvoidError::StartInside {
                    obstacle: j,
                    distance: *distance,
                    safety_radius: *radius,
                };
            }
        }
        AvoidError::Timed(TimedError::NoSafePath { mover, .. }) => {
            if let Some(j) = moving(*mover) {
                return AvoidError::NoSafePath { obstacle: j };
            }
        }
        AvoidError::Enclosed { ring, .. } => ring.iter_mut().for_each(|i| *i = fixed(*i)),
        AvoidError::Geom(_) | AvoidError::TooManyObstacles { .. } => {}
    }
    e
}

/// The plan of every vehicle.
#[derive(Clone, Debug, PartialEq)]
pub struct Fleet {
    /// One entry per vehicle, in the input order.
    pub vehicles: Vec<FleetEntry>,
    /// The input index of each static obstacle: static obstacle k of a timed plan (in
    /// [`VehicleAvoidance::conflicts`], [`crate::avoid::Candidate::around`], …) is obstacle
    /// `static_index[k]`. Untimed plans index all obstacles directly.
    pub static_index: Vec<usize>,
}

/// What [`plan_fleet_with`] keeps from one plan to the next: the inputs and each vehicle's
/// plan. In priority order a vehicle's plan depends only on the obstacles, the separation, and
/// itself and the vehicles before it; where those are the same, bit for bit, it is reused.
#[derive(Clone, Debug, Default)]
pub struct FleetMemo {
    obstacles: Vec<FleetObstacle>,
    separation: f64,
    vehicles: Vec<FleetVehicle>,
    entries: Vec<FleetEntry>,
    reused: usize,
}

impl FleetMemo {
    /// How many vehicles the last plan reused (a prefix of the priority order).
    pub fn reused(&self) -> usize {
        self.reused
    }

    /// How many leading vehicles of the new inputs have plans here that hold for them.
    fn reusable(
        &self,
        obstacles: &[FleetObstacle],
        vehicles: &[FleetVehicle],
        separation: f64,
    ) -> usize {
        let same_obstacles = self.obstacles.len() == obstacles.len()
            && self.obstacles.iter().zip(obstacles).all(|(a, b)| {
                bits(&[a.circle.center.x, a.circle.center.y, a.circle.radius])
                    == bits(&[b.circle.center.x, b.circle.center.y, b.circle.radius])
                    && bits(&[a.velocity.x, a.velocity.y]) == bits(&[b.velocity.x, b.velocity.y])
            });
        if !same_obstacles || self.separation.to_bits() != separation.to_bits() {
            return 0;
        }
        let key = |v: &FleetVehicle| {
            let (s, g) = (v.start, v.goal);
            bits(&[
                s.position.x,
                s.position.y,
                s.heading,
                g.position.x,
                g.position.y,
                g.heading,
                v.rho,
                v.speed.unwrap_or(f64::NAN),
            ])
        };
        // The routes' numbers, bit for bit.
        let same_route = |a: &FleetVehicle, b: &FleetVehicle| {
            a.waypoints.len() == b.waypoints.len()
                && a.waypoints.iter().zip(&b.waypoints).all(|(p, q)| {
                    bits(&[p.position.x, p.position.y]) == bits(&[q.position.x, q.position.y])
                        && p.heading.map(f64::to_bits) == q.heading.map(f64::to_bits)
                })
        };
        self.vehicles
            .iter()
            .zip(vehicles)
            .zip(&self.entries)
            .take_while(|((a, b), _)| {
                key(a) == key(b) && a.speed.is_some() == b.speed.is_some() && same_route(a, b)
            })
            .count()
    }
}

/// The bit patterns of `xs` (so that −0 and 0, or two NaNs, are told apart as the planner's
/// arithmetic may tell them apart).
fn bits<const N: usize>(xs: &[f64; N]) -> [u64; N] {
    xs.map(f64::to_bits)
}

/// Plans `vehicles` in order round `obstacles`, keeping timed vehicles `separation` apart (see
/// the module docs). `Err` only for obstacles the planner cannot take (non-finite, too many),
/// naming the obstacle by its input index.
pub fn plan_fleet(
    obstacles: &[FleetObstacle],
    vehicles: &[FleetVehicle],
    separation: f64,
) -> Result<Fleet, AvoidError> {
    plan_fleet_with(&mut FleetMemo::default(), obstacles, vehicles, separation)
}

/// [`plan_fleet`], reusing the plans of the leading vehicles whose inputs `memo` holds from
/// the last call (an edit of vehicle k leaves vehicles before k as they were), and keeping
/// this plan's there. The result equals [`plan_fleet`]'s.
pub fn plan_fleet_with(
    memo: &mut FleetMemo,
    obstacles: &[FleetObstacle],
    vehicles: &[FleetVehicle],
    separation: f64,
) -> Result<Fleet, AvoidError> {
    let reuse = memo.reusable(obstacles, vehicles, separation);
    let fleet = plan_after(&memo.entries[..reuse], obstacles, vehicles, separation);
    match &fleet {
        Ok(f) => {
            *memo = FleetMemo {
                obstacles: obstacles.to_vec(),
                separation,
                vehicles: vehicles.to_vec(),
                entries: f.vehicles.clone(),
                reused: reuse,
            };
        }
        Err(_) => *memo = FleetMemo::default(),
    }
    fleet
}

/// The airspace of `obstacles` as the planner takes it: every safety circle (for untimed
/// vehicles), the static ones alone with their input indices, and the moving ones as traffic.
pub(crate) struct Airspace {
    /// Every obstacle's safety circle at time 0.
    pub all: Obstacles,
    /// The static obstacles: static obstacle k is input obstacle `static_index[k]`.
    pub fixed: Obstacles,
    /// The input index of each static obstacle.
    pub static_index: Vec<usize>,
    /// The moving obstacles.
    pub movers: Traffic,
    /// Who each mover of `movers` is.
    pub movers_who: Vec<Who>,
}

impl Airspace {
    /// Splits `obstacles` into static circles and moving traffic; `Err` for obstacles the
    /// planner cannot take, naming the obstacle by its input index.
    pub(crate) fn new(obstacles: &[FleetObstacle]) -> Result<Self, AvoidError> {
        let all: Vec<Circle> = obstacles.iter().map(|o| o.circle).collect();
        let all_set = Obstacles::new(&all)?;
        // Validation of `all` covers the static subset: its errors cannot occur.
        let static_index: Vec<usize> = (0..obstacles.len())
            .filter(|&j| obstacles[j].velocity == DVec2::ZERO)
            .collect();
        let fixed_set = if static_index.len() == obstacles.len() {
            all_set.clone()
        } else {
            let fixed: Vec<Circle> = static_index.iter().map(|&j| all[j]).collect();
            Obstacles::new(&fixed)?
        };
        let mut base = Traffic::new();
        let mut base_who = Vec::new();
        for (j, o) in obstacles.iter().enumerate() {
            if o.velocity != DVec2::ZERO {
                base.add_obstacle(
                    Who::Obstacle(j),
                    o.circle.center,
                    o.velocity,
                    o.circle.radius,
                );
                base_who.push(Who::Obstacle(j));
            }
        }
        Ok(Airspace {
            all: all_set,
            fixed: fixed_set,
            static_index,
            movers: base,
            movers_who: base_who,
        })
    }
}

/// [`plan_fleet`] with the plans of the first `known.len()` vehicles given.
fn plan_after(
    known: &[FleetEntry],
    obstacles: &[FleetObstacle],
    vehicles: &[FleetVehicle],
    separation: f64,
) -> Result<Fleet, AvoidError> {
    let Airspace {
        all: all_set,
        fixed: fixed_set,
        static_index,
        movers: base,
        movers_who: base_who,
    } = Airspace::new(obstacles)?;
    let mut planner = Planner::new();
    let mut out: Vec<FleetEntry> = Vec::with_capacity(vehicles.len());
    out.extend_from_slice(known);
    for v in &vehicles[known.len()..] {
        let Some(speed) = v.speed else {
            let (avoidance, stops) = v.plan_static(&mut planner, &all_set);
            out.push(FleetEntry {
                avoidance,
                timed: false,
                movers: Vec::new(),
                approaches: Vec::new(),
                residual: Vec::new(),
                ignores_vehicles: false,
                stops,
            });
            continue;
        };
        let mut traffic = base.clone();
        let mut movers = base_who.clone();
        if separation > 0.0 {
            for (i, e) in out.iter().enumerate() {
                if let (true, Some(path), Some(s)) = (e.timed, e.path(), vehicles[i].speed) {
                    traffic.add_flight(Who::Vehicle(i), path, s, separation);
                    movers.push(Who::Vehicle(i));
                }
            }
        }
        let (mut avoidance, mut stops) = v.plan_timed(&mut planner, &fixed_set, &traffic, speed);
        let mut ignores_vehicles = false;
        let failed = avoidance.as_ref().is_ok_and(|a| a.chosen.is_err());
        if failed && movers.len() > base_who.len() {
            let (alone, alone_stops) = v.plan_timed(&mut planner, &fixed_set, &base, speed);
            if alone.as_ref().is_ok_and(|a| a.chosen.is_ok()) {
                avoidance = alone;
                stops = alone_stops;
                movers = base_who.clone();
                ignores_vehicles = true;
            }
        }
        out.push(FleetEntry {
            avoidance,
            timed: true,
            movers,
            approaches: Vec::new(),
            residual: Vec::new(),
            ignores_vehicles,
            stops,
        });
    }
    // Closest approaches and residual conflicts, now that every path is known.
    let flights: Vec<Option<(&Path, f64)>> = out
        .iter()
        .zip(vehicles)
        .map(|(e, v)| match (e.timed, e.path(), v.speed) {
            (true, Some(p), Some(s)) => Some((p, s)),
            _ => None,
        })
        .collect();
    let rhos: Vec<f64> = vehicles.iter().map(|v| v.rho).collect();
    let found = approaches(obstacles, &flights, &rhos, separation);
    for (e, (list, residual)) in out.iter_mut().zip(found) {
        e.approaches = list;
        e.residual = residual;
    }
    Ok(Fleet {
        vehicles: out,
        static_index,
    })
}

/// For every flight (a path flown at a speed from t = 0; `None`: not timed), its closest
/// approaches ordered by time — to every moving obstacle, every other flight, and every static
/// obstacle whose safety circle it comes within its turn radius `rhos[k]` of — and the other
/// flights it comes closer to than `separation` (proven, beyond [`crate::avoid::TOLERANCE`]).
pub(crate) fn approaches(
    obstacles: &[FleetObstacle],
    flights: &[Option<(&Path, f64)>],
    rhos: &[f64],
    separation: f64,
) -> Vec<(Vec<Closest>, Vec<Closest>)> {
    let pieces: Vec<Option<Flown>> = flights
        .iter()
        .map(|f| f.map(|(p, s)| Flown::new(timed::pieces(p, s, 0.0))))
        .collect();
    let mut out = vec![(Vec::new(), Vec::new()); flights.len()];
    for k in 0..flights.len() {
        let (Some((path, _)), Some(flown)) = (flights[k], pieces[k].as_ref()) else {
            continue;
        };
        let mut list = Vec::new();
        for (j, o) in obstacles.iter().enumerate() {
            if o.velocity == DVec2::ZERO {
                let near = path
                    .segments()
                    .iter()
                    .map(|s| collide::distance_to_segment(s, o.circle.center))
                    .fold(f64::INFINITY, f64::min);
                if near - o.circle.radius >= rhos[k] {
                    continue;
                }
            }
            let piece = Piece::linear_from_zero(o.circle.center, o.velocity);
            if let Some(a) = closest_pieces(flown, &[piece], APPROACH_TOL) {
                list.push(Closest {
                    who: Who::Obstacle(j),
                    approach: a,
                    clearance: a.distance - o.circle.radius,
                });
            }
        }
        let mut residual = Vec::new();
        for (i, f) in pieces.iter().enumerate() {
            let Some(other) = f.as_ref().filter(|_| i != k) else {
                continue;
            };
            if let Some(a) = closest_pieces(flown, &other.pieces, APPROACH_TOL) {
                let c = Closest {
                    who: Who::Vehicle(i),
                    approach: a,
                    clearance: a.distance - separation,
                };
                // A proven violation: the distance attained is below the separation.
                let tol = crate::avoid::TOLERANCE * separation.max(1.0);
                if separation > 0.0 && a.distance < separation - tol {
                    residual.push(c);
                }
                list.push(c);
            }
        }
        list.sort_by(|a, b| a.approach.time.total_cmp(&b.approach.time));
        out[k] = (list, residual);
    }
    out
}
