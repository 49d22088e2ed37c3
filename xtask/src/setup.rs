//! Installs what veer's build and tests need, only where it is missing (idempotent).

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::util::{self, Result};

const WASM_TARGET: &str = "wasm32-unknown-unknown";

/// How wasm32 code gets compiled on this machine.
#[derive(Clone, Debug)]
pub enum WasmToolchain {
    /// rustup's toolchain with the wasm32 target installed (the normal case).
    Rustup,
    /// Debian's `rustc-web` + `rust-web-src`, std built from source, linked by rustup's rust-lld.
    Debian { lld: PathBuf },
}

impl WasmToolchain {
    /// `cargo` set up to build for wasm32 with this toolchain; `subcommand` is e.g. "build".
    pub fn cargo(&self, subcommand: &str) -> Command {
        let mut cmd = util::cargo();
        cmd.arg(subcommand);
        if let WasmToolchain::Debian { lld } = self {
            cmd.arg("--config")
                .arg(util::root().join(".cargo/wasm-debian.toml"))
                .arg("--config")
                .arg(format!("target.{WASM_TARGET}.linker=\"{}\"", lld.display()))
                .arg("--target-dir")
                .arg(util::target_dir().join("debian"))
                // -Zbuild-std needs an unstable cargo; the variable must be in cargo's own env.
                .env("RUSTC_BOOTSTRAP", "1");
        }
        cmd.args(["--target", WASM_TARGET]);
        cmd
    }

    /// `cargo build --release` of the web app's wasm: std rebuilt for size with panics that
    /// trap (`.cargo/wasm-release.toml`), in a target folder of its own so that the tests'
    /// wasm builds are not rebuilt each time.
    pub fn release_cargo(&self) -> Command {
        let mut cmd = util::cargo();
        cmd.arg("build");
        cmd.arg("--config")
            .arg(util::root().join(".cargo/wasm-release.toml"))
            .env("RUSTC_BOOTSTRAP", "1");
        match self {
            WasmToolchain::Rustup => {
                cmd.arg("-Zbuild-std=std,panic_abort");
            }
            WasmToolchain::Debian { lld } => {
                cmd.arg("--config")
                    .arg(util::root().join(".cargo/wasm-debian.toml"))
                    .arg("--config")
                    .arg(format!("target.{WASM_TARGET}.linker=\"{}\"", lld.display()));
            }
        }
        cmd.arg("--target-dir").arg(self.release_root());
        cmd.args(["--target", WASM_TARGET, "--release"]);
        cmd
    }

    /// Where [`Self::release_cargo`] puts `release/veer.wasm`.
    pub fn release_dir(&self) -> PathBuf {
        self.release_root().join(WASM_TARGET).join("release")
    }

    fn release_root(&self) -> PathBuf {
        util::target_dir().join(match self {
            WasmToolchain::Rustup => "wasm-release",
            WasmToolchain::Debian { .. } => "debian-release",
        })
    }
}

/// The wasm32 target: rustup first, Debian's packages where rustup cannot reach its server.
///
/// `VEER_WASM_TOOLCHAIN=debian` skips rustup (to exercise the fallback on a machine that has
/// rustup's target).
pub fn wasm_toolchain() -> Result<WasmToolchain> {
    if std::env::var("VEER_WASM_TOOLCHAIN").as_deref() == Ok("debian") {
        return debian_toolchain();
    }
    let installed = util::output(Command::new("rustup").args(["target", "list", "--installed"]));
    if installed
        .as_deref()
        .is_some_and(|t| t.lines().any(|l| l.trim() == WASM_TARGET))
    {
        println!("xtask: ✓ rustup target {WASM_TARGET}");
        if rustup_rust_src() {
            return Ok(WasmToolchain::Rustup);
        }
    } else if util::find_program("rustup").is_some()
        && util::run(Command::new("rustup").args(["target", "add", WASM_TARGET])).is_ok()
        && rustup_rust_src()
    {
        return Ok(WasmToolchain::Rustup);
    }
    eprintln!("xtask: rustup could not add {WASM_TARGET}; falling back to Debian's rustc-web");
    debian_toolchain()
}

