#![cfg(not(target_arch = "wasm32"))]
//! A plan's paths read back (`plan::read_path`, what the Python package samples): every PATH and
//! CANDIDATE of every fixture's plan gives back the path it was written from, starting at the
//! vehicle's start pose; bad paths are refused naming the field.

use veer::plan::{read_path, PathJson, SegmentJson};
use veer::scenario::Scenario;
use veer::scenario::ScenarioError;

/// The fixtures `veer plan` plans (some are refused as a whole: those are left out).
fn planned_fixtures() -> Vec<(String, Scenario, veer::plan::Plan)> {
    let mut out = Vec::new();
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures");
    let mut files = vec![format!("{root}/scenario.json")];
    for dir in ["arrival", "avoid", "dynamic", "shortest"] {
        let mut names: Vec<String> = std::fs::read_dir(format!("{root}/{dir}"))
            .unwrap()
            .map(|e| e.unwrap().path().display().to_string())
            .collect();
        names.sort();
        files.extend(names);
    }
    for f in files {
        let scenario = Scenario::from_json(&std::fs::read_to_string(&f).unwrap()).unwrap();
        if let Ok(plan) = veer::plan::plan(&scenario) {
            out.push((f, scenario, plan));
        }
    }
    assert!(out.len() >= 15, "most fixtures plan: {}", out.len());
    out
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

fn close2(a: [f64; 2], b: [f64; 2]) -> bool {
    close(a[0], b[0]) && close(a[1], b[1])
}

/// Written again, the path read back is the one read, to rounding.
fn same(written: &PathJson, again: &PathJson) -> bool {
    close(written.length, again.length)
        && written.word == again.word
        && written.segments.len() == again.segments.len()
        && written
            .segments
            .iter()
            .zip(&again.segments)
            .all(|pair| match pair {
                (
                    SegmentJson::Arc {
                        center: c,
                        radius: r,
                        turn: t,
                        start: s,
                        end: e,
                        sweep_deg: d,
                        length: l,
                    },
                    SegmentJson::Arc {
                        center: c2,
                        radius: r2,
                        turn: t2,
                        start: s2,
                        end: e2,
                        sweep_deg: d2,
                        length: l2,
                    },
                ) => {
                    close2(*c, *c2)
                        && r == r2
                        && t == t2
                        && close2(*s, *s2)
                        && close2(*e, *e2)
                        && close(*d, *d2)
                        && close(*l, *l2)
                }
                (
                    SegmentJson::Line {
                        start: s,
                        end: e,
                        length: l,
                    },
                    SegmentJson::Line {
                        start: s2,
                        end: e2,
                        length: l2,
                    },
                ) => close2(*s, *s2) && close2(*e, *e2) && close(*l, *l2),
                _ => false,
            })
}

#[test]
fn every_path_of_every_plan_reads_back_as_written() {
    let mut read = 0;
    for (file, scenario, plan) in planned_fixtures() {
        for (v, entry) in scenario.vehicles.iter().zip(&plan.vehicles) {
            let mut paths: Vec<String> = Vec::new();
            paths.extend(
                entry
                    .direct
                    .iter()
                    .map(|p| serde_json::to_string(p).unwrap()),
            );
            paths.extend(
                entry
                    .candidates
                    .iter()
                    .map(|c| serde_json::to_string(c).unwrap()),
            );
            paths.extend(
                entry
                    .stretch
                    .iter()
                    .map(|s| serde_json::to_string(&s.path).unwrap()),
            );
            for text in paths {
                let written: PathJson = match serde_json::from_str::<PathJson>(&text) {
                    Ok(p) => p,
                    // A candidate: its PATH fields.
                    Err(_) => {
                        let c: veer::plan::CandidateJson = serde_json::from_str(&text).unwrap();
                        PathJson {
                            length: c.length,
                            word: c.word,
                            segments: c.segments,
                        }
                    }
                };
                let path = read_path(&text).unwrap_or_else(|e| panic!("{file}: {e}"));
                assert!(same(&written, &PathJson::from(&path)), "{file}: {text}");
                let start = path.start();
                let expected = v.start.to_pose();
                assert!(start.position.distance(expected.position) < 1e-9, "{file}");
                let turn = (start.heading - expected.heading).rem_euclid(std::f64::consts::TAU);
                assert!(
                    turn.min(std::f64::consts::TAU - turn) < 1e-9,
                    "{file}: heading"
                );
                read += 1;
            }
        }
    }
    assert!(read >= 40, "{read} paths read");
}

fn field_of(text: &str) -> (String, String) {
    match read_path(text) {
        Err(ScenarioError::Parse { path, message }) => (path, message),
        Err(ScenarioError::Invalid { field, reason }) => (field, reason),
        Ok(_) => panic!("accepted: {text}"),
    }
}

#[test]
fn bad_paths_are_refused_naming_the_field() {
    let arc = r#"{"kind": "arc", "center": [0, 50], "radius": 50, "turn": "L", "start": [0, 0], "end": [50, 50], "sweep_deg": 90, "length": 78.5}"#;
    let path =
        |segment: &str| format!(r#"{{"length": 1, "word": "L", "segments": [{arc}, {segment}]}}"#);
    // An arc may start anywhere on its circle.
    assert!(read_path(&path(&arc.replace("[0, 0]", "[50, 50]"))).is_ok());
    for (text, field, says) in [
        (
            path(&arc.replace("\"radius\": 50", "\"radius\": -50")),
            "segments[1].radius",
            "greater than 0",
        ),
        (
            path(&arc.replace("\"sweep_deg\": 90", "\"sweep_deg\": -1")),
            "segments[1].sweep_deg",
            "at least 0",
        ),
        (
            path(&arc.replace("[0, 0]", "[0, 10]")),
            "segments[1].start",
            "on the arc's circle",
        ),
        (
            path(&arc.replace("\"turn\": \"L\"", "\"turn\": \"X\"")),
            "segments[1].turn",
            "unknown variant",
        ),
        (
            path(r#"{"kind": "line", "start": [0, 0], "end": [1]}"#),
            "segments[1].end",
            "invalid length",
        ),
        (
            path(r#"{"kind": "line", "start": [0, "a"], "end": [1, 1], "length": 1}"#),
            "segments[1].start[1]",
            "invalid type: string",
        ),
        (
            path(r#"{"kind": "line", "start": [0, 0], "end": [1, 1], "length": 1, "radius": 1}"#),
            "segments[1].radius",
            "a line has no such field",
        ),
        (
            path(&arc.replace(r#""turn": "L", "#, "")),
            "segments[1]",
            "missing field `turn` of an arc",
        ),
        (
            path(r#"{"kind": "spiral"}"#),
            "segments[1].kind",
            "unknown variant `spiral`",
        ),
        (
            path(r#"{"kind": "line", "start": [0, 0], "end": [1, 1], "length": 1, "colour": 1}"#),
            "segments[1].colour",
            "unknown field",
        ),
        (
            r#"{"length": 1, "word": "", "segments": []}"#.into(),
            "segments",
            "at least one segment",
        ),
        (
            r#"{"length": 1, "word": "L"}"#.into(),
            ".",
            "missing field `segments`",
        ),
        (
            r#"{"length": 1, "word": "L", "segments": [], "colour": 1}"#.into(),
            "colour",
            "unknown field",
        ),
        (
            r#"{"length": "far", "word": "L", "segments": []}"#.into(),
            "length",
            "invalid type",
        ),
        (r#"{"length": 1,"#.into(), ".", "EOF"),
        ("nonsense".into(), ".", "expected ident"),
    ] {
        let (named, message) = field_of(&text);
        assert_eq!(named, field, "{text}: {message}");
        assert!(message.contains(says), "{text}: {message}");
    }
}

#[test]
fn plan_json_is_the_plan_written() {
    let text = include_str!("fixtures/scenario.json");
    let plan = veer::plan::plan(&Scenario::from_json(text).unwrap()).unwrap();
    assert_eq!(veer::plan::plan_json(text).unwrap(), plan.to_json());
    let e = veer::plan::plan_json(&text.replacen(r#""turn_radius":50"#, r#""turn_radius":-50"#, 1));
    assert!(
        matches!(e, Err(veer::plan::PlanError::Scenario(ScenarioError::Invalid { field, .. })) if field == "vehicles[0].turn_radius")
    );
}

#[test]
fn a_path_made_in_code_with_a_non_finite_number_is_refused() {
    let line = |end: [f64; 2]| PathJson {
        length: 1.0,
        word: "S".into(),
        segments: vec![SegmentJson::Line {
            start: [0.0, 0.0],
            end,
            length: 1.0,
        }],
    };
    assert!(line([1.0, 0.0]).to_path().is_ok());
    let e = line([f64::NAN, 0.0]).to_path().unwrap_err();
    assert_eq!(
        e.to_string(),
        "segments[0].end: must be a finite number, got NaN"
    );
}

#[test]
fn the_compact_plan_json_is_the_plan_json_without_its_spacing() {
    for (f, _, plan) in planned_fixtures() {
        let (pretty, compact) = (plan.to_json(), plan.to_json_compact());
        assert!(!compact.contains('\n'), "{f}: one line");
        assert!(compact.len() < pretty.len(), "{f}");
        let parse = |s: &str| serde_json::from_str::<serde_json::Value>(s).unwrap();
        assert_eq!(parse(&compact), parse(&pretty), "{f}: the same JSON");
    }
}
