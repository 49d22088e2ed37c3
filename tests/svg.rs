//! SVG figures as a specification (issue 8, figure export): the figure parsed as XML says
//! exactly what the plan says — every arc and line of every path with its centre, radius and
//! end points to 1e-6 m, every obstacle and safety circle — in the canvas's layer order, with
//! hidden layers left out and never a NaN; and `veer svg` writes the same document as
//! [`svg::figure_for`], failing on bad input exactly as `veer plan` does.
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::{PI, TAU};
use std::io::Write;
use std::process::{Command, Output, Stdio};

use glam::DVec2;
use roxmltree::{Document, Node};
use veer::avoid::{self, VehicleAvoidance};
use veer::geom::{Pose, Turn, TurnCircle};
use veer::path::{Arc, Line, Path, Segment};
use veer::presets;
use veer::scenario::Scenario;
use veer::scene::{self, Layer};
use veer::svg::{self, SvgOptions, ViewBox};

const EXAMPLE: &str = include_str!("fixtures/scenario.json");
const EXAMPLE_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/scenario.json");
const BOOK: [&str; 5] = ["straight", "start-arc", "final-arc", "two", "overlap"];
const TOL: f64 = 1e-6;

// --- scenes and plans ------------------------------------------------------------------------

fn example() -> Scenario {
    Scenario::from_json(EXAMPLE).expect("the example scenario is valid")
}

/// The example and the book's cases, named.
fn cases() -> Vec<(String, Scenario)> {
    let mut out = vec![("example".to_owned(), example())];
    for id in BOOK {
        out.push((
            id.to_owned(),
            presets::preset(id, 1).expect("a book preset"),
        ));
    }
    out
}

/// Each vehicle's static plan, as the page draws them.
fn plans(s: &Scenario) -> Vec<Option<VehicleAvoidance>> {
    veer::plan::drawn_plans(s).expect("valid obstacles")
}

/// Each vehicle's shortest plan, as `veer plan` reports it, whose chosen path the page draws.
fn best(s: &Scenario) -> Vec<Option<VehicleAvoidance>> {
    veer::plan::best_plans(s).expect("valid obstacles")
}

/// The figure `veer svg` writes: the first answer, and the shortest path as the chosen one.
fn figure(s: &Scenario, options: &SvgOptions) -> String {
    svg::figure_with_best(s, &plans(s), &best(s), options)
}

// --- reading the SVG back --------------------------------------------------------------------

fn parse(text: &str) -> Document<'_> {
    Document::parse(text).unwrap_or_else(|e| panic!("not well-formed XML: {e}\n{text}"))
}

fn by_id<'a, 'i>(doc: &'a Document<'i>, id: &str) -> Node<'a, 'i> {
    doc.descendants()
        .find(|n| n.attribute("id") == Some(id))
        .unwrap_or_else(|| panic!("no element #{id}"))
}

/// Elements named `tag` with attribute `key` = `value`, in document order.
fn elements<'a, 'i>(doc: &'a Document<'i>, tag: &str, key: &str, value: &str) -> Vec<Node<'a, 'i>> {
    doc.descendants()
        .filter(|n| n.has_tag_name(tag) && n.attribute(key) == Some(value))
        .collect()
}

fn num(n: Node, key: &str) -> f64 {
    let text = n.attribute(key).unwrap_or_else(|| panic!("no {key}"));
    let v: f64 = text.parse().unwrap_or_else(|_| panic!("{key}={text:?}"));
    assert!(v.is_finite(), "{key}={text}");
    v
}

/// The world group's `matrix(a b c d e f)`.
fn world_matrix(doc: &Document) -> [f64; 6] {
    let t = by_id(doc, "world")
        .attribute("transform")
        .expect("a transform");
    let inner = t
        .strip_prefix("matrix(")
        .and_then(|t| t.strip_suffix(')'))
        .unwrap_or_else(|| panic!("not a matrix: {t}"));
    let v: Vec<f64> = inner
        .split([' ', ','])
        .filter(|s| !s.is_empty())
        .map(|s| s.parse().expect("a number"))
        .collect();
    v.try_into().expect("six numbers")
}

/// Checks that the world group only scales and flips y (so that its user coordinates are
/// world metres, y up) and returns (pixels per metre, where the world origin is on screen).
fn world_transform(doc: &Document) -> (f64, DVec2) {
    let [a, b, c, d, e, f] = world_matrix(doc);
    assert!(
        a > 0.0 && b == 0.0 && c == 0.0 && d == -a,
        "{a} {b} {c} {d}"
    );
    (a, DVec2::new(e, f))
}

/// Screen pixel of a world point through the world group's transform.
fn to_screen(doc: &Document, p: DVec2) -> DVec2 {
    let (k, origin) = world_transform(doc);
    origin + DVec2::new(k * p.x, -k * p.y)
}

/// One drawing command of a path, in world coordinates.
#[derive(Clone, Copy, Debug)]
enum Piece {
    Line {
        from: DVec2,
        to: DVec2,
    },
    /// An arc as the SVG gives it (SVG 1.1 §F.6.2), circle recovered by §F.6.5.
    Arc {
        from: DVec2,
        to: DVec2,
        radius: f64,
        large: bool,
        /// 1: the positive-angle direction (counter-clockwise with y up).
        sweep: bool,
    },
}

impl Piece {
    fn from(&self) -> DVec2 {
        match *self {
            Piece::Line { from, .. } | Piece::Arc { from, .. } => from,
        }
    }

    fn to(&self) -> DVec2 {
        match *self {
            Piece::Line { to, .. } | Piece::Arc { to, .. } => to,
        }
    }
}

/// A path data token stream: command letters and numbers, separated by spaces or commas.
struct Tokens<'a> {
    d: &'a str,
    tokens: std::vec::IntoIter<&'a str>,
}

impl<'a> Tokens<'a> {
    fn new(d: &'a str) -> Self {
        let tokens: Vec<&str> = d.split([' ', ',']).filter(|s| !s.is_empty()).collect();
        Self {
            d,
            tokens: tokens.into_iter(),
        }
    }

    fn number(&mut self, what: &str) -> f64 {
        let t = self
            .tokens
            .next()
            .unwrap_or_else(|| panic!("{what} missing in {}", self.d));
        let v: f64 = t
            .parse()
            .unwrap_or_else(|_| panic!("{what}: {t:?} in {}", self.d));
        assert!(v.is_finite(), "{t}");
        v
    }

    fn point(&mut self) -> DVec2 {
        DVec2::new(self.number("x"), self.number("y"))
    }

    fn flag(&mut self, what: &str) -> bool {
        match self.tokens.next() {
            Some("0") => false,
            Some("1") => true,
            t => panic!("{what} flag {t:?} in {}", self.d),
        }
    }
}

