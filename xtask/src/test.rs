//! `cargo xtask test`: every suite (native, the Python package, wasm in Node, wasm in Chromium,
//! end-to-end), then one summary line. Exits non-zero if anything failed.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::setup::{self, WasmToolchain};
use crate::util::{self, Result};
use crate::{python, serve, wasm};

/// The outcome of one suite.
struct Suite {
    name: &'static str,
    passed: u64,
    failed: u64,
    /// The command itself succeeded (it compiled, ran and exited 0).
    ok: bool,
}

/// Adds the counts a test runner prints on `line` to `passed` / `failed`.
///
/// libtest and wasm-bindgen-test-runner: `test result: ok. 12 passed; 0 failed; …`;
/// node's test runner (spec reporter): `ℹ pass 3` / `ℹ fail 0`; pytest's last line:
/// `===== 3 passed, 1 failed, 2 skipped in 0.52s =====` (errors count as failures).
fn count(line: &str, passed: &mut u64, failed: &mut u64) {
    let line = line.trim();
    if let Some((p, f)) = pytest_totals(line) {
        *passed += p;
        *failed += f;
        return;
    }
    if let Some(rest) = line.strip_prefix("test result: ") {
        let number_before = |word: &str| {
            rest.split(';').find_map(|part| {
                part.trim()
                    .strip_suffix(word)?
                    .trim()
                    .rsplit(' ')
                    .next()?
                    .parse::<u64>()
                    .ok()
            })
        };
        *passed += number_before("passed").unwrap_or(0);
        *failed += number_before("failed").unwrap_or(0);
    } else if let Some(n) = line
        .strip_prefix("ℹ pass ")
        .and_then(|n| n.parse::<u64>().ok())
    {
        *passed += n;
    } else if let Some(n) = line
        .strip_prefix("ℹ fail ")
        .and_then(|n| n.parse::<u64>().ok())
    {
        *failed += n;
    }
}

/// The passed and failed (or errored) counts of pytest's summary line, `None` for any other
/// line: `N word` parts, comma-separated, then ` in 1.23s` (and maybe ` (0:01:05)`), in `=`s.
fn pytest_totals(line: &str) -> Option<(u64, u64)> {
    let line = line.trim_matches(|c: char| c == '=' || c.is_whitespace());
    let (parts, time) = line.rsplit_once(" in ")?;
    let seconds = time.split(' ').next()?.strip_suffix('s')?;
    seconds.parse::<f64>().ok()?;
    let (mut passed, mut failed) = (0, 0);
    for part in parts.split(", ") {
        let (n, word) = part.split_once(' ')?;
        let n: u64 = n.parse().ok()?;
        match word {
            "passed" => passed += n,
            "failed" | "error" | "errors" => failed += n,
            "skipped" | "deselected" | "xfailed" | "xpassed" | "warning" | "warnings" => {}
            _ => return None,
        }
    }
    Some((passed, failed))
}

fn run_suite(name: &'static str, cmd: &mut Command) -> Suite {
    println!("\nxtask: ===== {name} =====");
    let (mut passed, mut failed) = (0, 0);
    let ok = match util::run_tee(cmd, |l| count(l, &mut passed, &mut failed)) {
        Ok(ok) => ok,
        Err(e) => {
            eprintln!("xtask: {e}");
            false
        }
    };
    Suite {
        name,
        passed,
        failed,
        ok,
    }
}

/// Where the tests compiled for wasm32 are: `tests/wasm_*.rs` (the library, in Node), and the
/// app crate's `browser_*.rs` (in Chromium, with both graphics backends).
struct WasmTests {
    package: &'static str,
    dir: &'static str,
    prefix: &'static str,
    features: &'static str,
    /// Run in Chromium (else in Node).
    browser: bool,
}

const NODE_TESTS: WasmTests = WasmTests {
    package: "veer",
    dir: "tests",
    prefix: "wasm_",
    features: "",
    browser: false,
};

