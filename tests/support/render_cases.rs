//! The renderer's pixel-test cases, drawn natively (lavapipe) and in the browser (WebGPU and
//! WebGL2) and compared with the same reference PNGs in `tests/reference/`. Each case also checks
//! the facts it stands for (colours at known pixels, anti-aliased edges, round arcs), so a
//! refreshed reference cannot hide a wrong picture.
#![allow(dead_code)]

#[path = "pixels.rs"]
mod pixels;

use pixels::{Image, Tolerance};
use std::f32::consts::{FRAC_PI_2, PI, TAU};
use veer::draw::{
    DiscInstance, FrameData, Glyph, GlyphInstance, StrokeInstance, StrokeShape, View,
};
use veer::render::readback::OffscreenTarget;
use veer::render::Renderer;
use veer::theme::{Srgba, Theme};

/// Measured: lavapipe, SwiftShader WebGPU and SwiftShader WebGL2 differ by at most one level
/// (rounding of anti-aliased edges); a few pixels of slack for other drivers.
const TOLERANCE: Tolerance = Tolerance {
    per_channel: 2,
    max_differing: 8,
};

pub struct Case {
    pub name: &'static str,
    size: [u32; 2],
    /// The reference, compiled in for the browser (natively it is read from disk, so that
    /// `VEER_UPDATE_REFERENCES=1` can rewrite it).
    reference: Option<&'static [u8]>,
    build: fn() -> (FrameData, View),
    check: fn(&Image) -> Result<(), String>,
}

macro_rules! reference {
    ($name:literal) => {{
        #[cfg(target_arch = "wasm32")]
        let r = Some(
            // Beside this file (it is also compiled as part of crates/app/tests).
            include_bytes!(concat!("../reference/", $name, ".png")).as_slice(),
        );
        #[cfg(not(target_arch = "wasm32"))]
        let r = None;
        r
    }};
}

pub fn cases() -> Vec<Case> {
    vec![
        Case {
            name: "disc_ring",
            size: [64, 64],
            reference: reference!("disc_ring"),
            build: disc_ring,
            check: check_disc_ring,
        },
        Case {
            name: "left_right",
            size: [96, 64],
            reference: reference!("left_right"),
            build: left_right,
            check: check_left_right,
        },
        Case {
            name: "zoom_arc",
            size: [128, 128],
            reference: reference!("zoom_arc"),
            build: zoom_arc,
            check: check_zoom_arc,
        },
        Case {
            name: "glyph",
            size: [64, 64],
            reference: reference!("glyph"),
            build: glyph,
            check: check_glyph,
        },
        Case {
            name: "dashes",
            size: [96, 16],
            reference: reference!("dashes"),
            build: dashes,
            check: check_dashes,
        },
    ]
}

const BACKGROUND: Srgba = Srgba::hex(0xf7f7f2);
const FILL: Srgba = Srgba::hex(0x5b6770);
const RING: Srgba = Srgba::hex(0xd1495b);

fn view(size: [u32; 2], center: [f32; 2], ppm: f32) -> View {
    View {
        center,
        pixels_per_metre: ppm,
        viewport_px: size,
    }
}

fn frame() -> FrameData {
    let mut f = FrameData::default();
    f.background = Some(BACKGROUND);
    f
}

fn close(a: [u8; 4], b: Srgba, tol: u8) -> bool {
    a.iter().zip(b.0).all(|(x, y)| x.abs_diff(y) <= tol)
}

fn expect(img: &Image, x: u32, y: u32, color: Srgba, what: &str) -> Result<(), String> {
    let p = img.at(x, y);
    if close(p, color, 2) {
        Ok(())
    } else {
        Err(format!(
            "{what}: pixel ({x}, {y}) is {p:?}, expected {:?}",
            color.0
        ))
    }
}

/// Strictly between two colours in every channel that differs: an anti-aliased edge pixel.
fn between(p: [u8; 4], a: Srgba, b: Srgba) -> bool {
    (0..3).all(|i| {
        let (lo, hi) = (a.0[i].min(b.0[i]), a.0[i].max(b.0[i]));
        lo == hi || (p[i] > lo && p[i] < hi)
    })
}

// --- disc_ring: a filled disc with a ring, 2 px per metre -------------------------------------

fn disc_ring() -> (FrameData, View) {
    let mut f = frame();
    f.discs.push(DiscInstance {
        center: [0.0, 0.0],
        radius: 10.0,
        stroke_px: 3.0,
        fill: FILL,
        stroke: RING,
    });
    // A second disc whose edge falls between pixel centres, for the anti-aliasing check.
    f.discs.push(DiscInstance {
        center: [-13.0, 13.0],
        radius: 2.25,
        stroke_px: 0.0,
        fill: FILL,
        stroke: FILL,
    });
    (f, view([64, 64], [0.0, 0.0], 2.0))
}

