//! Example scenes for the app: the book's avoidance cases (Tsourdos, White & Shanmugavel 2011,
//! ch. 4; the same geometry as `tests/avoid_book.rs`) and a busy sky of random obstacles that is
//! the same for a seed on every platform.

use std::f64::consts::TAU;

use glam::DVec2;
use thiserror::Error;

use crate::scenario::{Obstacle, Scenario, ScenarioPose, ScenarioWaypoint, Vehicle, Velocity};
use veer_core::avoid::MAX_OBSTACLES;
use veer_core::random::SplitMix64;

/// An example scene, as the app lists it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Preset {
    /// What [`preset`] is called with (also fit for a URL).
    pub id: &'static str,
    /// A short name.
    pub title: &'static str,
    /// One plain sentence saying what the scene shows.
    pub description: &'static str,
}

/// Every example scene, in the order the app lists them.
pub const PRESETS: &[Preset] = &[
    Preset {
        id: "straight",
        title: "Obstacle on the straight",
        description: "An obstacle sits on the straight line, so the UAV can pass it on the left or on the right.",
    },
    Preset {
        id: "start-arc",
        title: "Obstacle on the first turn",
        description: "An obstacle sits on the first turn, so the UAV turns wider to go round it.",
    },
    Preset {
        id: "final-arc",
        title: "Obstacle on the last turn",
        description: "An obstacle sits on the last turn, so the UAV turns wider before the goal.",
    },
    Preset {
        id: "two",
        title: "Two obstacles in a row",
        description: "Two obstacles lie one after the other, and the path goes round both.",
    },
    Preset {
        id: "overlap",
        title: "Two overlapping obstacles",
        description: "Two obstacles overlap, so the UAV cannot fly between them and goes round the pair.",
    },
    Preset {
        id: "ring",
        title: "Goal inside a ring",
        description: "A closed ring of obstacles surrounds the goal, so there is no safe path at all.",
    },
    Preset {
        id: "head-on",
        title: "Head-on intruder",
        description: "An aircraft flies straight at the UAV along its line, so the UAV turns aside in time.",
    },
    Preset {
        id: "crossing",
        title: "Crossing intruder",
        description: "An aircraft crosses the UAV's line from the side; the UAV goes round where it will be, not where it is.",
    },
    Preset {
        id: "swap",
        title: "Two UAVs swapping places",
        description: "Two UAVs fly to each other's start; the second one planned keeps clear of the first.",
    },
    Preset {
        id: "gap",
        title: "Four UAVs through one gap",
        description: "Four UAVs cross through one gap between two obstacles, each keeping clear of those planned before it.",
    },
    Preset {
        id: "together",
        title: "Three UAVs arriving together",
        description: "Three UAVs from different places reach one target area at the same time: each path but the longest is lengthened (flown slower, with wider turns or loiter turns) to last as long.",
    },
    Preset {
        id: "survey",
        title: "A survey route through six waypoints",
        description: "The UAV flies through six waypoints in order, round an obstacle on its first line; veer chooses the heading at each waypoint to make the whole route shortest.",
    },
    Preset {
        id: "busy",
        title: "Busy sky",
        description: "Many random obstacles fill the sky; a new seed gives a new sky.",
    },
];

/// How many obstacles `preset("busy", seed)` has.
pub const BUSY_COUNT: usize = 40;

/// The vehicles' turn radius (metres), as in `tests/fixtures/scenario.json`.
const TURN_RADIUS: f64 = 50.0;
/// The vehicles' airspeed (m/s).
const SPEED: f64 = 20.0;