const BROWSER_TESTS: WasmTests = WasmTests {
    package: "veer-app",
    dir: "crates/app/tests",
    prefix: "browser_",
    features: "webgpu,webgl",
    browser: true,
};

/// Test files of `dir` by name prefix.
fn wasm_tests(dir: &str, prefix: &str) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(util::root().join(dir))
        .into_iter()
        .flatten()
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter_map(|f| Some(f.strip_suffix(".rs")?.to_owned()))
        .filter(|f| f.starts_with(prefix))
        .collect();
    names.sort();
    names
}

fn wasm_suite(name: &'static str, toolchain: &WasmToolchain, which: &WasmTests) -> Suite {
    let tests = wasm_tests(which.dir, which.prefix);
    if tests.is_empty() {
        eprintln!("xtask: no {}/{}*.rs files", which.dir, which.prefix);
        return Suite {
            name,
            passed: 0,
            failed: 0,
            ok: false,
        };
    }
    let mut cmd = toolchain.cargo("test");
    cmd.current_dir(util::root())
        .args(["--package", which.package]);
    if !which.features.is_empty() {
        cmd.args(["--features", which.features]);
    }
    for t in &tests {
        cmd.args(["--test", t]);
    }
    // Software WebGPU/WebGL (SwiftShader) is slow to start; the default is 20 s per test.
    cmd.env("WASM_BINDGEN_TEST_TIMEOUT", "120");
    if which.browser {
        cmd.env("CHROMEDRIVER", setup::CHROMEDRIVER).env(
            "WASM_BINDGEN_TEST_WEBDRIVER_JSON",
            util::root().join("webdriver.json"),
        );
    }
    run_suite(name, &mut cmd)
}

/// The lint gate, over the whole workspace: `cargo fmt --check`, `cargo clippy` (every target,
/// natively and for wasm32: the crates the page's wasm is built from, with both graphics
/// backends) and `cargo doc` (the crates' documentation: missing docs in the core and the
/// formats, broken links), warnings as errors. Each command counts as one test.
fn lint_suite(toolchain: &WasmToolchain) -> Suite {
    const NAME: &str = "lints (rustfmt, clippy native and wasm32, rustdoc)";
    println!("\nxtask: ===== {NAME} =====");
    let root = util::root();
    let mut fmt = util::cargo();
    fmt.current_dir(&root).args(["fmt", "--all", "--check"]);
    let mut clippy = util::cargo();
    clippy.current_dir(&root).args([
        "clippy",
        "--workspace",
        "--all-targets",
        "--quiet",
        "--",
        "-D",
        "warnings",
    ]);
    let mut clippy_wasm = toolchain.cargo("clippy");
    clippy_wasm.current_dir(&root);
    for package in [
        "veer-core",
        "veer-formats",
        "veer-picture",
        "veer-render",
        "veer-app",
        "veer-figure",
        "veer-extras",
    ] {
        clippy_wasm.args(["--package", package]);
    }
    clippy_wasm.args([
        "--features",
        "veer-app/webgpu,veer-app/webgl",
        "--all-targets",
        "--quiet",
        "--",
        "-D",
        "warnings",
    ]);
    let mut doc = util::cargo();
    doc.current_dir(&root)
        .args(["doc", "--workspace", "--no-deps", "--quiet"])
        .args(["--exclude", "veer-python", "--exclude", "xtask"])
        .env("RUSTDOCFLAGS", "-D warnings");
    checks(NAME, [&mut fmt, &mut clippy, &mut clippy_wasm, &mut doc])
}

/// A suite of commands that each count as one test: passed where it exits with 0.
fn checks<'a>(name: &'static str, commands: impl IntoIterator<Item = &'a mut Command>) -> Suite {
    let (mut passed, mut failed) = (0, 0);
    for cmd in commands {
        match util::run(cmd) {
            Ok(()) => passed += 1,
            Err(e) => {
                eprintln!("xtask: {e}");
                failed += 1;
            }
        }
    }
    Suite {
        name,
        passed,
        failed,
        ok: true,
    }
}