fn check_disc_ring(img: &Image) -> Result<(), String> {
    expect(img, 0, 63, BACKGROUND, "corner")?;
    expect(img, 32, 32, FILL, "disc centre")?;
    // The 3 px ring spans radius 18.5…21.5 px: pixel x = 51 (centre 51.5) is 19.5 px right.
    expect(img, 51, 32, RING, "ring right")?;
    expect(img, 12, 32, RING, "ring left")?;
    expect(img, 57, 32, BACKGROUND, "beyond the ring")?;
    // Its outer edge (21.5 px) passes the centre of pixel x = 53: half covered.
    let edge = img.at(53, 32);
    if !between(edge, RING, BACKGROUND) {
        return Err(format!(
            "ring edge pixel (53, 32) = {edge:?} is not anti-aliased"
        ));
    }
    // Small disc: centre (6, 6) px, radius 4.5 px; pixel (10, 6) is centred 4.5 px out: half.
    let edge = img.at(10, 6);
    if !between(edge, FILL, BACKGROUND) {
        return Err(format!(
            "disc edge pixel (10, 6) = {edge:?} is not anti-aliased"
        ));
    }
    Ok(())
}

// --- left_right: two trajectories round an obstacle in the theme's colours --------------------

fn stroke(shape: StrokeShape, color: Srgba, half_width_px: f32) -> StrokeInstance {
    StrokeInstance {
        shape,
        half_width_px,
        dash_px: 0.0,
        gap_px: 0.0,
        s0: 0.0,
        color,
    }
}

fn left_right() -> (FrameData, View) {
    let t = Theme::default();
    let mut f = frame();
    f.discs.push(DiscInstance {
        center: [0.0, 0.0],
        radius: 8.0,
        stroke_px: 0.0,
        fill: FILL,
        stroke: FILL,
    });
    f.new_layer();
    // Left of the obstacle (seen flying +x) is above it: clockwise round it, radius 12.
    f.strokes.push(stroke(
        StrokeShape::Line {
            start: [-20.0, 12.0],
            end: [-0.0, 12.0],
        },
        t.left_path,
        1.5,
    ));
    f.strokes.push(stroke(
        StrokeShape::Arc {
            center: [0.0, 0.0],
            radius: 12.0,
            start_angle: FRAC_PI_2,
            sweep: -FRAC_PI_2,
        },
        t.left_path,
        1.5,
    ));
    // Right of it, below: counter-clockwise, radius 12.
    f.strokes.push(stroke(
        StrokeShape::Arc {
            center: [0.0, 0.0],
            radius: 12.0,
            start_angle: -PI,
            sweep: FRAC_PI_2,
        },
        t.right_path,
        1.5,
    ));
    f.strokes.push(stroke(
        StrokeShape::Line {
            start: [0.0, -12.0],
            end: [20.0, -12.0],
        },
        t.right_path,
        1.5,
    ));
    (f, view([96, 64], [0.0, 0.0], 2.0))
}

fn check_left_right(img: &Image) -> Result<(), String> {
    let t = Theme::default();
    // World (x, y) → pixel (48 + 2x, 32 - 2y).
    expect(img, 28, 8, t.left_path, "left line at (-10, 12)")?;
    // On the left arc at 45°: (12 cos 45°, 12 sin 45°) = (8.49, 8.49) → pixel (64.97, 15.03).
    expect(img, 64, 15, t.left_path, "left arc at 45°")?;
    expect(img, 68, 56, t.right_path, "right line at (10, -12)")?;
    // On the right arc at 225°: (-8.49, -8.49) → pixel (31.03, 48.97).
    expect(img, 31, 48, t.right_path, "right arc at 225°")?;
    expect(img, 48, 32, FILL, "obstacle")?;
    // The left path does not go below the obstacle, nor the right one above it.
    expect(img, 31, 15, BACKGROUND, "no stroke at 135°")?;
    expect(img, 64, 48, BACKGROUND, "no stroke at 315°")
}

// --- zoom_arc: a circle zoomed 4× stays round ------------------------------------------------

fn zoom_arc() -> (FrameData, View) {
    let mut f = frame();
    // Radius 5 m at 2 px/m would be 10 px; zoomed ×4 (8 px/m) it is 40 px.
    f.strokes.push(stroke(
        StrokeShape::Arc {
            center: [0.0, 0.0],
            radius: 5.0,
            start_angle: 0.3,
            sweep: TAU,
        },
        RING,
        2.0,
    ));
    (f, view([128, 128], [0.0, 0.0], 8.0))
}

fn check_zoom_arc(img: &Image) -> Result<(), String> {
    for k in 0..24 {
        let a = k as f32 * TAU / 24.0;
        let at = |r: f32| {
            (
                (64.0 + r * a.cos()).floor() as u32,
                (64.0 - r * a.sin()).floor() as u32,
            )
        };
        let (x, y) = at(40.0);
        let p = img.at(x, y);
        // Within half a pixel of the circle the 4 px wide stroke covers the pixel fully.
        if !close(p, RING, 40) {
            return Err(format!(
                "angle {k}×15°: pixel ({x}, {y}) on the circle is {p:?}"
            ));
        }
        for r in [35.0, 45.0] {
            let (x, y) = at(r);
            expect(
                img,
                x,
                y,
                BACKGROUND,
                &format!("angle {k}×15°, radius {r} px"),
            )?;
        }
    }
    Ok(())
}