/// Reads path data of `M`, `L` and `A` commands with absolute coordinates (all the figure
/// writes; anything else fails the test).
fn pieces(d: &str) -> Vec<Piece> {
    let mut t = Tokens::new(d);
    let mut at: Option<DVec2> = None;
    let mut out = Vec::new();
    while let Some(letter) = t.tokens.next() {
        let from = at;
        let piece = match letter {
            "M" => {
                at = Some(t.point());
                continue;
            }
            "L" => Piece::Line {
                from: from.expect("L after M"),
                to: t.point(),
            },
            "A" => {
                let (rx, ry, rotation) = (t.number("rx"), t.number("ry"), t.number("rotation"));
                assert_eq!(rx, ry, "a circle's arc: {d}");
                assert_eq!(rotation, 0.0, "{d}");
                let large = t.flag("large-arc");
                let sweep = t.flag("sweep");
                Piece::Arc {
                    from: from.expect("A after M"),
                    to: t.point(),
                    radius: rx,
                    large,
                    sweep,
                }
            }
            c => panic!("unexpected command {c:?} in {d}"),
        };
        at = Some(piece.to());
        out.push(piece);
    }
    out
}

/// An arc's circle and signed sweep from its endpoint form, by the conversion of SVG 1.1
/// §F.6.5 with rx = ry = r and φ = 0 (and the radius correction of §F.6.6); written out here
/// independently of the code under test.
fn arc_circle(from: DVec2, to: DVec2, r: f64, large: bool, sweep: bool) -> (DVec2, f64, f64) {
    let half = (from - to) / 2.0; // (x1', y1')
    let mut r = r;
    let lambda = half.length_squared() / (r * r);
    if lambda > 1.0 {
        r *= lambda.sqrt();
    }
    let d2 = half.length_squared();
    let mut coef = ((r * r - d2) / d2).max(0.0).sqrt();
    if large == sweep {
        coef = -coef;
    }
    let centre = DVec2::new(coef * half.y, -coef * half.x) + (from + to) / 2.0;
    let angle = |p: DVec2| (p.y - centre.y).atan2(p.x - centre.x);
    let mut delta = angle(to) - angle(from);
    if sweep && delta < 0.0 {
        delta += TAU;
    } else if !sweep && delta > 0.0 {
        delta -= TAU;
    }
    (centre, r, delta)
}

/// A piece of drawing read back as geometry: a line, or an arc with its recovered circle.
#[derive(Clone, Copy, Debug)]
enum Drawn {
    Line {
        from: DVec2,
        to: DVec2,
    },
    Arc {
        from: DVec2,
        to: DVec2,
        center: DVec2,
        radius: f64,
        /// Signed: positive counter-clockwise.
        sweep: f64,
    },
}

impl Drawn {
    fn of(p: Piece) -> Self {
        match p {
            Piece::Line { from, to } => Drawn::Line { from, to },
            Piece::Arc {
                from,
                to,
                radius,
                large,
                sweep,
            } => {
                let (center, radius, sweep) = arc_circle(from, to, radius, large, sweep);
                Drawn::Arc {
                    from,
                    to,
                    center,
                    radius,
                    sweep,
                }
            }
        }
    }

    /// `next` continues this piece on the same line or circle in the same direction: the two
    /// are one segment of the plan cut in two (at a half or whole turn, or at the edge of a
    /// safety circle).
    fn merge(self, next: Drawn) -> Option<Drawn> {
        match (self, next) {
            (Drawn::Line { from, to }, Drawn::Line { from: f2, to: t2 }) => {
                let (u, v) = (to - from, t2 - f2);
                let same_way =
                    u.perp_dot(v).abs() <= 1e-9 * u.length() * v.length() && u.dot(v) > 0.0;
                (same_way && near(to, f2)).then_some(Drawn::Line { from, to: t2 })
            }
            (
                Drawn::Arc {
                    from,
                    to,
                    center,
                    radius,
                    sweep,
                },
                Drawn::Arc {
                    from: f2,
                    to: t2,
                    center: c2,
                    radius: r2,
                    sweep: s2,
                },
            ) => (near(to, f2)
                && near(center, c2)
                && (radius - r2).abs() <= TOL
                && sweep.signum() == s2.signum())
            .then_some(Drawn::Arc {
                from,
                to: t2,
                center,
                radius,
                sweep: sweep + s2,
            }),
            _ => None,
        }
    }
}

fn near(a: DVec2, b: DVec2) -> bool {
    a.distance(b) <= TOL
}

/// The pieces of several path elements, in order, joined back into segments.
fn drawn_segments<'a>(ds: impl IntoIterator<Item = &'a str>) -> Vec<Drawn> {
    let mut out: Vec<Drawn> = Vec::new();
    for d in ds {
        for p in pieces(d) {
            let drawn = Drawn::of(p);
            match out.last().and_then(|last| last.merge(drawn)) {
                Some(merged) => *out.last_mut().unwrap() = merged,
                None => out.push(drawn),
            }
        }
    }
    out
}

/// Checks that `drawn` is `path`'s segments of non-zero length: kind, end points, centre,
/// radius and sweep, each to [`TOL`].
fn assert_matches(what: &str, drawn: &[Drawn], path: &Path) {
    // Arcs that go on round the same circle (a route's turn through a waypoint) read back as
    // one, as `drawn_segments` joins the pieces of one arc.
    let mut expected: Vec<Segment> = Vec::new();
    for seg in path.segments().iter().filter(|s| s.length() > 0.0) {
        if let (Some(Segment::Arc(last)), Segment::Arc(a)) = (expected.last_mut(), seg) {
            if near(last.center, a.center) && last.radius == a.radius && last.turn == a.turn {
                last.sweep += a.sweep;
                continue;
            }
        }
        expected.push(*seg);
    }
    assert_eq!(
        drawn.len(),
        expected.len(),
        "{what}: {drawn:?}\nvs {expected:?}"
    );
    for (i, (d, seg)) in drawn.iter().zip(&expected).enumerate() {
        let at = format!("{what}, segment {i} ({})", seg.letter());
        match (d, seg) {
            (Drawn::Line { from, to }, Segment::Line(l)) => {
                assert!(
                    near(*from, l.start) && near(*to, l.end),
                    "{at}: {d:?} vs {l:?}"
                );
            }
            (
                Drawn::Arc {
                    from,
                    to,
                    center,
                    radius,
                    sweep,
                },
                Segment::Arc(a),
            ) => {
                assert!(
                    near(*from, a.start()),
                    "{at}: start {from} vs {}",
                    a.start()
                );
                assert!(near(*to, a.end()), "{at}: end {to} vs {}", a.end());
                assert!(
                    (radius - a.radius).abs() <= TOL,
                    "{at}: r {radius} vs {}",
                    a.radius
                );
                // A chord far shorter than the radius does not pin the centre down in floating
                // point (its direction is lost to rounding); such an arc is a dot on any figure.
                if from.distance(*to) > 1e-6 * a.radius.max(1.0) {
                    assert!(
                        near(*center, a.center),
                        "{at}: centre {center} vs {}",
                        a.center
                    );
                    let signed = a.turn.sign() * a.sweep;
                    assert!(
                        (sweep - signed).abs() <= TOL,
                        "{at}: sweep {sweep} vs {signed}"
                    );
                }
            }
            _ => panic!("{at}: drawn {d:?}, planned {seg:?}"),
        }
    }
}

