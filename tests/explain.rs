//! Explain's steps say only what is true of the plan (issue 14): every number in every caption
//! and formula is one the test measures on the plan's own geometry (to the caption's rounding),
//! every obstacle an arc is said to go round is the one its circle is built on, every tangent
//! called inner or outer is one, ties read as ties and "-0.0" never appears. Over every preset
//! and 100 seeded random scenes (static and in time).

mod common;

use common::Rng;
use veer::avoid::{Chosen, Side, VehicleAvoidance};
use veer::explain::{self, About, Step};
use veer::path::{Path, Segment};
use veer::scenario::Scenario;
use veer::timeline::{is_timed, Timeline};

/// The numbers written in `text` (decimal digits only: subscripts and superscripts are not
/// numbers), each with how many decimals it was written to.
fn numbers(text: &str) -> Vec<(f64, usize)> {
    let mut out = Vec::new();
    let b: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < b.len() {
        let starts = b[i].is_ascii_digit()
            && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == '.'));
        if !starts {
            i += 1;
            continue;
        }
        let neg = i > 0 && b[i - 1] == '-';
        let mut j = i;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        let mut decimals = 0;
        if j + 1 < b.len() && b[j] == '.' && b[j + 1].is_ascii_digit() {
            j += 1;
            while j < b.len() && b[j].is_ascii_digit() {
                j += 1;
                decimals += 1;
            }
        }
        let s: String = b[i..j].iter().collect();
        let v: f64 = s.parse().unwrap();
        out.push((if neg { -v } else { v }, decimals));
        i = j;
    }
    out
}

/// Whether `written` (to `decimals`) is `fact` rounded, with a little slack for ties in
/// rounding.
fn rounds_to(written: f64, decimals: usize, fact: f64) -> bool {
    let q = 10f64.powi(decimals as i32);
    (written - fact).abs() <= 0.5 / q + 1e-9 * fact.abs().max(1.0)
        || (written.abs() - fact.abs()).abs() <= 0.5 / q + 1e-9 * fact.abs().max(1.0)
}

/// Checks every number of `text` against `facts`; the numbers that stand for counts
/// (`allowed` integers) pass too.
fn check_numbers(scene: &str, step: &Step, text: &str, facts: &[f64]) {
    for (x, d) in numbers(text) {
        assert!(
            facts.iter().any(|&f| rounds_to(x, d, f)),
            "{scene}: step {:?} says {x} (to {d} decimals), which is none of the plan's numbers {facts:?}:\n{text}",
            step.about
        );
    }
}

/// The obstacles `text` names, by input index.
fn named(s: &Scenario, text: &str) -> Vec<usize> {
    let words: Vec<&str> = text
        .split(|c: char| !(c.is_alphanumeric() || c == '_' || c == '-'))
        .collect();
    (0..s.obstacles.len())
        .filter(|&k| words.contains(&s.obstacles[k].id.as_str()))
        .collect()
}

/// The plan the page draws for vehicle 0: the first answer of a static scene, the plan of a
/// scene planned whole (in time, or a route) otherwise.
fn drawn(s: &Scenario) -> Option<VehicleAvoidance> {
    if veer::plan::planned_whole(s) {
        Timeline::plan(s).ok()?.plans.into_iter().next()?.ok()
    } else {
        let obstacles = veer::plan::static_obstacles(s).ok()?;
        veer::plan::static_plans(s, &obstacles)
            .into_iter()
            .next()?
            .ok()
    }
}

fn check_scene(scene: &str, s: &Scenario) -> usize {
    check_scene_steps(scene, s).len()
}

