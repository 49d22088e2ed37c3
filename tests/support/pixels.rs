//! Image comparison for the pixel tests, after wgpu's own image tests: a per-channel tolerance and
//! a maximum count of differing pixels; on failure (natively) the actual image and a diff image
//! are written next to the build (`target/pixel-tests/NAME-actual.png`, `NAME-diff.png`).
//! `VEER_UPDATE_REFERENCES=1` rewrites the references from what the native GPU draws.
#![allow(dead_code)]

/// An RGBA8 image, rows top to bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

impl Image {
    pub fn at(&self, x: u32, y: u32) -> [u8; 4] {
        let i = ((y * self.width + x) * 4) as usize;
        [
            self.rgba[i],
            self.rgba[i + 1],
            self.rgba[i + 2],
            self.rgba[i + 3],
        ]
    }

    pub fn decode_png(bytes: &[u8]) -> Result<Self, String> {
        let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        decoder.set_transformations(png::Transformations::EXPAND);
        let mut reader = decoder.read_info().map_err(|e| e.to_string())?;
        let mut buf = vec![0; reader.output_buffer_size().ok_or("PNG too large")?];
        let info = reader.next_frame(&mut buf).map_err(|e| e.to_string())?;
        if info.color_type != png::ColorType::Rgba || info.bit_depth != png::BitDepth::Eight {
            return Err(format!(
                "reference must be 8-bit RGBA, is {:?} {:?}",
                info.color_type, info.bit_depth
            ));
        }
        buf.truncate(info.buffer_size());
        Ok(Self {
            width: info.width,
            height: info.height,
            rgba: buf,
        })
    }

    pub fn encode_png(&self) -> Vec<u8> {
        let mut out = Vec::new();
        {
            let mut encoder = png::Encoder::new(&mut out, self.width, self.height);
            encoder.set_color(png::ColorType::Rgba);
            encoder.set_depth(png::BitDepth::Eight);
            let mut writer = encoder.write_header().expect("PNG header");
            writer.write_image_data(&self.rgba).expect("PNG data");
        }
        out
    }
}

/// How far an image may be from its reference.
#[derive(Clone, Copy, Debug)]
pub struct Tolerance {
    /// A pixel differs when any channel is off by more than this.
    pub per_channel: u8,
    /// At most this many pixels may differ.
    pub max_differing: usize,
}

/// Compares `actual` with `reference`; on mismatch returns a message and a diff image (differing
/// pixels red, scaled by how much; the rest a faint grey copy of the reference).
pub fn compare(actual: &Image, reference: &Image, tol: Tolerance) -> Result<(), (String, Image)> {
    if (actual.width, actual.height) != (reference.width, reference.height) {
        let msg = format!(
            "size {}×{} differs from the reference's {}×{}",
            actual.width, actual.height, reference.width, reference.height
        );
        return Err((msg, actual.clone()));
    }
    let mut diff = Vec::with_capacity(actual.rgba.len());
    let (mut differing, mut worst) = (0usize, 0u8);
    for (a, r) in actual
        .rgba
        .chunks_exact(4)
        .zip(reference.rgba.chunks_exact(4))
    {
        let off = a
            .iter()
            .zip(r)
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap_or(0);
        worst = worst.max(off);
        if off > tol.per_channel {
            differing += 1;
            diff.extend_from_slice(&[255, 255 - off, 255 - off, 255]);
        } else {
            let grey = (u16::from(r[0]) + u16::from(r[1]) + u16::from(r[2])) / 3;
            let faint = (192 + grey / 4) as u8;
            diff.extend_from_slice(&[faint, faint, faint, 255]);
        }
    }
    if differing > tol.max_differing {
        let msg = format!(
            "{differing} pixels differ by more than {} (worst {worst}); at most {} may",
            tol.per_channel, tol.max_differing
        );
        return Err((
            msg,
            Image {
                width: actual.width,
                height: actual.height,
                rgba: diff,
            },
        ));
    }
    Ok(())
}