fn d_of<'a>(n: &Node<'a, '_>) -> &'a str {
    n.attribute("d").expect("path data")
}

/// The `d` of the path elements of vehicle `id` with `data-path` = `name`, in document order.
fn path_ds<'a>(doc: &'a Document, id: &str, name: &str) -> Vec<&'a str> {
    doc.descendants()
        .filter(|n| {
            n.has_tag_name("path")
                && n.attribute("data-vehicle") == Some(id)
                && n.attribute("data-path") == Some(name)
        })
        .map(|n| d_of(&n))
        .collect()
}

/// The `data-layer` of the layer group an element is in.
fn layer_of<'a>(n: Node<'a, '_>) -> Option<&'a str> {
    n.ancestors().find_map(|a| a.attribute("data-layer"))
}

/// Every number in every attribute that holds numbers parses as a finite f64, and the text has
/// no NaN or infinity anywhere.
fn assert_all_finite(text: &str) {
    for bad in ["NaN", "nan", "inf"] {
        assert!(!text.contains(bad), "{bad} in the figure:\n{text}");
    }
    let doc = parse(text);
    for n in doc.descendants().filter(|n| n.is_element()) {
        for a in n.attributes() {
            let numeric = matches!(
                a.name(),
                "cx" | "cy"
                    | "r"
                    | "x"
                    | "y"
                    | "width"
                    | "height"
                    | "stroke-width"
                    | "stroke-dasharray"
                    | "points"
                    | "d"
                    | "transform"
                    | "viewBox"
            );
            if !numeric {
                continue;
            }
            let inner = a
                .value()
                .trim_start_matches("matrix(")
                .trim_end_matches(')');
            for t in inner.split([' ', ',']).filter(|s| !s.is_empty()) {
                if t.chars().all(char::is_alphabetic) {
                    continue;
                }
                let v: f64 = t
                    .parse()
                    .unwrap_or_else(|_| panic!("{}={:?}: {t:?}", a.name(), a.value()));
                assert!(v.is_finite(), "{}={}", a.name(), a.value());
            }
        }
    }
}

// --- the figure says what the plan says -------------------------------------------------------

#[test]
fn every_path_is_drawn_with_the_plans_exact_arcs_and_lines() {
    for (name, scenario) in cases() {
        let plans = plans(&scenario);
        let best = best(&scenario);
        let text = svg::figure_with_best(&scenario, &plans, &best, &SvgOptions::default());
        let doc = parse(&text);
        world_transform(&doc);
        for (i, (v, plan)) in scenario.vehicles.iter().zip(&plans).enumerate() {
            let plan = plan.as_ref().expect("the book's cases plan");
            let id = v.id.as_str();
            let at = |what: &str| format!("{name}/{id}/{what}");
            assert_matches(
                &at("direct"),
                &drawn_segments(path_ds(&doc, id, "direct")),
                &plan.direct,
            );
            assert!(
                !plan.candidates.is_empty(),
                "{name}: the direct path is unsafe"
            );
            for c in &plan.candidates {
                let side = match c.side {
                    avoid::Side::Left => "left",
                    avoid::Side::Right => "right",
                };
                let ds = path_ds(&doc, id, side);
                assert_eq!(ds.len(), 1, "{}: one element", at(side));
                assert_matches(&at(side), &drawn_segments(ds), &c.path);
            }
            // The chosen path is the shortest, as `veer plan` reports it.
            let chosen = path_ds(&doc, id, "chosen");
            assert_eq!(chosen.len(), 1, "{}", at("chosen"));
            let flown = best[i].as_ref().and_then(VehicleAvoidance::chosen_path);
            let flown = flown.expect("a safe path");
            assert!(flown.length() <= plan.chosen_path().unwrap().length() + 1e-9);
            assert_matches(&at("chosen"), &drawn_segments(chosen), flown);
        }
        assert_all_finite(&text);
    }
}

/// Every preset, static or in time: the figure `veer svg` writes draws, as each vehicle's
/// chosen path, exactly the path `veer plan` reports it flies (the page's final picture).
#[test]
fn every_presets_figure_draws_the_path_veer_plan_reports() {
    for p in presets::PRESETS {
        draws_what_veer_plan_reports(p.id, &presets::preset(p.id, 1).unwrap());
    }
}

/// A route's figure draws the route `veer plan` reports, and marks every waypoint.
#[test]
fn a_routes_figure_draws_the_route_veer_plan_reports_and_marks_its_waypoints() {
    for name in ["static", "in_time", "waypoint_inside"] {
        let path = format!(
            "{}/tests/fixtures/route/{name}.json",
            env!("CARGO_MANIFEST_DIR")
        );
        let scenario = Scenario::from_json(&std::fs::read_to_string(path).unwrap()).unwrap();
        draws_what_veer_plan_reports(name, &scenario);
        let text = svg::figure_for(&scenario, &SvgOptions::default()).unwrap();
        let doc = parse(&text);
        let v = &scenario.vehicles[0];
        for (k, w) in v.waypoints.iter().enumerate() {
            let marks: Vec<Node> = elements(&doc, "circle", "data-waypoint", &k.to_string());
            assert_eq!(marks.len(), 1, "{name}: waypoint {k}");
            assert_eq!(layer_of(marks[0]), Some("poses"));
            assert!(
                (num(marks[0], "cx") - w.x).abs() <= TOL
                    && (num(marks[0], "cy") - w.y).abs() <= TOL
            );
            let stems = elements(&doc, "path", "data-waypoint", &k.to_string());
            assert_eq!(
                stems.len(),
                usize::from(w.heading.is_some()),
                "{name}: waypoint {k}"
            );
        }
    }
}

