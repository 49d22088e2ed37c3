#![cfg(not(target_arch = "wasm32"))]
//! Simultaneous arrival (issue 17): every vehicle of the team arrives at the same T on a path
//! of length speed × T, flyable and safe in time. The flights are checked here by an
//! independent sampler (positions evaluated from the segments' own numbers, obstacles at
//! p0 + v·t), not by the planner's checks; the radius stretch against the closed-form LSL
//! length of Shkel & Lumelsky (2001) as /work/shared/notes/geometry.md writes it.

use std::f64::consts::{PI, TAU};

use glam::DVec2;
use veer::arrival::{
    grow_radius, loiter_turns, plan_together, ArrivalError, Method, Refusal, TeamVehicle, Together,
    MAX_LOITER_TURNS,
};
use veer::dubins::Word;
use veer::fleet::FleetObstacle;
use veer::geom::{Pose, Turn};
use veer::scenario::Scenario;

#[path = "support/flight.rs"]
mod flight;
use flight::{position, seg_len};

fn fixture(name: &str) -> Scenario {
    let path = format!(
        "{}/tests/fixtures/arrival/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    Scenario::from_json(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn team(s: &Scenario) -> (Vec<FleetObstacle>, Vec<TeamVehicle>) {
    let (obstacles, vehicles) = s.fleet_inputs();
    let team = vehicles
        .into_iter()
        .zip(&s.vehicles)
        .map(|(vehicle, v)| {
            let (min_speed, max_speed) = v.speeds().unwrap();
            TeamVehicle {
                vehicle,
                min_speed,
                max_speed,
            }
        })
        .collect();
    (obstacles, team)
}

fn together(s: &Scenario) -> Result<Together, ArrivalError> {
    let (obstacles, team) = team(s);
    plan_together(&obstacles, &team, s.separation(), s.arrival_time)
}

/// Every requirement of issue 17 checked on `out` for scenario `s`, independently of the
/// planner.
fn check_team(s: &Scenario, out: &Together) {
    let t_arrive = out.time;
    let sep = s.separation();
    for (i, (v, st)) in s.vehicles.iter().zip(&out.stretches).enumerate() {
        let path = &st.path;
        let length: f64 = path.segments().iter().map(seg_len).sum();
        // Arrival at T; length = speed × T.
        assert!((length / st.speed - t_arrive).abs() <= 1e-6, "{}", v.id);
        let want = st.speed * t_arrive;
        assert!(
            (length - want).abs() <= 1e-9 * want.max(1.0),
            "{}: {length} vs {want}",
            v.id
        );
        let (lo, hi) = v.speeds().unwrap();
        assert!(
            st.speed >= lo * (1.0 - 1e-9) && st.speed <= hi * (1.0 + 1e-9),
            "{}",
            v.id
        );
        // Flyable: starts and ends at its poses, G1 joins, no arc tighter than ρ.
        let (start, goal) = (v.start.to_pose(), v.goal.to_pose());
        flight::assert_flyable(
            path,
            (start.position, start.heading),
            (goal.position, goal.heading),
            v.turn_radius,
            1e-6,
            &v.id,
        );
        // Outside every safety circle at every sampled instant.
        let steps = 20_000;
        for k in 0..=steps {
            let t = t_arrive * k as f64 / steps as f64;
            let p = position(path, st.speed, t).unwrap();
            for o in &s.obstacles {
                let d = p.distance(o.center_at(t));
                assert!(
                    d >= o.safety_radius() - 1e-6,
                    "{} in {} at t = {t}: {d}",
                    v.id,
                    o.id
                );
            }
            for (j, other) in out.stretches.iter().enumerate().filter(|&(j, _)| j != i) {
                if let (Some(q), true) = (position(&other.path, other.speed, t), sep > 0.0) {
                    let d = p.distance(q);
                    assert!(
                        d >= sep - 1e-6,
                        "{} and {} at t = {t}: {d}",
                        v.id,
                        s.vehicles[j].id
                    );
                }
            }
        }
    }
}

/// The LSL length at radius r (Shkel & Lumelsky 2001, geometry.md's table), written out here.
fn lsl_length(from: Pose, to: Pose, r: f64) -> f64 {
    let md = |x: f64| x.rem_euclid(TAU);
    let dv = (to.position - from.position) / r;
    let d = dv.length();
    let th = dv.y.atan2(dv.x);
    let (a, b) = (md(from.heading - th), md(to.heading - th));
    let (sa, sb, ca, cb) = (a.sin(), b.sin(), a.cos(), b.cos());
    let p2 = 2.0 + d * d - 2.0 * (a - b).cos() + 2.0 * d * (sa - sb);
    let phi = (cb - ca).atan2(d + sa - sb);
    r * (md(phi - a) + p2.sqrt() + md(b - phi))
}

#[test]
fn vehicles_that_can_absorb_the_difference_by_speed_fly_their_paths_slower() {
    let s = fixture("speed");
    let out = together(&s).unwrap();
    // uav1's 1000 m at 25 m/s: 40 s; uav2's 900 m at 22.5 m/s.
    assert!((out.time - 40.0).abs() < 1e-9, "{}", out.time);
    assert_eq!(out.latest, Some(0));
    for st in &out.stretches {
        assert_eq!(st.method, Method::Speed);
        assert_eq!(st.path.length(), st.unstretched_length);
    }
    assert!((out.stretches[1].speed - 22.5).abs() < 1e-9);
    check_team(&s, &out);
}

#[test]
fn a_dubins_path_is_stretched_by_growing_its_turn_radius() {
    let s = fixture("radius");
    let out = together(&s).unwrap();
    // uav2 flies 450 m straight at 20 m/s: T = 22.5 s; uav1's LSL (432.1 m) grows to 450 m.
    assert!((out.time - 22.5).abs() < 1e-9, "{}", out.time);
    assert_eq!(out.latest, Some(1));
    let st = &out.stretches[0];
    assert_eq!(st.method, Method::Radius, "{st:?}");
    let leg = st.leg.unwrap();
    assert_eq!((leg.first, leg.end, leg.word), (0, 3, Word::Lsl));
    let r = st.radius.unwrap();
    assert!(
        r > 50.0 && leg.bracket[0] <= r && r <= leg.bracket[1],
        "{r} {leg:?}"
    );
    let (from, to) = (s.vehicles[0].start.to_pose(), s.vehicles[0].goal.to_pose());
    // The independent closed form at r is the path flown, and it is 450 m to 1e-9 m.
    assert!((lsl_length(from, to, r) - st.path.length()).abs() < 1e-9);
    assert!(
        (st.path.length() - 450.0).abs() < 1e-9,
        "{}",
        st.path.length()
    );
    // Within the bracket the length rises monotonically through 450 m.
    let [lo, hi] = leg.bracket;
    let mut prev = lsl_length(from, to, lo);
    assert!(prev <= 450.0 && lsl_length(from, to, hi) >= 450.0);
    for k in 1..=100 {
        let len = lsl_length(from, to, lo + (hi - lo) * k as f64 / 100.0);
        assert!(len >= prev, "not monotone at step {k}");
        prev = len;
    }
    check_team(&s, &out);
}

#[test]
fn radius_growth_is_exact_and_monotone_over_a_range_of_targets() {
    let (from, to) = (
        Pose::from_degrees(0.0, 0.0, 0.0),
        Pose::from_degrees(400.0, 100.0, 90.0),
    );
    let mut last_r = 50.0;
    // The LSL at ρ = 50 m is 432.09 m; its first turn wraps from 0 to 2π at r = 100 m, where
    // it is 300 + 50π = 457.08 m.
    for want in [435.0, 440.0, 445.0, 450.0, 455.0] {
        let (p, leg) = grow_radius(from, to, 50.0, want).unwrap();
        assert!((p.length() - want).abs() <= 1e-9, "{want}: {}", p.length());
        assert!((lsl_length(from, to, p.radius()) - want).abs() <= 1e-9);
        assert_eq!(leg.word, Word::Lsl);
        // A longer path needs a larger radius: the method's length grows with r.
        assert!(p.radius() > last_r, "{want}");
        last_r = p.radius();
    }
    // A straight path does not grow with the radius.
    let ahead = Pose::from_degrees(600.0, 0.0, 0.0);
    assert!(grow_radius(from, ahead, 50.0, 700.0).is_none());
}

#[test]
fn loiter_turns_add_the_length_exactly() {
    // ⌊1000 / 2π·50⌋ = 3 turns of 1000 / 6π m.
    let (k, r) = loiter_turns(1000.0, 2000.0, 50.0).unwrap();
    assert_eq!(k, 3);
    assert!((TAU * r * k as f64 - 1000.0).abs() < 1e-9 && r >= 50.0);
    // Less than a turn: one turn of ρ, where the top speed has room for it.
    assert_eq!(loiter_turns(100.0, 400.0, 50.0), Some((1, 50.0)));
    assert_eq!(loiter_turns(100.0, 300.0, 50.0), None);
    // Many turns: at most the limit, wider.
    let (k, r) = loiter_turns(1e7, 2e7, 50.0).unwrap();
    assert_eq!(k, MAX_LOITER_TURNS);
    assert!((TAU * r * k as f64 - 1e7).abs() < 1e-6);
}

#[test]
fn a_straight_path_loiters_on_the_side_clear_of_obstacles() {
    let s = fixture("loiter");
    let out = together(&s).unwrap();
    assert!((out.time - 60.0).abs() < 1e-9);
    let st = &out.stretches[0];
    assert_eq!(st.method, Method::Loiter, "{st:?}");
    // 600 m to add: one turn of 600 / 2π = 95.5 m. The left circle, about (0, 95.5), comes
    // within 31 m of `above` (safety radius 50): the right one is flown.
    assert_eq!((st.turns, st.turn), (Some(1), Some(Turn::Right)));
    assert!((st.radius.unwrap() - 600.0 / TAU).abs() < 1e-9);
    let left = DVec2::new(0.0, 600.0 / TAU);
    assert!((left.distance(DVec2::new(0.0, 160.0)) - 600.0 / TAU).abs() < 50.0);
    assert_eq!(out.stretches[1].method, Method::Speed);
    check_team(&s, &out);
}

#[test]
fn a_short_stretch_of_a_straight_path_detours_round_a_waypoint() {
    let s = fixture("waypoint");
    let out = together(&s).unwrap();
    // uav2's 650 m at 20 m/s: T = 32.5 s. uav1's 600 m line needs 50 m more: a straight path
    // does not grow with the radius, and a loiter turn (2π·50 m) is longer.
    assert!((out.time - 32.5).abs() < 1e-9);
    let st = &out.stretches[0];
    assert_eq!(st.method, Method::Waypoint, "{st:?}");
    let w = st.waypoint.unwrap();
    assert!((w.x - 300.0).abs() < 1e-6 && w.y.abs() > 1.0, "{w}");
    assert!((st.path.length() - 650.0).abs() < 1e-9);
    // The direct LSL has turns of zero length, kept as in `direct`.
    assert_eq!(st.path.word(), "LLSRRSLL");
    check_team(&s, &out);
}

#[test]
fn a_stretch_that_meets_a_mover_gives_way_to_the_next_method() {
    let s = fixture("mover");
    let out = together(&s).unwrap();
    assert_eq!(out.time, 60.0);
    assert_eq!(out.requested, Some(60.0));
    let st = &out.stretches[0];
    // The straight 1000 m at 50/3 m/s is at (500, 0) at t = 30 s, where the intruder is.
    let o = &s.obstacles[0];
    assert_eq!(o.center_at(30.0), DVec2::new(500.0, 0.0));
    assert_eq!(st.unstretched_length, 1000.0);
    // So it flies one turn of ρ first, faster: (1000 + 100π) / 60 m/s.
    assert_eq!(st.method, Method::Loiter, "{st:?}");
    assert_eq!((st.turns, st.radius), (Some(1), Some(50.0)));
    assert!((st.speed - (1000.0 + 100.0 * PI) / 60.0).abs() < 1e-9);
    check_team(&s, &out);
}

#[test]
fn four_uavs_among_ten_moving_obstacles_arrive_together() {
    let mut planned = 0;
    for seed in 1..=4 {
        let mut s = veer::presets::busy_traffic(seed, 10, 4);
        s.arrive_together = true;
        match together(&s) {
            Ok(out) => {
                check_team(&s, &out);
                planned += 1;
            }
            Err(e) => {
                eprintln!("seed {seed}: {e:?}");
                assert!(
                    matches!(e, ArrivalError::NoStretch { .. }),
                    "seed {seed}: {e}"
                )
            }
        }
    }
    assert!(planned >= 3, "only {planned} of 4 scenes planned");
}

#[test]
fn a_requested_time_earlier_than_possible_is_refused_naming_the_vehicle() {
    let s = fixture("too_early");
    match together(&s) {
        Err(ArrivalError::TooEarly {
            vehicle,
            requested,
            earliest,
            ..
        }) => {
            // uav2: 1200 m at its top speed 30 m/s: 40 s.
            assert_eq!(vehicle, 1);
            assert_eq!(requested, 30.0);
            assert!((earliest - 40.0).abs() < 1e-9);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_time_so_late_that_no_stretch_is_safe_is_refused_with_the_reasons() {
    let s = fixture("too_late");
    let Err(ArrivalError::NoStretch {
        vehicle, attempts, ..
    }) = together(&s)
    else {
        panic!("expected a refusal");
    };
    assert_eq!(vehicle, 0);
    // Too slow at L / T = 2 m/s; straight, so no radius; 5400 m to add: 17 loiter turns of
    // 5400 / 34π = 50.6 m, whose circles about (0, ±50.6) cut the safety circles about
    // (0, ±110) of radius 50; a waypoint beside the 600 m line adds at most ~1000 m.
    assert!(attempts.iter().any(|a| a.method == Method::Speed
        && matches!(a.refusal, Refusal::TooSlow { speed, .. } if (speed - 2.0).abs() < 1e-9)));
    assert!(attempts
        .iter()
        .any(|a| a.method == Method::Waypoint && a.refusal == Refusal::NoDetour));
    assert!(attempts
        .iter()
        .any(|a| a.method == Method::Radius && matches!(a.refusal, Refusal::NoRadius { .. })));
    let loiters: Vec<_> = attempts
        .iter()
        .filter(|a| a.method == Method::Loiter)
        .collect();
    assert_eq!(loiters.len(), 2, "{attempts:?}");
    assert!(loiters
        .iter()
        .all(|a| matches!(a.refusal, Refusal::Obstacle { .. })));
}

#[test]
fn a_team_with_a_route_arrives_together_and_still_passes_its_waypoints() {
    let path = format!(
        "{}/tests/fixtures/route/together.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let s = Scenario::from_json(&std::fs::read_to_string(path).unwrap()).unwrap();
    let out = together(&s).unwrap();
    check_team(&s, &out);
    // The survey's stretched path starts a segment at each waypoint.
    let st = &out.stretches[0];
    let route = s.vehicles[0].route();
    assert_eq!(st.stops.len(), route.len());
    for (w, &i) in route.iter().zip(&st.stops) {
        let p = flight::ends(&st.path.segments()[i]).0 .0;
        assert!(p.distance(w.position) <= 1e-9, "{p} vs {}", w.position);
    }
}

/// `veer plan`'s refusal of a time earlier than possible keeps the planner's data: the vehicle
/// and its earliest arrival as numbers, the ids by index, the field it is about; its message is
/// what the CLI prints.
#[test]
fn plan_refuses_an_early_time_with_the_arrival_error_and_its_ids() {
    let s = fixture("too_early");
    let e = veer::plan::plan(&s).unwrap_err();
    let veer::plan::PlanError::Arrival {
        error:
            ArrivalError::TooEarly {
                vehicle,
                earliest,
                requested,
                ..
            },
        vehicles,
        ..
    } = &e
    else {
        panic!("{e:?}");
    };
    assert_eq!(vehicles[*vehicle], "uav2");
    assert_eq!((*requested, (*earliest * 1e6).round() / 1e6), (30.0, 40.0));
    assert_eq!(e.field(), Some("arrival_time"));
    assert!(
        e.to_string()
            .starts_with("arrival_time: vehicle uav2 cannot arrive by 30 s"),
        "{e}"
    );
}