/// The page's scripts type-checked by TypeScript (`tsc --checkJs`, strict) against the `.d.ts`
/// wasm-bindgen wrote into `site/pkg/` and `www/json.d.ts`: the page's own config and the
/// planning worker's (its globals are a worker's). Each counts as one test.
fn scripts_suite(site: &Path) -> Suite {
    const NAME: &str = "page scripts (tsc --checkJs)";
    println!("\nxtask: ===== {NAME} =====");
    let tsc = util::root().join("node_modules/.bin/tsc");
    let mut commands = ["tsconfig.json", "tsconfig.worker.json"].map(|config| {
        let mut cmd = Command::new(&tsc);
        cmd.arg("-p").arg(site.join(config));
        cmd
    });
    checks(NAME, &mut commands)
}

/// The Python package (`python/`): its venv, `pip install ./python`, then pytest.
fn python_suite() -> Suite {
    const NAME: &str = "python (pytest)";
    println!("\nxtask: ===== {NAME}: venv, pip install ./python =====");
    match python::prepare() {
        Ok((venv, cli)) => run_suite(NAME, &mut python::pytest(&venv, &cli)),
        Err(e) => {
            eprintln!("xtask: {e}");
            Suite {
                name: "python (not run: install failed)",
                passed: 0,
                failed: 0,
                ok: false,
            }
        }
    }
}

/// The end-to-end tests `files` (paths under the root; none: all of `tests/e2e`) against the
/// built `site`, served as `xtask serve` serves it, and its `dist/` written to the target dir.
fn e2e_suite(site: PathBuf, files: &[String]) -> Result<Suite> {
    // The static site too, for its own test (served under a sub-path by the test itself).
    let dist = util::target_dir().join("dist-test");
    crate::dist::write(&site, &dist)?;
    let server = serve::Server::bind("127.0.0.1:0", &site)?;
    let url = format!("http://127.0.0.1:{}/", server.port());
    std::thread::spawn(move || server.run());
    let root = util::root();
    let mut node = Command::new("node");
    node.args(["--test", "--test-reporter=spec", "--test-concurrency=1"]);
    if files.is_empty() {
        node.arg(root.join("tests/e2e"));
    } else {
        node.args(files.iter().map(|f| root.join(f)));
    }
    Ok(run_suite(
        "end-to-end (Chromium + playwright-core)",
        node.current_dir(&root)
            .env("VEER_URL", url)
            .env("VEER_DIST", &dist)
            // The CLI the native tests built, for the figure test (page and CLI agree).
            .env("VEER_CLI", util::target_dir().join("debug/veer"))
            .env("VEER_WEBDRIVER_JSON", root.join("webdriver.json")),
    ))
}

pub fn run() -> Result {
    let started = std::time::Instant::now();
    let toolchain = setup::wasm_toolchain()?;
    let wasm_bindgen = setup::wasm_bindgen_cli()?;
    setup::chromium()?;
    setup::vulkan_driver()?;
    setup::npm_packages()?;
    setup::lint_tools()?;

    let mut suites = vec![lint_suite(&toolchain)];
    suites.push(run_suite(
        "native (cargo test)",
        util::cargo()
            .current_dir(util::root())
            // Every test target runs, even after one fails, so the counts are complete. The
            // Python extension is built and tested by its own suite (maturin, pytest).
            .args([
                "test",
                "--workspace",
                "--exclude",
                "veer-python",
                "--no-fail-fast",
            ]),
    ));
    suites.push(python_suite());
    suites.push(wasm_suite("wasm in Node", &toolchain, &NODE_TESTS));
    suites.push(wasm_suite("wasm in Chromium", &toolchain, &BROWSER_TESTS));

    println!("\nxtask: ===== release builds (size budgets, then the end-to-end tests) =====");
    let site = util::root().join("www");
    match wasm::build_site(&toolchain, &wasm_bindgen, &site) {
        Ok(built) => {
            for b in &built {
                println!("xtask: {}", b.report());
            }
            let over = built.iter().filter(|b| !b.within_budget()).count() as u64;
            suites.push(Suite {
                name: "release wasm size budgets",
                passed: built.len() as u64 - over,
                failed: over,
                ok: true,
            });
            suites.push(scripts_suite(&site));
            suites.push(e2e_suite(site, &[])?);
        }
        Err(e) => {
            eprintln!("xtask: {e}");
            suites.push(Suite {
                name: "end-to-end (not run: build failed)",
                passed: 0,
                failed: 0,
                ok: false,
            });
        }
    }

    summary(&suites, started)
}