fn check_scene_steps(scene: &str, s: &Scenario) -> Vec<Step> {
    let timeline = Timeline::plan(s).unwrap();
    let steps = explain::steps(s, &timeline);
    assert!(!steps.is_empty(), "{scene}: no steps");
    let Some(plan) = drawn(s) else {
        return steps;
    };
    let v = &s.vehicles[0];
    let rho = v.turn_radius;
    let speed = if is_timed(s) { v.speed } else { None };
    for step in &steps {
        let text = format!("{} {}", step.caption, step.formula);
        assert!(
            !text.contains("-0.0 ") && !text.contains("-0.0)"),
            "{scene}: -0.0 in {text}"
        );
        assert!(
            !text.contains("NaN") && !text.contains("inf"),
            "{scene}: {text}"
        );
        match step.about {
            About::Direct => {
                // A route's waypoints, counted.
                let stops = s.vehicles[0].waypoints.len() as f64;
                let mut facts = vec![rho, plan.direct.length(), stops];
                for seg in plan.direct.segments() {
                    facts.extend(segment_facts(seg));
                }
                check_numbers(scene, step, &text, &facts);
            }
            About::Meets { obstacle } => {
                let o = &s.obstacles[obstacle];
                assert_eq!(
                    step.emphasis, obstacle as i32,
                    "{scene}: the ring is on the obstacle met"
                );
                assert_eq!(named(s, &text), vec![obstacle], "{scene}: {text}");
                let mut facts = vec![
                    o.radius,
                    o.margin,
                    o.safety_radius(),
                    plan.conflicts.len() as f64 - 1.0,
                ];
                match step.time {
                    None => {
                        // Where the direct path is inside the circle, sampled every 1 cm.
                        let (enter, exit) =
                            inside(&plan.direct, |p| p.distance(o.center()) < o.safety_radius());
                        assert!(
                            enter.is_finite(),
                            "{scene}: the direct path does not enter {}",
                            o.id
                        );
                        // The true ends lie within a sample of those.
                        facts.extend([enter, enter - 0.01, exit, exit + 0.01]);
                        if let Some(t) = plan.timed.as_ref().and_then(|t| t.first_time) {
                            facts.push(t);
                        }
                    }
                    Some(t) => {
                        let speed = speed.unwrap();
                        let uav = plan.direct.pose_at(t * speed).position;
                        let at = o.center_at(t);
                        // At that instant the UAV is on the mover's safety circle, and not
                        // inside it before.
                        assert!(
                            (uav.distance(at) - o.safety_radius()).abs()
                                <= 1e-6 * o.safety_radius().max(1.0),
                            "{scene}: at t = {t} the UAV is {} from {}",
                            uav.distance(at),
                            o.id
                        );
                        let first = (0..10_000).map(|i| t * i as f64 / 10_000.0).find(|&u| {
                            plan.direct
                                .pose_at(u * speed)
                                .position
                                .distance(o.center_at(u))
                                < o.safety_radius() * (1.0 - 1e-6)
                        });
                        assert!(
                            first.is_none(),
                            "{scene}: the UAV is inside {}'s circle earlier, at {first:?}",
                            o.id
                        );
                        let rest = plan
                            .direct
                            .segments()
                            .iter()
                            .map(|seg| sampled_distance(seg, o.center()))
                            .fold(f64::INFINITY, f64::min)
                            - o.safety_radius();
                        if text.contains("At rest") {
                            assert!(rest > 0.0, "{scene}: says clear at rest");
                        }
                        facts.extend([t, speed, uav.x, uav.y, at.x, at.y, rest]);
                    }
                }
                check_numbers(scene, step, &text, &facts);
            }
            About::Segment { side, index } => {
                let side = if side == "left" {
                    Side::Left
                } else {
                    Side::Right
                };
                let c = plan
                    .candidate(side)
                    .expect("a step for a candidate that exists");
                let path = &c.path;
                let segs = path.segments();
                let seg = &segs[index];
                assert_eq!(
                    step.reveal[if side == Side::Left { 0 } else { 1 }],
                    index as i32 + 1
                );
                let mut facts = vec![rho, path.length()];
                facts.extend(segment_facts(seg));
                if let Some(speed) = speed {
                    let s0: f64 = segs[..index].iter().map(Segment::length).sum();
                    facts.extend([s0 / speed, (s0 + seg.length()) / speed, speed]);
                }
                if index == 0 {
                    // The lead sentence may compare with the book's five-segment paths: the test
                    // measures those itself.
                    facts.extend(
                        book_lengths(s, &plan, side)
                            .iter()
                            .flat_map(|&b| [b, b - path.length()]),
                    );
                }
                let names = named(s, &step.caption);
                let first_conflict = plan.conflicts[0];
                match seg {
                    Segment::Line(_) => {
                        let arcs = (index.checked_sub(1).map(|j| &segs[j]), segs.get(index + 1));
                        if let (Some(Segment::Arc(p)), Some(Segment::Arc(n))) = arcs {
                            let d = p.center.distance(n.center);
                            facts.extend([p.radius, n.radius, d]);
                            let inner = p.turn != n.turn;
                            assert!(
                                step.caption.contains(if inner {
                                    "inner tangent"
                                } else {
                                    "outer tangent"
                                }),
                                "{scene}: {}",
                                step.caption
                            );
                            let r = if inner {
                                p.radius + n.radius
                            } else {
                                p.radius - n.radius
                            };
                            let len = (d * d - r * r).max(0.0).sqrt();
                            assert!(
                                (len - seg.length()).abs() <= 1e-6 * d.max(1.0),
                                "{scene}: the tangent's length is not √(d² − r²)"
                            );
                        }
                        let lead_names: Vec<usize> = if index == 0 {
                            names.clone()
                        } else {
                            Vec::new()
                        };
                        assert!(
                            names
                                .iter()
                                .all(|k| lead_names.contains(k) || *k == first_conflict),
                            "{scene}: a tangent names {names:?}: {}",
                            step.caption
                        );
                    }
                    Segment::Arc(a) => {
                        // The obstacle named in the segment's own caption (after the lead).
                        let caption = if index == 0 {
                            own_sentence(&step.caption)
                        } else {
                            step.caption.clone()
                        };
                        for k in named(s, &caption) {
                            let o = &s.obstacles[k];
                            let d = a.center.distance(o.center());
                            facts.extend([o.radius, o.margin, o.safety_radius(), d]);
                            let tol = 1e-6 * o.center().abs().max_element().max(a.radius).max(1.0);
                            if caption.starts_with(&format!("Round {}:", o.id)) {
                                assert!(
                                    d <= tol,
                                    "{scene}: an arc said round {} is not centred on it",
                                    o.id
                                );
                                assert!(
                                    (a.radius - o.safety_radius().max(rho)).abs() <= tol,
                                    "{scene}: its radius is not max(r + margin, ρ)"
                                );
                            } else if caption.contains("touching turn") {
                                assert!(
                                    (d - (rho - o.safety_radius())).abs() <= tol,
                                    "{scene}: said to touch {} but |c − o| = {d}",
                                    o.id
                                );
                            } else if caption.contains("grown turn circle") {
                                assert!(
                                    d + o.safety_radius() <= a.radius + tol,
                                    "{scene}: the grown circle does not hold {}'s safety circle",
                                    o.id
                                );
                                assert!(a.radius > rho, "{scene}: grown but not larger than ρ");
                            } else if let Some(t) = time_after(&caption, "where it will be at t = ")
                            {
                                // A ghost: the mover is there at that time (to the caption's 0.1 s).
                                let off = o.center_at(t).distance(a.center);
                                let slack = o.velocity().length() * 0.05 + tol;
                                let touching = caption.contains("touching");
                                let want = if touching {
                                    (d - (rho - o.safety_radius()))
                                        .abs()
                                        .min((d - (rho + o.safety_radius())).abs())
                                } else {
                                    off
                                };
                                if touching {
                                    facts.push(t);
                                    let g = o.center_at(t);
                                    let dg = a.center.distance(g);
                                    assert!(
                                        (dg - (rho - o.safety_radius())).abs() <= slack
                                            || (dg - (rho + o.safety_radius())).abs() <= slack,
                                        "{scene}: said to touch {}'s ghost at t = {t}: {want}",
                                        o.id
                                    );
                                } else {
                                    assert!(
                                        off <= slack,
                                        "{scene}: {} is {off} m from the arc's centre at t = {t}",
                                        o.id
                                    );
                                    facts.push(t);
                                }
                            } else if caption.starts_with(&format!("Round where {} passes", o.id)) {
                                let t0 = time_after(&caption, "from t = ").unwrap();
                                let t1 = time_after(&caption, "s to t = ").unwrap();
                                let mid = o.center_at(0.5 * (t0 + t1));
                                let slack = o.velocity().length() * 0.1 + tol;
                                assert!(
                                    mid.distance(a.center) <= slack,
                                    "{scene}: the widened ghost's centre is not where {} is",
                                    o.id
                                );
                                let w = a.radius - o.safety_radius();
                                facts.extend([
                                    t0,
                                    t1,
                                    w / o.velocity().length(),
                                    o.velocity().length(),
                                    0.5 * (t1 - t0),
                                ]);
                            } else if caption.contains("touches") {
                                let r = o.safety_radius();
                                assert!(
                                    [rho + r, (r - rho).abs()]
                                        .iter()
                                        .any(|&want| (d - want).abs() <= tol),
                                    "{scene}: said to touch {} at one point, but |c − o| = {d}",
                                    o.id
                                );
                            } else {
                                panic!("{scene}: an arc's caption names {} without saying how: {caption}", o.id);
                            }
                            assert_eq!(
                                step.emphasis, k as i32,
                                "{scene}: the ring is not on the obstacle the arc is about"
                            );
                        }
                        if caption.starts_with("The start arc: on the start's turn circle") {
                            assert!((a.radius - rho).abs() <= 1e-9 * rho, "{scene}");
                            assert!(
                                a.start().distance(v.start.to_pose().position)
                                    <= 1e-6 * rho.max(1.0)
                                    || index > 0,
                                "{scene}"
                            );
                        }
                        if caption.contains("loiter") {
                            let speed = speed.unwrap();
                            facts.extend([a.length() / speed]);
                        }
                        if caption.contains("more than a whole turn") {
                            assert!(a.sweep > std::f64::consts::TAU, "{scene}: {caption}");
                            // How many loops ("2 loops"), counted here.
                            facts.push((a.sweep / std::f64::consts::TAU).floor());
                            if let Some(speed) = speed {
                                facts.push(a.radius * std::f64::consts::TAU / speed);
                            }
                        }
                        // Its circle is drawn with it.
                        assert_eq!(
                            step.circles,
                            vec![[a.center.x, a.center.y, a.radius]],
                            "{scene}"
                        );
                    }
                }
                check_numbers(scene, step, &text, &facts);
            }
            About::Choice => {
                let len = |side| plan.candidate(side).map(|c| c.path.length());
                let mut facts: Vec<f64> = [len(Side::Left), len(Side::Right)]
                    .into_iter()
                    .flatten()
                    .collect();
                if let (Some(l), Some(r)) = (len(Side::Left), len(Side::Right)) {
                    facts.push((l - r).abs());
                    let tie = format!("{l:.1}") == format!("{r:.1}");
                    assert_eq!(
                        step.caption.contains("equally long"),
                        tie,
                        "{scene}: {}",
                        step.caption
                    );
                }
                if let Some(p) = plan.chosen_path() {
                    if let Some(speed) = speed {
                        facts.push(p.length() / speed);
                    }
                }
                match plan.chosen {
                    Ok(Chosen::Left) => assert!(step.caption.contains("left"), "{scene}"),
                    Ok(Chosen::Right) => assert!(step.caption.contains("right"), "{scene}"),
                    _ => {}
                }
                // The "0.1 m" of "to 0.1 m" is the rounding itself.
                facts.push(0.1);
                check_numbers(scene, step, &text, &facts);
            }
            _ => {}
        }
    }
    steps
}

