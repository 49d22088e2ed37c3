//! The scene module as a specification: what a scenario and its plans turn into, layer by layer.
#![cfg(not(target_arch = "wasm32"))]

use glam::DVec2;
use veer::avoid::{Chosen, VehicleAvoidance};
use veer::camera::Camera;
use veer::draw::{Glyph, StrokeInstance, StrokeShape};
use veer::edit::Target;
use veer::scenario::Scenario;
use veer::scene::{self, Layer, Options, Scene};
use veer::theme::Theme;

const EXAMPLE: &str = include_str!("fixtures/scenario.json");

/// Each vehicle's static plan, as the page draws them.
fn plans(s: &Scenario) -> Vec<Option<VehicleAvoidance>> {
    veer::plan::drawn_plans(s).expect("valid obstacles")
}

fn built(s: &Scenario, options: &Options) -> Scene {
    let camera = Camera::fit(
        DVec2::new(-100.0, -100.0),
        DVec2::new(500.0, 200.0),
        [900, 600],
        20.0,
    );
    let mut scene = Scene::default();
    scene::build(
        &mut scene,
        s,
        &plans(s),
        &camera,
        &Theme::default(),
        options,
    );
    scene
}

fn length(s: &StrokeInstance) -> f64 {
    match s.shape {
        StrokeShape::Line { start, end } => {
            f64::from(((end[0] - start[0]).powi(2) + (end[1] - start[1]).powi(2)).sqrt())
        }
        StrokeShape::Arc { radius, sweep, .. } => f64::from(radius * sweep.abs()),
    }
}

fn midpoint(s: &StrokeInstance) -> DVec2 {
    match s.shape {
        StrokeShape::Line { start, end } => {
            DVec2::new(f64::from(start[0] + end[0]), f64::from(start[1] + end[1])) / 2.0
        }
        StrokeShape::Arc {
            center,
            radius,
            start_angle,
            sweep,
        } => {
            let a = f64::from(start_angle + sweep / 2.0);
            DVec2::new(f64::from(center[0]), f64::from(center[1]))
                + f64::from(radius) * DVec2::new(a.cos(), a.sin())
        }
    }
}