/// `scenario`'s figure (`veer svg`) draws, for each vehicle, the chosen path `veer plan`
/// reports, with its length (arriving together: the path it flies stretched); none for a
/// vehicle without a plan.
fn draws_what_veer_plan_reports(id: &str, scenario: &Scenario) {
    let text = svg::figure_for(scenario, &SvgOptions::default()).unwrap();
    let doc = parse(&text);
    let planned = veer::plan::plan(scenario).unwrap();
    let json: serde_json::Value = serde_json::from_str(&planned.to_json()).unwrap();
    let d = veer::plan::drawn(scenario).unwrap();
    assert_eq!(d.flown.is_empty(), !scenario.together(), "{id}");
    for (i, v) in scenario.vehicles.iter().enumerate() {
        let entry = &json["vehicles"][i];
        let shown = veer::scene::flown_chosen(&d.best, &d.flown, i, &d.plans[i]);
        let ds = path_ds(&doc, &v.id, "chosen");
        let Some((_, path)) = shown else {
            assert!(
                ds.is_empty(),
                "{}/{}: a chosen path without a plan",
                id,
                v.id
            );
            assert!(!entry["error"].is_null(), "{}/{}: {entry}", id, v.id);
            continue;
        };
        assert_matches(&format!("{}/{}", id, v.id), &drawn_segments(ds), path);
        let length = match entry["chosen"].as_str().unwrap() {
            _ if !entry["stretch"].is_null() => entry["stretch"]["path"]["length"].as_f64(),
            "direct" => entry["direct"]["length"].as_f64(),
            side => entry["candidates"]
                .as_array()
                .unwrap()
                .iter()
                .find(|c| c["side"] == side)
                .and_then(|c| c["length"].as_f64()),
        };
        let length = length.unwrap();
        assert!(
            (path.length() - length).abs() <= 1e-6 * length.max(1.0),
            "{}/{}: drawn {} m, veer plan {length} m",
            id,
            v.id,
            path.length()
        );
    }
}

#[test]
fn arcs_are_one_command_each_with_the_right_flags() {
    // The example's right candidate, RSLSL: three arcs of under 90°, each one `A` whose sweep
    // flag says its turn (1: left, counter-clockwise) and whose large-arc flag is 0.
    let s = example();
    let plan = plans(&s).remove(0).unwrap();
    let right = plan.candidate(avoid::Side::Right).unwrap();
    let doc_text = figure(&s, &SvgOptions::default());
    let doc = parse(&doc_text);
    let ds = path_ds(&doc, "uav1", "right");
    let arcs: Vec<Piece> = pieces(ds[0])
        .into_iter()
        .filter(|p| matches!(p, Piece::Arc { .. }))
        .collect();
    let planned: Vec<&Arc> = right
        .path
        .segments()
        .iter()
        .filter_map(|s| match s {
            Segment::Arc(a) if a.sweep > 0.0 => Some(a),
            _ => None,
        })
        .collect();
    assert_eq!(arcs.len(), planned.len());
    for (p, a) in arcs.iter().zip(planned) {
        let Piece::Arc {
            large,
            sweep,
            radius,
            ..
        } = *p
        else {
            unreachable!()
        };
        assert_eq!(sweep, a.turn == Turn::Left);
        assert_eq!(large, a.sweep > PI);
        assert_eq!(radius, a.radius);
    }
    // Written coordinates read back as the very same floats: the last arc ends on the goal.
    let last = pieces(ds[0]).last().unwrap().to();
    assert_eq!(last, right.path.segments().last().unwrap().end());
}

#[test]
fn the_direct_path_is_dashed_exactly_where_it_is_unsafe() {
    let s = example();
    let plan = plans(&s).remove(0).unwrap();
    let text = figure(&s, &SvgOptions::default());
    let doc = parse(&text);
    let parts = elements(&doc, "path", "data-path", "direct");
    let spans: Vec<&str> = parts
        .iter()
        .map(|n| n.attribute("data-span").unwrap())
        .collect();
    assert_eq!(spans, ["safe", "unsafe", "safe"]);
    // The dashed stretch runs from where the path enters o1's safety circle to where it
    // leaves; the solid ones are not dashed.
    let hit = plan.hits[0];
    let unsafe_part = pieces(d_of(&parts[1]));
    assert!(near(
        unsafe_part[0].from(),
        plan.direct.pose_at(hit.s_enter).position
    ));
    assert!(near(
        unsafe_part.last().unwrap().to(),
        plan.direct.pose_at(hit.s_exit).position
    ));
    assert!(parts[1].attribute("stroke-dasharray").is_some());
    assert!(parts[0].attribute("stroke-dasharray").is_none());
    // Both ends of the unsafe stretch are on the safety circle.
    let o = &s.obstacles[0];
    for p in [unsafe_part[0].from(), unsafe_part.last().unwrap().to()] {
        assert!((p.distance(o.center()) - o.safety_radius()).abs() < 1e-6);
    }
    // A safe direct path is one solid element: two obstacles far off the route.
    let mut safe = example();
    safe.obstacles[0].y = 1000.0;
    let doc_text = figure(&safe, &SvgOptions::default());
    let doc = parse(&doc_text);
    let parts = elements(&doc, "path", "data-path", "direct");
    assert_eq!(parts.len(), 1);
    assert_eq!(parts[0].attribute("data-span"), Some("safe"));
    let chosen = elements(&doc, "path", "data-path", "chosen");
    assert_eq!(chosen[0].attribute("data-side"), Some("direct"));
}

#[test]
fn obstacles_and_safety_circles_are_circles_of_the_scenario() {
    for (name, scenario) in cases() {
        let text = figure(&scenario, &SvgOptions::default());
        let doc = parse(&text);
        for o in &scenario.obstacles {
            for (class, layer, r) in [
                ("obstacle", "obstacles", o.radius),
                ("safety", "safety-circles", o.safety_radius()),
            ] {
                let found: Vec<Node> = elements(&doc, "circle", "data-obstacle", &o.id)
                    .into_iter()
                    .filter(|n| n.attribute("class") == Some(class))
                    .collect();
                assert_eq!(found.len(), 1, "{name}: {class} {}", o.id);
                let c = found[0];
                assert_eq!(layer_of(c), Some(layer));
                assert!((num(c, "cx") - o.x).abs() <= TOL, "{name}: {}", o.id);
                assert!((num(c, "cy") - o.y).abs() <= TOL);
                assert!((num(c, "r") - r).abs() <= TOL);
            }
        }
    }
}

