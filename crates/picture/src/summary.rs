//! The result in words and numbers, for the app's panel and screen readers (pure): per vehicle
//! which path is flown and why, each path's word, length and clearance, and where a failure is.

use glam::DVec2;
use serde::Serialize;

use veer_core::arrival::{Method, Stretch, Together};
use veer_core::avoid::AvoidError;
use veer_core::avoid::{Chosen, Obstacles, Side, VehicleAvoidance};
use veer_core::path::{Path, Segment};
use veer_formats::scenario::{Scenario, Vehicle};

/// One path as the panel lists it.
#[derive(Clone, Debug, PartialEq)]
pub struct PathSummary {
    /// `"direct"`, `"left"` or `"right"`.
    pub name: &'static str,
    /// Letters spaced, the arcs round obstacles in brackets, e.g. `"R S [L] S R"`.
    pub word: String,
    /// Metres.
    pub length: f64,
    /// Least distance to any safety circle (negative: the path enters one).
    pub min_clearance: f64,
    /// Whether this is the path flown.
    pub chosen: bool,
}

/// What went wrong, and the world point it is about (a pose or an obstacle).
#[derive(Clone, Debug, PartialEq)]
pub struct Fault {
    /// What went wrong, naming what it is about.
    pub message: String,
    /// Where (world metres).
    pub at: DVec2,
}

/// A vehicle's result.
#[derive(Clone, Debug, PartialEq)]
pub struct VehicleSummary {
    /// The vehicle's id.
    pub id: String,
    /// `"direct"`, `"left"`, `"right"`, or `None` when there is no plan.
    pub chosen: Option<&'static str>,
    /// Why that path, in one sentence.
    pub reason: String,
    /// Direct first, then the candidates.
    pub paths: Vec<PathSummary>,
    /// Why there is no plan, where there is none.
    pub fault: Option<Fault>,
}

/// Summarises vehicle `index` of `scenario`, planned as `plan`, obstacles named by their ids.
pub fn vehicle(
    scenario: &Scenario,
    index: usize,
    plan: Result<&VehicleAvoidance, &AvoidError>,
    obstacles: &Obstacles,
) -> VehicleSummary {
    let name = |i: usize| scenario.obstacle_name(i);
    let v = &scenario.vehicles[index];
    let plan = match plan {
        Ok(p) => p,
        Err(e) => return failed(v, e, scenario, &name),
    };
    let chosen = plan.chosen.as_ref().ok().copied();
    let mut paths = vec![PathSummary {
        name: "direct",
        word: marked_word(&plan.direct, &[]),
        length: plan.direct.length(),
        min_clearance: obstacles.min_clearance(&plan.direct),
        chosen: chosen == Some(Chosen::Direct),
    }];
    for c in &plan.candidates {
        let centres: Vec<DVec2> = c
            .around
            .iter()
            .filter_map(|&i| scenario.obstacles.get(i).map(|o| o.center()))
            .collect();
        paths.push(PathSummary {
            name: c.side.name(),
            word: marked_word(&c.path, &centres),
            length: c.path.length(),
            min_clearance: c.min_clearance,
            chosen: chosen == Some(c.side.into()),
        });
    }
    // A route's waypoints.
    let stops = v.waypoints().len();
    let (chosen_name, reason, fault) = match &plan.chosen {
        Ok(Chosen::Direct) => (
            "direct",
            format!(
                "The direct {} ({}, {:.1} m) clears every safety circle.",
                match stops {
                    0 => "Dubins path".to_owned(),
                    1 => "route through 1 waypoint".to_owned(),
                    n => format!("route through {n} waypoints"),
                },
                plan.direct.word(),
                plan.direct.length()
            ),
            None,
        ),
        Ok(side @ (Chosen::Left | Chosen::Right)) => {
            let first_index = plan.conflicts.first().copied();
            let first = first_index.map_or_else(String::new, name);
            let side = if *side == Chosen::Left {
                Side::Left
            } else {
                Side::Right
            };
            let other = match side {
                Side::Left => Side::Right,
                Side::Right => Side::Left,
            };
            let why = match (plan.candidate(side), plan.candidate(other)) {
                // Equal to the 0.1 m shown: a tie, not "0.0 m shorter".
                (Some(a), Some(b)) if (b.path.length() - a.path.length()).abs() < 0.05 => {
                    format!("both sides are equally long; the {} is taken", side.name())
                }
                (Some(a), Some(b)) => format!(
                    "passing it on the {} is {:.1} m shorter than on the {}",
                    side.name(),
                    b.path.length() - a.path.length(),
                    other.name()
                ),
                _ if stops > 0 => "each leg it blocks is flown round the obstacles".to_owned(),
                _ => format!("only the {} side has a safe path", side.name()),
            };
            let what = if first.is_empty() {
                // Planned in time round another UAV only (no obstacle is in the way).
                "comes closer to another UAV in flight than the separation".to_owned()
            } else if first_index
                .and_then(|i| scenario.obstacles.get(i))
                .is_some_and(|o| o.is_moving())
            {
                // A conflict in time (a plan in time names a mover first where it meets one
                // first): at rest the path may be clear of it.
                format!("would meet {first} in flight (it moves)")
            } else {
                format!("enters {first}'s safety circle")
            };
            // Whole loops flown (a wait, in time): said, not left as "passing it on the left".
            let (loops, loop_len) = plan
                .chosen_path()
                .map_or(&[][..], Path::segments)
                .iter()
                .filter_map(|seg| match seg {
                    Segment::Arc(a) => Some((a.whole_loops(), a.radius)),
                    Segment::Line(_) => None,
                })
                .filter(|&(k, _)| k > 0)
                .fold((0, 0.0), |(n, _), (k, r)| {
                    (n + k, std::f64::consts::TAU * r)
                });
            let why = if loops > 0 {
                format!("{why}, and it flies {loops} whole loop{} ({loop_len:.1} m each) more than its turns need, which makes it arrive later", if loops > 1 { "s" } else { "" })
            } else {
                why
            };
            let reason = if stops > 0 {
                format!("The direct route {what}; {why}.")
            } else {
                format!("The direct path {what}; {why}.")
            };
            (side.name(), reason, None)
        }
        Err(e) => return failed_with_paths(v, e, scenario, &name, paths),
    };
    VehicleSummary {
        id: v.id.clone(),
        chosen: Some(chosen_name),
        reason,
        paths,
        fault,
    }
}

