//! veer's developer tasks, run as `cargo xtask <task>` (alias in `.cargo/config.toml`).
//!
//! Every task installs what it needs first, and only what is missing.

mod dist;
mod headers;
mod python;
mod serve;
mod setup;
mod test;
mod util;
mod wasm;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "cargo xtask",
    about = "veer's setup, build, serve and test tasks"
)]
struct Cli {
    #[command(subcommand)]
    task: Task,
}

#[derive(Subcommand)]
enum Task {
    /// Install everything the build and tests need (wasm32 target, wasm-bindgen-cli, Chromium, lavapipe, npm packages, rustfmt and clippy).
    Setup,
    /// Build the web app (release; WebGPU-only and WebGPU + WebGL2 variants) into www/pkg/ and
    /// print their sizes against the budgets.
    Build,
    /// Build the web app into dist/ for any static host: content-hashed asset names, relative
    /// paths, a Content-Security-Policy (see README, "Deploy").
    Dist,
    /// Build the web app and serve www/ on http://HOST:PORT.
    Serve {
        #[arg(long, default_value_t = 8080)]
        port: u16,
        #[arg(long, default_value = "127.0.0.1")]
        host: String,
    },
    /// Run every test: lints, native, the Python package, wasm in Node, wasm in Chromium, end-to-end.
    Test,
    /// Run the Python package's suite alone (`python/tests`), as `cargo xtask test` does.
    #[command(hide = true)]
    TestPython,
    /// Run the end-to-end suite alone (or the files named, e.g. tests/e2e/embed.test.mjs)
    /// against the site last built, as `cargo xtask test` does.
    #[command(hide = true)]
    TestE2e { files: Vec<String> },
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.task {
        Task::Setup => setup_all(),
        Task::Build => build(),
        Task::Dist => dist(),
        Task::Serve { port, host } => serve(&host, port),
        Task::Test => test::run(),
        Task::TestPython => test::run_python(),
        Task::TestE2e { files } => test::run_e2e(&files),
    };
    if let Err(e) = result {
        eprintln!("xtask: error: {e}");
        std::process::exit(1);
    }
}

fn setup_all() -> util::Result {
    setup::wasm_toolchain()?;
    setup::wasm_bindgen_cli()?;
    setup::chromium()?;
    setup::vulkan_driver()?;
    setup::npm_packages()?;
    setup::lint_tools()
}

/// Builds both wasm variants into www/pkg/ and prints their sizes (what the app needs, not the
/// browser).
fn build() -> util::Result {
    let toolchain = setup::wasm_toolchain()?;
    let wasm_bindgen = setup::wasm_bindgen_cli()?;
    setup::npm_packages()?;
    let built = wasm::build_site(&toolchain, &wasm_bindgen, &util::root().join("www"))?;
    println!("\nrelease wasm (after wasm-bindgen and wasm-opt -Oz):");
    for b in &built {
        println!("  {}", b.report());
    }
    Ok(())
}

fn dist() -> util::Result {
    build()?;
    let out = util::root().join("dist");
    let files = dist::write(&util::root().join("www"), &out)?;
    println!("\nxtask: wrote {} ({} files):", out.display(), files.len());
    for (from, to) in &files {
        println!("  {from:<26} → {to}");
    }
    Ok(())
}

fn serve(host: &str, port: u16) -> util::Result {
    build()?;
    let server = serve::Server::bind(&format!("{host}:{port}"), &util::root().join("www"))?;
    println!(
        "\nveer is served at http://{host}:{}/  (Ctrl-C stops it)",
        server.port()
    );
    server.run();
    Ok(())
}