#[test]
fn layers_come_in_the_canvas_order_and_hold_their_elements() {
    let s = example();
    let text = figure(
        &s,
        &SvgOptions {
            shown: veer::scene::Shown {
                construction: true,
                ..veer::scene::Shown::default()
            },
            ..SvgOptions::default()
        },
    );
    let doc = parse(&text);
    let world = by_id(&doc, "world");
    let layers: Vec<&str> = world
        .children()
        .filter(|n| n.is_element())
        .map(|n| n.attribute("data-layer").expect("each child is a layer"))
        .collect();
    let expected: Vec<&str> = Layer::ALL.iter().map(|l| svg::layer_name(*l)).collect();
    assert_eq!(layers, expected);
    for (path, layer) in [
        ("direct", "direct"),
        ("left", "candidates"),
        ("right", "candidates"),
        ("chosen", "chosen"),
    ] {
        let found = elements(&doc, "path", "data-path", path);
        assert!(!found.is_empty(), "{path}");
        for n in found {
            assert_eq!(layer_of(n), Some(layer), "{path}");
        }
    }
    for n in doc.descendants().filter(|n| n.has_tag_name("polygon")) {
        assert_eq!(layer_of(n), Some("poses"));
    }
    // The background is painted first, outside the world.
    let first = doc
        .root_element()
        .children()
        .find(|n| n.has_tag_name("rect"))
        .unwrap();
    assert_eq!(first.attribute("id"), Some("background"));
}

#[test]
fn hiding_a_layer_removes_its_elements() {
    let s = example();
    let count = |options: &SvgOptions, key: &str, value: &str| {
        let text = figure(&s, options);
        let doc = parse(&text);
        doc.descendants()
            .filter(|n| n.attribute(key) == Some(value))
            .count()
    };
    let all = SvgOptions {
        shown: veer::scene::Shown {
            construction: true,
            ..veer::scene::Shown::default()
        },
        ..SvgOptions::default()
    };
    for (key, value) in [
        ("data-path", "direct"),
        ("data-path", "left"),
        ("data-path", "right"),
        ("class", "turn-circle"),
        ("class", "grid"),
    ] {
        assert!(count(&all, key, value) > 0, "{value} shown");
    }
    for (options, value) in [
        (
            SvgOptions {
                shown: veer::scene::Shown {
                    direct: false,
                    ..veer::scene::Shown::default()
                },
                ..all.clone()
            },
            "direct",
        ),
        (
            SvgOptions {
                shown: veer::scene::Shown {
                    left: false,
                    ..veer::scene::Shown::default()
                },
                ..all.clone()
            },
            "left",
        ),
        (
            SvgOptions {
                shown: veer::scene::Shown {
                    right: false,
                    ..veer::scene::Shown::default()
                },
                ..all.clone()
            },
            "right",
        ),
    ] {
        assert_eq!(count(&options, "data-path", value), 0, "{value} hidden");
        // The chosen path stays whatever is hidden, as on the canvas.
        assert_eq!(count(&options, "data-path", "chosen"), 1);
    }
    assert_eq!(count(&SvgOptions::default(), "class", "turn-circle"), 0);
    let no_grid = SvgOptions {
        shown: veer::scene::Shown {
            grid: false,
            ..veer::scene::Shown::default()
        },
        ..all
    };
    assert_eq!(count(&no_grid, "class", "grid"), 0);
}

#[test]
fn the_construction_shows_both_turn_circles_of_start_and_goal() {
    let s = example();
    let text = figure(
        &s,
        &SvgOptions {
            shown: veer::scene::Shown {
                construction: true,
                ..veer::scene::Shown::default()
            },
            ..SvgOptions::default()
        },
    );
    let doc = parse(&text);
    let circles: Vec<Node> = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("turn-circle"))
        .collect();
    assert_eq!(circles.len(), 4);
    let v = &s.vehicles[0];
    for n in circles {
        assert_eq!(layer_of(n), Some("construction"));
        let pose = match n.attribute("data-pose") {
            Some("start") => v.start.to_pose(),
            Some("goal") => v.goal.to_pose(),
            p => panic!("{p:?}"),
        };
        let turn = match n.attribute("data-turn") {
            Some("L") => Turn::Left,
            Some("R") => Turn::Right,
            t => panic!("{t:?}"),
        };
        let c = TurnCircle::of_pose(&pose, v.turn_radius, turn);
        assert!(near(DVec2::new(num(n, "cx"), num(n, "cy")), c.center));
        assert!((num(n, "r") - v.turn_radius).abs() <= TOL);
        assert!(n.attribute("stroke-dasharray").is_some(), "dashed");
    }
}

#[test]
fn the_construction_shows_avoidance_circles_rotation_tangent_points_and_notes() {
    let s = example();
    let text = figure(
        &s,
        &SvgOptions {
            shown: veer::scene::Shown {
                construction: true,
                ..veer::scene::Shown::default()
            },
            ..SvgOptions::default()
        },
    );
    let doc = parse(&text);
    let plan = plans(&s)[0].clone().unwrap();
    let shortest = best(&s)[0].clone().unwrap();
    let class = |tag: &str, c: &str| elements(&doc, tag, "class", c);
    // Two of the four turn circles are flown by the chosen path.
    let flown = class("circle", "turn-circle")
        .into_iter()
        .filter(|n| n.attribute("data-flown") == Some("true"))
        .count();
    assert_eq!(flown, 2);
    // Each candidate's arcs between its ends are avoidance circles, exactly the arcs' circles;
    // so are the shortest path's (`data-side="chosen"`), which is shorter here: its turn past o1
    // touches the safety circle.
    let shorter = shortest.chosen_path().unwrap();
    assert!(shorter.length() < plan.chosen_path().unwrap().length() - 1.0);
    let paths = plan.candidates.iter().map(|c| (c.side.name(), &c.path));
    for (side, path) in paths.chain([("chosen", shorter)]) {
        let segs = path.segments();
        let arcs: Vec<_> = segs[1..segs.len() - 1]
            .iter()
            .filter_map(|seg| match seg {
                Segment::Arc(a) => Some(*a),
                Segment::Line(_) => None,
            })
            .collect();
        let circles: Vec<Node> = class("circle", "avoidance")
            .into_iter()
            .filter(|n| n.attribute("data-side") == Some(side))
            .collect();
        assert_eq!(circles.len(), arcs.len(), "{side}");
        for (n, a) in circles.iter().zip(&arcs) {
            assert!(near(DVec2::new(num(*n, "cx"), num(*n, "cy")), a.center));
            assert!((num(*n, "r") - a.radius).abs() <= TOL);
            assert_eq!(layer_of(*n), Some("construction"));
        }
        let arrows = class("path", "rotation")
            .into_iter()
            .filter(|n| n.attribute("data-side") == Some(side))
            .count();
        assert_eq!(arrows, arcs.len());
        let points = class("circle", "tangent-point")
            .into_iter()
            .filter(|n| n.attribute("data-side") == Some(side))
            .count();
        assert_eq!(points, segs.len());
    }
    // Notes: letter and length of the chosen (shortest) path's segments, as the canvas notes
    // them.
    let chosen = shorter;
    let notes = class("text", "note");
    assert!(!notes.is_empty() && notes.len() <= chosen.segments().len());
    for n in notes {
        let text = n.text().unwrap();
        let (letter, rest) = text.split_once(' ').unwrap();
        // An arc's note ends with its sweep in whole degrees: "L 78.5 m · 90°".
        let (rest, sweep) = match rest.split_once(" · ") {
            Some((r, deg)) => (r, Some(deg.trim_end_matches('°').parse::<f64>().unwrap())),
            None => (rest, None),
        };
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
            "{text}"
        );
        assert!(
            n.attribute("transform").unwrap().ends_with("scale(1 -1)"),
            "upright"
        );
    }
    // Without the construction, none of it.
    let plain = figure(&s, &SvgOptions::default());
    for c in ["avoidance", "rotation", "tangent-point", "note"] {
        assert!(!plain.contains(&format!("class=\"{c}\"")), "{c}");
    }
}