#[test]
fn every_scene_has_all_layers_in_the_specified_order() {
    let example = Scenario::from_json(EXAMPLE).unwrap();
    let empty = Scenario::from_json(r#"{"vehicles":[],"obstacles":[]}"#).unwrap();
    for s in [&example, &empty] {
        let scene = built(s, &Options::default());
        assert_eq!(scene.layers, Layer::ALL.to_vec());
        assert_eq!(scene.frame.layers().count(), Layer::ALL.len());
    }
}

#[test]
fn an_obstacle_on_the_path_gives_an_unsafe_direct_path_and_both_candidates() {
    let s = Scenario::from_json(EXAMPLE).unwrap();
    let plan = plans(&s).remove(0).unwrap();
    assert_eq!(
        plan.conflicts,
        vec![0],
        "the example's obstacle cuts the direct path"
    );
    let theme = Theme::default();
    let scene = built(&s, &Options::default());

    // Direct: grey; dashed exactly where it is inside the safety circle.
    let direct = scene.strokes(Layer::Direct);
    assert!(direct.iter().all(|d| d.color == theme.direct_path));
    let dashed: Vec<_> = direct.iter().filter(|d| d.dash_px > 0.0).collect();
    assert!(!dashed.is_empty(), "the unsafe part is dashed");
    let unsafe_len: f64 = plan.hits.iter().map(|h| h.s_exit - h.s_enter).sum();
    let dashed_len: f64 = dashed.iter().map(|d| length(d)).sum();
    assert!(
        (dashed_len - unsafe_len).abs() < 1e-3,
        "{dashed_len} vs {unsafe_len}"
    );
    let safety = s.obstacles[0].safety_radius();
    for d in &dashed {
        assert!((midpoint(d) - s.obstacles[0].center()).length() < safety + 1e-3);
    }
    let total: f64 = direct.iter().map(length).sum();
    assert!((total - plan.direct.length()).abs() < 1e-3);

    // Candidates: the left one solid blue, the right one dashed vermillion.
    let cands = scene.strokes(Layer::Candidates);
    let left: Vec<_> = cands
        .iter()
        .filter(|c| c.color == theme.left_path)
        .collect();
    let right: Vec<_> = cands
        .iter()
        .filter(|c| c.color == theme.right_path)
        .collect();
    assert!(
        !left.is_empty() && !right.is_empty(),
        "both candidates are drawn"
    );
    assert!(left.iter().all(|c| c.dash_px == 0.0));
    assert!(
        right.iter().all(|c| c.dash_px > 0.0),
        "the right one also differs in pattern"
    );
    assert_eq!(left.len() + right.len(), cands.len());

    // Chosen: the chosen side's colour, wider than the candidates, solid, and as long as its path.
    let chosen = scene.strokes(Layer::Chosen);
    let side_color = match plan.chosen {
        Ok(Chosen::Left) => theme.left_path,
        Ok(Chosen::Right) => theme.right_path,
        other => panic!("expected a detour, got {other:?}"),
    };
    assert!(!chosen.is_empty());
    assert!(chosen
        .iter()
        .all(|c| c.color == side_color && c.dash_px == 0.0));
    assert!(chosen[0].half_width_px > cands[0].half_width_px);
    let chosen_len: f64 = chosen.iter().map(length).sum();
    assert!((chosen_len - plan.chosen_path().unwrap().length()).abs() < 1e-3);

    // Poses: a filled start glyph and an outlined goal glyph, at their headings.
    let poses = scene.glyphs(Layer::Poses);
    assert_eq!(poses.len(), 2);
    assert_eq!(
        (poses[0].glyph, poses[1].glyph),
        (Glyph::Aircraft, Glyph::AircraftOutline)
    );
    assert!((poses[1].heading - std::f32::consts::FRAC_PI_2).abs() < 1e-6);
    assert_eq!(poses[1].center, [400.0, 100.0]);

    // Obstacles are discs under dashed safety rings.
    assert_eq!(scene.discs(Layer::Obstacles).len(), 1);
    let rings = scene.strokes(Layer::SafetyCircles);
    assert_eq!(rings.len(), 1);
    assert!(matches!(rings[0].shape, StrokeShape::Arc { radius, .. } if radius == 40.0));
}

#[test]
fn toggles_hide_what_they_name() {
    let s = Scenario::from_json(EXAMPLE).unwrap();
    let theme = Theme::default();
    let options = Options {
        shown: veer::scene::Shown {
            left: false,
            direct: false,
            grid: false,
            ..veer::scene::Shown::default()
        },
        ..Options::default()
    };
    let scene = built(&s, &options);
    assert!(scene
        .strokes(Layer::Candidates)
        .iter()
        .all(|c| c.color == theme.right_path));
    assert!(scene.strokes(Layer::Direct).is_empty());
    assert!(scene.strokes(Layer::Grid).is_empty() && scene.labels.is_empty());
    assert!(scene.strokes(Layer::Construction).is_empty());
    let with = built(
        &s,
        &Options {
            shown: veer::scene::Shown {
                construction: true,
                ..veer::scene::Shown::default()
            },
            ..Options::default()
        },
    );
    // Two turn circles at each of the two poses, the flown ones wider; for each candidate its
    // avoidance circles with an arrowhead (two barbs) on the arc, and a dot at each join.
    let plan = plans(&s)[0].clone().unwrap();
    let construction = with.strokes(Layer::Construction);
    let turn_circles = &construction[..4];
    assert_eq!(
        turn_circles
            .iter()
            .filter(|c| c.half_width_px > 0.5)
            .count(),
        2,
        "the first and last arcs of the chosen path are on two of them"
    );
    let middle_arcs: usize = plan
        .candidates
        .iter()
        .map(|c| {
            let segs = c.path.segments();
            segs[1..segs.len() - 1]
                .iter()
                .filter(|s| matches!(s, veer::path::Segment::Arc(_)))
                .count()
        })
        .sum();
    assert!(middle_arcs >= 2, "both candidates go round the obstacle");
    assert_eq!(construction.len(), 4 + 3 * middle_arcs);
    let joins: usize = plan
        .candidates
        .iter()
        .map(|c| c.path.segments().len())
        .sum();
    assert_eq!(with.discs(Layer::Construction).len(), joins);
    // The avoidance circles are centred on the obstacle.
    let o = s.obstacles[0].center();
    let avoidance: Vec<_> = construction[4..]
        .iter()
        .filter_map(|k| match k.shape {
            StrokeShape::Arc { center, radius, .. } => Some((center, radius)),
            StrokeShape::Line { .. } => None,
        })
        .collect();
    assert_eq!(avoidance.len(), middle_arcs);
    for (center, radius) in avoidance {
        assert!((DVec2::new(f64::from(center[0]), f64::from(center[1])) - o).length() < 1e-3);
        assert!(f64::from(radius) >= s.obstacles[0].safety_radius() - 1e-3);
    }
    // Notes: the chosen path's segments, letter and length, and an arc's sweep α in degrees
    // ("L 78.5 m · 90°"), beside each (none without the construction layer).
    let chosen = plan.chosen_path().unwrap();
    assert!(built(&s, &Options::default()).notes.is_empty());
    assert!(!with.notes.is_empty() && with.notes.len() <= chosen.segments().len());
    for n in &with.notes {
        let (letter, rest) = n.text.split_once(' ').unwrap();
        assert!(["L", "R", "S"].contains(&letter), "{}", n.text);
        let (rest, sweep) = match rest.split_once(" · ") {
            Some((r, deg)) => (r, Some(deg.trim_end_matches('°').parse::<f64>().unwrap())),
            None => (rest, None),
        };
        assert_eq!(sweep.is_some(), letter != "S", "{}", n.text);
        let length: f64 = rest.trim_end_matches(" m").parse().unwrap();
        assert!(
            chosen
                .segments()
                .iter()
                .any(|seg| seg.letter().to_string() == letter
                    && (seg.length() - length).abs() <= 0.05
                    && match (seg, sweep) {
                        (veer::path::Segment::Arc(a), Some(d)) =>
                            (a.sweep.to_degrees() - d).abs() <= 0.5,
                        (veer::path::Segment::Line(_), None) => true,
                        _ => false,
                    }),
            "{}",
            n.text
        );
    }
}

#[test]
fn the_explain_steps_can_build_candidates_segment_by_segment_and_hold_back_the_choice() {
    let s = Scenario::from_json(EXAMPLE).unwrap();
    let theme = Theme::default();
    let all = built(&s, &Options::default());
    let plan = plans(&s)[0].clone().unwrap();
    let left = plan.candidate(veer::avoid::Side::Left).unwrap();
    let lefts = |scene: &Scene| {
        scene
            .strokes(Layer::Candidates)
            .iter()
            .filter(|k| k.color == theme.left_path)
            .map(length)
            .sum::<f64>()
    };
    for k in 0..=left.path.segments().len() {
        let scene = built(
            &s,
            &Options {
                reveal: [k, 0],
                ..Options::default()
            },
        );
        let want: f64 = left.path.segments()[..k].iter().map(|s| s.length()).sum();
        assert!(
            (lefts(&scene) - want).abs() < 1e-2,
            "{k} segments: {} vs {want}",
            lefts(&scene)
        );
        assert!(scene
            .strokes(Layer::Candidates)
            .iter()
            .all(|c| c.color != theme.right_path));
    }
    assert!((lefts(&all) - left.path.length()).abs() < 1e-2);
    // The choice held back, and an obstacle ringed.
    let held = built(
        &s,
        &Options {
            show_chosen: false,
            emphasis: Some(0),
            ..Options::default()
        },
    );
    assert!(held.strokes(Layer::Chosen).is_empty() && !all.strokes(Layer::Chosen).is_empty());
    let rings = held.discs(Layer::Highlights);
    assert_eq!(rings.len(), 1);
    assert_eq!(rings[0].center, [200.0, 40.0]);
}

#[test]
fn hover_and_selection_ring_what_they_point_at() {
    let s = Scenario::from_json(EXAMPLE).unwrap();
    let options = Options {
        hover: Some(Target::Obstacle(0)),
        selected: Some(Target::Goal(0)),
        ..Options::default()
    };
    let scene = built(&s, &options);
    let rings = scene.discs(Layer::Highlights);
    assert_eq!(rings.len(), 2);
    assert_eq!(rings[0].center, [200.0, 40.0]);
    assert!(rings[0].radius > 40.0, "outside the safety circle");
    assert_eq!(rings[1].center, [400.0, 100.0]);
    assert!(
        rings[1].stroke_px > rings[0].stroke_px,
        "the selection is bolder"
    );
    // Out-of-range targets are ignored, not a panic.
    let stale = Options {
        hover: Some(Target::Obstacle(7)),
        selected: Some(Target::Start(3)),
        ..Options::default()
    };
    assert!(built(&s, &stale).discs(Layer::Highlights).is_empty());
}

#[test]
fn grid_labels_name_the_lines_in_metres() {
    let scene = built(&Scenario::from_json(EXAMPLE).unwrap(), &Options::default());
    assert!(!scene.labels.is_empty());
    assert!(scene.labels.iter().any(|l| l.text == "0 m"));
    assert_eq!(scene.labels.len(), scene.strokes(Layer::Grid).len());
}

#[test]
fn ten_thousand_obstacles_build_with_the_same_number_of_draw_calls() {
    let many = |n: usize| {
        let obstacles: Vec<String> = (0..n)
            .map(|i| {
                format!(
                    r#"{{"id":"o{i}","x":{},"y":{},"radius":2,"margin":1}}"#,
                    1000 + (i % 100) * 10,
                    (i / 100) * 10
                )
            })
            .collect();
        let json = format!(
            r#"{{"vehicles":[{{"id":"u","start":{{"x":0,"y":0,"heading":0}},"goal":{{"x":400,"y":100,"heading":90}},"turn_radius":50}}],"obstacles":[{}]}}"#,
            obstacles.join(",")
        );
        Scenario::from_json(&json).unwrap()
    };
    let small = built(&many(10), &Options::default());
    let large = built(&many(10_000), &Options::default());
    assert_eq!(large.discs(Layer::Obstacles).len(), 10_000);
    assert_eq!(large.strokes(Layer::SafetyCircles).len(), 10_000);
    assert_eq!(small.frame.draw_calls(), large.frame.draw_calls());
}

#[test]
fn at_a_time_obstacles_move_uavs_fly_and_movers_show_their_velocity() {
    let mut s = Scenario::from_json(EXAMPLE).unwrap();
    s.obstacles[0].velocity = Some(veer::scenario::Velocity { x: 2.0, y: 0.0 });
    let still = built(&s, &Options::default());
    // At time 0 (no timeline) the obstacle is where the scenario puts it and no UAV flies.
    assert_eq!(still.discs(Layer::Obstacles)[0].center, [200.0, 40.0]);
    let glyphs_at_0 = still.glyphs(Layer::Poses).len();
    let at = built(
        &s,
        &Options {
            time: Some(5.0),
            ..Options::default()
        },
    );
    assert_eq!(at.discs(Layer::Obstacles)[0].center, [210.0, 40.0]);
    let ring = midpoint(&at.strokes(Layer::SafetyCircles)[0]);
    assert!(
        (ring - DVec2::new(210.0, 40.0)).length() > 1.0,
        "the ring moved with it"
    );
    // One more glyph: the UAV, 5 s × its speed along its chosen path.
    let flying: Vec<_> = at
        .glyphs(Layer::Poses)
        .iter()
        .filter(|g| g.color == Theme::default().uav)
        .collect();
    assert_eq!(at.glyphs(Layer::Poses).len(), glyphs_at_0 + 1);
    assert_eq!(flying.len(), 1);
    let p = plans(&s)[0]
        .as_ref()
        .unwrap()
        .chosen_path()
        .unwrap()
        .clone();
    let speed = s.vehicles[0].speed.unwrap();
    let expect = p.pose_at(5.0 * speed).position;
    assert!(
        (DVec2::new(
            f64::from(flying[0].center[0]),
            f64::from(flying[0].center[1])
        ) - expect)
            .length()
            < 1e-3
    );
    // The velocity arrow: a shaft from the obstacle to its knob 10 s ahead, and two barbs.
    let theme = Theme::default();
    let arrow: Vec<_> = at
        .strokes(Layer::Poses)
        .iter()
        .filter(|k| k.color == theme.velocity)
        .collect();
    assert_eq!(arrow.len(), 3);
    let tip = veer::edit::velocity_handle(&s.obstacles[0], 5.0);
    assert!(at
        .discs(Layer::Poses)
        .iter()
        .any(|d| d.center == [tip.x as f32, tip.y as f32]));
    // Static obstacles have none.
    assert!(
        built(&Scenario::from_json(EXAMPLE).unwrap(), &Options::default())
            .strokes(Layer::Poses)
            .iter()
            .all(|k| k.color != theme.velocity)
    );
}

#[test]
fn closest_approaches_are_marked_in_the_highlights() {
    let s = veer::presets::preset("crossing", 0).unwrap();
    let tl = veer::timeline::Timeline::plan(&s).unwrap();
    let marks = tl.marks(&s);
    let mut scene = built(&s, &Options::default());
    let before = scene.discs(Layer::Highlights).len();
    let camera = Camera::fit(
        DVec2::new(-100.0, -300.0),
        DVec2::new(1100.0, 300.0),
        [900, 600],
        20.0,
    );
    scene::mark_approaches(
        &mut scene,
        &marks,
        &camera,
        &Theme::default(),
        &Options::default(),
    );
    // A dot at each end, a ring where the intruder will be, the line between: in the top layer.
    assert_eq!(scene.discs(Layer::Highlights).len(), before + 2);
    let strokes = scene.strokes(Layer::Highlights);
    assert_eq!(strokes.len(), 2);
    let ring = strokes
        .iter()
        .find(|k| matches!(k.shape, StrokeShape::Arc { .. }))
        .unwrap();
    let StrokeShape::Arc { center, radius, .. } = ring.shape else {
        unreachable!()
    };
    assert_eq!(center, [marks[0].other.x as f32, marks[0].other.y as f32]);
    assert_eq!(radius, s.obstacles[0].safety_radius() as f32);
    // It is the conflict the detour is for: drawn in the highlight colour.
    assert!(marks[0].caused_detour);
    assert_eq!(ring.color.with_alpha(255), Theme::default().highlight);
}

/// Once the page has the plan as `veer plan` plans it (the extras wasm's, `App.setPlanned`),
/// its chosen path, the shortest, is drawn as the chosen one in its side's colour, with its
/// touching turn in the construction; the book's candidates stay drawn as they were.
#[test]
fn a_shorter_path_is_drawn_as_the_chosen_one_and_the_book_candidates_stay() {
    let s = Scenario::from_json(include_str!("fixtures/shortest/free_turn.json")).unwrap();
    let first = plans(&s);
    let best = veer::timeline::Timeline::plan(&s)
        .unwrap()
        .plans
        .remove(0)
        .unwrap();
    assert_eq!(best.chosen, Ok(Chosen::Left));
    let path = best.chosen_path().unwrap().clone();
    assert!(path.length() < first[0].as_ref().unwrap().chosen_path().unwrap().length());
    let camera = Camera::fit(
        DVec2::new(200.0, 200.0),
        DVec2::new(600.0, 900.0),
        [900, 600],
        20.0,
    );
    let theme = Theme::default();
    let options = Options {
        shown: veer::scene::Shown {
            construction: true,
            ..veer::scene::Shown::default()
        },
        ..Options::default()
    };
    let (mut plain, mut with) = (Scene::default(), Scene::default());
    scene::build(&mut plain, &s, &first, &camera, &theme, &options);
    let shown = [Some(best.clone())];
    scene::build_with_best(&mut with, &s, &first, &shown, &camera, &theme, &options);

    let chosen = with.strokes(Layer::Chosen);
    let drawn: f64 = chosen.iter().map(length).sum();
    assert!(
        (drawn - path.length()).abs() < 1e-3,
        "{drawn} vs {}",
        path.length()
    );
    assert!(chosen
        .iter()
        .all(|c| c.color == theme.left_path && c.dash_px == 0.0));
    assert_eq!(
        with.strokes(Layer::Candidates),
        plain.strokes(Layer::Candidates)
    );
    // The touching turn's circle (radius ρ, not centred on the obstacle) joins the construction.
    let rho = s.vehicles[0].turn_radius as f32;
    let turn = |sc: &Scene| {
        sc.strokes(Layer::Construction)
            .iter()
            .filter(|c| matches!(c.shape, StrokeShape::Arc { radius, sweep, .. } if (radius - rho).abs() < 1e-3 && sweep.abs() > 6.0))
            .count()
    };
    assert!(
        turn(&with) > turn(&plain),
        "{} vs {}",
        turn(&with),
        turn(&plain)
    );
    // The notes are the drawn chosen path's segments (those long enough to note).
    let px = 1.0 / camera.pixels_per_metre;
    let notes: Vec<String> = path
        .segments()
        .iter()
        .filter_map(|seg| scene::segment_note(seg, px).map(|(_, text)| text))
        .collect();
    assert!(notes.len() >= 3);
    assert_eq!(
        with.notes
            .iter()
            .map(|n| n.text.clone())
            .collect::<Vec<_>>(),
        notes
    );
    // Without one, the plan's own chosen path is drawn.
    let plain_len: f64 = plain.strokes(Layer::Chosen).iter().map(length).sum();
    assert!((plain_len - first[0].as_ref().unwrap().chosen_path().unwrap().length()).abs() < 1e-3);
    // Where the best plan's path is the first answer's, nothing is drawn twice.
    let same = [first[0].clone()];
    let mut again = Scene::default();
    scene::build_with_best(&mut again, &s, &first, &same, &camera, &theme, &options);
    assert_eq!(
        again.strokes(Layer::Construction),
        plain.strokes(Layer::Construction)
    );
    assert_eq!(again.strokes(Layer::Chosen), plain.strokes(Layer::Chosen));
}

#[test]
fn each_uav_of_a_fleet_has_its_own_colour_the_first_keeps_the_themes() {
    // Four UAVs through one gap (issue 14: with every UAV black and every left path blue, one
    // could not tell them apart).
    let s = veer::presets::preset("gap", 1).unwrap();
    let theme = Theme::default();
    let at = built(
        &s,
        &Options {
            time: Some(10.0),
            ..Options::default()
        },
    );
    let poses = at.glyphs(Layer::Poses);
    for (k, v) in s.vehicles.iter().enumerate() {
        let want = |first: veer::theme::Srgba| theme.vehicle(k).unwrap_or(first);
        let at_pose = |x: f64, y: f64| {
            poses
                .iter()
                .find(|g| g.center == [x as f32, y as f32])
                .unwrap_or_else(|| panic!("{}: no glyph at ({x}, {y})", v.id))
        };
        assert_eq!(
            at_pose(v.start.x, v.start.y).color,
            want(theme.start),
            "{}",
            v.id
        );
        assert_eq!(
            at_pose(v.goal.x, v.goal.y).color,
            want(theme.goal),
            "{}",
            v.id
        );
        if k > 0 {
            let own = theme.vehicle(k).unwrap();
            // Its chosen path in its colour; its start, goal and icon in flight at t = 10 s.
            assert!(
                at.strokes(Layer::Chosen).iter().any(|st| st.color == own),
                "{}",
                v.id
            );
            assert_eq!(
                poses.iter().filter(|g| g.color == own).count(),
                3,
                "{}",
                v.id
            );
        }
    }
    // The four differ from each other, and the first is the theme's own.
    let starts: Vec<_> = s
        .vehicles
        .iter()
        .map(|v| {
            poses
                .iter()
                .find(|g| g.center == [v.start.x as f32, v.start.y as f32])
                .unwrap()
                .color
        })
        .collect();
    assert_eq!(starts[0], theme.start);
    for i in 0..starts.len() {
        for j in 0..i {
            assert_ne!(starts[i], starts[j], "uav{} and uav{}", i + 1, j + 1);
        }
    }
    // The first flies in the theme's colour.
    assert_eq!(poses.iter().filter(|g| g.color == theme.uav).count(), 1);
}

#[test]
fn while_explain_builds_the_first_uavs_candidates_the_others_are_not_drawn() {
    // Explain is about the first UAV: its segments one by one, no other UAV's candidates
    // (which would otherwise show their first segments too). Two copies of the example, far
    // apart, so that both UAVs detour.
    let mut s = Scenario::from_json(EXAMPLE).unwrap();
    let mut v = s.vehicles[0].clone();
    v.id = "uav2".into();
    v.start.y += 2000.0;
    v.goal.y += 2000.0;
    let mut o = s.obstacles[0].clone();
    o.id = "o2".into();
    o.y += 2000.0;
    s.vehicles[0].speed = Some(20.0);
    v.speed = Some(20.0);
    s.vehicles.push(v);
    s.obstacles.push(o);
    let drawn = plans(&s);
    assert!(drawn
        .iter()
        .all(|p| p.as_ref().is_some_and(|p| !p.candidates.is_empty())));
    let theme = Theme::default();
    let colours = |sc: &Scene| -> std::collections::BTreeSet<[u8; 4]> {
        sc.strokes(Layer::Candidates)
            .iter()
            .map(|st| st.color.0)
            .collect()
    };
    let all = built(&s, &Options::default());
    assert!(
        colours(&all).contains(&theme.vehicle(1).unwrap().0),
        "uav2's candidates drawn"
    );
    let revealed = built(
        &s,
        &Options {
            reveal: [1, 0],
            ..Options::default()
        },
    );
    assert_eq!(
        colours(&revealed),
        [theme.left_path.0].into_iter().collect(),
        "only the first UAV's first left segment"
    );
}

#[test]
fn the_fitted_box_holds_every_point_of_every_path_drawn() {
    // What the app's "fit" and the figures' default view fit: every preset, its candidates'
    // arcs round the obstacles included (they bulge past their end points).
    for p in veer::presets::PRESETS {
        let s = veer::presets::preset(p.id, 1).unwrap();
        let first = plans(&s);
        let best = veer::plan::best_plans(&s).unwrap();
        let (lo, hi) = scene::bounds(&s, &first, &best);
        let paths =
            first.iter().chain(&best).flatten().flat_map(|a| {
                std::iter::once(&a.direct).chain(a.candidates.iter().map(|c| &c.path))
            });
        for path in paths {
            for pose in path.sample(0.5).unwrap() {
                let q = pose.position;
                assert!(
                    q.cmpge(lo - 1e-9).all() && q.cmple(hi + 1e-9).all(),
                    "{}: {q} outside {lo}..{hi}",
                    p.id
                );
            }
        }
        for o in &s.obstacles {
            let r = DVec2::splat(o.safety_radius());
            assert!((o.center() - r).cmpge(lo).all() && (o.center() + r).cmple(hi).all());
        }
    }
}

/// A team arriving together is drawn flying its stretched paths: each UAV at the time shown
/// where its stretched path puts it at its stretch's speed, and that path drawn as the chosen
/// one (the loiter turns included), while the candidates stay the unstretched plan's.
#[test]
fn a_team_arriving_together_flies_its_stretched_paths() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/arrival/loiter.json"
    ))
    .unwrap();
    let s = Scenario::from_json(&text).unwrap();
    let together = veer::plan::together(&s).unwrap();
    let tl = veer::timeline::Timeline::of_together(&s, &together);
    let plans: Vec<Option<VehicleAvoidance>> = tl.plans.iter().map(|p| p.clone().ok()).collect();
    let flown: Vec<_> = tl.flights.iter().map(|f| f.flown.clone()).collect();
    let t = 0.4 * together.time;
    let camera = Camera::fit(
        DVec2::new(-500.0, -500.0),
        DVec2::new(1500.0, 800.0),
        [900, 600],
        20.0,
    );
    let theme = Theme::default();
    let options = Options {
        time: Some(t),
        ..Options::default()
    };
    let mut scene = Scene::default();
    scene::build_flown(
        &mut scene,
        &s,
        &plans,
        &[],
        &flown,
        &camera,
        &theme,
        &options,
    );
    let mut own = Scene::default();
    scene::build(&mut own, &s, &plans, &camera, &theme, &options);
    for (k, f) in flown.iter().enumerate() {
        let f = f.as_ref().unwrap();
        let want = f.path.pose_at(f.speed * t).position;
        let at = scene
            .glyphs(Layer::Poses)
            .iter()
            .filter(|g| g.glyph == Glyph::Aircraft)
            .map(|g| DVec2::new(f64::from(g.center[0]), f64::from(g.center[1])))
            .any(|c| (c - want).length() < 1e-3);
        assert!(at, "UAV {k} drawn at {want} along its stretched path");
    }
    // The stretched paths are longer than the chosen ones: more of the chosen layer drawn.
    let drawn = |sc: &Scene| sc.strokes(Layer::Chosen).iter().map(length).sum::<f64>();
    assert!(
        drawn(&scene) > drawn(&own) + 1.0,
        "{} against {}",
        drawn(&scene),
        drawn(&own)
    );
    // The candidates are the unstretched plan's, as without the stretch.
    assert_eq!(
        scene.strokes(Layer::Candidates),
        own.strokes(Layer::Candidates)
    );

    // In the construction, what a stretch adds round its full circle in the highlight colour:
    // here one loiter turn's circle, of the stretch's radius.
    let (k, st) = together
        .stretches
        .iter()
        .enumerate()
        .find(|(_, st)| st.turns.is_some())
        .expect("the loiter fixture loiters");
    let unstretched = plans[k].as_ref().and_then(VehicleAvoidance::chosen_path);
    let circles = scene::stretched_circles(&st.path, unstretched);
    assert_eq!(circles.len(), 1, "{circles:?}");
    assert!((circles[0].radius - st.radius.unwrap()).abs() < 1e-9);
    let construction = Options {
        shown: scene::Shown {
            construction: true,
            ..scene::Shown::default()
        },
        ..options
    };
    let highlighted = |sc: &Scene| {
        sc.strokes(Layer::Construction)
            .iter()
            .filter(|s| s.color == theme.highlight)
            .count()
    };
    let mut with = Scene::default();
    scene::build_flown(
        &mut with,
        &s,
        &plans,
        &[],
        &flown,
        &camera,
        &theme,
        &construction,
    );
    let mut without = Scene::default();
    scene::build(&mut without, &s, &plans, &camera, &theme, &construction);
    assert_eq!(highlighted(&without), 0);
    let stretched: usize = together
        .stretches
        .iter()
        .zip(&plans)
        .map(|(st, p)| {
            scene::stretched_circles(&st.path, p.as_ref().and_then(VehicleAvoidance::chosen_path))
                .len()
        })
        .sum();
    assert!(stretched >= 1);
    assert_eq!(
        highlighted(&with),
        stretched,
        "one highlighted circle per stretched circle"
    );
    // A path flown as it is adds none.
    assert!(scene::stretched_circles(unstretched.unwrap(), unstretched).is_empty());
}