// --- dashes: a dashed line, 6 px dashes and 4 px gaps -----------------------------------------

fn dashes() -> (FrameData, View) {
    let mut f = frame();
    f.strokes.push(StrokeInstance {
        shape: StrokeShape::Line {
            start: [-40.0, 0.0],
            end: [40.0, 0.0],
        },
        half_width_px: 2.0,
        dash_px: 6.0,
        gap_px: 4.0,
        s0: 0.0,
        color: RING,
    });
    (f, view([96, 16], [0.0, 0.0], 1.0))
}

fn check_dashes(img: &Image) -> Result<(), String> {
    // The line starts at pixel x = 8; dash k covers [8 + 10k, 14 + 10k), gap [14 + 10k, 18 + 10k).
    for k in 0..7 {
        let x0 = 8 + 10 * k;
        expect(img, x0 + 3, 8, RING, &format!("middle of dash {k}"))?;
        expect(img, x0 + 8, 8, BACKGROUND, &format!("middle of gap {k}"))?;
    }
    Ok(())
}

// --- glyph: an aircraft pointing along its heading ---------------------------------------------

fn glyph() -> (FrameData, View) {
    let mut f = frame();
    f.glyphs.push(GlyphInstance {
        glyph: Glyph::Aircraft,
        center: [0.0, 0.0],
        heading: FRAC_PI_2,
        size_px: 40.0,
        color: RING,
    });
    (f, view([64, 64], [0.0, 0.0], 1.0))
}

fn check_glyph(img: &Image) -> Result<(), String> {
    // Heading 90°: the nose (0.5 sizes ahead) points up the screen.
    expect(img, 32, 17, RING, "near the nose, above the centre")?;
    // Behind the tail notch (0.4 sizes back on the axis) there is no glyph.
    expect(img, 32, 48, BACKGROUND, "in the tail notch")?;
    // The left wing (0.41 back, 0.29 left) is on the screen's left for a glyph flying up.
    expect(img, 20, 48, RING, "left wing")?;
    expect(img, 43, 48, RING, "right wing")?;
    expect(img, 32, 5, BACKGROUND, "beyond the nose")
}

// --- running ------------------------------------------------------------------------------------

async fn draw(device: &wgpu::Device, queue: &wgpu::Queue, case: &Case) -> Result<Image, String> {
    let [w, h] = case.size;
    let target = OffscreenTarget::new(device, w, h);
    let mut renderer = Renderer::new(device, OffscreenTarget::FORMAT);
    let (frame, view) = (case.build)();
    queue.submit([renderer.render(device, queue, &target.view, view, &frame)]);
    let rgba = target
        .read_rgba(device, queue)
        .await
        .map_err(|e| e.to_string())?;
    Ok(Image {
        width: w,
        height: h,
        rgba,
    })
}

#[cfg(not(target_arch = "wasm32"))]
fn against_reference(case: &Case, actual: &Image, backend: &str) -> Result<(), String> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let path = root
        .join("tests/reference")
        .join(format!("{}.png", case.name));
    if std::env::var_os("VEER_UPDATE_REFERENCES").is_some() {
        std::fs::write(&path, actual.encode_png()).map_err(|e| e.to_string())?;
        return Ok(());
    }
    let bytes = std::fs::read(&path).map_err(|e| {
        format!(
            "{}: {e} (create it with VEER_UPDATE_REFERENCES=1 cargo test --test render_native)",
            path.display()
        )
    })?;
    let reference = Image::decode_png(&bytes)?;
    pixels::compare(actual, &reference, TOLERANCE).map_err(|(msg, diff)| {
        let out = root.join("target/pixel-tests");
        let _ = std::fs::create_dir_all(&out);
        let _ = std::fs::write(
            out.join(format!("{}-{backend}-actual.png", case.name)),
            actual.encode_png(),
        );
        let _ = std::fs::write(
            out.join(format!("{}-{backend}-diff.png", case.name)),
            diff.encode_png(),
        );
        format!(
            "{msg}; wrote target/pixel-tests/{}-{backend}-{{actual,diff}}.png",
            case.name
        )
    })
}

#[cfg(target_arch = "wasm32")]
fn against_reference(case: &Case, actual: &Image, _backend: &str) -> Result<(), String> {
    let bytes = case.reference.ok_or("no reference compiled in")?;
    let reference = Image::decode_png(bytes)?;
    pixels::compare(actual, &reference, TOLERANCE).map_err(|(msg, _)| msg)
}

/// Draws every case; returns one message per failure.
pub async fn run_all(device: &wgpu::Device, queue: &wgpu::Queue, backend: &str) -> Vec<String> {
    let mut failures = Vec::new();
    for case in cases() {
        let result = match draw(device, queue, &case).await {
            Ok(img) => (case.check)(&img).and_then(|()| against_reference(&case, &img, backend)),
            Err(e) => Err(e),
        };
        if let Err(e) = result {
            failures.push(format!("[{backend}] {}: {e}", case.name));
        }
    }
    failures
}