#[test]
fn the_figure_uses_the_themes_colours_and_widths() {
    let s = example();
    let options = SvgOptions::default();
    let theme = &options.theme;
    let text = figure(&s, &options);
    let doc = parse(&text);
    let (k, _) = world_transform(&doc);
    let one = |key: &str, value: &str| elements(&doc, "path", key, value)[0];
    let left = one("data-path", "left");
    let right = one("data-path", "right");
    let chosen = one("data-path", "chosen");
    assert_eq!(
        left.attribute("stroke"),
        Some(theme.left_path.css().as_str())
    );
    assert_eq!(
        right.attribute("stroke"),
        Some(theme.right_path.css().as_str())
    );
    // The example flies right: the chosen path is in the right path's colour, wider, solid.
    assert_eq!(
        chosen.attribute("stroke"),
        Some(theme.right_path.css().as_str())
    );
    assert!(chosen.attribute("stroke-dasharray").is_none());
    let px = |n: Node| num(n, "stroke-width") * k;
    let width = 2.0 * f64::from(theme.path_half_width_px);
    assert!((px(left) - width).abs() < 1e-9);
    assert!((px(chosen) - width * f64::from(theme.chosen_scale)).abs() < 1e-9);
    // Right is dashed with the canvas's pattern, in pixels.
    let dash: Vec<f64> = right
        .attribute("stroke-dasharray")
        .unwrap()
        .split(' ')
        .map(|t| t.parse::<f64>().unwrap() * k)
        .collect();
    let expected = veer::theme::Theme::default().right_dash_px.map(f64::from);
    assert!((dash[0] - expected[0]).abs() < 1e-9 && (dash[1] - expected[1]).abs() < 1e-9);
    let direct = one("data-path", "direct");
    assert_eq!(
        direct.attribute("stroke"),
        Some(theme.direct_path.css().as_str())
    );
    let background = by_id(&doc, "background");
    assert_eq!(
        background.attribute("fill"),
        Some(theme.background.css().as_str())
    );
}

#[test]
fn poses_are_aircraft_glyphs_pointing_along_their_headings() {
    let s = example();
    let options = SvgOptions::default();
    let text = figure(&s, &options);
    let doc = parse(&text);
    let (k, _) = world_transform(&doc);
    let v = &s.vehicles[0];
    for (which, pose) in [("start", v.start.to_pose()), ("goal", v.goal.to_pose())] {
        let n = elements(&doc, "polygon", "data-pose", which)[0];
        let points: Vec<DVec2> = n
            .attribute("points")
            .unwrap()
            .split(' ')
            .map(|p| {
                let (x, y) = p.split_once(',').unwrap();
                DVec2::new(x.parse().unwrap(), y.parse().unwrap())
            })
            .collect();
        assert_eq!(points.len(), 4);
        // The nose is half a glyph ahead of the pose, along its heading.
        let length_m = f64::from(options.theme.pose_glyph_px) / k;
        let nose = pose.position + pose.direction() * (0.5 * length_m);
        assert!(near(points[0], nose), "{which}: {} vs {nose}", points[0]);
    }
}

#[test]
fn the_result_is_stated_in_words() {
    let text = figure(&example(), &SvgOptions::default());
    let doc = parse(&text);
    let title = by_id(&doc, "title").text().unwrap();
    let desc = by_id(&doc, "desc").text().unwrap();
    assert!(
        title.contains("1 vehicle") && title.contains("1 obstacle"),
        "{title}"
    );
    // The book's construction, then (as the page's panel says it) why the path flown, the
    // shortest, is shorter.
    assert_eq!(
        desc,
        "uav1: the book's construction gives the right path (R S [L] S L, 440.3 m). The direct \
         path enters o1's safety circle; passing it on the right is 14.6 m shorter than on the \
         left. Shorter still: R S L S L, 436.6 m, 3.7 m (0.8 %) shorter than the right path \
         above: a turn of radius ρ = 50.0 m touches o1's safety circle instead of circling its \
         centre. uav1 flies that path."
    );
    // Where the first answer is already the shortest, it is the one flown.
    let two = presets::preset("straight", 1).unwrap();
    let text = figure(&two, &SvgOptions::default());
    let doc = parse(&text);
    let desc = by_id(&doc, "desc").text().unwrap();
    assert!(desc.starts_with("uav1 flies the "), "{desc}");
    assert!(!desc.contains("Shorter still"), "{desc}");
    assert_eq!(
        doc.root_element().attribute("aria-labelledby"),
        Some("title desc")
    );
}

// --- the view ---------------------------------------------------------------------------------

#[test]
fn the_default_view_fits_the_scene_inside_a_margin() {
    // A U-turn whose left detour swings far out round `a`, beyond its segments' end points.
    let u_turn = Scenario::from_json(
        r#"{"vehicles": [{"id": "u", "start": {"x": 0, "y": 0, "heading": 0},
            "goal": {"x": 0, "y": -1, "heading": 180}, "turn_radius": 50}],
            "obstacles": [{"id": "a", "x": 120, "y": -20, "radius": 20, "margin": 5},
                          {"id": "b", "x": -60, "y": 60, "radius": 15, "margin": 5}]}"#,
    )
    .unwrap();
    let mut all = cases();
    all.push(("u-turn".into(), u_turn));
    for (name, scenario) in all {
        let plans = plans(&scenario);
        let options = SvgOptions::default();
        let text = svg::figure(&scenario, &plans, &options);
        let doc = parse(&text);
        let [w, h] = options.size_px.map(f64::from);
        let (lo, hi) = scene::bounds(&scenario, &plans, &[]);
        let m = svg::FIT_MARGIN_PX;
        for corner in [lo, hi, DVec2::new(lo.x, hi.y), DVec2::new(hi.x, lo.y)] {
            let p = to_screen(&doc, corner);
            assert!(
                p.x >= m - 1e-6 && p.x <= w - m + 1e-6 && p.y >= m - 1e-6 && p.y <= h - m + 1e-6,
                "{name}: {corner} at {p}"
            );
        }
        // Every point of every path is inside the figure too.
        let inside = |p: DVec2| {
            p.x >= m - 1e-6 && p.x <= w - m + 1e-6 && p.y >= m - 1e-6 && p.y <= h - m + 1e-6
        };
        for plan in plans.iter().flatten() {
            let paths =
                std::iter::once(&plan.direct).chain(plan.candidates.iter().map(|c| &c.path));
            for path in paths {
                for pose in path.sample(0.5).unwrap() {
                    let p = to_screen(&doc, pose.position);
                    assert!(inside(p), "{name}: {} at {p}", pose.position);
                }
            }
        }
        let root = doc.root_element();
        assert_eq!(num(root, "width"), w);
        assert_eq!(root.attribute("viewBox"), Some("0 0 900 600"));
    }
}

