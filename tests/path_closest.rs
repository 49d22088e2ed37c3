//! `Path::closest`: the nearest point of a path to a point (the page's hover on a path, and the
//! profile plot's marker). Exact per segment, so no sample of the path is nearer.

use proptest::prelude::*;
use veer::dubins::Dubins;
use veer::geom::Pose;
use veer::glam::DVec2;

#[test]
fn a_point_beside_a_straight_path_projects_onto_it() {
    let path = Dubins::new(
        Pose::new(DVec2::ZERO, 0.0),
        Pose::new(DVec2::new(100.0, 0.0), 0.0),
        10.0,
    )
    .unwrap()
    .shortest()
    .to_path();
    let (s, d) = path.closest(DVec2::new(30.0, 4.0)).unwrap();
    assert!((s - 30.0).abs() < 1e-9 && (d - 4.0).abs() < 1e-9, "{s} {d}");
    // Beyond the end: the end point.
    let (s, d) = path.closest(DVec2::new(103.0, 4.0)).unwrap();
    assert!(
        (s - 100.0).abs() < 1e-9 && (d - 5.0).abs() < 1e-9,
        "{s} {d}"
    );
    assert_eq!(path.closest(DVec2::NAN), None);
}

#[test]
fn on_an_arc_the_projection_is_radial() {
    // A U-turn to the left: a half circle of radius 10 about (0, 10).
    let path = Dubins::new(
        Pose::new(DVec2::ZERO, 0.0),
        Pose::new(DVec2::new(0.0, 20.0), std::f64::consts::PI),
        10.0,
    )
    .unwrap()
    .shortest()
    .to_path();
    assert!((path.length() - std::f64::consts::PI * 10.0).abs() < 1e-9);
    // Outside the circle at the quarter point (10, 10): 3 m away, a quarter of the way round... half.
    let (s, d) = path.closest(DVec2::new(13.0, 10.0)).unwrap();
    assert!(
        (s - path.length() / 2.0).abs() < 1e-9 && (d - 3.0).abs() < 1e-9,
        "{s} {d}"
    );
    // The centre is 10 m from every point of the arc.
    let (_, d) = path.closest(DVec2::new(0.0, 10.0)).unwrap();
    assert!((d - 10.0).abs() < 1e-9);
}

proptest! {
    #[test]
    fn no_sample_of_the_path_is_nearer(
        x0 in -200.0..200.0f64, y0 in -200.0..200.0f64, h0 in 0.0..360.0f64,
        x1 in -200.0..200.0f64, y1 in -200.0..200.0f64, h1 in 0.0..360.0f64,
        rho in 5.0..80.0f64, px in -300.0..300.0f64, py in -300.0..300.0f64,
    ) {
        let path = Dubins::new(Pose::from_degrees(x0, y0, h0), Pose::from_degrees(x1, y1, h1), rho)
            .unwrap()
            .shortest()
            .to_path();
        let p = DVec2::new(px, py);
        let Some((s, d)) = path.closest(p) else { return Ok(()) };
        prop_assert!((0.0..=path.length() + 1e-9).contains(&s));
        prop_assert!((path.pose_at(s).position.distance(p) - d).abs() < 1e-6);
        for pose in path.sample(path.length() / 2000.0 + 1e-3).unwrap() {
            prop_assert!(d <= pose.position.distance(p) + 1e-9, "sample at {:?} nearer than {}", pose, d);
        }
    }
}