/// The scene of preset `id`; `seed` chooses the sky of `"busy"` and is ignored by the others.
pub fn preset(id: &str, seed: u64) -> Result<Scenario, PresetError> {
    let half = 0.5f64.sqrt() * TURN_RADIUS;
    Ok(match id {
        // The direct line from (0, 0) to (1000, 0) crosses the safety circle from x = 400 to 600.
        "straight" => scene(
            (0.0, 0.0, 0.0),
            (1000.0, 0.0, 0.0),
            &[(500.0, 0.0, 80.0, 20.0)],
        ),
        // The direct path is RSR; its first turn, about (50, 0), passes the obstacle's centre
        // at 135°.
        "start-arc" => scene(
            (0.0, 0.0, 90.0),
            (300.0, 0.0, -90.0),
            &[(TURN_RADIUS - half, half, 8.0, 2.0)],
        ),
        // The mirror image in time: the last turn, about (−50, 0), passes it at 45°.
        "final-arc" => scene(
            (-300.0, 0.0, 90.0),
            (0.0, 0.0, -90.0),
            &[(-TURN_RADIUS + half, half, 8.0, 2.0)],
        ),
        "two" => scene(
            (0.0, 0.0, 0.0),
            (1500.0, 0.0, 0.0),
            &[(500.0, 10.0, 80.0, 20.0), (1000.0, -10.0, 80.0, 20.0)],
        ),
        // Centres 117 m apart, safety radii 100 m: no gap between them.
        "overlap" => scene(
            (0.0, 0.0, 0.0),
            (1000.0, 0.0, 0.0),
            &[(450.0, 30.0, 80.0, 20.0), (550.0, -30.0, 80.0, 20.0)],
        ),
        // Twelve safety circles of 60 m on a circle of 200 m about the goal, neighbours
        // 2·200·sin 15° ≈ 103.5 m apart: the ring is closed.
        "ring" => {
            let ring: Vec<_> = (0..12)
                .map(|k| {
                    let t = TAU * k as f64 / 12.0;
                    (200.0 * t.cos(), 200.0 * t.sin(), 50.0, 10.0)
                })
                .collect();
            scene((-1000.0, 0.0, 0.0), (0.0, 0.0, 0.0), &ring)
        }
        // tests/fixtures/dynamic/head_on.json: closing at 40 m/s from 1000 m.
        "head-on" => {
            let mut s = scene(
                (0.0, 0.0, 0.0),
                (1000.0, 0.0, 0.0),
                &[(1000.0, 0.0, 20.0, 10.0)],
            );
            s.obstacles[0].velocity = Some(Velocity { x: -20.0, y: 0.0 });
            s
        }
        // tests/fixtures/dynamic/crossing.json: the intruder reaches the UAV's line at x = 300
        // at t = 20 s, 5 s after the UAV passes there (its static position is off the line).
        "crossing" => {
            let mut s = scene(
                (0.0, 0.0, 0.0),
                (1000.0, 0.0, 0.0),
                &[(300.0, -200.0, 40.0, 10.0)],
            );
            s.obstacles[0].velocity = Some(Velocity { x: 0.0, y: 10.0 });
            s
        }
        "swap" => fleet(
            &[
                ((0.0, 0.0, 0.0), (1000.0, 0.0, 0.0)),
                ((1000.0, 0.0, 180.0), (0.0, 0.0, 180.0)),
            ],
            &[],
        ),
        // A wall of overlapping safety circles (70 m, 130 m apart) on the x = 600 line with one
        // 160 m gap about y = 0.
        "gap" => {
            let wall: Vec<_> = (0..5)
                .flat_map(|k| {
                    let y = 150.0 + 130.0 * f64::from(k);
                    [(600.0, y, 60.0, 10.0), (600.0, -y, 60.0, 10.0)]
                })
                .collect();
            fleet(
                &[
                    ((0.0, 120.0, 0.0), (1200.0, -120.0, 0.0)),
                    ((0.0, -120.0, 0.0), (1200.0, 120.0, 0.0)),
                    ((-250.0, 40.0, 0.0), (1200.0, -40.0, 0.0)),
                    ((-250.0, -40.0, 0.0), (1200.0, 40.0, 0.0)),
                ],
                &wall,
            )
        }
        // The book's coordinated arrival: three UAVs from the west, the north and the
        // south-west to three goals 150 m apart on one line, round two obstacles, at 18–25 m/s:
        // the nearest has to fly farther than its slowest speed allows.
        "together" => {
            let mut s = fleet(
                &[
                    ((0.0, 0.0, 0.0), (1500.0, 0.0, 0.0)),
                    ((700.0, 700.0, -45.0), (1500.0, 150.0, 0.0)),
                    ((200.0, -900.0, 60.0), (1500.0, -150.0, 0.0)),
                ],
                &[(800.0, 60.0, 60.0, 10.0), (900.0, -420.0, 50.0, 10.0)],
            );
            for v in &mut s.vehicles {
                v.min_speed = Some(18.0);
                v.max_speed = Some(25.0);
            }
            s.arrive_together = true;
            s
        }
        "survey" => {
            let mut s = scene(
                (0.0, 0.0, 0.0),
                (1000.0, 850.0, 0.0),
                &[(500.0, 170.0, 40.0, 10.0), (420.0, 700.0, 40.0, 10.0)],
            );
            s.vehicles[0].waypoints = [
                (300.0, 150.0),
                (700.0, 150.0),
                (800.0, 400.0),
                (500.0, 500.0),
                (200.0, 650.0),
                (600.0, 850.0),
            ]
            .map(|(x, y)| ScenarioWaypoint {
                x,
                y,
                heading: None,
            })
            .to_vec();
            s
        }
        "busy" => busy_sky(seed, BUSY_COUNT),
        _ => {
            return Err(PresetError::Unknown {
                id: id.chars().take(32).collect(),
            })
        }
    })
}

