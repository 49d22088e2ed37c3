#![cfg(not(target_arch = "wasm32"))]
//! The `veer` binary: `plan` round-trips the example scenario, bad input fails with a message
//! naming the field (or the line) and a non-zero exit; `dubins` answers line by line.

use std::process::Output;

#[path = "support/cli.rs"]
mod cli;

use veer::dubins;
use veer::geom::Pose;
use veer::plan::Plan;

const EXAMPLE: &str = include_str!("fixtures/scenario.json");

fn veer(args: &[&str], stdin: &str) -> Output {
    cli::output(args, Some(stdin))
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Runs `veer plan -` on `scenario`, expects failure, returns stderr.
fn plan_fails(scenario: &str) -> String {
    let out = veer(&["plan", "-"], scenario);
    assert!(!out.status.success(), "accepted: {scenario}");
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty(), "no plan on failure");
    stderr(&out)
}

#[test]
fn plan_round_trips_the_example_scenario() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/scenario.json");
    let from_file = veer(&["plan", path], "");
    assert!(from_file.status.success(), "{}", stderr(&from_file));
    let from_stdin = veer(&["plan", "-"], EXAMPLE);
    assert!(from_stdin.status.success(), "{}", stderr(&from_stdin));
    assert_eq!(from_file.stdout, from_stdin.stdout);
    let plan: Plan = serde_json::from_slice(&from_file.stdout).expect("the output is a plan");
    assert_eq!(plan.vehicles.len(), 1);
    let v = &plan.vehicles[0];
    assert_eq!(v.id, "uav1");
    // The direct path cuts o1's safety circle: the plan flies round it.
    assert!(v.error.is_none());
    assert_eq!(v.conflicts, ["o1"]);
    assert_eq!(v.candidates.len(), 2);
    let best = v
        .candidates
        .iter()
        .min_by(|a, b| a.length.total_cmp(&b.length))
        .unwrap();
    assert_eq!(v.chosen, Some(best.side.into()));
    let direct = v.direct.as_ref().unwrap();
    let expected = dubins::shortest(
        Pose::from_degrees(0.0, 0.0, 0.0),
        Pose::from_degrees(400.0, 100.0, 90.0),
        50.0,
    )
    .unwrap();
    assert_eq!(direct.word, expected.word().as_str());
    assert!((direct.length - expected.length()).abs() < 1e-9);
    // Writing the parsed plan again gives the same text: nothing is lost on the way.
    let again = format!("{}\n", plan.to_json());
    assert_eq!(again, String::from_utf8_lossy(&from_file.stdout));
}

#[test]
fn bad_json_is_an_error_naming_where() {
    let e = plan_fails(r#"{"vehicles": [{"id": "a" "start": {}}], "obstacles": []}"#);
    assert!(
        e.contains("vehicles[0]") && e.contains("line 1 column"),
        "{e}"
    );
    let e = plan_fails("{\"vehicles\": [");
    assert!(e.contains("vehicles") && e.contains("EOF"), "{e}");
}

#[test]
fn unknown_field_is_an_error_naming_it() {
    let e = plan_fails(&EXAMPLE.replacen(r#""speed":20"#, r#""speed":20,"colour":"red""#, 1));
    assert!(
        e.contains("vehicles[0].colour") && e.contains("unknown field `colour`"),
        "{e}"
    );
}

#[test]
fn nan_written_as_a_huge_exponent_is_an_error_naming_the_field() {
    let e = plan_fails(&EXAMPLE.replacen(r#""heading":90"#, r#""heading":1e999"#, 1));
    assert!(
        e.contains("vehicles[0].goal.heading") && e.contains("out of range"),
        "{e}"
    );
}

#[test]
fn negative_radius_is_an_error_naming_the_field() {
    let e = plan_fails(&EXAMPLE.replacen(r#""radius":30"#, r#""radius":-30"#, 1));
    assert!(
        e.contains("obstacles[0].radius") && e.contains("greater than 0"),
        "{e}"
    );
    let e = plan_fails(&EXAMPLE.replacen(r#""turn_radius":50"#, r#""turn_radius":-50"#, 1));
    assert!(
        e.contains("vehicles[0].turn_radius") && e.contains("-50"),
        "{e}"
    );
}

#[test]
fn a_missing_file_is_an_error_naming_it() {
    let out = veer(&["plan", "/nonexistent/scenario.json"], "");
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("/nonexistent/scenario.json"));
}

#[test]
fn usage_errors_exit_non_zero() {
    assert!(!veer(&[], "").status.success());
    assert!(!veer(&["plan"], "").status.success());
    assert!(!veer(&["fly"], "").status.success());
}

#[test]
fn dubins_prints_length_and_word_per_line() {
    let input = "0 0 0 400 100 90 50\n\n# a comment\n0 0 0 10 4 180 1\n  1.5 -2 45 1.5 -2 45 3  \n";
    let out = veer(&["dubins"], input);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3);
    let queries = [
        ((0.0, 0.0, 0.0), (400.0, 100.0, 90.0), 50.0),
        ((0.0, 0.0, 0.0), (10.0, 4.0, 180.0), 1.0),
        ((1.5, -2.0, 45.0), (1.5, -2.0, 45.0), 3.0),
    ];
    for (line, (a, b, rho)) in lines.iter().zip(queries) {
        let expected = dubins::shortest(
            Pose::from_degrees(a.0, a.1, a.2),
            Pose::from_degrees(b.0, b.1, b.2),
            rho,
        )
        .unwrap();
        let (len, word) = line.split_once(' ').unwrap();
        assert_eq!(len.parse::<f64>().unwrap(), expected.length(), "{line}");
        assert_eq!(word, expected.word().as_str());
    }
    assert_eq!(lines[2], "0 LSL");
}

#[test]
fn dubins_errors_name_the_line() {
    for (input, line, what) in [
        ("0 0 0 1 1 90 1\n1 2 3\n", "line 2", "expected 7 numbers"),
        ("0 0 nan 1 1 90 1\n", "line 1", "h0 must be a finite number"),
        (
            "0 0 0 1 1 90 1\n\n0 0 0 1 1 90 x\n",
            "line 3",
            "rho is not a number",
        ),
        (
            "0 0 0 1 1 90 -2\n",
            "line 1",
            "turn radius must be greater than 0",
        ),
        (
            "0 0 0 1 1e999 90 1\n",
            "line 1",
            "y1 must be a finite number",
        ),
    ] {
        let out = veer(&["dubins"], input);
        assert_eq!(out.status.code(), Some(1), "{input:?}");
        let e = stderr(&out);
        assert!(e.contains(line) && e.contains(what), "{input:?}: {e}");
    }
}
