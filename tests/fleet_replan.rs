//! Replanning a fleet with a [`FleetMemo`] kept between plans (as the planning worker does on
//! every change) gives exactly what a fresh plan gives, and reuses the vehicles before the one
//! edited: in priority order a vehicle's plan depends only on the obstacles, the separation,
//! itself and the vehicles before it.

use glam::DVec2;
use veer::fleet::{plan_fleet, plan_fleet_with, FleetMemo, FleetObstacle, FleetVehicle};
use veer::presets::{busy_traffic, preset};

fn inputs(scenario: &veer::scenario::Scenario) -> (Vec<FleetObstacle>, Vec<FleetVehicle>, f64) {
    let (o, v) = scenario.fleet_inputs();
    (o, v, scenario.separation())
}

/// Plans with the memo and afresh, asserts they agree, and returns how many it reused.
fn check(
    memo: &mut FleetMemo,
    obstacles: &[FleetObstacle],
    vehicles: &[FleetVehicle],
    separation: f64,
) -> usize {
    let kept = plan_fleet_with(memo, obstacles, vehicles, separation);
    let fresh = plan_fleet(obstacles, vehicles, separation);
    assert_eq!(kept, fresh);
    memo.reused()
}

#[test]
fn dragging_a_uav_replans_as_afresh_and_keeps_the_uavs_before_it() {
    for (scenario, k) in [
        (preset("gap", 1).unwrap(), 2),
        (preset("swap", 1).unwrap(), 1),
        (busy_traffic(3, 10, 4), 3),
        (busy_traffic(5, 30, 6), 2),
    ] {
        let (obstacles, mut vehicles, separation) = inputs(&scenario);
        let mut memo = FleetMemo::default();
        assert_eq!(check(&mut memo, &obstacles, &vehicles, separation), 0);
        let p0 = vehicles[k].start.position;
        for i in 1..=12 {
            let a = i as f64 / 12.0 * std::f64::consts::TAU;
            vehicles[k].start.position = p0 + 40.0 * DVec2::new(a.sin(), 1.0 - a.cos());
            assert_eq!(check(&mut memo, &obstacles, &vehicles, separation), k);
        }
        // Its goal and turn radius too; and the same inputs again reuse every vehicle.
        vehicles[k].goal.position.y += 25.0;
        assert_eq!(check(&mut memo, &obstacles, &vehicles, separation), k);
        vehicles[k].rho *= 1.1;
        assert_eq!(check(&mut memo, &obstacles, &vehicles, separation), k);
        assert_eq!(
            check(&mut memo, &obstacles, &vehicles, separation),
            vehicles.len()
        );
    }
}

#[test]
fn an_obstacle_moved_or_the_separation_changed_replans_every_uav() {
    let (mut obstacles, vehicles, separation) = inputs(&busy_traffic(2, 10, 4));
    let mut memo = FleetMemo::default();
    check(&mut memo, &obstacles, &vehicles, separation);
    let c0 = obstacles[0].circle.center;
    for i in 1..=6 {
        obstacles[0].circle.center = c0 + DVec2::new(10.0 * i as f64, 0.0);
        assert_eq!(check(&mut memo, &obstacles, &vehicles, separation), 0);
    }
    obstacles[1].velocity.x += 1.0;
    assert_eq!(check(&mut memo, &obstacles, &vehicles, separation), 0);
    assert_eq!(check(&mut memo, &obstacles, &vehicles, separation + 5.0), 0);
    // A heading negated is a new input, even −0 for 0 (compared bit for bit).
    let mut turned = vehicles.clone();
    turned[0].start.heading = -turned[0].start.heading;
    if turned[0].start.heading.to_bits() != vehicles[0].start.heading.to_bits() {
        check(&mut memo, &obstacles, &vehicles, separation + 5.0);
        assert_eq!(check(&mut memo, &obstacles, &turned, separation + 5.0), 0);
    }
}

#[test]
fn uavs_added_or_removed_at_the_end_keep_the_others() {
    let (obstacles, vehicles, separation) = inputs(&busy_traffic(4, 10, 4));
    let mut memo = FleetMemo::default();
    check(&mut memo, &obstacles, &vehicles[..2], separation);
    assert_eq!(check(&mut memo, &obstacles, &vehicles, separation), 2);
    assert_eq!(check(&mut memo, &obstacles, &vehicles[..3], separation), 3);
    // Removing the first changes every vehicle's place in the order: nothing reused.
    assert_eq!(check(&mut memo, &obstacles, &vehicles[1..], separation), 0);
}

#[test]
fn dragging_a_waypoint_replans_its_uav_as_afresh_and_keeps_the_uavs_before_it() {
    let scenario = busy_traffic(3, 10, 4);
    let (obstacles, mut vehicles, separation) = inputs(&scenario);
    let k = 2;
    let (a, b) = (vehicles[k].start.position, vehicles[k].goal.position);
    vehicles[k].waypoints = vec![veer::route::Waypoint {
        position: a.lerp(b, 0.5) + DVec2::new(0.0, 60.0),
        heading: None,
    }];
    let mut memo = FleetMemo::default();
    assert_eq!(check(&mut memo, &obstacles, &vehicles, separation), 0);
    for i in 1..=6 {
        vehicles[k].waypoints[0].position.x += 10.0 * i as f64;
        assert_eq!(check(&mut memo, &obstacles, &vehicles, separation), k);
    }
    // Given a heading, then cleared: each a change.
    vehicles[k].waypoints[0].heading = Some(0.5);
    assert_eq!(check(&mut memo, &obstacles, &vehicles, separation), k);
    vehicles[k].waypoints[0].heading = None;
    assert_eq!(check(&mut memo, &obstacles, &vehicles, separation), k);
    assert_eq!(
        check(&mut memo, &obstacles, &vehicles, separation),
        vehicles.len()
    );
}