/// The preset ids, comma-separated (for [`PresetError`]'s message).
pub fn known_ids() -> String {
    PRESETS.iter().map(|p| p.id).collect::<Vec<_>>().join(", ")
}

/// A busy sky: vehicle `uav1` from (0, 0) to (2000, 1000), both heading east, and `count`
/// obstacles (at most [`MAX_OBSTACLES`]) `o1`, `o2`, … drawn from `seed`: centres in the box
/// between start and goal widened by 200 m, radius 15–60 m, margin 0–20 m (whole metres). A
/// centre drawn closer to the start or the goal than its safety radius + 2ρ is pushed away to
/// that distance, so both poses and their turn circles are clear; the path may still be blocked.
/// The same seed gives the same sky on every platform (an integer generator, then only IEEE
/// operations that are correctly rounded: + − × ÷ √ and rounding), and obstacle k does not
/// depend on `count`.
pub fn busy_sky(seed: u64, count: usize) -> Scenario {
    const WIDEN: f64 = 200.0;
    let (start, goal) = ((0.0, 0.0, 0.0), (2000.0, 1000.0, 0.0));
    let mut rng = SplitMix64::new(seed);
    let obstacles = (0..count.min(MAX_OBSTACLES))
        .map(|k| {
            let mut x = rng.range(start.0 - WIDEN, goal.0 + WIDEN).round();
            let mut y = rng.range(start.1 - WIDEN, goal.1 + WIDEN).round();
            let radius = rng.range(15.0, 60.0).round();
            let margin = rng.range(0.0, 20.0).round();
            // Whole metres, so the push may land up to 1 m short of `keep`: 2ρ is ample.
            let keep = radius + margin + 2.0 * TURN_RADIUS;
            for (px, py) in [(start.0, start.1), (goal.0, goal.1)] {
                let (dx, dy) = (x - px, y - py);
                // Not `hypot`: that comes from the platform's libm; `sqrt` is exact everywhere.
                let d = (dx * dx + dy * dy).sqrt();
                if d < keep {
                    // Straight out from the pose (north if the centre is on it).
                    let (ux, uy) = if d > 0.0 {
                        (dx / d, dy / d)
                    } else {
                        (0.0, 1.0)
                    };
                    x = (px + ux * (keep + 1.0)).round();
                    y = (py + uy * (keep + 1.0)).round();
                }
            }
            Obstacle {
                id: format!("o{}", k + 1),
                x,
                y,
                radius,
                margin,
                velocity: None,
            }
        })
        .collect();
    Scenario {
        vehicles: vec![vehicle(start, goal)],
        obstacles,
        min_separation: None,
        arrive_together: false,
        arrival_time: None,
    }
}

/// Turn radius (m) of [`busy_route`]'s UAV.
pub const ROUTE_RHO: f64 = 30.0;

/// A long route, the benchmark of routes through waypoints (`benches/route.rs` and the browser's
/// `tests/e2e/bench.test.mjs`): UAV `uav1` (ρ = [`ROUTE_RHO`], no speed, no obstacles) from
/// the origin through `count` waypoints (at most [`crate::scenario::MAX_WAYPOINTS`]) with free
/// headings to a goal, each stop 150–400 m after the last along a line that turns by up to
/// ±1.5 rad at every stop, the start's and goal's headings random. Positions are whole metres
/// and headings whole degrees, so the scene reads the same in JSON and (its directions come
/// from the platform's `sin`/`cos`, then rounding) on every platform but for a rounding tie.
pub fn busy_route(seed: u64, count: usize) -> Scenario {
    let mut rng = SplitMix64::new(seed);
    let start_heading = rng.range(0.0, 360.0).round();
    let mut dir = rng.range(0.0, TAU);
    let mut at = DVec2::ZERO;
    let mut stops = Vec::new();
    for _ in 0..=count.min(crate::scenario::MAX_WAYPOINTS) {
        dir += rng.range(-1.5, 1.5);
        at += DVec2::from_angle(dir) * rng.range(150.0, 400.0);
        at = at.round();
        stops.push(at);
    }
    let goal = stops.pop().unwrap_or_default();
    let goal_heading = rng.range(0.0, 360.0).round();
    let mut s = scene(
        (0.0, 0.0, start_heading),
        (goal.x, goal.y, goal_heading),
        &[],
    );
    let v = &mut s.vehicles[0];
    (v.turn_radius, v.speed) = (ROUTE_RHO, None);
    v.waypoints = stops
        .into_iter()
        .map(|p| ScenarioWaypoint {
            x: p.x,
            y: p.y,
            heading: None,
        })
        .collect();
    s
}

/// Turn radius (m), speed (m/s) and separation (m) of [`busy_traffic`]'s UAVs.
pub const TRAFFIC_UAV: (f64, f64, f64) = (30.0, 20.0, 30.0);