/// The caption of a first segment without its lead sentences (which name the conflict).
fn own_sentence(caption: &str) -> String {
    for lead in [
        "The start arc",
        "The final arc",
        "A tangent",
        "A straight",
        "Round ",
        "A touching",
        "A turn",
        "A free",
        "A loiter",
    ] {
        if let Some(i) = caption.find(lead) {
            return caption[i..].to_owned();
        }
    }
    caption.to_owned()
}

/// The number written after `prefix` in `text`.
fn time_after(text: &str, prefix: &str) -> Option<f64> {
    let i = text.find(prefix)? + prefix.len();
    numbers(&text[i..]).first().map(|n| n.0)
}

/// Length, radius, sweep (degrees and radians) of a segment.
fn segment_facts(seg: &Segment) -> Vec<f64> {
    match seg {
        Segment::Line(l) => vec![l.length()],
        // (2πR: the length of a whole loop, which an arc of more than 360° flies once more.)
        Segment::Arc(a) => vec![
            a.length(),
            a.radius,
            a.sweep,
            a.sweep.to_degrees(),
            a.radius * std::f64::consts::TAU,
        ],
    }
}

/// The least distance from `p` to segment `seg`, sampled every 1 cm (independent of the
/// library's closed form).
fn sampled_distance(seg: &Segment, p: glam::DVec2) -> f64 {
    let n = (seg.length() / 0.01).ceil().max(1.0) as usize;
    (0..=n)
        .map(|i| {
            seg.pose_at(seg.length() * i as f64 / n as f64, 0.0)
                .position
                .distance(p)
        })
        .fold(f64::INFINITY, f64::min)
}