/// A route's waypoints: a ring each, and a heading knob 34 CSS px along the heading it is
/// given (a solid stem) or the one its plan passes it at (a dashed stem), where the pointer
/// grabs it (`edit::waypoint_handle`); selected, a ring round it.
#[test]
fn a_routes_waypoints_have_rings_and_knobs_along_their_headings() {
    let s = Scenario::from_json(include_str!("fixtures/route/static.json")).unwrap();
    let plans = plans(&s);
    let camera = Camera::fit(
        DVec2::new(-100.0, -400.0),
        DVec2::new(1300.0, 400.0),
        [900, 600],
        20.0,
    );
    let m = 1.0 / camera.pixels_per_metre;
    let options = Options {
        selected: Some(Target::Waypoint(0, 0)),
        ..Options::default()
    };
    let mut scene = Scene::default();
    scene::build(&mut scene, &s, &plans, &camera, &Theme::default(), &options);
    let discs = scene.discs(Layer::Poses);
    let strokes = scene.strokes(Layer::Poses);
    let near =
        |c: [f32; 2], p: DVec2| DVec2::new(f64::from(c[0]), f64::from(c[1])).distance(p) < 1e-3;
    for (k, w) in s.vehicles[0].waypoints.iter().enumerate() {
        let at = DVec2::new(w.x, w.y);
        assert!(
            discs.iter().any(|d| near(d.center, at)),
            "waypoint {k}'s ring"
        );
        let knob = veer::edit::waypoint_handle(&s.vehicles[0], plans[0].as_ref(), k, m).unwrap();
        assert!((knob.distance(at) / m - 34.0).abs() < 1e-6);
        assert!(
            discs.iter().any(|d| near(d.center, knob)),
            "waypoint {k}'s knob"
        );
        let stem = strokes
            .iter()
            .find(|st| matches!(st.shape, StrokeShape::Line { start, end } if near(start, at) && near(end, knob)))
            .unwrap_or_else(|| panic!("waypoint {k}'s stem"));
        // Dashed where veer chose the heading, solid where the scenario gives it.
        assert_eq!(stem.dash_px > 0.0, w.heading.is_none(), "waypoint {k}");
    }
    // The given heading (0°): its knob due east of it.
    let given = veer::edit::waypoint_handle(&s.vehicles[0], None, 1, m).unwrap();
    assert!((given - DVec2::new(800.0 + 34.0 * m, -300.0)).length() < 1e-9);
    // The selection ring round the first waypoint.
    assert!(scene
        .discs(Layer::Highlights)
        .iter()
        .any(|d| near(d.center, DVec2::new(400.0, 300.0))));
}
