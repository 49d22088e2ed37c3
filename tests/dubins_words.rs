#![cfg(not(target_arch = "wasm32"))]
//! Hand-checked Dubins cases: each word on its own, each word winning once, the words that
//! cannot exist, and the degenerate cases (coincident poses, a goal on the start's circle).

mod common;

use std::f64::consts::{FRAC_PI_2, FRAC_PI_6, PI, TAU};

use common::pose_err;
use veer::dubins::{self, Dubins, Word};
use veer::geom::GeomError;
use veer::geom::{Pose, Turn};
use veer::path::Segment;

const EPS: f64 = 1e-12;

fn origin() -> Pose {
    Pose::from_degrees(0.0, 0.0, 0.0)
}

fn assert_params(d: &Dubins, word: Word, expected: [f64; 3]) {
    let path = d
        .word(word)
        .unwrap_or_else(|| panic!("{word} should exist"));
    for (got, want) in path.params().iter().zip(expected) {
        assert!(
            (got - want).abs() < EPS,
            "{word}: params {:?}, expected {expected:?}",
            path.params()
        );
    }
    let (dp, dh) = pose_err(&path.end_pose(), &d.goal());
    assert!(
        dp < 1e-12 && dh < 1e-12,
        "{word} misses the goal by {dp}, {dh}"
    );
}

fn assert_shortest(d: &Dubins, word: Word, length: f64) {
    let s = d.shortest();
    assert_eq!(s.word(), word);
    assert!(
        (s.length() - length).abs() < EPS * length.max(1.0),
        "{}",
        s.length()
    );
}

// Goal 10 ahead and 4 to the left, facing back: left circles (0,1) and (10,3), the line
// between them leaves at atan(2/10), and the last turn completes the half turn.
#[test]
fn lsl_half_turn() {
    let d = Dubins::new(origin(), Pose::from_degrees(10.0, 4.0, 180.0), 1.0).unwrap();
    let t = 0.2f64.atan();
    assert_params(&d, Word::Lsl, [t, 104f64.sqrt(), PI - t]);
    assert_shortest(&d, Word::Lsl, 104f64.sqrt() + PI);
}

#[test]
fn rsr_mirror_of_lsl() {
    let d = Dubins::new(origin(), Pose::from_degrees(10.0, -4.0, 180.0), 1.0).unwrap();
    let t = 0.2f64.atan();
    assert_params(&d, Word::Rsr, [t, 104f64.sqrt(), PI - t]);
    assert_shortest(&d, Word::Rsr, 104f64.sqrt() + PI);
}

// Goal 10 ahead, 2 to the left, same heading: circles (0,1) and (10,1), the crossing tangent
// has length √(10² − 2²) and leaves at asin(2/10).
#[test]
fn lsr_lane_change() {
    let d = Dubins::new(origin(), Pose::from_degrees(10.0, 2.0, 0.0), 1.0).unwrap();
    let t = 0.2f64.asin();
    assert_params(&d, Word::Lsr, [t, 96f64.sqrt(), t]);
    assert_shortest(&d, Word::Lsr, 96f64.sqrt() + 2.0 * t);
}

#[test]
fn rsl_lane_change() {
    let d = Dubins::new(origin(), Pose::from_degrees(10.0, -2.0, 0.0), 1.0).unwrap();
    let t = 0.2f64.asin();
    assert_params(&d, Word::Rsl, [t, 96f64.sqrt(), t]);
    assert_shortest(&d, Word::Rsl, 96f64.sqrt() + 2.0 * t);
}

// Left circles (0,1) and (−1, 1 − √3), 2 apart, so the middle circle makes an equilateral
// triangle with them: γ = π/3, middle arc 2π − π/3; the outer arcs are π/6 each.
#[test]
fn lrl_tight_reversal() {
    let s3 = 3f64.sqrt();
    let goal = Pose::from_degrees(-1.0 + s3 / 2.0, 1.5 - s3, 120.0);
    let d = Dubins::new(origin(), goal, 1.0).unwrap();
    assert_params(&d, Word::Lrl, [FRAC_PI_6, 5.0 * PI / 3.0, FRAC_PI_6]);
    assert_shortest(&d, Word::Lrl, TAU);
}