#[test]
fn a_view_box_is_shown_exactly() {
    let options = SvgOptions {
        view: Some(ViewBox {
            lo: DVec2::new(-100.0, -100.0),
            hi: DVec2::new(500.0, 300.0),
        }),
        size_px: [900, 600],
        ..SvgOptions::default()
    };
    let text = figure(&example(), &options);
    let doc = parse(&text);
    // 600 m × 400 m in 900 × 600 px: 1.5 px per metre, lower-left at the bottom-left corner.
    assert!(near(
        to_screen(&doc, DVec2::new(-100.0, -100.0)),
        DVec2::new(0.0, 600.0)
    ));
    assert!(near(
        to_screen(&doc, DVec2::new(500.0, 300.0)),
        DVec2::new(900.0, 0.0)
    ));
}

// --- what cannot be drawn is not ------------------------------------------------------------

/// A path of one arc of `sweep` about (10, 20), radius 5, turning `turn`.
fn one_arc(sweep: f64, turn: Turn) -> (Path, Arc) {
    let start = Pose::new(
        DVec2::new(15.0, 20.0),
        if turn == Turn::Left {
            PI / 2.0
        } else {
            -PI / 2.0
        },
    );
    let arc = Arc::from_pose(&start, 5.0, turn, sweep);
    (Path::new(start, vec![arc.into()]), arc)
}

#[test]
fn a_full_circle_is_split_in_two_arcs_of_the_same_circle() {
    for turn in [Turn::Left, Turn::Right] {
        for sweep in [TAU, TAU - 1e-3, PI, PI + 1e-3] {
            let (path, arc) = one_arc(sweep, turn);
            let d = svg::path_data(&path).unwrap();
            let ps = pieces(&d);
            assert_eq!(ps.len(), 2, "{sweep}: {d}");
            for p in &ps {
                let Piece::Arc {
                    from,
                    to,
                    radius,
                    large,
                    sweep: flag,
                } = *p
                else {
                    panic!()
                };
                let (c, r, _) = arc_circle(from, to, radius, large, flag);
                assert!(near(c, arc.center) && (r - 5.0).abs() < 1e-12, "{d}");
                assert_eq!(flag, turn == Turn::Left);
            }
            assert_matches(
                &format!("sweep {sweep}"),
                &drawn_segments([d.as_str()]),
                &path,
            );
        }
        // Well away from a half or whole turn an arc stays one command.
        for sweep in [0.5, 3.0, 3.3, 6.0] {
            let (path, _) = one_arc(sweep, turn);
            let d = svg::path_data(&path).unwrap();
            assert_eq!(pieces(&d).len(), 1, "{d}");
            assert_matches("one arc", &drawn_segments([d.as_str()]), &path);
        }
    }
}

#[test]
fn zero_length_paths_draw_nothing() {
    let p = Pose::new(DVec2::new(1.0, 2.0), 0.3);
    let zero = Path::new(
        p,
        vec![
            Arc::from_pose(&p, 5.0, Turn::Left, 0.0).into(),
            Line::from_pose(&p, 0.0).into(),
        ],
    );
    assert_eq!(svg::path_data(&zero), None);
    assert_eq!(svg::path_data(&Path::new(p, Vec::new())), None);
    // A vehicle already at its goal: no path element at all, and no NaN.
    let mut s = example();
    s.vehicles[0].goal = s.vehicles[0].start;
    s.obstacles.clear();
    let text = figure(&s, &SvgOptions::default());
    let doc = parse(&text);
    assert_eq!(
        doc.descendants()
            .filter(|n| n.has_tag_name("path") && n.attribute("data-path").is_some())
            .count(),
        0
    );
    assert_all_finite(&text);
}

#[test]
fn non_finite_numbers_never_reach_the_figure() {
    // A scenario built in code is not validated: its NaN obstacle and infinite pose are left
    // out, the rest is drawn, and the document is still well-formed.
    let mut s = example();
    let mut bad = s.obstacles[0].clone();
    bad.id = "bad".into();
    bad.x = f64::NAN;
    s.obstacles.push(bad);
    let mut lost = s.vehicles[0].clone();
    lost.id = "lost".into();
    lost.start.x = f64::INFINITY;
    s.vehicles.push(lost);
    let plans = vec![plans(&example()).remove(0), None];
    let text = svg::figure(&s, &plans, &SvgOptions::default());
    assert_all_finite(&text);
    let doc = parse(&text);
    assert_eq!(elements(&doc, "circle", "data-obstacle", "bad").len(), 0);
    assert_eq!(elements(&doc, "circle", "data-obstacle", "o1").len(), 2);
    assert_eq!(path_ds(&doc, "uav1", "chosen").len(), 1);
    let desc = by_id(&doc, "desc").text().unwrap();
    assert!(desc.contains("lost: no plan"), "{desc}");
    // Ids that are not XML-safe are escaped.
    let mut odd = example();
    odd.vehicles[0].id = "a<\"&'>".into();
    let text = figure(&odd, &SvgOptions::default());
    let doc = parse(&text);
    assert_eq!(path_ds(&doc, "a<\"&'>", "chosen").len(), 1);
}

#[test]
fn figure_for_plans_the_scenario_and_refuses_bad_ones() {
    let s = example();
    let options = SvgOptions::default();
    assert_eq!(svg::figure_for(&s, &options).unwrap(), figure(&s, &options));
    let mut bad = s.clone();
    bad.obstacles[0].radius = -30.0;
    let e = svg::figure_for(&bad, &options).unwrap_err();
    assert_eq!(
        e.to_string(),
        "obstacles[0].radius: must be greater than 0, got -30"
    );
}

// --- the CLI ----------------------------------------------------------------------------------

fn veer(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_veer"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("veer runs");
    // A usage error exits before reading: a broken pipe here is no failure.
    let _ = child
        .stdin
        .take()
        .expect("a pipe")
        .write_all(stdin.as_bytes());
    child.wait_with_output().expect("veer ends")
}

fn stdout(o: &Output) -> String {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout.clone()).expect("UTF-8")
}

