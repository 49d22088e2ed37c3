//! Building the web app: release wasm → wasm-bindgen (`--target web`) → wasm-opt, into `www/pkg/`.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::setup::WasmToolchain;
use crate::util::{self, Result};

/// Which graphics backends a build carries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    /// WebGL2 only: the fallback for browsers without a WebGPU adapter.
    WebGl2Only,
    /// WebGPU only: the smallest download.
    WebGpuOnly,
    /// The SVG export alone (no app, no GPU), loaded when a figure is exported.
    Figure,
    /// Planning in time and the example scenes (no app, no GPU), fetched after the app starts.
    Extras,
}

impl Variant {
    pub const ALL: [Variant; 4] = [
        Variant::WebGpuOnly,
        Variant::WebGl2Only,
        Variant::Figure,
        Variant::Extras,
    ];

    pub fn label(self) -> &'static str {
        match self {
            Variant::WebGl2Only => "WebGL2 only",
            Variant::WebGpuOnly => "WebGPU only",
            Variant::Figure => "SVG export",
            Variant::Extras => "extras",
        }
    }

    /// Its folder under `www/pkg/`; `www/main.js` loads `webgpu/` where the browser offers a
    /// WebGPU adapter, else `webgl/`.
    pub fn dir(self) -> &'static str {
        match self {
            Variant::WebGl2Only => "webgl",
            Variant::WebGpuOnly => "webgpu",
            Variant::Figure => "figure",
            Variant::Extras => "extras",
        }
    }

    /// The crate it is built from (its own `cdylib`), and the features it is built with.
    pub fn package(self) -> (&'static str, &'static [&'static str]) {
        match self {
            Variant::WebGl2Only => ("veer-app", &["webgl"]),
            Variant::WebGpuOnly => ("veer-app", &["webgpu"]),
            Variant::Figure => ("veer-figure", &[]),
            Variant::Extras => ("veer-extras", &[]),
        }
    }

    /// Cargo settings of its own on top of `.cargo/wasm-release.toml` (opt-level "z").
    ///
    /// The extras plan in the planning worker, after the app's first frame: veer's own code at
    /// opt-level 3 (dependencies and std stay "z") plans 1.6–2.3× as fast in V8 (presets in
    /// time, `busy_traffic(10, 4)` and `(100, 10)`, measured side by side in Node) for 25 KB
    /// more gzipped (139.6 against 114.6 KB). `veer-picture` (Explain's captions, the panel's
    /// words: not on the planning path) stays "z": at 3, once it was a crate of its own, its
    /// code was inlined into the exports for 4.8 KB more gzipped, and no plan got faster. The
    /// extras crate itself (the exports' glue: reading the scenario, choosing how to plan it,
    /// the JSON handed back) stays "z" too: with a team's arrival planned there, at 3 its
    /// `planned` inlined the whole of it, 189.7 against 179.3 KB gzipped, no faster in Node.
    /// So the plan JSON it hands back is written in `veer-formats` (`Plan::to_json_compact`),
    /// where the serialiser is built at 3: 0.91–0.95× the planning time for 1.5 KB (202.7 →
    /// 204.2 KB).
    /// Four dependencies on the planning path are at 3 as well: `libm` (sine and cosine, feature
    /// `wasm-sincos`), `compiler_builtins` (std's other maths in wasm, e.g. `atan2`), `talc`
    /// (the allocator) and `zmij` (serde_json's float printing, the plan JSON): 0.91–0.94× the
    /// planning time in Node (`benches/wasm_plan.mjs`, the same plans) for 2.7 KB more gzipped
    /// (199.9 → 202.7 KB as `cargo xtask build` counts).
    /// `serde_json` and `itoa` at 3 as well were no faster, 1 KB larger; `+simd128` was no
    /// faster (0.98–1.0×: LLVM vectorised only copies).
    pub fn cargo_config(self) -> &'static [&'static str] {
        match self {
            Variant::Extras => &[
                "profile.release.opt-level=3",
                "profile.release.package.\"*\".opt-level=\"z\"",
                "profile.release.package.veer-picture.opt-level=\"z\"",
                "profile.release.package.veer-extras.opt-level=\"z\"",
                "profile.release.package.libm.opt-level=3",
                "profile.release.package.compiler_builtins.opt-level=3",
                "profile.release.package.talc.opt-level=3",
                "profile.release.package.zmij.opt-level=3",
            ],
            _ => &[],
        }
    }

    /// Download budget of the `.wasm`, gzipped: issue 5's targets, 150 KB (WebGPU) and 800 KB
    /// (WebGL2, of which wgpu-core, naga's WGSL → GLSL path and the GLES backend are ~700 KB).
    pub fn budget_gz(self) -> u64 {
        match self {
            Variant::WebGl2Only => 800_000,
            Variant::WebGpuOnly => 150_000,
            // Loaded on demand or after the start; ceilings against growth. It plans as
            // `veer plan` does, with the proofs of "no path" (`avoid::enclosure`, ~3 KB of it),
            // routes (~2 KB) and a team's arrival together (`veer_core::arrival`, ~10 KB: the
            // export draws the stretched paths the page shows).
            Variant::Figure => 137_000,
            // Built for speed (see `cargo_config`), fetched by the planning worker after the
            // first frame; Explain's captions (`crates/picture/src/explain.rs`, ~15 KB of it) live here, out
            // of the app's first download, as issue 14 asks; as in the figure, the proofs; and
            // a team's arrival together (`veer_core::arrival`, ~6 KB of it, issue 17), and
            // routes through waypoints (`veer_core::route`, ~14 KB, since the page edits them).
            Variant::Extras => 205_000,
        }
    }
}