#[test]
fn rlr_tight_reversal() {
    let s3 = 3f64.sqrt();
    let goal = Pose::from_degrees(-1.0 + s3 / 2.0, -(1.5 - s3), -120.0);
    let d = Dubins::new(origin(), goal, 1.0).unwrap();
    assert_params(&d, Word::Rlr, [FRAC_PI_6, 5.0 * PI / 3.0, FRAC_PI_6]);
    assert_shortest(&d, Word::Rlr, TAU);
}

#[test]
fn lengths_scale_with_the_turn_radius() {
    let d = Dubins::new(origin(), Pose::from_degrees(500.0, 100.0, 180.0), 50.0).unwrap();
    assert_shortest(&d, Word::Lsl, 50.0 * (10.0 + PI));
}

// Overlapping circles have no crossing tangent: the goal 1 ahead facing back.
#[test]
fn lsr_and_rsl_do_not_exist_when_circles_overlap() {
    let d = Dubins::new(origin(), Pose::from_degrees(1.0, 0.0, 180.0), 1.0).unwrap();
    assert!(d.word(Word::Lsr).is_none());
    assert!(d.word(Word::Rsl).is_none());
    assert!(d.word(Word::Lsl).is_some() && d.word(Word::Rsr).is_some());
}

// Circles more than 4ρ apart cannot both touch a third circle of radius ρ.
#[test]
fn ccc_words_do_not_exist_far_apart() {
    let d = Dubins::new(origin(), Pose::from_degrees(4.1, 0.0, 0.0), 1.0).unwrap();
    assert!(d.word(Word::Lrl).is_none());
    assert!(d.word(Word::Rlr).is_none());
    // 4 apart exactly (left circles (0,1) and (4,1)): the middle arc is a half turn.
    let d = Dubins::new(origin(), Pose::from_degrees(4.0, 0.0, 0.0), 1.0).unwrap();
    let lrl = d.word(Word::Lrl).expect("touching CCC exists");
    assert!((lrl.params()[1] - PI).abs() < EPS, "{:?}", lrl.params());
}

#[test]
fn coincident_poses_give_a_zero_length_path() {
    // Headings that differ by whole turns are the same pose.
    for turns in [0.0, 360.0, -720.0] {
        let p = Pose::from_degrees(3.0, -7.0, 37.0);
        let q = Pose::from_degrees(3.0, -7.0, 37.0 + turns);
        let s = dubins::shortest(p, q, 20.0).unwrap();
        assert_eq!(s.length(), 0.0, "heading offset {turns}");
        let end = s.to_path().end_pose();
        assert!((end.position - p.position).length() < 1e-13 * 20.0);
        assert!(common::angle_err(end.heading, p.heading) < 1e-12);
    }
}

// The goal lies a quarter turn along the start's right circle: the path is that arc.
#[test]
fn goal_on_the_start_circle_is_one_arc() {
    let d = Dubins::new(origin(), Pose::from_degrees(1.0, -1.0, -90.0), 1.0).unwrap();
    let s = d.shortest();
    assert!((s.length() - FRAC_PI_2).abs() < EPS);
    let path = s.to_path();
    let nonzero: Vec<&Segment> = path
        .segments()
        .iter()
        .filter(|seg| seg.length() > EPS)
        .collect();
    assert_eq!(nonzero.len(), 1);
    match nonzero[0] {
        Segment::Arc(a) => assert_eq!(a.turn, Turn::Right),
        Segment::Line(_) => panic!("expected an arc"),
    }
    // The same quarter turn as RSR on its own: no full loop on either arc.
    let rsr = d.word(Word::Rsr).unwrap();
    assert!((rsr.length() - FRAC_PI_2).abs() < EPS, "{:?}", rsr.params());
}

