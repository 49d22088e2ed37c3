//! A uniform grid over the obstacles' safety circles: which circles can meet a box or a line
//! segment, without looking at all of them.
//!
//! Each circle is listed in every cell its bounding box overlaps (compressed rows: `starts`,
//! `items`). A circle meeting a segment contains a point of the segment, that point lies in
//! the circle's box and so in a cell listing the circle, and the segment passes through that
//! cell: walking the cells along the segment (Amanatides & Woo 1987) finds every such circle.
//! Circles so large that they would fill many cells are kept in a short `big` list that every
//! query visits, and so are all circles of a small set.

use glam::DVec2;

use crate::geom::Circle;

/// A circle covering more cells than this goes to the `big` list.
const BIG_CELLS: usize = 256;
/// Up to this many circles all go to the `big` list, without cells: visiting each is cheaper
/// than walking cells (a one-obstacle replan ×0.8 in time).
const SCAN_MAX: usize = 8;

/// The grid. Empty (every query visits only `big`) until [`Grid::build`].
#[derive(Clone, Debug, Default)]
pub struct Grid {
    origin: DVec2,
    cell: f64,
    inv: f64,
    nx: usize,
    ny: usize,
    starts: Vec<u32>,
    items: Vec<u32>,
    big: Vec<u32>,
    counts: Vec<u32>,
}

impl Grid {
    /// Side of a cell (metres); 0 for an empty grid.
    pub fn cell_size(&self) -> f64 {
        self.cell
    }

