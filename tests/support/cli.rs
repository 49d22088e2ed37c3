//! Running the `veer` binary from the CLI tests: arguments, optional standard input, and what
//! it printed.
#![allow(dead_code)] // each CLI test uses a part

use std::io::Write;
use std::process::{Command, Output, Stdio};

/// `veer` with `args`, fed `stdin` (nothing where `None`), run to its end.
pub fn output(args: &[&str], stdin: Option<&str>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_veer"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("veer runs");
    let mut input = child.stdin.take().expect("piped stdin");
    if let Some(text) = stdin {
        input
            .write_all(text.as_bytes())
            .expect("veer reads its input");
    }
    drop(input);
    child.wait_with_output().expect("veer finishes")
}

/// [`output`] as (exited with success, stdout, stderr).
pub fn run(args: &[&str], stdin: Option<&str>) -> (bool, String, String) {
    let out = output(args, stdin);
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The path of fixture `name` (no `.json`) under tests/fixtures/`dir`.
pub fn fixture(dir: &str, name: &str) -> String {
    format!(
        "{}/tests/fixtures/{dir}/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    )
}

/// `veer plan` of fixture `dir`/`name`, which must succeed, as JSON.
pub fn plan_fixture(dir: &str, name: &str) -> serde_json::Value {
    let (ok, out, err) = run(&["plan", &fixture(dir, name)], None);
    assert!(ok, "{err}");
    serde_json::from_str(&out).expect("a plan")
}

/// A JSON number (panics, naming the value, on anything else).
pub fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("a number: {v}"))
}