/// The first entry and last exit (arc length) where `inside` holds along `path`, sampled every
/// 1 cm.
fn inside(path: &Path, inside: impl Fn(glam::DVec2) -> bool) -> (f64, f64) {
    let n = (path.length() / 0.01).ceil() as usize;
    let (mut enter, mut exit) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..=n {
        let s = path.length() * i as f64 / n as f64;
        if inside(path.pose_at(s).position) {
            enter = enter.min(s);
            exit = exit.max(s);
        }
    }
    (enter, exit)
}

/// The lengths of the book's five-segment paths round the first conflict on `side`, built
/// here from the poses and the avoidance circle, the safe ones and all.
fn book_lengths(s: &Scenario, plan: &VehicleAvoidance, side: Side) -> Vec<f64> {
    let v = &s.vehicles[0];
    let Some(&k) = plan.conflicts.first() else {
        return Vec::new();
    };
    let o = &s.obstacles[k];
    let avoid =
        veer::avoid::single::avoidance_circle(&o.safety_circle(), v.turn_radius, side.turn());
    veer::avoid::single::five_segment(v.start.to_pose(), v.goal.to_pose(), v.turn_radius, &avoid)
        .map(|p| p.length())
        .collect()
}

#[test]
fn every_number_of_every_preset_step_is_the_plans() {
    let mut steps = 0;
    for p in veer::presets::PRESETS {
        let s = veer::presets::preset(p.id, 1).unwrap();
        steps += check_scene(p.id, &s);
    }
    assert!(steps > 60, "only {steps} steps over the presets");
}

