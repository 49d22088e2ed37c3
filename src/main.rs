//! The `veer` command-line tool: the planner from the shell, JSON in, JSON out.

#[cfg(not(target_arch = "wasm32"))]
mod cli;

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

// The CLI is native only; on wasm32 this binary target exists only so that `cargo test
// --target wasm32-unknown-unknown` (which builds every binary) compiles.
#[cfg(target_arch = "wasm32")]
fn main() {}