/// `cargo xtask test-python`: the Python suite alone, with the same summary.
pub fn run_python() -> Result {
    let started = std::time::Instant::now();
    summary(&[python_suite()], started)
}

/// `cargo xtask test-e2e [FILES]`: the end-to-end suite alone (or those files of it) against
/// the site last built (`cargo xtask build`), as `cargo xtask test` runs it.
pub fn run_e2e(files: &[String]) -> Result {
    let started = std::time::Instant::now();
    let site = util::root().join("www");
    if !site.join("pkg/webgpu/veer_bg.wasm").is_file() {
        return Err("www/pkg/ is not built: run `cargo xtask build` first".to_owned());
    }
    summary(&[e2e_suite(site, files)?], started)
}

/// Prints each suite's verdict and the `summary:` line; fails if any suite did.
fn summary(suites: &[Suite], started: std::time::Instant) -> Result {
    println!(
        "\nxtask: ===== summary ({:.0} s) =====",
        started.elapsed().as_secs_f64()
    );
    for s in suites {
        let verdict = if s.ok && s.failed == 0 {
            "ok"
        } else {
            "FAILED"
        };
        println!(
            "xtask: {verdict:>6}  {:<45} {} passed, {} failed",
            s.name, s.passed, s.failed
        );
    }
    let passed: u64 = suites.iter().map(|s| s.passed).sum();
    let failed: u64 = suites.iter().map(|s| s.failed).sum();
    let broken = suites.iter().filter(|s| !s.ok && s.failed == 0).count() as u64;
    // One extra failure per suite that broke without a failing test (did not build, crashed).
    println!("summary: {passed} passed, {} failed", failed + broken);
    if failed + broken > 0 {
        Err("some tests failed".to_owned())
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::count;

    fn counts(lines: &[&str]) -> (u64, u64) {
        let (mut p, mut f) = (0, 0);
        for l in lines {
            count(l, &mut p, &mut f);
        }
        (p, f)
    }

    #[test]
    fn reads_libtest_and_wasm_bindgen_test_result_lines() {
        assert_eq!(
            counts(&[
                "test result: ok. 12 passed; 0 failed; 1 ignored; 0 measured; 0 filtered out; finished in 0.01s",
                "test result: FAILED. 3 passed; 2 failed; 0 ignored; 0 measured; 0 filtered out",
                "test something ... ok",
            ]),
            (15, 2)
        );
    }

    #[test]
    fn reads_pytest_summary_lines() {
        assert_eq!(
            counts(&[
                "============ 135 passed, 2 warnings in 8.44s ============",
                "2 failed, 40 passed, 3 skipped, 1 error in 65.02s (0:01:05)",
                "=== 1 passed in 0.01s ===",
                // Not summaries: a test's own output, a progress line, a libtest line.
                "copied 3 passed files in 2.5s",
                "python/tests/test_plan.py ......F..  [ 53%]",
                "== 7 passed in no time ==",
            ]),
            (176, 3)
        );
    }

    #[test]
    fn reads_node_spec_reporter_totals() {
        assert_eq!(
            counts(&["ℹ tests 4", "ℹ pass 3", "ℹ fail 1", "ℹ cancelled 0"]),
            (3, 1)
        );
    }
}