#[test]
fn the_cli_writes_the_same_svg_as_figure_for() {
    let s = example();
    let expected = svg::figure_for(&s, &SvgOptions::default()).unwrap();
    assert_eq!(stdout(&veer(&["svg", EXAMPLE_PATH], "")), expected);
    assert_eq!(stdout(&veer(&["svg", "-"], EXAMPLE)), expected);
    let options = SvgOptions {
        shown: veer::scene::Shown {
            direct: false,
            left: false,
            right: false,
            construction: true,
            ..veer::scene::Shown::default()
        },
        size_px: [300, 200],
        ..SvgOptions::default()
    };
    let args = [
        "svg",
        "--no-direct",
        "--no-left",
        "--no-right",
        "--construction",
        "--width",
        "300",
        "--height",
        "200",
        "-",
    ];
    assert_eq!(
        stdout(&veer(&args, EXAMPLE)),
        svg::figure_for(&s, &options).unwrap()
    );
}

#[test]
fn the_cli_fails_on_bad_input_as_plan_does() {
    for (scenario, field) in [
        (
            r#"{"vehicles": [{"id": "a" "start": {}}], "obstacles": []}"#.to_owned(),
            "vehicles[0]",
        ),
        (
            EXAMPLE.replacen(r#""speed":20"#, r#""speed":20,"colour":"red""#, 1),
            "vehicles[0].colour",
        ),
        (
            EXAMPLE.replacen(r#""heading":90"#, r#""heading":1e999"#, 1),
            "vehicles[0].goal.heading",
        ),
        (
            EXAMPLE.replacen(r#""radius":30"#, r#""radius":-30"#, 1),
            "obstacles[0].radius",
        ),
    ] {
        let svg_out = veer(&["svg", "-"], &scenario);
        let plan_out = veer(&["plan", "-"], &scenario);
        assert_eq!(svg_out.status.code(), Some(1), "{scenario}");
        assert!(svg_out.stdout.is_empty(), "no figure on failure");
        let e = String::from_utf8_lossy(&svg_out.stderr);
        assert!(e.contains(field), "{e}");
        assert_eq!(svg_out.stderr, plan_out.stderr, "the same message as plan");
    }
    let missing = veer(&["svg", "/nonexistent/scenario.json"], "");
    assert_eq!(missing.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&missing.stderr).contains("/nonexistent/scenario.json"));
    for args in [
        &["svg"][..],
        &["svg", "--width", "0", "-"],
        &["svg", "--height", "x", "-"],
        &["svg", "--colour", "-"],
    ] {
        let out = veer(args, EXAMPLE);
        assert_eq!(out.status.code(), Some(2), "{args:?}: a usage error");
        assert!(out.stdout.is_empty());
    }
}

#[test]
fn the_cli_shows_a_given_view_and_refuses_a_bad_one() {
    let s = example();
    let view = svg::view_box([-50.0, -75.5, 450.0, 200.0]).unwrap();
    let options = SvgOptions {
        view: Some(view),
        ..SvgOptions::default()
    };
    let out = stdout(&veer(&["svg", "--view", "-50,-75.5,450,200", "-"], EXAMPLE));
    assert_eq!(out, svg::figure_for(&s, &options).unwrap());
    assert_ne!(out, svg::figure_for(&s, &SvgOptions::default()).unwrap());
    for bad in ["1,2,3", "0,0,-1,5", "0,0,nan,5", "a,b,c,d", "0,0,1e999,1"] {
        let o = veer(&["svg", "--view", bad, "-"], EXAMPLE);
        assert_eq!(o.status.code(), Some(2), "--view {bad}");
        assert!(
            String::from_utf8_lossy(&o.stderr).contains("--view"),
            "--view {bad}"
        );
    }
}

#[test]
fn each_uav_of_a_fleet_is_drawn_in_its_own_colour_as_on_the_canvas() {
    let s = veer::presets::preset("gap", 1).unwrap();
    let text = svg::figure_for(&s, &SvgOptions::default()).unwrap();
    let theme = veer::theme::Theme::default();
    // An element's stroke (or fill) colour, found by its attributes.
    let paint = |attrs: &str, what: &str| -> Vec<String> {
        text.lines()
            .filter(|l| l.contains(attrs))
            .filter_map(|l| {
                let at = l.find(&format!("{what}=\""))? + what.len() + 2;
                Some(l[at..at + 7].to_owned())
            })
            .collect()
    };
    for (k, v) in s.vehicles.iter().enumerate().skip(1) {
        let own = theme.vehicle(k).unwrap().css();
        let starts = paint(
            &format!("data-vehicle=\"{}\" data-pose=\"start\"", v.id),
            "fill",
        );
        assert_eq!(starts, vec![own.clone()], "{}", v.id);
        for side in ["left", "right"] {
            for stroke in paint(
                &format!("data-vehicle=\"{}\" data-path=\"{side}\"", v.id),
                "stroke",
            ) {
                assert_eq!(stroke, own, "{} {side}", v.id);
            }
        }
    }
    // The first keeps the theme's side colours.
    let first = paint("data-vehicle=\"uav1\" data-pose=\"start\"", "fill");
    assert_eq!(first, vec![theme.start.css()]);
}

/// A team arriving together is drawn flying its stretched paths, what each stretch adds in the
/// construction in the highlight colour, and `<desc>` says T and how each path lasts it.
#[test]
fn a_team_arriving_together_is_drawn_along_its_stretched_paths() {
    let path = format!(
        "{}/tests/fixtures/arrival/loiter.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let scenario = Scenario::from_json(&std::fs::read_to_string(path).unwrap()).unwrap();
    draws_what_veer_plan_reports("loiter", &scenario);
    let options = SvgOptions {
        shown: veer::scene::Shown {
            construction: true,
            ..Default::default()
        },
        ..Default::default()
    };
    let text = svg::figure_for(&scenario, &options).unwrap();
    let doc = parse(&text);
    let together = veer::plan::together(&scenario).unwrap();
    // uav1 loiters: its loiter circle is drawn in the highlight colour; uav2 sets T.
    let stretch = elements(&doc, "circle", "class", "stretch");
    assert_eq!(stretch.len(), 1, "{text}");
    let s = &together.stretches[0];
    let r = s.radius.unwrap();
    assert!((num(stretch[0], "r") - r).abs() <= TOL);
    let desc = doc
        .descendants()
        .find(|n| n.has_tag_name("desc"))
        .and_then(|n| n.text())
        .unwrap();
    assert!(
        desc.ends_with(&veer::summary::arrival(&scenario, &together)),
        "{desc}"
    );
    assert!(desc.contains("uav1 plans the direct path"), "{desc}");
    assert!(
        desc.contains("uav2: it flies its path unchanged, at its top speed"),
        "{desc}"
    );
}
