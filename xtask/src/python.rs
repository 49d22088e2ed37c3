//! The Python package's suite (`python/`): a virtual environment of its own, made once and kept
//! in the target folder, the package installed into it as README says (`pip install ./python`,
//! which builds the wheel with maturin), then pytest, comparing with the CLI the native tests
//! built.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::setup;
use crate::util::{self, Result};

/// What the suite installs from PyPI (the build backend, the test runner, the runtime
/// dependency); installed once, again only when this list changes.
const REQUIREMENTS: &[&str] = &["maturin>=1.16,<2", "pytest>=7", "numpy>=1.21"];

/// A virtual environment.
pub struct Venv {
    dir: PathBuf,
}

impl Venv {
    /// A program of its `bin/` (`python`, `pip`, `pytest`).
    fn bin(&self, program: &str) -> PathBuf {
        self.dir.join("bin").join(program)
    }

    /// `PATH` with its `bin/` first, as activating it sets it (the build backend runs
    /// `maturin` from `PATH`).
    fn path_env(&self) -> std::ffi::OsString {
        let mut dirs = vec![self.dir.join("bin")];
        dirs.extend(
            std::env::var_os("PATH").map_or_else(Vec::new, |p| std::env::split_paths(&p).collect()),
        );
        std::env::join_paths(dirs).unwrap_or_default()
    }

    /// Whether its interpreter runs (a venv outlives the Python it was made with).
    fn works(&self) -> bool {
        util::output(Command::new(self.bin("python")).args(["-c", "pass"])).is_some()
    }
}

/// The suite's virtual environment (`python-venv` in the target folder) with
/// [`REQUIREMENTS`]: made where missing or broken, installed where the list changed.
pub fn venv() -> Result<Venv> {
    let venv = Venv {
        dir: util::target_dir().join("python-venv"),
    };
    if !venv.works() {
        let python = setup::python3()?;
        if venv.dir.exists() {
            std::fs::remove_dir_all(&venv.dir)
                .map_err(|e| format!("cannot remove {}: {e}", venv.dir.display()))?;
        }
        setup::python_venv(&python, &venv.dir)?;
    }
    let stamp = venv.dir.join(".veer-requirements");
    let wanted = REQUIREMENTS.join("\n");
    if std::fs::read_to_string(&stamp).is_ok_and(|s| s == wanted) {
        println!("xtask: ✓ python venv ({})", REQUIREMENTS.join(", "));
        return Ok(venv);
    }
    util::run(
        Command::new(venv.bin("pip"))
            .args(["install", "--quiet", "--disable-pip-version-check"])
            .args(REQUIREMENTS),
    )?;
    std::fs::write(&stamp, wanted).map_err(|e| format!("cannot write {}: {e}", stamp.display()))?;
    Ok(venv)
}

/// Builds the wheel and installs it in `venv`: `pip install ./python`, with the venv's maturin
/// (no isolated build environment to download each time) and without reinstalling numpy.
/// Cargo builds into the usual target folder, so a warm run rebuilds only what changed.
pub fn install(venv: &Venv) -> Result {
    util::run(
        Command::new(venv.bin("pip"))
            .args(["install", "--quiet", "--disable-pip-version-check"])
            .args(["--no-build-isolation", "--no-deps", "--force-reinstall"])
            .arg(util::root().join("python"))
            .env("PATH", venv.path_env())
            .env("CARGO_TARGET_DIR", util::target_dir()),
    )
}

/// The CLI the tests compare with: the one the native tests build, built as they build it (the
/// same packages, so the same features: nothing rebuilt, and after the native suite nothing to
/// do).
pub fn cli() -> Result<PathBuf> {
    util::run(util::cargo().current_dir(util::root()).args([
        "test",
        "--workspace",
        "--exclude",
        "veer-python",
        "--no-run",
        "--quiet",
    ]))?;
    Ok(util::target_dir().join("debug/veer"))
}

/// pytest on `python/tests` in `venv`, comparing with `cli`.
pub fn pytest(venv: &Venv, cli: &Path) -> Command {
    let mut cmd = Command::new(venv.bin("pytest"));
    cmd.current_dir(util::root())
        .args(["python/tests", "-ra"])
        .env("VEER_CLI", cli)
        // No __pycache__ folders in the checkout.
        .env("PYTHONDONTWRITEBYTECODE", "1");
    cmd
}

/// Everything before pytest: the venv, the package, the CLI.
pub fn prepare() -> Result<(Venv, PathBuf)> {
    let venv = venv()?;
    install(&venv)?;
    Ok((venv, cli()?))
}