/// A random scene: one UAV and 1–4 obstacles near the line between its poses, sometimes one of
/// them moving across it.
fn random_scene(rng: &mut Rng, moving: bool, near_start: bool) -> Scenario {
    let rho = rng.range(20.0, 90.0);
    let (sx, sy, sh) = (
        rng.range(-100.0, 100.0),
        rng.range(-100.0, 100.0),
        rng.range(-180.0, 180.0),
    );
    let (gx, gy, gh) = (
        sx + rng.range(400.0, 1200.0),
        sy + rng.range(-300.0, 300.0),
        rng.range(-180.0, 180.0),
    );
    let n = 1 + (rng.unit() * 4.0) as usize;
    let mut obstacles = Vec::new();
    for k in 0..n {
        let f = rng.range(0.2, 0.8);
        let (x, y) = (
            sx + f * (gx - sx) + rng.range(-60.0, 60.0),
            sy + f * (gy - sy) + rng.range(-60.0, 60.0),
        );
        // A mover is aimed to be where the UAV flies when it gets there.
        let (velocity, x, y) = if moving && k == 0 {
            let (vx, vy) = (rng.range(-5.0, 5.0), rng.range(5.0, 15.0));
            let t = ((x - sx).hypot(y - sy)) / 20.0 * rng.range(0.9, 1.1);
            (
                format!(r#","velocity":{{"x":{vx},"y":{vy}}}"#),
                x - vx * t,
                y - vy * t,
            )
        } else {
            (String::new(), x, y)
        };
        obstacles.push(format!(
            r#"{{"id":"o{}","x":{x},"y":{y},"radius":{},"margin":{}{velocity}}}"#,
            k + 1,
            rng.range(10.0, 70.0),
            rng.range(0.0, 20.0)
        ));
    }
    if near_start {
        // A small obstacle where a start turn goes: on the book's grown turn circles.
        let a = sh.to_radians() + rng.range(-1.2, 1.2);
        let d = rho * rng.range(0.8, 1.6);
        obstacles.push(format!(
            r#"{{"id":"o{}","x":{},"y":{},"radius":{},"margin":2}}"#,
            n + 1,
            sx + d * a.cos(),
            sy + d * a.sin(),
            rng.range(3.0, 10.0)
        ));
    }
    let speed = if moving { r#","speed":20"# } else { "" };
    let json = format!(
        r#"{{"vehicles":[{{"id":"uav1","start":{{"x":{sx},"y":{sy},"heading":{sh}}},"goal":{{"x":{gx},"y":{gy},"heading":{gh}}},"turn_radius":{rho}{speed}}}],"obstacles":[{}]}}"#,
        obstacles.join(",")
    );
    Scenario::from_json(&json).unwrap()
}

/// Kinds of caption the random scenes must reach (the grown turn circle, rarer, is the
/// start-arc and final-arc presets').
const KINDS: &[&str] = &[
    "The start arc: on the start's turn circle",
    "The final arc",
    "inner tangent",
    "outer tangent",
    "an arc of its avoidance circle",
    "not the book's five-segment shape",
    "would enter",
    "where it will be at t =",
    "shorter than the",
];

#[test]
fn every_number_of_random_scenes_is_the_plans() {
    let mut rng = Rng::new(14);
    let mut steps = 0;
    let mut seen = std::collections::BTreeMap::new();
    for i in 0..100 {
        let s = random_scene(&mut rng, i % 4 == 3, i % 4 == 1);
        if veer::plan::static_obstacles(&s).is_err() {
            continue;
        }
        let inside = s.obstacles.iter().any(|o| {
            let d = |x: f64, y: f64| glam::DVec2::new(x, y).distance(o.center());
            d(s.vehicles[0].start.x, s.vehicles[0].start.y) <= o.safety_radius()
                || d(s.vehicles[0].goal.x, s.vehicles[0].goal.y) <= o.safety_radius()
        });
        if inside {
            continue;
        }
        let checked = check_scene_steps(&format!("random scene {i}: {}", s.to_json()), &s);
        steps += checked.len();
        for st in &checked {
            for kind in KINDS {
                if st.caption.contains(kind) {
                    *seen.entry(*kind).or_insert(0) += 1;
                }
            }
        }
    }
    assert!(steps > 400, "only {steps} steps over the random scenes");
    // The scenes reach every kind of step the construction has.
    for kind in KINDS {
        assert!(
            seen.contains_key(kind),
            "no random scene has a step with {kind:?}: {seen:?}"
        );
    }
}

#[test]
fn the_two_obstacle_preset_names_each_arcs_own_obstacle() {
    let s = veer::presets::preset("two", 1).unwrap();
    let steps = explain::steps(&s, &Timeline::plan(&s).unwrap());
    let rounds: Vec<(String, i32)> = steps
        .iter()
        .filter(|st| {
            matches!(st.about, About::Segment { side: "left", .. })
                && st.caption.contains("Round o")
        })
        .map(|st| (own_sentence(&st.caption)[..8].to_owned(), st.emphasis))
        .collect();
    assert_eq!(
        rounds,
        vec![("Round o1".to_owned(), 0), ("Round o2".to_owned(), 1)]
    );
}

#[test]
fn the_start_arc_preset_names_the_grown_circle() {
    let s = veer::presets::preset("start-arc", 1).unwrap();
    let steps = explain::steps(&s, &Timeline::plan(&s).unwrap());
    let grown = steps
        .iter()
        .find(|st| st.caption.contains("grown turn circle"))
        .expect("a grown turn step");
    assert!(
        grown.caption.contains("radius 146.9 m"),
        "{}",
        grown.caption
    );
    assert!(!steps.iter().any(|st| st.caption.contains(
        "start's turn circle (radius ρ = 50.0 m), turning right (clockwise) through α = 160"
    )));
}

#[test]
fn the_crossing_preset_says_the_conflict_is_in_time() {
    let s = veer::presets::preset("crossing", 1).unwrap();
    let steps = explain::steps(&s, &Timeline::plan(&s).unwrap());
    let meets = steps
        .iter()
        .find(|st| matches!(st.about, About::Meets { .. }))
        .unwrap();
    assert!(
        meets.time.is_some(),
        "the timeline is set to the meeting instant"
    );
    assert!(
        meets.caption.contains("the conflict is in time"),
        "{}",
        meets.caption
    );
    assert!(
        !meets.caption.contains("dashed where it is inside"),
        "{}",
        meets.caption
    );
}

#[test]
fn ties_read_as_ties_and_zero_turns_as_none() {
    let s = veer::presets::preset("straight", 1).unwrap();
    let steps = explain::steps(&s, &Timeline::plan(&s).unwrap());
    let choice = steps.iter().find(|st| st.about == About::Choice).unwrap();
    assert!(
        choice.caption.starts_with("Both sides are equally long"),
        "{}",
        choice.caption
    );
    assert!(!choice.caption.contains("0.0 m shorter"));
    let direct = &steps[0];
    assert!(
        direct.caption.contains("no turn is needed at the start"),
        "{}",
        direct.caption
    );
    assert!(
        !direct.caption.contains("a left turn of 0.0°"),
        "{}",
        direct.caption
    );
}

#[test]
fn a_path_that_is_not_the_books_shape_says_why() {
    // The first scene with ρ = 81: the avoidance circle and the goal's turn circle overlap.
    let s = Scenario::from_json(
        r#"{"vehicles":[{"id":"uav1","start":{"x":0,"y":0,"heading":0},"goal":{"x":1000,"y":0,"heading":0},"turn_radius":81}],
            "obstacles":[{"id":"o1","x":500,"y":0,"radius":80,"margin":20}]}"#,
    )
    .unwrap();
    let steps = explain::steps(&s, &Timeline::plan(&s).unwrap());
    for st in &steps {
        if let About::Segment { index: 0, .. } = st.about {
            let plan = drawn(&s).unwrap();
            let side = if st.reveal[0] == 1 {
                Side::Left
            } else {
                Side::Right
            };
            let c = plan.candidate(side).unwrap();
            let arcs = c
                .path
                .segments()
                .iter()
                .filter(|x| matches!(x, Segment::Arc(_)))
                .count();
            if arcs > 3 {
                assert!(
                    st.caption.contains("not the book's five-segment shape"),
                    "{}",
                    st.caption
                );
            }
        }
    }
}

#[test]
fn the_direct_step_lists_all_six_words_with_the_shortest_marked() {
    let mut rng = Rng::new(6);
    for i in 0..30 {
        let s = random_scene(&mut rng, false, false);
        let steps = explain::steps(&s, &Timeline::plan(&s).unwrap());
        let direct = steps.iter().find(|st| st.about == About::Direct).unwrap();
        let v = &s.vehicles[0];
        let d =
            veer::dubins::Dubins::new(v.start.to_pose(), v.goal.to_pose(), v.turn_radius).unwrap();
        let words: Vec<&str> = direct.words.iter().map(|w| w.word).collect();
        assert_eq!(
            words,
            ["LSL", "LSR", "RSL", "RSR", "RLR", "LRL"],
            "scene {i}"
        );
        for w in &direct.words {
            let want = d.word(w.word.parse().unwrap()).map(|p| p.length());
            assert_eq!(w.length, want, "scene {i}: {}", w.word);
        }
        let marked: Vec<_> = direct.words.iter().filter(|w| w.shortest).collect();
        assert_eq!(marked.len(), 1, "scene {i}");
        let least = direct
            .words
            .iter()
            .filter_map(|w| w.length)
            .fold(f64::INFINITY, f64::min);
        assert_eq!(
            marked[0].length,
            Some(least),
            "scene {i}: the shortest is marked"
        );
        // The direct path drawn is that word (its length, to rounding).
        let plan = drawn(&s).unwrap();
        assert!(
            (plan.direct.length() - least).abs() <= 1e-9 * least.max(1.0),
            "scene {i}"
        );
        // Every other step has no table.
        assert!(steps.iter().filter(|st| !st.words.is_empty()).count() == 1);
    }
}

#[test]
fn the_marks_are_the_points_the_captions_name_and_the_words_are_drawable() {
    let mut rng = Rng::new(9);
    let mut tangents = 0;
    for i in 0..40 {
        let s = random_scene(&mut rng, false, false);
        let Some(plan) = drawn(&s) else { continue };
        let steps = explain::steps(&s, &Timeline::plan(&s).unwrap());
        for st in &steps {
            let mark = |label: &str| {
                st.marks
                    .iter()
                    .find(|m| m.label == label)
                    .map(|m| glam::DVec2::new(m.x, m.y))
            };
            let About::Segment { side, index } = st.about else {
                assert!(st.marks.is_empty() || matches!(st.about, About::Meets { .. }));
                continue;
            };
            let side = if side == "left" {
                Side::Left
            } else {
                Side::Right
            };
            let segs = plan.candidate(side).unwrap().path.segments();
            match &segs[index] {
                Segment::Arc(a) => assert_eq!(mark("c"), Some(a.center), "scene {i}"),
                Segment::Line(l) => {
                    assert_eq!(
                        (mark("T₁"), mark("T₂")),
                        (Some(l.start), Some(l.end)),
                        "scene {i}"
                    );
                    if let (Some(Segment::Arc(p)), Some(Segment::Arc(n))) =
                        (index.checked_sub(1).map(|j| &segs[j]), segs.get(index + 1))
                    {
                        let (c1, c2) = (mark("c₁").unwrap(), mark("c₂").unwrap());
                        // T₁ on the circle before, T₂ on the one after; d is |c₁c₂|.
                        assert!(
                            (c1.distance(l.start) - p.radius).abs() <= 1e-6 * p.radius.max(1.0)
                        );
                        assert!((c2.distance(l.end) - n.radius).abs() <= 1e-6 * n.radius.max(1.0));
                        let d = numbers(&st.caption[st.caption.find("|c₁c₂| = ").unwrap()..])[0].0;
                        assert!(rounds_to(d, 1, c1.distance(c2)), "scene {i}: d = {d}");
                        tangents += 1;
                    }
                }
            }
        }
        // Each word's points run from the start to the goal along a path of its length.
        let v = &s.vehicles[0];
        for w in &steps[0].words {
            let Some(len) = w.length else {
                assert!(w.points.is_empty());
                continue;
            };
            let p = |k: usize| glam::DVec2::from_array(w.points[k]);
            let tol = 1e-6 * len.max(1.0);
            assert!(
                p(0).distance(glam::DVec2::new(v.start.x, v.start.y)) <= tol,
                "{}",
                w.word
            );
            assert!(
                p(48).distance(glam::DVec2::new(v.goal.x, v.goal.y)) <= tol,
                "{}",
                w.word
            );
            let chord: f64 = (1..=48).map(|k| p(k).distance(p(k - 1))).sum();
            assert!(
                chord <= len + tol && chord >= 0.9 * len,
                "{}: {chord} of {len}",
                w.word
            );
        }
    }
    assert!(tangents > 40, "{tangents} tangents");
}

/// A team arriving together ends with how T is found and how each UAV's path lasts it: at T on
/// the timeline, every number of each caption and formula one of the plan's (T, the earliest
/// arrivals and top speeds, each unstretched and flown length and their difference, each speed,
/// ρ and the grown radius or loiter turns), and the choice before them no longer claims the
/// cruise arrival.
#[test]
fn a_team_arriving_together_is_explained_to_its_stretches() {
    for name in ["speed", "radius", "loiter", "mover"] {
        let path = format!(
            "{}/tests/fixtures/arrival/{name}.json",
            env!("CARGO_MANIFEST_DIR")
        );
        let s = Scenario::from_json(&std::fs::read_to_string(path).unwrap()).unwrap();
        let together = veer::plan::together(&s).unwrap();
        let tl = Timeline::of_together(&s, &together);
        let steps = explain::steps(&s, &tl);
        let n = s.vehicles.len();
        let last: Vec<&Step> = steps.iter().rev().take(n + 1).rev().collect();
        assert_eq!(last[0].title, "Arriving together: the time T", "{name}");
        for (k, v) in s.vehicles.iter().enumerate() {
            assert_eq!(last[k + 1].title, format!("Arriving together: {}", v.id));
        }
        let mut facts = vec![together.time];
        facts.extend(&together.earliest);
        for (v, st) in s.vehicles.iter().zip(&together.stretches) {
            facts.extend([
                st.unstretched_length,
                st.path.length(),
                st.path.length() - st.unstretched_length,
                st.speed,
                v.turn_radius,
            ]);
            facts.extend(v.speeds().map(|(_, max)| max));
            facts.extend(st.radius);
            facts.extend(st.radius.map(|r| std::f64::consts::TAU * r));
            facts.extend(st.turns.map(|k| k as f64));
            assert!(
                (st.speed * together.time - st.path.length()).abs() < 1e-6,
                "{name}: L = v·T"
            );
        }
        facts.extend(together.requested);
        // The panel's sentence of it is written from the same plan, in the same words.
        let sentence = veer::summary::arrival(&s, &together);
        assert!(
            sentence.starts_with("Arriving together at T = "),
            "{sentence}"
        );
        check_numbers(name, last[0], &sentence, &facts);
        for (v, st) in s.vehicles.iter().zip(&together.stretches) {
            let how = veer::summary::stretch_how(st, v);
            assert!(sentence.contains(&format!("{}: {how}", v.id)), "{sentence}");
            assert!(
                last.iter().any(|step| step.caption.contains(&how)),
                "Explain says {how}"
            );
        }
        for step in &last {
            assert_eq!(step.about, About::Together, "{name}");
            assert_eq!(step.time, Some(together.time));
            assert!(step.layers.chosen);
            check_numbers(name, step, &step.caption, &facts);
            check_numbers(name, step, &step.formula, &facts);
        }
        for step in &steps {
            assert!(
                !step.caption.contains("It arrives at t ="),
                "{name}: {:?} claims the cruise arrival: {}",
                step.about,
                step.caption
            );
        }
    }
}