fn failed(
    v: &Vehicle,
    e: &AvoidError,
    scenario: &Scenario,
    name: &dyn Fn(usize) -> String,
) -> VehicleSummary {
    failed_with_paths(v, e, scenario, name, Vec::new())
}

fn failed_with_paths(
    v: &Vehicle,
    e: &AvoidError,
    scenario: &Scenario,
    name: &dyn Fn(usize) -> String,
    paths: Vec<PathSummary>,
) -> VehicleSummary {
    let message = format!("{}: {}", v.id, e.describe(name));
    let obstacle_at = |i: usize| scenario.obstacles.get(i).map(|o| o.center());
    let at = match e {
        AvoidError::StartInside { .. } | AvoidError::Geom(_) => Some(v.start.to_pose().position),
        AvoidError::GoalInside { .. } | AvoidError::Enclosed { end: "goal", .. } => {
            Some(v.goal.to_pose().position)
        }
        AvoidError::Enclosed { .. } => Some(v.start.to_pose().position),
        AvoidError::NoSafePath { obstacle } | AvoidError::SearchLimit { obstacle, .. } => {
            obstacle_at(*obstacle)
        }
        AvoidError::BadObstacle { index, .. } => obstacle_at(*index),
        AvoidError::WaypointInside { obstacle, .. } => obstacle_at(*obstacle),
        AvoidError::TooManyObstacles { .. } | AvoidError::Timed(_) => None,
        AvoidError::Leg { .. } => None,
    };
    VehicleSummary {
        id: v.id.clone(),
        chosen: None,
        reason: message.clone(),
        paths,
        fault: at.filter(|p| p.is_finite()).map(|at| Fault { message, at }),
    }
}

/// The path's word with spaces, arcs about one of `centres` (the obstacles it goes round) in
/// brackets: `"R S [L] S R"`.
pub fn marked_word(path: &Path, centres: &[DVec2]) -> String {
    let mut out = String::new();
    for seg in path.segments() {
        if !out.is_empty() {
            out.push(' ');
        }
        match seg {
            Segment::Line(_) => out.push('S'),
            Segment::Arc(a) => {
                let letter = a.turn.letter();
                let scale = 1e-9 * a.radius.max(1.0);
                if centres.iter().any(|c| c.distance(a.center) <= scale) {
                    out.push('[');
                    out.push(letter);
                    out.push(']');
                } else {
                    out.push(letter);
                }
            }
        }
    }
    out
}