// The goal straight ahead on the start's heading: one line, no turns (and no loops).
#[test]
fn goal_straight_ahead_is_one_line() {
    let d = Dubins::new(
        Pose::from_degrees(1.0, 1.0, 45.0),
        Pose::from_degrees(11.0, 11.0, 45.0),
        3.0,
    )
    .unwrap();
    for w in [Word::Lsl, Word::Rsr] {
        let p = d.word(w).unwrap();
        assert!(
            (p.length() - 200f64.sqrt()).abs() < 1e-12,
            "{w}: {:?}",
            p.params()
        );
    }
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let p = origin();
    let q = Pose::from_degrees(10.0, 0.0, 0.0);
    let nan = f64::NAN;
    assert!(matches!(
        Dubins::new(Pose::from_xy(nan, 0.0, 0.0), q, 1.0),
        Err(GeomError::NonFinite {
            name: "start",
            part: "x",
            ..
        })
    ));
    assert!(matches!(
        Dubins::new(p, Pose::from_xy(0.0, 0.0, f64::INFINITY), 1.0),
        Err(GeomError::NonFinite {
            name: "goal",
            part: "heading",
            ..
        })
    ));
    for rho in [0.0, -1.0, -0.0] {
        assert!(matches!(
            Dubins::new(p, q, rho),
            Err(GeomError::NotPositive { .. })
        ));
    }
    assert!(matches!(
        Dubins::new(p, q, nan),
        Err(GeomError::NonFinite { .. })
    ));
    // Finite numbers whose ratio overflows.
    let far = Pose::from_xy(1e308, 0.0, 0.0);
    assert!(Dubins::new(p, far, 1e-10).is_err());
    let msg = Dubins::new(p, q, -2.0).unwrap_err().to_string();
    assert!(msg.contains("turn radius") && msg.contains("-2"), "{msg}");
}

#[test]
fn words_print_and_parse() {
    for w in Word::ALL {
        assert_eq!(w.as_str().parse::<Word>().unwrap(), w);
        assert_eq!(w.to_string(), w.as_str());
        assert_eq!(w.as_str().chars().nth(1) == Some('S'), !w.is_ccc());
    }
    assert!("LLL".parse::<Word>().is_err());
}

#[test]
fn path_model_of_a_dubins_path() {
    let rho = 2.0;
    let d = Dubins::new(origin(), Pose::from_degrees(20.0, 4.0, 0.0), rho).unwrap();
    let dp = d.word(Word::Lsr).unwrap();
    let path = dp.to_path();
    assert_eq!(path.word(), "LSR");
    assert!((path.length() - dp.length()).abs() < EPS);
    let [a, b, _] = dp.segment_lengths();
    assert_eq!(path.curvature_at(0.5 * a), 1.0 / rho);
    assert_eq!(path.curvature_at(a + 0.5 * b), 0.0);
    assert_eq!(path.curvature_at(path.length()), -1.0 / rho);
    for s in [0.0, -5.0] {
        let (dp_, dh) = pose_err(&path.pose_at(s), &origin());
        assert!(dp_ < 1e-15 && dh < 1e-15);
    }
    let (dp_, dh) = pose_err(&path.pose_at(path.length() + 5.0), &d.goal());
    assert!(dp_ < 1e-12 && dh < 1e-12);
    // Samples: 0, step, ..., and the end.
    let step = 1.0;
    let samples = path.sample(step).unwrap();
    assert_eq!(samples.len(), path.length().floor() as usize + 2);
    assert_eq!(samples[0], path.pose_at(0.0));
    assert_eq!(*samples.last().unwrap(), path.end_pose());
    for w in samples.windows(2) {
        assert!((w[1].position - w[0].position).length() <= step + 1e-12);
    }
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e-300] {
        assert!(path.sample(bad).is_err(), "step {bad}");
    }
}
