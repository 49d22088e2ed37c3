//! `Segment::bounds`: the box of a segment, arcs bulging past their end points included, which
//! the app's fit and the figures' default view (`scene::bounds`) are made of.

use proptest::prelude::*;
use veer::geom::{Pose, Turn};
use veer::glam::DVec2;
use veer::path::{Arc, Line, Segment};

/// Every point the segment passes, every 1 mm (and its end).
fn points(seg: &Segment) -> Vec<DVec2> {
    let len = seg.length();
    let n = (len / 1e-3).ceil().max(1.0) as usize;
    (0..=n)
        .map(|k| seg.pose_at(len * k as f64 / n as f64, 0.0).position)
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn the_box_holds_every_point_and_each_side_is_touched(
        x in -100.0..100.0f64, y in -100.0..100.0f64, h in -7.0..7.0f64,
        r in 0.5..5.0f64, sweep in 0.0..7.0f64, left in any::<bool>(), line in any::<bool>(),
    ) {
        let start = Pose::new(DVec2::new(x, y), h);
        let seg: Segment = if line {
            Line::from_pose(&start, r * sweep).into()
        } else {
            let turn = if left { Turn::Left } else { Turn::Right };
            Arc::from_pose(&start, r, turn, sweep).into()
        };
        let (lo, hi) = seg.bounds();
        let pts = points(&seg);
        for p in &pts {
            prop_assert!(p.x >= lo.x - 1e-9 && p.y >= lo.y - 1e-9, "{p} below {lo}");
            prop_assert!(p.x <= hi.x + 1e-9 && p.y <= hi.y + 1e-9, "{p} above {hi}");
        }
        // Tight: sampled every 1 mm of arc, a point lies within 1 mm of each side.
        let near = |f: &dyn Fn(&DVec2) -> f64| pts.iter().map(f).fold(f64::INFINITY, f64::min);
        prop_assert!(near(&|p| p.x - lo.x) < 1e-3 && near(&|p| hi.x - p.x) < 1e-3);
        prop_assert!(near(&|p| p.y - lo.y) < 1e-3 && near(&|p| hi.y - p.y) < 1e-3);
    }
}

#[test]
fn a_half_turn_bulges_past_its_ends() {
    // Left from (0, 0) heading east round (0, 10): its top is at y = 20, its east side at x = 10.
    let arc = Arc::from_pose(&Pose::new(DVec2::ZERO, 0.0), 10.0, Turn::Left, 2.0);
    let (lo, hi) = Segment::Arc(arc).bounds();
    assert!((hi.x - 10.0).abs() < 1e-12, "{hi}");
    assert!(lo.y.abs() < 1e-12 && lo.x.abs() < 1e-12, "{lo}");
    let end = arc.end();
    assert!(
        hi.y >= end.y && hi.x > end.x.max(0.0),
        "the bulge, not the ends: {hi} vs {end}"
    );
}
