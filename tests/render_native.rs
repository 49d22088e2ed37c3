//! Pixel tests of the renderer on a native GPU (Mesa's lavapipe in CI): the same cases the browser
//! tests draw on WebGPU and WebGL2, compared with the same reference images.
#![cfg(not(target_arch = "wasm32"))]

#[path = "support/render_cases.rs"]
mod render_cases;

use veer::render::headless;

#[test]
fn render_cases_match_their_references_on_a_native_gpu() {
    let gpu = pollster::block_on(headless::open()).expect("a native GPU (lavapipe) is available");
    eprintln!("adapter: {} ({:?})", gpu.info.name, gpu.info.backend);
    let failures = pollster::block_on(render_cases::run_all(&gpu.device, &gpu.queue, "native"));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
