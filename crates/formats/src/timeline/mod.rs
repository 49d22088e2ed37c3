//! What the page's timeline shows of a scene in time (issue 7): every vehicle planned in order
//! round moving obstacles and the UAVs before it ([`veer_core::fleet`]), read like a static plan
//! (input obstacle indices), with arrival times, closest approaches and the conflict each
//! detour is for. Pure Rust. The page runs it in its extras wasm (`crates/extras`) and gets the
//! result as numbers ([`wire`]); it draws the plans and [`Timeline::marks`] and plays the time.

pub mod wire;

use glam::DVec2;

use crate::scenario::Scenario;
use veer_core::arrival::Together;
use veer_core::avoid::dynamic::Conflict;
use veer_core::avoid::traffic::Who;
use veer_core::avoid::AvoidError;
use veer_core::avoid::VehicleAvoidance;
use veer_core::fleet::{self, Closest};
use veer_core::path::Path;

/// Whether `scenario` needs planning in time: an obstacle moves, several UAVs share the sky, or
/// the team is to arrive together (a lone UAV at a time asked for). A single UAV among static
/// obstacles otherwise plans the same either way, and faster statically.
pub fn is_timed(scenario: &Scenario) -> bool {
    scenario.vehicles.len() > 1
        || scenario.obstacles.iter().any(|o| o.is_moving())
        || scenario.together()
}

/// How long a timeline of `flights` runs: the latest arrival (s), 0 without one.
fn latest_arrival(flights: &[Flight]) -> f64 {
    flights.iter().filter_map(|f| f.arrival).fold(0.0, f64::max)
}

/// A closest approach to mark: where the UAV and the other object (obstacle or UAV) are at
/// that instant, and the other's safety radius (an obstacle's, or the separation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ApproachMark {
    /// Where the UAV is then.
    pub uav: DVec2,
    /// Where the other object is then.
    pub other: DVec2,
    /// The other's safety radius (m): an obstacle's, or the separation.
    pub radius: f64,
    /// It is the conflict the chosen path detours for (drawn in the highlight colour).
    pub caused_detour: bool,
}

/// One vehicle's flight.
#[derive(Clone, Debug, PartialEq)]
pub struct Flight {
    /// When it reaches the goal (s); `None` without a speed or a path.
    pub arrival: Option<f64>,
    /// What the direct path meets first, and when (s), in time.
    pub first: Option<(Who, f64)>,
    /// Closest approaches of its chosen path, by time (obstacles and vehicles by input index).
    pub approaches: Vec<Closest>,
    /// Other vehicles it comes closer to than the separation.
    pub residual: Vec<Closest>,
    /// Where the team arrives together: the path flown (its chosen path stretched) and the
    /// speed it is flown at, in place of the chosen path at the cruise speed.
    pub flown: Option<Flown>,
}

/// A vehicle's stretched flight: the path and its speed, flown to arrive at the team's T.
#[derive(Clone, Debug, PartialEq)]
pub struct Flown {
    /// The path flown.
    pub path: Path,
    /// Its speed (m/s).
    pub speed: f64,
}

/// A scene planned in time.
#[derive(Clone, Debug, PartialEq)]
pub struct Timeline {
    /// Each vehicle's avoidance, in input obstacle indices ([`fleet::FleetEntry::input_indexed`]).
    pub plans: Vec<Result<VehicleAvoidance, AvoidError>>,
    /// Each vehicle's flight in time, in input order.
    pub flights: Vec<Flight>,
    /// The latest arrival (s): how long the timeline runs.
    pub duration: f64,
    /// The separation the UAVs keep (m).
    pub separation: f64,
    /// Where the team arrives together: how it was planned (T, what set it, each stretch).
    pub together: Option<Together>,
}

impl Timeline {
    /// Plans `scenario` (valid) in time. `Err` only for obstacles the planner refuses as a
    /// whole (too many), naming them by input index.
    pub fn plan(scenario: &Scenario) -> Result<Self, AvoidError> {
        Ok(Self::of_fleet(scenario, &scenario.plan_fleet()?))
    }

    /// The timeline of `fleet`, planned from `scenario` ([`Scenario::plan_fleet`]).
    pub fn of_fleet(scenario: &Scenario, fleet: &fleet::Fleet) -> Self {
        let mut plans = Vec::with_capacity(fleet.vehicles.len());
        let mut flights = Vec::with_capacity(fleet.vehicles.len());
        for (e, v) in fleet.vehicles.iter().zip(&scenario.vehicles) {
            let arrival = e
                .path()
                .zip(v.speed)
                .map(|(p, speed)| veer_core::timed::duration(p, speed));
            let first = e.avoidance.as_ref().ok().and_then(|a| {
                let t = a.timed.as_ref()?;
                let who = match t.first? {
                    Conflict::Obstacle(k) => Who::Obstacle(*fleet.static_index.get(k)?),
                    Conflict::Mover(m) => *e.movers.get(m)?,
                };
                Some((who, t.first_time.unwrap_or(0.0)))
            });
            plans.push(e.input_indexed(&fleet.static_index));
            flights.push(Flight {
                arrival,
                first,
                approaches: e.approaches.clone(),
                residual: e.residual.clone(),
                flown: None,
            });
        }
        let duration = latest_arrival(&flights);
        Self {
            plans,
            flights,
            duration,
            separation: scenario.separation(),
            together: None,
        }
    }

    /// The timeline of a team arriving together, planned from `scenario`
    /// ([`crate::plan::together`]): each vehicle's plan of its unstretched path, and its
    /// stretched path flown at its stretch's speed, arriving at T; the closest approaches those
    /// of the stretched flights.
    pub fn of_together(scenario: &Scenario, together: &Together) -> Self {
        let mut out = Self::of_fleet(scenario, &together.fleet);
        for (f, s) in out.flights.iter_mut().zip(&together.stretches) {
            f.arrival = Some(veer_core::timed::duration(&s.path, s.speed));
            f.flown = Some(Flown {
                path: s.path.clone(),
                speed: s.speed,
            });
        }
        out.duration = latest_arrival(&out.flights);
        out.together = Some(together.clone());
        out
    }

    /// The closest approaches to mark: each vehicle's to every moving obstacle and every later
    /// vehicle (a pair once), and to whatever its detour is for. Static obstacles are left out:
    /// their closest approach is where the path touches the circle, plain to see.
    pub fn marks(&self, scenario: &Scenario) -> Vec<ApproachMark> {
        let mut out = Vec::new();
        for (k, f) in self.flights.iter().enumerate() {
            for c in &f.approaches {
                let detour_for = f.first.is_some_and(|(w, _)| w == c.who)
                    && self.plans[k]
                        .as_ref()
                        .is_ok_and(|a| !a.candidates.is_empty());
                let (shown, radius) = match c.who {
                    Who::Obstacle(j) => match scenario.obstacles.get(j) {
                        Some(o) => (o.is_moving() || detour_for, o.safety_radius()),
                        None => continue,
                    },
                    Who::Vehicle(i) => (i > k || detour_for, self.separation),
                };
                if shown {
                    out.push(ApproachMark {
                        uav: c.approach.uav,
                        other: c.approach.other,
                        radius,
                        caused_detour: detour_for,
                    });
                }
            }
        }
        out
    }
}