/// rustup's `rust-src` (std's source, which the release build recompiles for size); installs it
/// where missing.
fn rustup_rust_src() -> bool {
    let sysroot = util::output(Command::new("rustc").args(["--print", "sysroot"]));
    let present = sysroot.is_some_and(|s| {
        Path::new(s.trim())
            .join("lib/rustlib/src/rust/library/std/Cargo.toml")
            .is_file()
    });
    if present {
        println!("xtask: ✓ rustup component rust-src");
        return true;
    }
    util::run(Command::new("rustup").args(["component", "add", "rust-src"])).is_ok()
}

/// rustfmt and clippy, the lint gate's tools: rustup's components where missing. Fails where
/// neither is there nor can be added (the gate then cannot run).
pub fn lint_tools() -> Result {
    for (tool, component) in [("fmt", "rustfmt"), ("clippy", "clippy")] {
        let present = util::output(util::cargo().args([tool, "--version"])).is_some();
        if present {
            println!("xtask: ✓ cargo {tool}");
            continue;
        }
        util::run(Command::new("rustup").args(["component", "add", component]))?;
    }
    Ok(())
}

fn debian_toolchain() -> Result<WasmToolchain> {
    if !Path::new("/usr/lib/rustlib/src/rust/library/std").is_dir() || !debian_has_wasm_target() {
        apt_install(&["rustc-web", "rust-web-src"])?;
    } else {
        println!("xtask: ✓ Debian rustc-web + rust-web-src");
    }
    let sysroot = util::output(Command::new("rustc").args(["--print", "sysroot"]))
        .ok_or("cannot ask rustup's rustc for its sysroot (needed for rust-lld)")?;
    let lld = Path::new(&sysroot).join("lib/rustlib/x86_64-unknown-linux-gnu/bin/rust-lld");
    if !lld.is_file() {
        return Err(format!("rust-lld not found at {}", lld.display()));
    }
    Ok(WasmToolchain::Debian { lld })
}

fn debian_has_wasm_target() -> bool {
    util::output(Command::new("/usr/bin/rustc").args(["--print", "target-list"]))
        .is_some_and(|t| t.lines().any(|l| l == WASM_TARGET))
}

/// wasm-bindgen-cli of exactly the version in Cargo.lock (the two must match byte for byte).
pub fn wasm_bindgen_cli() -> Result<PathBuf> {
    let wanted = util::locked_version("wasm-bindgen")?;
    if let Some(found) = wasm_bindgen_version() {
        if found == wanted {
            println!("xtask: ✓ wasm-bindgen-cli {wanted}");
            return wasm_bindgen_path();
        }
        eprintln!(
            "xtask: wasm-bindgen-cli is {found} but the crate is {wanted}; installing {wanted}"
        );
    }
    // No --locked: the CLI's lockfile names a crate version this registry lacks.
    util::run(util::cargo().args([
        "install",
        "wasm-bindgen-cli",
        "--force",
        "--version",
        &wanted,
    ]))?;
    match wasm_bindgen_version() {
        Some(v) if v == wanted => wasm_bindgen_path(),
        other => Err(format!(
            "wasm-bindgen-cli {wanted} is required (the `wasm-bindgen` crate is pinned to it) but \
             `wasm-bindgen --version` says {other:?}; install it with \
             `cargo install wasm-bindgen-cli --version {wanted}`"
        )),
    }
}

fn wasm_bindgen_path() -> Result<PathBuf> {
    util::find_program("wasm-bindgen").ok_or_else(|| "wasm-bindgen is not on PATH".to_owned())
}

/// The version `wasm-bindgen --version` reports ("wasm-bindgen 0.2.130" → "0.2.130").
pub fn wasm_bindgen_version() -> Option<String> {
    let exe = util::find_program("wasm-bindgen")?;
    let out = util::output(Command::new(exe).arg("--version"))?;
    out.split_whitespace().nth(1).map(str::to_owned)
}