/// A path's curvature profile, for the page's plot: the start heading and, segment by
/// segment, the length flown and the signed curvature (1/radius, positive turning left; 0 on a
/// line), so that the heading grows by curvature · length along each.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Profile {
    /// The heading at the start, degrees anticlockwise from +x.
    pub start_heading: f64,
    /// The segments in order.
    pub pieces: Vec<ProfilePiece>,
}

/// One segment of a [`Profile`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ProfilePiece {
    /// Its arc length, metres.
    pub length: f64,
    /// Its signed curvature, 1/m: σ/ρ with σ = +1 left, −1 right; 0 on a line.
    pub curvature: f64,
}

/// The [`Profile`] of `path`.
pub fn profile(path: &Path) -> Profile {
    let pieces = path
        .segments()
        .iter()
        .map(|seg| match seg {
            Segment::Arc(a) => ProfilePiece {
                length: a.length(),
                curvature: a.turn.sign() / a.radius,
            },
            Segment::Line(l) => ProfilePiece {
                length: l.length(),
                curvature: 0.0,
            },
        })
        .collect();
    Profile {
        start_heading: path.start().heading.to_degrees(),
        pieces,
    }
}

/// What an arc of a path is, in the construction's terms (see [`turn_kind`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TurnKind {
    /// On one of the start's turn circles.
    Start,
    /// On one of the goal's turn circles.
    Goal,
    /// Along obstacle `k`'s safety circle, or round its centre on a circle no tighter than ρ
    /// (the book's avoidance circle, concentric with the obstacle).
    Round(usize),
    /// A turn of radius ρ whose circle contains obstacle `k`'s safety circle (r < ρ) and
    /// touches it: centre ρ − r from the obstacle's (a touching turn).
    Touches(usize),
    /// A turn of radius ρ whose circle meets obstacle `k`'s safety circle at one point
    /// otherwise: from outside (centre ρ + r from the obstacle's), or from inside one no tighter
    /// than ρ (r − ρ), where the path touches that circle at a point.
    Meets(usize),
    /// A turn placed by no obstacle and no pose (a free turn).
    Free,
}

/// What the arc `a` of a path for vehicle `v` among `scenario`'s obstacles is, to a relative
/// 10⁻⁷: start or goal turn circle, round an obstacle's centre, touching a safety circle, or
/// free.
pub fn turn_kind(scenario: &Scenario, v: &Vehicle, a: &veer_core::path::Arc) -> TurnKind {
    use veer_core::geom::{Turn, TurnCircle};
    let rho = v.turn_radius;
    let eps = |x: DVec2, r: f64| 1e-7 * x.abs().max_element().max(r).max(rho).max(1.0);
    let same =
        |c: DVec2, r: f64| a.center.distance(c) <= eps(c, r) && (a.radius - r).abs() <= eps(c, r);
    for (pose, kind) in [
        (v.start.to_pose(), TurnKind::Start),
        (v.goal.to_pose(), TurnKind::Goal),
    ] {
        for turn in [Turn::Left, Turn::Right] {
            let c = TurnCircle::of_pose(&pose, rho, turn);
            if c.turn == a.turn && same(c.center, rho) {
                return kind;
            }
        }
    }
    let obstacles = || scenario.obstacles.iter().enumerate();
    if let Some((k, _)) =
        obstacles().find(|(_, o)| a.center.distance(o.center()) <= eps(o.center(), a.radius))
    {
        return TurnKind::Round(k);
    }
    if (a.radius - rho).abs() > eps(a.center, rho) {
        return TurnKind::Free;
    }
    for (k, o) in obstacles() {
        let (r, d) = (o.safety_radius(), a.center.distance(o.center()));
        let tol = eps(o.center(), rho.max(r));
        if r < rho && (d - (rho - r)).abs() <= tol {
            return TurnKind::Touches(k);
        }
        if (d - (rho + r)).abs() <= tol || (r >= rho && (d - (r - rho)).abs() <= tol) {
            return TurnKind::Meets(k);
        }
    }
    TurnKind::Free
}

