//! `veer._veer`: the planning core for Python, the functions `veer/__init__.py` wraps.
//!
//! Text in, text out where the CLI reads and writes JSON (so a plan is the very text `veer plan`
//! prints), native-endian raw `f64` buffers where numpy arrays go in or out (the stable ABI
//! has no buffer protocol before Python 3.11). Planning, figures and batches run with the GIL
//! released. Bad input raises `veer.ScenarioError` (a JSON document: scenario or path) or
//! `ValueError` (numbers), never a panic.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyByteArray, PyType};

use veer_core::dubins::{self, Word};
use veer_core::geom::GeomError;
use veer_core::geom::Pose;
use veer_formats::plan::PlanError;
use veer_formats::scenario::Scenario;
use veer_picture::svg::{self, SvgOptions};

/// `veer.ScenarioError`, defined in Python (`veer/_errors.py`) so that it is an ordinary class
/// with `message` and `field` attributes; imported once, on the first error.
static SCENARIO_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();

/// The Python exception for `e`: `veer.ScenarioError(message, field)`, `message` exactly what
/// `veer plan` prints after the file's name, `field` the path of the field it names (`None` for
/// the document as a whole, path `.`).
fn scenario_error(py: Python<'_>, e: &PlanError) -> PyErr {
    let field = e.field().map(str::to_owned);
    match SCENARIO_ERROR.import(py, "veer._errors", "ScenarioError") {
        Ok(class) => PyErr::from_type(class.clone(), (e.to_string(), field)),
        Err(import_failed) => import_failed,
    }
}

/// A `ValueError` with the library's message (e.g. `turn radius must be greater than 0, got
/// -2`), after `prefix` where one is given.
fn value_error(prefix: &str, e: &GeomError) -> PyErr {
    PyValueError::new_err(format!("{prefix}{e}"))
}

/// Parses, validates and plans the scenario JSON `scenario`: the plan JSON `veer plan` prints,
/// without its final newline (`veer_formats::plan::plan_json`, the CLI's own call).
#[pyfunction]
fn plan_json(py: Python<'_>, scenario: String) -> PyResult<String> {
    py.detach(|| veer_formats::plan::plan_json(&scenario))
        .map_err(|e| scenario_error(py, &e))
}

/// The SVG figure `veer svg` writes for the scenario JSON `scenario` with these options (the
/// CLI's flags: `direct=False` is `--no-direct`, `view` is `--view X0,Y0,X1,Y1`, …).
#[pyfunction(name = "svg")]
#[pyo3(signature = (scenario, *, direct = true, left = true, right = true, construction = false, view = None, width = svg::DEFAULT_SIZE_PX[0] as i64, height = svg::DEFAULT_SIZE_PX[1] as i64))]
#[allow(clippy::too_many_arguments)] // one per `veer svg` option, all keyword-only
fn figure(
    py: Python<'_>,
    scenario: String,
    direct: bool,
    left: bool,
    right: bool,
    construction: bool,
    view: Option<(f64, f64, f64, f64)>,
    width: i64,
    height: i64,
) -> PyResult<String> {
    let side = |name: &str, px: i64| {
        u32::try_from(px)
            .ok()
            .filter(|px| (1..=svg::MAX_SIZE_PX).contains(px))
            .ok_or_else(|| {
                PyValueError::new_err(format!(
                    "{name} must be from 1 to {} px, got {px}",
                    svg::MAX_SIZE_PX
                ))
            })
    };
    let size_px = [side("width", width)?, side("height", height)?];
    let view = view
        .map(|(x0, y0, x1, y1)| svg::view_box([x0, y0, x1, y1]))
        .transpose()
        .map_err(|e| PyValueError::new_err(format!("view: {e}")))?;
    let options = SvgOptions {
        shown: veer_picture::scene::Shown {
            direct,
            left,
            right,
            construction,
            ..veer_picture::scene::Shown::default()
        },
        size_px,
        view,
        ..SvgOptions::default()
    };
    py.detach(|| {
        let scenario = Scenario::from_json(&scenario)?;
        svg::figure_for(&scenario, &options)
    })
    .map_err(|e| scenario_error(py, &e.into()))
}

/// The shortest Dubins path from `start` to `goal` (`(x, y, heading)`, headings in degrees) with
/// turn radius `turn_radius`: its length and word, as `veer dubins` prints them.
#[pyfunction(name = "dubins")]
fn dubins_one(
    start: (f64, f64, f64),
    goal: (f64, f64, f64),
    turn_radius: f64,
) -> PyResult<(f64, &'static str)> {
    let path =
        dubins::shortest(pose(start), pose(goal), turn_radius).map_err(|e| value_error("", &e))?;
    Ok((path.length(), path.word().as_str()))
}

fn pose((x, y, heading): (f64, f64, f64)) -> Pose {
    Pose::from_degrees(x, y, heading)
}