/// Size of one built variant.
pub struct Built {
    pub variant: Variant,
    pub raw: u64,
    pub gz: u64,
}

impl Built {
    pub fn within_budget(&self) -> bool {
        self.gz <= self.variant.budget_gz()
    }

    pub fn report(&self) -> String {
        format!(
            "{:<16} {:>9} bytes raw, {:>8} bytes gzip -9 (budget {}): {}",
            self.variant.label(),
            self.raw,
            self.gz,
            self.variant.budget_gz(),
            if self.within_budget() {
                "ok"
            } else {
                "OVER BUDGET"
            }
        )
    }
}

/// Builds every variant into `site/pkg/{webgpu,webgl,figure,extras}/` and returns their sizes.
pub fn build_site(
    toolchain: &WasmToolchain,
    wasm_bindgen: &Path,
    site: &Path,
) -> Result<Vec<Built>> {
    Variant::ALL
        .into_iter()
        .map(|variant| {
            let wasm = build(
                toolchain,
                wasm_bindgen,
                variant,
                &site.join("pkg").join(variant.dir()),
            )?;
            let (raw, gz) = sizes(&wasm)?;
            Ok(Built { variant, raw, gz })
        })
        .collect()
}

/// Builds the release wasm of `variant` and writes the JS bindings and `veer_bg.wasm` to `out`.
/// Returns the path of the final `.wasm`.
pub fn build(
    toolchain: &WasmToolchain,
    wasm_bindgen: &Path,
    variant: Variant,
    out: &Path,
) -> Result<PathBuf> {
    let mut cargo = toolchain.release_cargo();
    let (package, features) = variant.package();
    cargo
        .current_dir(util::root())
        .args(["--lib", "--package", package]);
    if !features.is_empty() {
        cargo.args(["--features", &features.join(",")]);
    }
    for setting in variant.cargo_config() {
        cargo.args(["--config", setting]);
    }
    util::run(&mut cargo)?;
    let wasm = toolchain
        .release_dir()
        .join(format!("{}.wasm", package.replace('-', "_")));

    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    util::run(
        Command::new(wasm_bindgen)
            .arg(&wasm)
            .args(["--target", "web", "--out-name", "veer"])
            // The name section is half the file; the producers section is noise.
            .args(["--remove-name-section", "--remove-producers-section"])
            .arg("--out-dir")
            .arg(out),
    )?;
    let bg = out.join("veer_bg.wasm");
    if let Some(opt) = wasm_opt() {
        util::run(
            Command::new(opt)
                // One -Oz pass: `--converge` shrinks the raw file a little more but now makes the
                // gzipped WebGPU build 1.1 KB larger (149,050 against 147,919 B), and the
                // download is what the budget is about.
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_build_over_its_gzipped_budget_fails_the_check() {
        let at = |variant: Variant, gz| Built {
            variant,
            raw: 4 * gz,
            gz,
        };
        assert!(at(Variant::WebGpuOnly, 150_000).within_budget());
        assert!(!at(Variant::WebGpuOnly, 150_001).within_budget());
        assert!(at(Variant::WebGl2Only, 800_000).within_budget());
        assert!(!at(Variant::WebGl2Only, 800_001).within_budget());
        assert!(at(Variant::WebGpuOnly, 150_001)
            .report()
            .ends_with("OVER BUDGET"));
    }

    #[test]
    fn gzip_sizes_are_measured_not_guessed() {
        let file = std::env::temp_dir().join(format!("veer-size-{}", std::process::id()));
        std::fs::write(&file, vec![b'a'; 10_000]).unwrap();
        let (raw, gz) = sizes(&file).unwrap();
        assert_eq!(raw, 10_000);
        assert!(gz > 0 && gz < 200, "{gz}");
    }
}