/// Where the shortest path found ([`veer_core::avoid::Planner::plan`]) is shorter than the first
/// answer's ([`veer_core::avoid::Planner::plan_first`], the book's construction and the tangent
/// graph), and why: what the panel adds once the page has the refined plan.
#[derive(Clone, Debug, PartialEq)]
pub struct Shorter {
    /// The side of the first conflict it passes.
    pub side: Side,
    /// Its word, arcs round obstacles' centres in brackets (as [`marked_word`]).
    pub word: String,
    /// Metres.
    pub length: f64,
    /// Least distance to any safety circle.
    pub min_clearance: f64,
    /// Its curvature profile.
    pub profile: Profile,
    /// The first answer's length (`None`: the first answer found no path).
    pub first_length: Option<f64>,
    /// The obstacles whose safety circles its turns of radius ρ touch, in flight order.
    pub touches: Vec<usize>,
    /// How many of its turns no obstacle or pose places.
    pub free_turns: usize,
    /// All of it in one sentence.
    pub sentence: String,
}

/// Where each vehicle's plan `best` (of static `scenario`, as [`veer_formats::plan::plan`] plans it: the shortest
/// paths) is shorter than its first answer ([`veer_formats::plan::static_plans`], which the page draws at once),
/// and why ([`shorter`]); `None` for a vehicle where it is not, and for every
/// vehicle of a scene planned whole ([`veer_formats::plan::planned_whole`]: in time, or a
/// route), whose first answer the page does not draw. The page says this once its extras wasm has planned (`crates/extras`).
pub fn shorter_each(
    scenario: &Scenario,
    best: &[Result<VehicleAvoidance, AvoidError>],
) -> Vec<Option<Shorter>> {
    let obstacles = veer_formats::plan::static_obstacles(scenario).ok();
    let (Some(obstacles), false) = (obstacles, veer_formats::plan::planned_whole(scenario)) else {
        return vec![None; best.len()];
    };
    let first = veer_formats::plan::static_plans(scenario, &obstacles);
    (0..best.len())
        .map(|i| {
            let (Some(f), Some(Ok(b))) = (first.get(i), best.get(i)) else {
                return None;
            };
            shorter(scenario, i, f.as_ref(), b, &obstacles)
        })
        .collect()
}

/// How vehicle `index`'s shortest path (`best`) improves on the first answer (`first`), or
/// `None` where it does not (no shorter by more than 10⁻⁹ of its length, or no detour).
pub fn shorter(
    scenario: &Scenario,
    index: usize,
    first: Result<&VehicleAvoidance, &AvoidError>,
    best: &VehicleAvoidance,
    obstacles: &Obstacles,
) -> Option<Shorter> {
    let v = scenario.vehicles.get(index)?;
    let side = best.chosen.as_ref().ok()?.side()?;
    let path = best.chosen_path()?;
    let length = path.length();
    let first_path = first.ok().and_then(VehicleAvoidance::chosen_path);
    let first_length = first_path.map(Path::length);
    if first_length.is_some_and(|f| length >= f * (1.0 - 1e-9)) {
        return None;
    }
    let name = |i: usize| scenario.obstacle_name(i);
    let mut touches = Vec::new();
    let mut round = Vec::new();
    let mut free_turns = 0;
    for seg in path.segments() {
        if let Segment::Arc(a) = seg {
            match turn_kind(scenario, v, a) {
                TurnKind::Touches(k) if !touches.contains(&k) => touches.push(k),
                TurnKind::Round(k) if !round.contains(&k) => round.push(k),
                TurnKind::Free => free_turns += 1,
                _ => {}
            }
        }
    }
    let centres: Vec<DVec2> = round
        .iter()
        .map(|&k| scenario.obstacles[k].center())
        .collect();
    let word = marked_word(path, &centres);
    let mut why = Vec::new();
    if !touches.is_empty() {
        let names = list(touches.iter().map(|&k| name(k)));
        why.push(if touches.len() == 1 {
            format!("a turn of radius ρ = {:.1} m touches {names}'s safety circle instead of circling its centre", v.turn_radius)
        } else {
            format!("turns of radius ρ = {:.1} m touch the safety circles of {names} instead of circling their centres", v.turn_radius)
        });
    }
    match free_turns {
        0 => {}
        1 => why.push("one turn is free, placed where no obstacle sets it".to_owned()),
        n => why.push(format!(
            "{n} turns are free, placed where no obstacle sets them"
        )),
    }
    let first_side = first.ok().and_then(|p| p.chosen.as_ref().ok()?.side());
    if let (Some(f), Some(&c)) = (first_side, best.conflicts.first()) {
        if f != side {
            why.push(format!("it passes {} on the {}", name(c), side.name()));
        }
    }
    if why.is_empty() {
        why.push(format!(
            "it goes round {} more tightly",
            if round.is_empty() {
                "the obstacles".to_owned()
            } else {
                list(round.iter().map(|&k| name(k)))
            }
        ));
    }
    let sentence = match first_length {
        Some(f) => format!(
            "Shorter still: {word}, {length:.1} m, {:.1} m ({:.1} %) shorter than the {} path above: {}.",
            f - length,
            100.0 * (f - length) / f,
            first_side.map_or("chosen", Side::name),
            why.join("; ")
        ),
        None => format!(
            "A wider search found a path: {word}, {length:.1} m, passing on the {}: {}.",
            side.name(),
            why.join("; ")
        ),
    };
    Some(Shorter {
        side,
        word,
        length,
        min_clearance: obstacles.min_clearance(path),
        profile: profile(path),
        first_length,
        touches,
        free_turns,
        sentence,
    })
}

