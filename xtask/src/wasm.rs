//! Building the web app: release wasm → wasm-bindgen (`--target web`) → wasm-opt, into `www/pkg/`.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::setup::WasmToolchain;
use crate::util::{self, Result};

/// Which graphics backends a build carries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    /// WebGPU with the WebGL2 fallback (the app's build).
    WebGpuAndWebGl2,
    /// WebGPU only: the smallest download.
    WebGpuOnly,
}

impl Variant {
    pub fn label(self) -> &'static str {
        match self {
            Variant::WebGpuAndWebGl2 => "WebGPU + WebGL2",
            Variant::WebGpuOnly => "WebGPU only",
        }
    }
}

/// Builds the release wasm of `variant` and writes the JS bindings and `veer_bg.wasm` to `out`.
/// Returns the path of the final `.wasm`.
pub fn build(
    toolchain: &WasmToolchain,
    wasm_bindgen: &Path,
    variant: Variant,
    out: &Path,
) -> Result<PathBuf> {
    let mut cargo = toolchain.cargo("build");
    cargo
        .current_dir(util::root())
        .args(["--release", "--lib", "--package", "veer"]);
    if variant == Variant::WebGpuOnly {
        cargo.arg("--no-default-features");
    }
    util::run(&mut cargo)?;
    let wasm = toolchain.target_dir().join("release/veer.wasm");

    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    util::run(
        Command::new(wasm_bindgen)
            .arg(&wasm)
            .args(["--target", "web", "--out-name", "veer", "--no-typescript"])
            // The name section is half the file; the producers section is noise.
            .args(["--remove-name-section", "--remove-producers-section"])
            .arg("--out-dir")
            .arg(out),
    )?;
    let bg = out.join("veer_bg.wasm");
    if let Some(opt) = wasm_opt() {
        util::run(
            Command::new(opt)
                .arg("-Oz")
                // What rustc enables for wasm32 by default.
                .args([
                    "--enable-bulk-memory",
                    "--enable-mutable-globals",
                    "--enable-nontrapping-float-to-int",
                    "--enable-sign-ext",
                    "--enable-reference-types",
                    "--enable-multivalue",
                ])
                .arg(&bg)
                .arg("-o")
                .arg(&bg),
        )?;
    } else {
        eprintln!("xtask: wasm-opt not found (npm package binaryen); the wasm stays unoptimised");
    }
    Ok(bg)
}

/// npm's `binaryen` (Debian's is too old for bulk-memory output).
fn wasm_opt() -> Option<PathBuf> {
    let p = util::root().join("node_modules/.bin/wasm-opt");
    p.is_file().then_some(p)
}

/// Raw and gzip -9 sizes of a file, in bytes.
pub fn sizes(file: &Path) -> Result<(u64, u64)> {
    use std::io::Write;
    let bytes = std::fs::read(file).map_err(|e| format!("cannot read {}: {e}", file.display()))?;
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    gz.write_all(&bytes).map_err(|e| e.to_string())?;
    let zipped = gz.finish().map_err(|e| e.to_string())?;
    Ok((bytes.len() as u64, zipped.len() as u64))
}