    /// Rebuilds the grid over `circles`, reusing the buffers. Cells are about as large as the
    /// area per circle (so about one circle per cell), and never smaller than the mean radius.
    pub fn build(&mut self, circles: &[Circle]) {
        self.starts.clear();
        self.items.clear();
        self.big.clear();
        self.nx = 0;
        self.ny = 0;
        self.cell = 0.0;
        let n = circles.len();
        if n <= SCAN_MAX {
            self.big.extend(0..n as u32);
            return;
        }
        let mut lo = DVec2::splat(f64::INFINITY);
        let mut hi = DVec2::splat(f64::NEG_INFINITY);
        let mut mean_r = 0.0;
        for c in circles {
            lo = lo.min(c.center - c.radius);
            hi = hi.max(c.center + c.radius);
            mean_r += c.radius / n as f64;
        }
        let size = hi - lo;
        let mut cell = (size.x.sqrt() * size.y.sqrt() / (n as f64).sqrt()).max(mean_r);
        let max_cells = 4 * n + 64;
        if !(cell.is_finite() && cell > 0.0 && size.is_finite()) {
            self.big.extend(0..n as u32);
            return;
        }
        let dims = |cell: f64| {
            (
                ((size.x / cell).ceil() as usize).max(1),
                ((size.y / cell).ceil() as usize).max(1),
            )
        };
        let (mut nx, mut ny) = dims(cell);
        while nx.saturating_mul(ny) > max_cells {
            cell *= 1.5;
            (nx, ny) = dims(cell);
        }
        self.origin = lo;
        self.cell = cell;
        self.inv = 1.0 / cell;
        self.nx = nx;
        self.ny = ny;
        // Count, prefix-sum, fill.
        self.counts.clear();
        self.counts.resize(nx * ny, 0);
        for (i, c) in circles.iter().enumerate() {
            let (x0, y0, x1, y1) = self.cell_box(c.center - c.radius, c.center + c.radius);
            if (x1 - x0 + 1) * (y1 - y0 + 1) > BIG_CELLS {
                self.big.push(i as u32);
                continue;
            }
            for y in y0..=y1 {
                for x in x0..=x1 {
                    self.counts[y * nx + x] += 1;
                }
            }
        }
        self.starts.reserve(nx * ny + 1);
        let mut acc = 0u32;
        self.starts.push(0);
        for k in 0..nx * ny {
            acc += self.counts[k];
            self.starts.push(acc);
            self.counts[k] = self.starts[k];
        }
        self.items.resize(acc as usize, 0);
        let mut big = self.big.iter().peekable();
        for (i, c) in circles.iter().enumerate() {
            if big.peek().is_some_and(|&&b| b as usize == i) {
                big.next();
                continue;
            }
            let (x0, y0, x1, y1) = self.cell_box(c.center - c.radius, c.center + c.radius);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let slot = &mut self.counts[y * nx + x];
                    self.items[*slot as usize] = i as u32;
                    *slot += 1;
                }
            }
        }
    }

    /// The cell column of x, clamped to the grid. The float-to-int cast saturates (negative
    /// and NaN give 0), which clamps below without `f64::max`: in the wasm that is a call to
    /// `fmax` on every cell step of a segment walk.
    #[inline]
    fn col(&self, x: f64) -> usize {
        (((x - self.origin.x) * self.inv).floor() as usize).min(self.nx - 1)
    }

    /// The cell row of y, clamped to the grid (as [`Grid::col`]).
    #[inline]
    fn row(&self, y: f64) -> usize {
        (((y - self.origin.y) * self.inv).floor() as usize).min(self.ny - 1)
    }

    /// The cells (x0, y0, x1, y1), inclusive, that the box lo..hi overlaps (clamped).
    #[inline]
    fn cell_box(&self, lo: DVec2, hi: DVec2) -> (usize, usize, usize, usize) {
        (
            self.col(lo.x),
            self.row(lo.y),
            self.col(hi.x),
            self.row(hi.y),
        )
    }

    #[inline]
    fn cell_items(&self, x: usize, y: usize) -> &[u32] {
        let k = y * self.nx + x;
        &self.items[self.starts[k] as usize..self.starts[k + 1] as usize]
    }

    /// Calls `f` with every circle whose cells overlap the box lo..hi (some more than once,
    /// and some that do not meet the box); stops early, returning `true`, when `f` does.
    pub fn any_in_box(&self, lo: DVec2, hi: DVec2, mut f: impl FnMut(u32) -> bool) -> bool {
        for &i in &self.big {
            if f(i) {
                return true;
            }
        }
        if self.nx == 0 {
            return false;
        }
        let far = self.origin + DVec2::new(self.nx as f64, self.ny as f64) * self.cell;
        // NaN-safe: a box not overlapping the grid (or with NaN corners) visits nothing more.
        if !(hi.x >= self.origin.x && hi.y >= self.origin.y && lo.x <= far.x && lo.y <= far.y) {
            return false;
        }
        let (x0, y0, x1, y1) = self.cell_box(lo, hi);
        for y in y0..=y1 {
            for x in x0..=x1 {
                for &i in self.cell_items(x, y) {
                    if f(i) {
                        return true;
                    }
                }
            }
        }
        false
    }

    /// Calls `f` with every circle listed in a cell that the segment a→b passes through (some
    /// more than once); stops early, returning `true`, when `f` does.
    pub fn any_on_segment(&self, a: DVec2, b: DVec2, mut f: impl FnMut(u32) -> bool) -> bool {
        for &i in &self.big {
            if f(i) {
                return true;
            }
        }
        if self.nx == 0 {
            return false;
        }
        // Clip a→b to the grid's box (Liang–Barsky).
        let far = self.origin + DVec2::new(self.nx as f64, self.ny as f64) * self.cell;
        let d = b - a;
        let mut t = (0.0f64, 1.0f64);
        let inside = clip(-d.x, a.x - self.origin.x, &mut t)
            && clip(d.x, far.x - a.x, &mut t)
            && clip(-d.y, a.y - self.origin.y, &mut t)
            && clip(d.y, far.y - a.y, &mut t);
        let (t0, t1) = t;
        if !(inside && t0 <= t1) {
            return false;
        }
        let p0 = a + d * t0;
        let p1 = a + d * t1;
        let (mut x, mut y) = (self.col(p0.x), self.row(p0.y));
        let (xe, ye) = (self.col(p1.x), self.row(p1.y));
        let step_x: isize = if d.x > 0.0 { 1 } else { -1 };
        let step_y: isize = if d.y > 0.0 { 1 } else { -1 };
        // Parameter t (point a + t·d) at which the walk crosses the next column / row
        // boundary, and the parameter step between boundaries.
        let first = |i: usize, step: isize, o: f64, a: f64, dv: f64| -> (f64, f64) {
            if dv == 0.0 {
                return (f64::INFINITY, f64::INFINITY);
            }
            let edge = o + (i as f64 + if step > 0 { 1.0 } else { 0.0 }) * self.cell;
            ((edge - a) / dv, self.cell / dv.abs())
        };
        let (mut tx, dtx) = first(x, step_x, self.origin.x, a.x, d.x);
        let (mut ty, dty) = first(y, step_y, self.origin.y, a.y, d.y);
        let limit = self.nx + self.ny + 2;
        for _ in 0..limit {
            for &i in self.cell_items(x, y) {
                if f(i) {
                    return true;
                }
            }
            if x == xe && y == ye {
                break;
            }
            if tx < ty {
                let nx = x as isize + step_x;
                if nx < 0 || nx >= self.nx as isize {
                    break;
                }
                x = nx as usize;
                tx += dtx;
            } else {
                let ny = y as isize + step_y;
                if ny < 0 || ny >= self.ny as isize {
                    break;
                }
                y = ny as usize;
                ty += dty;
            }
        }
        false
    }
}

/// One boundary of the Liang–Barsky clip: narrows the parameter range `t` of the segment
/// a + t·d to the side q − t·p ≥ 0 of a grid edge; false when the segment is wholly outside a
/// boundary it runs parallel to. Plain comparisons rather than `f64::max`/`min`, which the
/// wasm calls out of line (`fmax`/`fmin`); like them, a NaN bound leaves `t` as it is.
#[inline]
fn clip(p: f64, q: f64, t: &mut (f64, f64)) -> bool {
    if p == 0.0 {
        return !(q < 0.0);
    }
    let r = q / p;
    if p < 0.0 {
        if r > t.0 {
            t.0 = r;
        }
    } else if r < t.1 {
        t.1 = r;
    }
    true
}