/// "a", "a and b", "a, b and c" (the panel's and Explain's lists).
/// How `stretch` lengthens vehicle `v`'s path to last the team's T, as a clause ("it flies the
/// same path slower", "it first flies 1 whole loiter turn of 50.0 m radius (314.2 m each)",
/// …; the vehicle that sets T "flies its path unchanged, at its top speed"): the one wording
/// of the panel's sentence ([`arrival`]) and of Explain's steps.
pub fn stretch_how(stretch: &Stretch, v: &Vehicle) -> String {
    let rho = v.turn_radius;
    let r = stretch.radius.unwrap_or(rho);
    let top = v.speeds().map_or(f64::INFINITY, |(_, top)| top);
    match stretch.method {
        // T = L / top for the vehicle that sets it: its speed is its top speed, to rounding.
        Method::Speed if stretch.speed >= top * (1.0 - 1e-9) => {
            "it flies its path unchanged, at its top speed".to_owned()
        }
        Method::Speed => "it flies the same path slower".to_owned(),
        Method::Radius => format!(
            "it flies a leg with its turns grown from ρ = {rho:.1} m to {r:.1} m (the length of a Dubins leg grows with its turn radius)"
        ),
        Method::Loiter => {
            let k = stretch.turns.unwrap_or(0);
            format!(
                "it first flies {k} whole loiter turn{} of {r:.1} m radius ({:.1} m each)",
                if k == 1 { "" } else { "s" },
                std::f64::consts::TAU * r
            )
        }
        Method::Waypoint => "it detours round a waypoint beside one of its lines".to_owned(),
    }
}

/// The panel's sentence of a team arriving together ([`Together`], planned from `scenario`):
/// the common time T, what set it, and how each vehicle's path lasts it.
pub fn arrival(scenario: &Scenario, together: &Together) -> String {
    let why = match (together.requested, together.latest) {
        (Some(_), _) => "as asked".to_owned(),
        (None, Some(k)) => format!(
            "{}'s earliest arrival at its top speed",
            scenario.vehicles.get(k).map_or("?", |v| v.id.as_str())
        ),
        (None, None) => "the earliest all can".to_owned(),
    };
    let how: Vec<String> = scenario
        .vehicles
        .iter()
        .zip(&together.stretches)
        .map(|(v, s)| {
            format!(
                "{}: {}, {:.1} m ({:.1} m unstretched) at {:.2} m/s",
                v.id,
                stretch_how(s, v),
                s.path.length(),
                s.unstretched_length,
                s.speed
            )
        })
        .collect();
    format!(
        "Arriving together at T = {:.2} s ({why}): {}.",
        together.time,
        how.join("; ")
    )
}

pub(crate) fn list(items: impl Iterator<Item = String>) -> String {
    let items: Vec<String> = items.collect();
    match items.split_last() {
        None => String::new(),
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} and {last}", rest.join(", ")),
    }
}
