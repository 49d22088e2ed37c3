#![cfg(not(target_arch = "wasm32"))]
//! `veer png`: the figure `veer svg` shows, as an image at 1, 2 or 4 pixels per figure pixel,
//! drawn by the app's renderer (on lavapipe here) in the theme's colours where the scene is.

use std::process::Command;

use glam::DVec2;
use veer::scenario::Scenario;
use veer::svg::SvgOptions;
use veer::theme::Theme;

const SCENARIO: &str = "tests/fixtures/scenario.json";

fn png(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_veer"))
        .arg("png")
        .args(args)
        .output()
        .expect("veer runs")
}

fn decode(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().expect("a PNG");
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgba);
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

#[test]
fn draws_the_svg_view_at_the_scale_asked_in_the_theme_colours() {
    let out = png(&[
        "--width", "300", "--height", "200", "--scale", "2", SCENARIO,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (w, h, rgba) = decode(&out.stdout);
    assert_eq!((w, h), (600, 400));
    // Where `veer svg` puts the obstacle's centre (its camera), twice as far in pixels.
    let s = Scenario::from_json(&std::fs::read_to_string(SCENARIO).unwrap()).unwrap();
    let plans = veer::plan::drawn_plans(&s).unwrap();
    let best = veer::plan::best_plans(&s).unwrap();
    let options = SvgOptions {
        size_px: [300, 200],
        ..SvgOptions::default()
    };
    let camera = veer::svg::camera(&s, &plans, &best, &options);
    let at = |p: DVec2| {
        let q = camera.world_to_screen(p) * 2.0;
        let i = (q.y.round() as usize * w as usize + q.x.round() as usize) * 4;
        [rgba[i], rgba[i + 1], rgba[i + 2]]
    };
    let theme = Theme::default();
    let close = |a: [u8; 3], b: [u8; 4]| a.iter().zip(b).all(|(x, y)| x.abs_diff(y) <= 3);
    assert!(
        close(at(s.obstacles[0].center()), theme.obstacle_fill.0),
        "{:?}",
        at(s.obstacles[0].center())
    );
    // The start glyph, and background far from everything.
    assert!(close(
        at(s.vehicles[0].start.to_pose().position + DVec2::X * 2.0),
        theme.start.0
    ));
    let corner = &rgba[..3];
    assert!(
        close([corner[0], corner[1], corner[2]], theme.background.0)
            || close([corner[0], corner[1], corner[2]], theme.grid.0)
    );
    // Layers follow the flags as in `veer svg`: without the left candidate, no left colour.
    let count = |rgba: &[u8], c: [u8; 4]| {
        rgba.chunks(4)
            .filter(|p| close([p[0], p[1], p[2]], c))
            .count()
    };
    assert!(count(&rgba, theme.left_path.0) > 200);
    let out = png(&["--width", "300", "--height", "200", "--no-left", SCENARIO]);
    let (_, _, plain) = decode(&out.stdout);
    assert_eq!(count(&plain, theme.left_path.0), 0);
}

#[test]
fn bad_input_gets_a_clear_error_and_no_image() {
    let out = png(&["--scale", "3", SCENARIO]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("the scale is 1, 2 or 4"));
    let out = png(&["tests/fixtures/does-not-exist.json"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("reading tests/fixtures/does-not-exist.json")
    );
    let out = png(&[
        "--width", "5000", "--height", "100", "--scale", "4", SCENARIO,
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("more than the GPU draws"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// A team arriving together is drawn flying its stretched paths, as `veer svg` draws it: uav1's
/// loiter turn (not on its unstretched, straight path) in the chosen path's colour.
#[test]
fn a_team_arriving_together_flies_its_stretched_paths() {
    const LOITER: &str = "tests/fixtures/arrival/loiter.json";
    let out = png(&[LOITER]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (w, _, rgba) = decode(&out.stdout);
    let s = Scenario::from_json(&std::fs::read_to_string(LOITER).unwrap()).unwrap();
    let d = veer::plan::drawn(&s).unwrap();
    let options = SvgOptions::default();
    let camera = veer::svg::camera_flown(&s, &d.plans, &d.best, &d.flown, &options);
    let flown = &d.flown[0].as_ref().expect("uav1 is stretched").path;
    // A quarter of the way round its loiter circle: 2ρ'/√2 off the straight line y = 0.
    let p = flown
        .pose_at(0.25 * std::f64::consts::TAU * d.together.unwrap().stretches[0].radius.unwrap())
        .position;
    assert!(p.y.abs() > 50.0, "{p}");
    let q = camera.world_to_screen(p);
    let i = (q.y.round() as usize * w as usize + q.x.round() as usize) * 4;
    let theme = Theme::default();
    let want = theme.chosen_direct.0;
    assert!(
        rgba[i..i + 3]
            .iter()
            .zip(want)
            .all(|(a, b)| a.abs_diff(b) <= 3),
        "drew {:?} at {p} where the stretched path is, not {want:?}",
        &rgba[i..i + 3]
    );
}