/// The six words, in the order of the codes [`dubins_many`] returns.
#[pyfunction]
fn words() -> Vec<&'static str> {
    Word::ALL.iter().map(|w| w.as_str()).collect()
}

/// [`dubins_one`] for `n` pairs: `starts` and `goals` hold `n` poses (`x, y, heading` as native
/// `f64`s, headings in degrees), `radii` `n` turn radii. Returns the `n` lengths (`f64`s) and
/// the `n` words as codes into [`words`]. The first pair that fails stops it, named by its index
/// in `shape` (the batch's shape, whose product is `n`).
#[pyfunction]
fn dubins_many<'py>(
    py: Python<'py>,
    starts: &[u8],
    goals: &[u8],
    radii: &[u8],
    shape: Vec<usize>,
) -> PyResult<(Bound<'py, PyByteArray>, Bound<'py, PyByteArray>)> {
    let n = radii.len() / 8;
    if starts.len() != 24 * n || goals.len() != 24 * n || radii.len() != 8 * n {
        return Err(PyValueError::new_err(format!(
            "expected {n} poses of 3 numbers in each of starts and goals, got {} and {} bytes",
            starts.len(),
            goals.len()
        )));
    }
    let (lengths, codes) = py
        .detach(|| {
            let (s, g, r) = (floats(starts), floats(goals), floats(radii));
            let mut lengths = Vec::with_capacity(8 * n);
            let mut codes = Vec::with_capacity(n);
            for i in 0..n {
                let at = |k: usize| (s[3 * i + k], g[3 * i + k]);
                let (x, y, h) = (at(0), at(1), at(2));
                let path = dubins::shortest(pose((x.0, y.0, h.0)), pose((x.1, y.1, h.1)), r[i])
                    .map_err(|e| (i, e))?;
                lengths.extend_from_slice(&path.length().to_ne_bytes());
                let word = path.word();
                codes.push(Word::ALL.iter().position(|&w| w == word).unwrap_or(0) as u8);
            }
            Ok((lengths, codes))
        })
        .map_err(|(i, e): (usize, GeomError)| value_error(&index(i, &shape), &e))?;
    Ok((PyByteArray::new(py, &lengths), PyByteArray::new(py, &codes)))
}

/// Native-endian `f64`s from raw bytes (any alignment).
fn floats(bytes: &[u8]) -> Vec<f64> {
    bytes
        .chunks_exact(8)
        .map(|c| f64::from_ne_bytes(c.try_into().unwrap_or([0; 8])))
        .collect()
}

/// Flat index `i` as numpy writes an index into an array of `shape`, to start a message:
/// `"[3]: "`, `"[1, 2]: "`; nothing for a single pair (shape `()`).
fn index(mut i: usize, shape: &[usize]) -> String {
    if shape.is_empty() {
        return String::new();
    }
    let mut parts = vec![0; shape.len()];
    for (k, &len) in shape.iter().enumerate().rev() {
        if len > 0 {
            parts[k] = i % len;
            i /= len;
        }
    }
    let parts: Vec<String> = parts.iter().map(usize::to_string).collect();
    format!("[{}]: ", parts.join(", "))
}

/// Poses every `step` metres along the PATH or CANDIDATE JSON `path` (`veer_formats::plan::read_path`,
/// `veer_core::path::Path::sample`: both ends included) as native `f64` triples `x, y, heading`
/// (heading in degrees counter-clockwise from +x, in [0, 360), as in the JSON).
#[pyfunction]
fn sample<'py>(py: Python<'py>, path: String, step: f64) -> PyResult<Bound<'py, PyByteArray>> {
    let path = py
        .detach(|| veer_formats::plan::read_path(&path))
        .map_err(|e| scenario_error(py, &e.into()))?;
    let poses = py
        .detach(|| path.sample(step))
        .map_err(|e| value_error("", &e))?;
    let mut out = Vec::with_capacity(24 * poses.len());
    for p in &poses {
        // A heading a rounding below 2π can come out as 360°: that is 0°.
        let degrees = p.heading.to_degrees();
        let heading = if degrees >= 360.0 {
            degrees - 360.0
        } else {
            degrees
        };
        for v in [p.position.x, p.position.y, heading] {
            out.extend_from_slice(&v.to_ne_bytes());
        }
    }
    Ok(PyByteArray::new(py, &out))
}

/// The native half of the `veer` package.
#[pymodule]
fn _veer(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(plan_json, m)?)?;
    m.add_function(wrap_pyfunction!(figure, m)?)?;
    m.add_function(wrap_pyfunction!(dubins_one, m)?)?;
    m.add_function(wrap_pyfunction!(dubins_many, m)?)?;
    m.add_function(wrap_pyfunction!(words, m)?)?;
    m.add_function(wrap_pyfunction!(sample, m)?)?;
    Ok(())
}
