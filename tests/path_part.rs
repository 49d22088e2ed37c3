//! `Path::pieces` and `Path::part`: a path cut between two arc lengths, the one cut the
//! planner's winding, the scene's dashed direct path and the SVG figure's stretches share.
//! Each piece is the stretch of the path it stands for, checked against `Path::pose_at`.

use proptest::prelude::*;
use veer::dubins::Dubins;
use veer::geom::{Pose, Turn};
use veer::glam::DVec2;
use veer::path::{Arc, Line, Path, Segment};

fn close(a: Pose, b: Pose) -> bool {
    let dh = (a.heading - b.heading).rem_euclid(std::f64::consts::TAU);
    (a.position - b.position).length() < 1e-9 && dh.min(std::f64::consts::TAU - dh) < 1e-9
}

/// A path that turns, runs straight, has a zero-length line at 100 m, and turns again.
fn bent() -> Path {
    let start = Pose::new(DVec2::ZERO, 0.0);
    let a = Arc::from_pose(&start, 50.0, Turn::Left, std::f64::consts::FRAC_PI_2);
    let l = Line::from_pose(&a.end_pose(), 100.0 - 25.0 * std::f64::consts::PI);
    let z = Line {
        start: l.end,
        end: l.end,
    };
    let b = Arc::from_pose(
        &Pose::new(l.end, a.end_pose().heading),
        20.0,
        Turn::Right,
        1.0,
    );
    Path::new(start, vec![a.into(), l.into(), z.into(), b.into()])
}

#[test]
fn the_whole_path_is_itself_bit_for_bit_but_for_its_zero_length_segments() {
    let path = bent();
    for seg in path.segments() {
        assert_eq!(seg.part(0.0, seg.length()), *seg);
    }
    let mut without = path.segments().to_vec();
    without.remove(2);
    let without = Path::new(path.start(), without);
    assert_eq!(path.part(0.0, path.length()), without);
    assert_eq!(path.part(f64::NEG_INFINITY, f64::INFINITY), without);
    assert_eq!(without.part(0.0, without.length()), without);
}

#[test]
fn a_zero_length_segment_is_a_piece_where_it_lies_and_no_part_of_a_path() {
    let path = bent();
    let near_100: Vec<_> = path
        .pieces(90.0, 160.0)
        .map(|(a, b, seg)| (a, b, seg.length()))
        .collect();
    assert_eq!(near_100.len(), 3, "{near_100:?}");
    assert!(near_100[1].2 == 0.0 && (near_100[1].0 - 100.0).abs() < 1e-9);
    assert_eq!(path.part(90.0, 160.0).segments().len(), 2);
    // From where it lies: it and the turn after it.
    assert_eq!(path.pieces(100.0, 160.0).count(), 2);
    // Outside the range it is not there.
    assert_eq!(path.pieces(0.0, 50.0).count(), 1);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn each_piece_is_the_stretch_of_the_path_it_stands_for(
        x in -400.0..400.0f64, y in -400.0..400.0f64, h0 in 0.0..6.3f64, h1 in 0.0..6.3f64,
        rho in 5.0..80.0f64, u in 0.0..1.0f64, v in 0.0..1.0f64,
    ) {
        let path = Dubins::new(Pose::new(DVec2::ZERO, h0), Pose::new(DVec2::new(x, y), h1), rho)
            .unwrap()
            .shortest()
            .to_path();
        let len = path.length();
        let (from, to) = (len * u.min(v), len * u.max(v));
        let mut s = from;
        for (a, b, seg) in path.pieces(from, to) {
            prop_assert!((a - s).abs() < 1e-9, "pieces in order, without gaps: {a} after {s}");
            prop_assert!((seg.length() - (b - a)).abs() < 1e-9);
            prop_assert!(close(seg.pose_at(0.0, path.pose_at(a).heading), path.pose_at(a)));
            prop_assert!(close(seg.pose_at(b - a, path.pose_at(b).heading), path.pose_at(b)));
            s = b;
        }
        prop_assert!((s - to).abs() < 1e-9 || from == to);
        let part = path.part(from, to);
        prop_assert!((part.length() - (to - from)).abs() < 1e-9);
        prop_assert!(close(part.start(), path.pose_at(from)));
        prop_assert!(part.join_error() < 1e-9, "the part flies on: G1");
        let radii_kept = part.segments().iter().all(|seg| match seg {
            Segment::Arc(a) => a.radius == rho,
            Segment::Line(_) => true,
        });
        prop_assert!(radii_kept);
    }
}
