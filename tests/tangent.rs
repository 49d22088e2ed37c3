#![cfg(not(target_arch = "wasm32"))]
//! Tangent lines between oriented circles: hand-checked cases, existence conditions, and the
//! defining properties on random circles.

use glam::DVec2;
use proptest::prelude::*;
use veer::geom::{tangent, Tangent, Turn, TurnCircle};

fn circle(x: f64, y: f64, r: f64, turn: Turn) -> TurnCircle {
    TurnCircle::new(DVec2::new(x, y), r, turn)
}

/// The defining properties: it leaves from circle 1 and arrives on circle 2, is straight with
/// the stated heading and length, and at both ends the heading is the circle's direction of
/// travel (so flying circle, line, circle never reverses).
fn check(c1: &TurnCircle, c2: &TurnCircle, t: &Tangent) {
    let tol = 1e-9
        * (1.0
            + c1.center.abs().max_element()
            + c2.center.abs().max_element()
            + c1.radius
            + c2.radius);
    assert!(
        ((t.start - c1.center).length() - c1.radius).abs() < tol,
        "{t:?}"
    );
    assert!(
        ((t.end - c2.center).length() - c2.radius).abs() < tol,
        "{t:?}"
    );
    assert!(((t.end - t.start).length() - t.length).abs() < tol, "{t:?}");
    let dir = DVec2::from_angle(t.heading);
    if t.length > tol {
        let v = (t.end - t.start).normalize();
        assert!((v - dir).length() < 1e-9, "{t:?}");
    }
    for c in [c1, c2] {
        let p = if std::ptr::eq(c, c1) { t.start } else { t.end };
        let travel = DVec2::from_angle(c.heading_at(c.circle().angle_of(p)));
        assert!((travel - dir).length() < 1e-9, "{c:?} {t:?}");
    }
}

#[test]
fn outer_tangent_of_equal_circles_is_parallel_to_the_centre_line() {
    let c1 = circle(0.0, 0.0, 1.0, Turn::Left);
    let c2 = circle(10.0, 0.0, 1.0, Turn::Left);
    let t = tangent(&c1, &c2).unwrap();
    assert_eq!(t.length, 10.0);
    assert_eq!(t.heading, 0.0);
    // Flying counter-clockwise and heading +x, the vehicle is below the centre.
    assert!((t.start - DVec2::new(0.0, -1.0)).length() < 1e-15);
    assert!((t.end - DVec2::new(10.0, -1.0)).length() < 1e-15);
    let r = tangent(
        &circle(0.0, 0.0, 1.0, Turn::Right),
        &circle(10.0, 0.0, 1.0, Turn::Right),
    )
    .unwrap();
    assert!((r.start - DVec2::new(0.0, 1.0)).length() < 1e-15);
}

// Radii 1 and 3, centres 10 apart: k = 2, L = √96, the line climbs at asin(2/10).
#[test]
fn outer_tangent_of_different_radii() {
    let c1 = circle(0.0, 0.0, 1.0, Turn::Left);
    let c2 = circle(10.0, 0.0, 3.0, Turn::Left);
    let t = tangent(&c1, &c2).unwrap();
    assert!((t.length - 96f64.sqrt()).abs() < 1e-14);
    assert!((t.heading + 0.2f64.asin()).abs() < 1e-14);
    check(&c1, &c2, &t);
}

// Left radius 1 to right radius 3, centres 10 apart: k = −4, L = √84.
#[test]
fn inner_tangent_of_different_radii() {
    let c1 = circle(0.0, 0.0, 1.0, Turn::Left);
    let c2 = circle(10.0, 0.0, 3.0, Turn::Right);
    let t = tangent(&c1, &c2).unwrap();
    assert!((t.length - 84f64.sqrt()).abs() < 1e-14);
    assert!((t.heading - 0.4f64.asin()).abs() < 1e-14);
    check(&c1, &c2, &t);
}

#[test]
fn inner_tangent_needs_separate_circles() {
    let c1 = circle(0.0, 0.0, 1.0, Turn::Left);
    assert!(tangent(&c1, &circle(3.9, 0.0, 3.0, Turn::Right)).is_none());
    // Touching: a zero-length tangent at the touching point, across the centre line.
    let c2 = circle(4.0, 0.0, 3.0, Turn::Right);
    let t = tangent(&c1, &c2).unwrap();
    assert_eq!(t.length, 0.0);
    assert!((t.start - DVec2::new(1.0, 0.0)).length() < 1e-15);
    assert!((t.heading - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    check(&c1, &c2, &t);
}

#[test]
fn outer_tangent_needs_neither_circle_strictly_inside_the_other() {
    let big = circle(0.0, 0.0, 5.0, Turn::Left);
    assert!(tangent(&big, &circle(1.0, 0.0, 1.0, Turn::Left)).is_none());
    // Internally touching at (5, 0).
    let small = circle(4.0, 0.0, 1.0, Turn::Left);
    let t = tangent(&big, &small).unwrap();
    assert_eq!(t.length, 0.0);
    assert!((t.start - DVec2::new(5.0, 0.0)).length() < 1e-15);
    check(&big, &small, &t);
    // Concentric, and the same circle: no (unique) tangent.
    assert!(tangent(&big, &circle(0.0, 0.0, 2.0, Turn::Left)).is_none());
    assert!(tangent(&big, &big).is_none());
}

fn turn() -> impl Strategy<Value = Turn> {
    prop_oneof![Just(Turn::Left), Just(Turn::Right)]
}

fn any_circle() -> impl Strategy<Value = TurnCircle> {
    (-100.0..100.0f64, -100.0..100.0f64, 0.1..30.0f64, turn())
        .prop_map(|(x, y, r, t)| circle(x, y, r, t))
}

proptest! {
    #[test]
    fn tangent_exists_exactly_when_d_at_least_abs_k(c1 in any_circle(), c2 in any_circle()) {
        let d = (c2.center - c1.center).length();
        let k = c2.signed_radius() - c1.signed_radius();
        match tangent(&c1, &c2) {
            Some(t) => {
                prop_assert!(d >= k.abs() * (1.0 - 1e-9));
                check(&c1, &c2, &t);
            }
            None => prop_assert!(d < k.abs() * (1.0 + 1e-9) || d == 0.0),
        }
    }
}
