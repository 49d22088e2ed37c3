//! `json_path::at` names the same field as `serde_path_to_error` for every kind of broken
//! scenario: wrong types, missing and unknown fields, bad numbers, truncated text, in compact
//! and pretty JSON. (veer's own locator keeps that crate's wrappers out of the browser's wasm.)

use serde_json::Value;
use veer::presets;
use veer::scenario::Scenario;
use veer::scenario::ScenarioError;

/// The path serde_path_to_error gives, or None when the text parses.
fn oracle(text: &str) -> Option<String> {
    let de = &mut serde_json::Deserializer::from_str(text);
    let result: Result<Scenario, _> = serde_path_to_error::deserialize(de);
    result.err().map(|e| e.path().to_string())
}

/// The oracle's path without an unknown (`?`) last segment: an error inside a key that is
/// cut off; veer names the object that holds it.
fn known(path: String) -> String {
    match path
        .strip_suffix('?')
        .map(|p| p.strip_suffix('.').unwrap_or(p))
    {
        Some("") => ".".to_string(),
        Some(p) => p.to_string(),
        None => path,
    }
}

/// The path veer gives for a text that does not parse. For a field given twice it names that
/// field, one step past the object serde_path_to_error names, which this strips to compare.
fn ours(text: &str) -> String {
    match Scenario::from_json(text) {
        Err(ScenarioError::Parse { path, message }) => {
            match message.strip_prefix("duplicate field `") {
                Some(rest) => {
                    let field = rest.split('`').next().unwrap();
                    path.strip_suffix(&format!(".{field}"))
                        .unwrap_or("(field not named)")
                        .to_string()
                }
                None => path,
            }
        }
        other => panic!("expected a parse error for {text}, got {other:?}"),
    }
}

/// Sample scenes: a book case, a busy sky, and one with movers and a separation.
fn scenes() -> Vec<Value> {
    let mut moving = presets::busy_sky(7, 3).to_json();
    moving = moving.replacen(
        "\"margin\"",
        "\"velocity\": {\"x\": 1.5, \"y\": -2},\n \"margin\"",
        1,
    );
    let mut moving: Value = serde_json::from_str(&moving).unwrap();
    moving["min_separation"] = Value::from(12.5);
    vec![
        serde_json::from_str(&presets::preset("two", 0).unwrap().to_json()).unwrap(),
        serde_json::from_str(&presets::busy_sky(3, 5).to_json()).unwrap(),
        moving,
    ]
}

/// Every place in `v`, as a JSON pointer.
fn pointers(v: &Value, at: String, out: &mut Vec<String>) {
    match v {
        Value::Object(m) => m
            .iter()
            .for_each(|(k, c)| pointers(c, format!("{at}/{k}"), out)),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, c)| pointers(c, format!("{at}/{i}"), out)),
        _ => {}
    }
    out.push(at);
}

/// Broken variants of `scene`: each value replaced by each wrong kind, each field removed,
/// an unknown field added to each object.
fn mutations(scene: &Value) -> Vec<Value> {
    let mut places = Vec::new();
    pointers(scene, String::new(), &mut places);
    let wrong = [
        Value::from("x"),
        Value::from(true),
        Value::Null,
        Value::from(-1),
        serde_json::json!([]),
        serde_json::json!({}),
    ];
    let mut out = Vec::new();
    for place in places.iter().filter(|p| !p.is_empty()) {
        for w in &wrong {
            let mut m = scene.clone();
            *m.pointer_mut(place).unwrap() = w.clone();
            out.push(m);
        }
        let (parent, last) = place.rsplit_once('/').unwrap();
        let mut m = scene.clone();
        match m.pointer_mut(parent).unwrap() {
            Value::Object(o) => drop(o.remove(last)),
            Value::Array(a) => drop(a.remove(last.parse::<usize>().unwrap())),
            _ => unreachable!(),
        }
        out.push(m);
    }
    for place in &places {
        let mut m = scene.clone();
        if let Some(Value::Object(o)) = m.pointer_mut(place) {
            o.insert("extra".into(), Value::from(1));
            out.push(m);
        }
    }
    out
}

#[test]
fn names_the_same_field_as_serde_path_to_error() {
    let mut checked = 0;
    for scene in scenes() {
        for m in mutations(&scene) {
            for text in [
                serde_json::to_string(&m).unwrap(),
                serde_json::to_string_pretty(&m).unwrap(),
            ] {
                if let Some(expected) = oracle(&text) {
                    assert_eq!(ours(&text), expected, "in {text}");
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 1000, "only {checked} broken scenes");
}

#[test]
fn names_the_field_in_truncated_and_malformed_text() {
    let mut checked = 0;
    for scene in scenes() {
        for text in [
            serde_json::to_string(&scene).unwrap(),
            serde_json::to_string_pretty(&scene).unwrap(),
        ] {
            let cut: Vec<String> = (0..text.len()).map(|n| text[..n].to_string()).collect();
            let malformed = [
                text.replacen("\"x\": ", "\"x\": 1e999, \"q\": ", 1),
                text.replacen(": 0", ": 0x", 1),
                text.replacen(": 2", ": tru", 1),
                text.replacen(",", ",,", 3),
                text.replacen(": ", " ", 2),
                text.replacen('}', "", 1),
                text.replacen(']', "}", 1),
                text.replacen("\"id\"", "id", 1),
                text.replacen("\"o1\"", "\"o1\\\"", 1),
                format!("{text} x"),
            ];
            for t in cut.iter().chain(&malformed) {
                if let Some(expected) = oracle(t).map(known) {
                    assert_eq!(ours(t), expected, "in {t}");
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 300, "only {checked} broken texts");
}
