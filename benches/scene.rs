//! Scene building (scenario + plans → layered draw data) for 10, 1,000 and 10,000 obstacles:
//! CPU time per frame, and the draw calls each frame needs (printed; they must not grow).
//! Run: `cargo bench --bench scene`. Issue 5's target: 10,000 obstacles under 2 ms per frame.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use veer::avoid::{Obstacles, Planner};
use veer::camera::Camera;
use veer::geom::Circle;
use veer::glam::DVec2;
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

fn build(c: &mut Criterion) {
    let mut group = c.benchmark_group("scene build");
    let theme = Theme::default();
    let camera = Camera::fit(
        DVec2::new(-1100.0, -100.0),
        DVec2::new(600.0, 1600.0),
        [1600, 1000],
        20.0,
    );
    for n in [10, 1_000, 10_000] {
        let s = scenario(n);
        let circles: Vec<Circle> = s.obstacles.iter().map(|o| o.safety_circle()).collect();
        let obstacles = Obstacles::new(&circles).expect("valid obstacles");
        let v = &s.vehicles[0];
        let plans = vec![Planner::new()
            .plan(
                &obstacles,
                v.start.to_pose(),
                v.goal.to_pose(),
                v.turn_radius,
            )
            .ok()];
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

criterion_group!(benches, build);
criterion_main!(benches);
