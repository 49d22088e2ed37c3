//! The CPU side of a frame for 10, 1,000 and 10,000 obstacles: scene building (scenario + plans
//! → layered draw data) alone, and a whole frame (scene build + instance-buffer fill + command
//! encoding, on Mesa's lavapipe when it is installed), and the draw calls each frame needs
//! (printed; they must not grow). Run: `cargo bench --bench scene`. Issue 5's target: 10,000
//! obstacles under 2 ms per frame. (The GPU's own work, submitted after each timed frame, is not
//! timed: on lavapipe it runs on the same CPU.)

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use veer::avoid::VehicleAvoidance;
use veer::camera::Camera;
use veer::glam::DVec2;
use veer::render::readback::OffscreenTarget;
use veer::render::{headless, Renderer};
use veer::scenario::Scenario;
use veer::scene::{self, Options, Scene};
use veer::theme::Theme;

/// The formats' example vehicle among `n` obstacles in rows beside its path.
fn scenario(n: usize) -> Scenario {
    let obstacles: Vec<String> = (0..n)
        .map(|i| {
            format!(
                r#"{{"id":"o{i}","x":{},"y":{},"radius":2,"margin":1}}"#,
                -1000 + (i as i64 % 100) * 12,
                300 + (i as i64 / 100) * 12
            )
        })
        .collect();
    Scenario::from_json(&format!(
        r#"{{"vehicles":[{{"id":"uav1","start":{{"x":0,"y":0,"heading":0}},"goal":{{"x":400,"y":100,"heading":90}},"turn_radius":50}}],"obstacles":[{{"id":"on-path","x":200,"y":40,"radius":30,"margin":10}}{}{}]}}"#,
        if n > 0 { "," } else { "" },
        obstacles.join(",")
    ))
    .expect("valid scenario")
}

/// The scenario of `n` obstacles and its plan.
fn planned(n: usize) -> (Scenario, Vec<Option<VehicleAvoidance>>) {
    let s = scenario(n);
    let plans = veer::plan::drawn_plans(&s).expect("valid obstacles");
    (s, plans)
}

/// A camera on the whole of `scenario`'s obstacle rows.
fn view(size: [u32; 2]) -> Camera {
    Camera::fit(
        DVec2::new(-1100.0, -100.0),
        DVec2::new(600.0, 1600.0),
        size,
        20.0,
    )
}

fn build(c: &mut Criterion) {
    let mut group = c.benchmark_group("scene build");
    let theme = Theme::default();
    let camera = view([1600, 1000]);
    for n in [10, 1_000, 10_000] {
        let (s, plans) = planned(n);
        let mut out = Scene::default();
        scene::build(&mut out, &s, &plans, &camera, &theme, &Options::default());
        println!(
            "{n} obstacles: {} discs, {} strokes, {} glyphs, {} draw calls",
            out.frame.discs.len(),
            out.frame.strokes.len(),
            out.frame.glyphs.len(),
            out.frame.draw_calls()
        );
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| {
                scene::build(
                    &mut out,
                    black_box(&s),
                    &plans,
                    &camera,
                    &theme,
                    &Options::default(),
                );
                black_box(out.frame.strokes.len())
            })
        });
    }
    group.finish();
}

/// Scene build + buffer fill + encoding, as the app does each frame.
fn frame(c: &mut Criterion) {
    let gpu = match pollster::block_on(headless::open()) {
        Ok(gpu) => gpu,
        Err(e) => {
            println!(
                "frame bench skipped: no native GPU ({e}); `cargo xtask setup` installs lavapipe"
            );
            return;
        }
    };
    let (w, h) = (1600, 1000);
    let target = OffscreenTarget::new(&gpu.device, w, h);
    let mut renderer = Renderer::new(&gpu.device, OffscreenTarget::FORMAT);
    let theme = Theme::default();
    let camera = view([w, h]);
    let mut group = c.benchmark_group("frame (build + buffer fill + encode)");
    for n in [10, 1_000, 10_000] {
        let (s, plans) = planned(n);
        let mut out = Scene::default();
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter_custom(|iters| {
                let mut timed = Duration::ZERO;
                for _ in 0..iters {
                    let t0 = Instant::now();
                    scene::build(
                        &mut out,
                        black_box(&s),
                        &plans,
                        &camera,
                        &theme,
                        &Options::default(),
                    );
                    let commands = renderer.render(
                        &gpu.device,
                        &gpu.queue,
                        &target.view,
                        camera.view(),
                        &out.frame,
                    );
                    timed += t0.elapsed();
                    // The GPU's work, untimed: submit and wait so that frames do not pile up.
                    gpu.queue.submit([commands]);
                    let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
                }
                timed
            })
        });
    }
    group.finish();
}

criterion_group!(benches, build, frame);
criterion_main!(benches);