/// Debian's Chromium and ChromeDriver, for the browser tests.
pub fn chromium() -> Result {
    if Path::new(CHROMIUM).is_file() && Path::new(CHROMEDRIVER).is_file() {
        println!("xtask: ✓ chromium + chromedriver");
        return Ok(());
    }
    apt_install(&["chromium", "chromium-driver"])
}

/// Mesa's software Vulkan driver (lavapipe), for the native pixel tests.
pub fn vulkan_driver() -> Result {
    let icd = Path::new("/usr/share/vulkan/icd.d");
    let has_lavapipe = std::fs::read_dir(icd)
        .into_iter()
        .flatten()
        .filter_map(|e| e.ok())
        .any(|e| e.file_name().to_string_lossy().starts_with("lvp_icd"));
    if has_lavapipe {
        println!("xtask: ✓ mesa-vulkan-drivers (lavapipe)");
        return Ok(());
    }
    apt_install(&["mesa-vulkan-drivers"])
}

pub const CHROMIUM: &str = "/usr/bin/chromium";
pub const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// The npm dev-dependencies (playwright-core, pngjs, binaryen, typescript) from the committed
/// lockfile.
pub fn npm_packages() -> Result {
    let root = util::root();
    let lock = std::fs::read(root.join("package-lock.json"))
        .map_err(|e| format!("cannot read package-lock.json: {e}"))?;
    let stamp = root.join("node_modules/.veer-installed-lock");
    if std::fs::read(&stamp).is_ok_and(|s| s == lock) {
        println!("xtask: ✓ npm packages");
        return Ok(());
    }
    if util::find_program("npm").is_none() {
        apt_install(&["nodejs", "npm"])?;
    }
    util::run(
        Command::new("npm")
            .args(["ci", "--no-audit", "--no-fund"])
            .current_dir(&root)
            // playwright-core never downloads browsers; make sure nothing else tries either.
            .env("PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD", "1"),
    )?;
    std::fs::write(&stamp, lock).map_err(|e| format!("cannot write {}: {e}", stamp.display()))
}

/// A `python3` of at least 3.9 (the Python package's floor), Debian's where there is none.
pub fn python3() -> Result<PathBuf> {
    let recent = |exe: &Path| {
        util::output(
            Command::new(exe).args(["-c", "import sys; print(int(sys.version_info >= (3, 9)))"]),
        )
        .as_deref()
            == Some("1")
    };
    if let Some(exe) = util::find_program("python3").filter(|exe| recent(exe)) {
        println!("xtask: ✓ python3 ({})", exe.display());
        return Ok(exe);
    }
    apt_install(&["python3", "python3-venv"])?;
    let exe = PathBuf::from("/usr/bin/python3");
    if recent(&exe) {
        Ok(exe)
    } else {
        Err("Debian's python3 is older than 3.9, which the Python package needs".into())
    }
}

/// A virtual environment at `dir` made by `python`; Debian's `python3-venv` where its `venv`
/// module cannot (Debian splits it off).
pub fn python_venv(python: &Path, dir: &Path) -> Result {
    let make = || util::run(Command::new(python).args(["-m", "venv"]).arg(dir));
    if make().is_ok() {
        return Ok(());
    }
    let _ = std::fs::remove_dir_all(dir);
    apt_install(&["python3-venv"])?;
    make()
}

fn apt_install(packages: &[&str]) -> Result {
    let sudo = !util::is_root();
    let apt = |args: &[&str]| {
        let mut cmd = if sudo {
            Command::new("sudo")
        } else {
            Command::new("apt-get")
        };
        if sudo {
            cmd.arg("apt-get");
        }
        cmd.args(args).env("DEBIAN_FRONTEND", "noninteractive");
        cmd
    };
    util::run(&mut apt(&["update", "-q"]))?;
    let mut install = apt(&["install", "-y", "-q"]);
    install.args(packages);
    util::run(&mut install).map_err(|e| format!("installing {packages:?} with apt-get failed: {e}"))
}