/// Busy traffic, the benchmark of planning in time (`benches/dynamic.rs` and the browser's
/// `tests/e2e/bench.test.mjs`): `movers` obstacles `o1`, `o2`, … over a square field of side
/// 400·√movers m (at least 800 m), safety radii 15–45 m, speeds 5–25 m/s in random directions,
/// none within its safety radius + 2.5ρ of a start or goal; `uavs` UAVs `uav1`, … crossing the
/// field alternately west→east and east→west at evenly spaced heights ([`TRAFFIC_UAV`]).
/// Centres and radii are whole metres and velocities whole cm/s, so the scene reads the same
/// in JSON and (its directions come from the platform's `sin`/`cos`, then rounding) on every
/// platform but for a rounding tie.
pub fn busy_traffic(seed: u64, movers: usize, uavs: usize) -> Scenario {
    let (rho, speed, separation) = TRAFFIC_UAV;
    let movers = movers.min(MAX_OBSTACLES);
    let side = 400.0 * (movers as f64).sqrt().max(2.0);
    let vehicles: Vec<Vehicle> = (0..uavs)
        .map(|i| {
            let y = (side * (i as f64 + 0.5) / uavs as f64).round();
            let (west, east) = ((0.0, y, 0.0), (side.round(), y, 0.0));
            let (start, goal) = if i % 2 == 0 {
                (west, east)
            } else {
                ((east.0, y, 180.0), (west.0, y, 180.0))
            };
            Vehicle {
                id: format!("uav{}", i + 1),
                turn_radius: rho,
                speed: Some(speed),
                ..vehicle(start, goal)
            }
        })
        .collect();
    let mut rng = SplitMix64::new(seed);
    let mut obstacles = Vec::with_capacity(movers);
    while obstacles.len() < movers {
        let (x, y) = (rng.range(0.0, side).round(), rng.range(0.0, side).round());
        let radius = rng.range(15.0, 45.0).round();
        let dir = rng.range(0.0, TAU);
        let v = rng.range(5.0, 25.0);
        let cm = |x: f64| (x * 100.0).round() / 100.0;
        let clear = |p: &ScenarioPose| {
            let (dx, dy) = (p.x - x, p.y - y);
            (dx * dx + dy * dy).sqrt() > radius + 2.5 * rho
        };
        if vehicles.iter().all(|u| clear(&u.start) && clear(&u.goal)) {
            obstacles.push(Obstacle {
                id: format!("o{}", obstacles.len() + 1),
                x,
                y,
                radius,
                margin: 0.0,
                velocity: Some(Velocity {
                    x: cm(v * dir.cos()),
                    y: cm(v * dir.sin()),
                }),
            });
        }
    }
    Scenario {
        vehicles,
        obstacles,
        min_separation: Some(separation),
        arrive_together: false,
        arrival_time: None,
    }
}

/// Start and goal as (x, y, heading in degrees); obstacles as (x, y, radius, margin).
type PoseSpec = (f64, f64, f64);

fn vehicle(start: PoseSpec, goal: PoseSpec) -> Vehicle {
    let pose = |(x, y, heading): PoseSpec| ScenarioPose { x, y, heading };
    Vehicle {
        speed: Some(SPEED),
        ..Vehicle::new("uav1", pose(start), pose(goal), TURN_RADIUS)
    }
}

/// Vehicles `uav1`, `uav2`, … flying `routes` (start, goal) round `obstacles`, 40 m apart.
fn fleet(routes: &[(PoseSpec, PoseSpec)], obstacles: &[(f64, f64, f64, f64)]) -> Scenario {
    let mut s = scene(routes[0].0, routes[0].1, obstacles);
    s.vehicles = routes
        .iter()
        .enumerate()
        .map(|(k, &(start, goal))| Vehicle {
            id: format!("uav{}", k + 1),
            ..vehicle(start, goal)
        })
        .collect();
    s.min_separation = Some(40.0);
    s
}

fn scene(start: PoseSpec, goal: PoseSpec, obstacles: &[(f64, f64, f64, f64)]) -> Scenario {
    Scenario {
        vehicles: vec![vehicle(start, goal)],
        obstacles: obstacles
            .iter()
            .enumerate()
            .map(|(k, &(x, y, radius, margin))| Obstacle {
                id: format!("o{}", k + 1),
                x,
                y,
                radius,
                margin,
                velocity: None,
            })
            .collect(),
        min_separation: None,
        arrive_together: false,
        arrival_time: None,
    }
}

/// An example scene id that [`crate::presets::preset`] does not know.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
pub enum PresetError {
    /// No preset has this id.
    #[error("unknown example scene {id:?}; the known ones are {}", known_ids())]
    Unknown {
        /// The id asked for (at most 32 characters of it).
        id: String,
    },
}
