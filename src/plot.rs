//! Dependency-free line plots written as PNG.
//!
//! Quick visual checks of simulation output (e.g. a displacement history) should not need a
//! plotting or compression stack, so this rasterises with a built-in 5x7 bitmap font and writes
//! PNGs made of stored (uncompressed) deflate blocks, which every image viewer accepts.

use std::io::Write;
use std::path::Path;

/// One polyline. Non-finite points break the line instead of poisoning the axis range.
pub struct Series {
    pub label: String,
    pub rgb: [u8; 3],
    pub points: Vec<(f64, f64)>,
    pub dashed: bool,
}

/// A single-panel line plot. Axis limits always come from the data, so there is nothing to
/// keep in sync when series change.
pub struct Plot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    pub width: u32,
    pub height: u32,
}

const INK: [u8; 3] = [30, 30, 30];
const GRID: [u8; 3] = [226, 226, 226];
/// Glyphs are 5x7; 2x makes them readable on a 1200 px wide image.
const SCALE: i64 = 2;
const TITLE_SCALE: i64 = 3;
const DASH: f64 = 12.0;
const GAP: f64 = 8.0;

impl Plot {
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Self {
        Plot {
            title: title.to_string(),
            x_label: x_label.to_string(),
            y_label: y_label.to_string(),
            series: Vec::new(),
            width: 1200,
            height: 700,
        }
    }

    /// Writes via `<name>.tmp` + rename so an interrupted or failed write never leaves a
    /// truncated PNG at `path` (a stale but valid plot is better than a broken one).
    pub fn write_png(&self, path: &Path) -> std::io::Result<()> {
        let png = encode_png(self.width, self.height, &self.render());
        let mut name = path
            .file_name()
            .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::InvalidInput, "no file name"))?
            .to_os_string();
        name.push(".tmp");
        let tmp = path.with_file_name(name);
        let result = std::fs::File::create(&tmp)
            .and_then(|mut f| f.write_all(&png).and_then(|()| f.sync_all()))
            .and_then(|()| std::fs::rename(&tmp, path));
        if result.is_err() {
            let _ = std::fs::remove_file(&tmp);
        }
        result
    }

    /// RGB8 pixels, row-major, `width * height * 3` bytes.
    pub fn render(&self) -> Vec<u8> {
        let mut c = Canvas::new(self.width, self.height);
        let (w, h) = (c.w, c.h);
        let ((xa, xb), (ya, yb)) = self.data_range();
        // Top leaves room for the title and the horizontal y label; bottom for ticks + x label.
        let (top, bottom) = (84, (h - 76).max(85));
        let (ystep, yticks) = nice_ticks(ya, yb, ((bottom - top) / 60).max(2) as usize);
        let ylabels = tick_labels(&yticks, ystep);
        let left = 24 + widest(&ylabels);
        let area = Rect::new(left, top, (w - 30).max(left + 1), bottom);
        let (xstep, xticks) = nice_ticks(xa, xb, ((area.r - area.l) / 110).max(2) as usize);
        // Axis limits snap to the outer ticks so grid lines meet the frame.
        let (x0, x1) = (xticks[0], xticks[xticks.len() - 1]);
        let (y0, y1) = (yticks[0], yticks[yticks.len() - 1]);
        let (aw, ah) = ((area.r - area.l) as f64, (area.b - area.t) as f64);
        let sx = |x: f64| area.l as f64 + (x - x0) / (x1 - x0) * aw;
        let sy = |y: f64| area.b as f64 - (y - y0) / (y1 - y0) * ah;
        let map = |(x, y): (f64, f64)| (sx(x), sy(y));
        for (&v, s) in xticks.iter().zip(&tick_labels(&xticks, xstep)) {
            let x = sx(v).round() as i64;
            c.fill(Rect::new(x, area.t, x, area.b), GRID);
            c.fill(Rect::new(x, area.b, x, area.b + 6), INK);
            let tx = (x - text_width(s, SCALE) / 2).min(w - 2 - text_width(s, SCALE));
            c.text(tx, area.b + 12, s, SCALE, INK);
        }
        for (&v, s) in yticks.iter().zip(&ylabels) {
            let y = sy(v).round() as i64;
            c.fill(Rect::new(area.l, y, area.r, y), GRID);
            c.fill(Rect::new(area.l - 6, y, area.l, y), INK);
            c.text(area.l - 12 - text_width(s, SCALE), y - 7, s, SCALE, INK);
        }
        // Frame before data, so curves lying on an outer tick stay visible on top of it.
        c.outline(area, INK);
        let mapped: Vec<Vec<(f64, f64)>> = self
            .series
            .iter()
            .map(|s| s.points.iter().map(|&p| map(p)).collect())
            .collect();
        for (s, pts) in self.series.iter().zip(&mapped) {
            c.polyline(pts, area, s.rgb, s.dashed);
        }
        let tw = text_width(&self.title, TITLE_SCALE);
        c.text(((w - tw) / 2).max(4), 16, &self.title, TITLE_SCALE, INK);
        let xl = area.l + (area.r - area.l - text_width(&self.x_label, SCALE)) / 2;
        c.text(xl, area.b + 44, &self.x_label, SCALE, INK);
        c.text(12, area.t - 30, &self.y_label, SCALE, INK);
        self.legend(&mut c, area, &mapped);
        c.px
    }

    fn legend(&self, c: &mut Canvas, area: Rect, mapped: &[Vec<(f64, f64)>]) {
        let rows: Vec<&Series> = self.series.iter().filter(|s| !s.label.is_empty()).collect();
        if rows.is_empty() {
            return;
        }
        let bw = 60 + widest(rows.iter().map(|s| &s.label));
        let bh = 12 + 24 * rows.len() as i64;
        let (l, r, t, b) = (area.l + 12, area.r - 12 - bw, area.t + 12, area.b - 12 - bh);
        // Pick the corner that covers the fewest curve samples so the legend hides little data.
        let corners =
            [(r, t), (l, t), (r, b), (l, b)].map(|(x, y)| Rect::new(x, y, x + bw, y + bh));
        let cost = |k: &Rect| {
            let mut n = 0usize;
            for pts in mapped {
                walk(pts, *k, |_, _, _| n += 1);
            }
            n
        };
        let best = corners.into_iter().min_by_key(cost).unwrap_or(corners[0]);
        c.fill(best, [255, 255, 255]);
        c.outline(best, [150, 150, 150]);
        for (i, s) in rows.iter().enumerate() {
            let y = best.t + 18 + 24 * i as i64;
            let (xa, xb) = ((best.l + 10) as f64, (best.l + 42) as f64);
            c.polyline(&[(xa, y as f64), (xb, y as f64)], best, s.rgb, s.dashed);
            c.text(best.l + 50, y - 7, &s.label, SCALE, INK);
        }
    }

    fn data_range(&self) -> ((f64, f64), (f64, f64)) {
        let inf = f64::INFINITY;
        let (mut x0, mut x1, mut y0, mut y1) = (inf, -inf, inf, -inf);
        for &(x, y) in self.series.iter().flat_map(|s| &s.points) {
            if x.is_finite() && y.is_finite() {
                (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
            }
        }
        (widen(x0, x1), widen(y0, y1))
    }
}

/// Empty or constant data still needs a non-zero span to divide by.
fn widen(lo: f64, hi: f64) -> (f64, f64) {
    if lo > hi {
        return (0.0, 1.0);
    }
    if hi - lo > 1e-12 * lo.abs().max(hi.abs()) && hi - lo > f64::MIN_POSITIVE {
        return (lo, hi);
    }
    let d = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
    (lo - d, hi + d)
}

/// Steps of 1, 2 or 5 x 10^k: readers interpolate between such ticks without arithmetic.
/// `target` is the maximum number of intervals; returns the step and ticks covering `[lo, hi]`.
fn nice_ticks(lo: f64, hi: f64, target: usize) -> (f64, Vec<f64>) {
    let raw = (hi - lo) / target.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let m = [1.0, 2.0, 5.0]
        .into_iter()
        .find(|&m| m * mag >= raw * (1.0 - 1e-9));
    let step = m.unwrap_or(10.0) * mag;
    let k0 = (lo / step + 1e-9).floor() as i64;
    let k1 = ((hi / step - 1e-9).ceil() as i64).max(k0 + 1);
    // At least two ticks always, so callers may index the first and last.
    let ticks = (k0..=k1).take(1000).map(|k| k as f64 * step).collect();
    (step, ticks)
}

/// Decimals follow the step so labels are as short as possible yet all distinct; the whole axis
/// switches to exponent form together so neighbouring labels never mix styles.
fn tick_labels(ticks: &[f64], step: f64) -> Vec<String> {
    let lg = |x: f64| (x.abs().log10() + 1e-9).floor();
    let sci = step < 1e-4 || ticks.iter().any(|v| v.abs() >= 1e5);
    let fmt = |&v: &f64| {
        // Snap float noise (and -0.0) to zero so the origin never reads "-0.00".
        let v = if v.abs() < 1e-6 * step { 0.0 } else { v };
        match (sci, v == 0.0) {
            (true, true) => "0".to_string(),
            (true, false) => format!("{:.*e}", (lg(v) - lg(step)).max(0.0) as usize, v),
            (false, _) => format!("{:.*}", (-lg(step)).max(0.0) as usize, v),
        }
    };
    ticks.iter().map(fmt).collect()
}

/// Inclusive pixel rectangle.
#[derive(Clone, Copy)]
struct Rect {
    l: i64,
    t: i64,
    r: i64,
    b: i64,
}

impl Rect {
    const fn new(l: i64, t: i64, r: i64, b: i64) -> Self {
        Rect { l, t, r, b }
    }
}

struct Canvas {
    w: i64,
    h: i64,
    px: Vec<u8>,
}

impl Canvas {
    fn new(w: u32, h: u32) -> Self {
        Canvas {
            w: w.into(),
            h: h.into(),
            px: vec![255; w as usize * h as usize * 3],
        }
    }

    fn fill(&mut self, r: Rect, c: [u8; 3]) {
        for y in r.t.max(0)..=r.b.min(self.h - 1) {
            for x in r.l.max(0)..=r.r.min(self.w - 1) {
                let i = (y * self.w + x) as usize * 3;
                self.px[i..i + 3].copy_from_slice(&c);
            }
        }
    }

    fn outline(&mut self, r: Rect, c: [u8; 3]) {
        let Rect { l, t, r, b } = r;
        for (x0, y0, x1, y1) in [(l, t, r, t), (l, b, r, b), (l, t, l, b), (r, t, r, b)] {
            self.fill(Rect::new(x0, y0, x1, y1), c);
        }
    }

    fn text(&mut self, x: i64, y: i64, s: &str, scale: i64, c: [u8; 3]) {
        for (i, ch) in s.chars().enumerate() {
            let gx = x + i as i64 * 6 * scale;
            let drop = if "gpqy".contains(ch) { 2 } else { 0 };
            for (row, bits) in (drop..).zip(glyph(ch)) {
                for col in 0..5i64 {
                    if bits >> (4 - col) & 1 == 1 {
                        let (px, py) = (gx + col * scale, y + row * scale);
                        self.fill(Rect::new(px, py, px + scale - 1, py + scale - 1), c);
                    }
                }
            }
        }
    }

    /// 2x2 square brush stamped along the clipped polyline; dashes follow arc length so the
    /// pattern stays even across many short segments.
    fn polyline(&mut self, pts: &[(f64, f64)], clip: Rect, c: [u8; 3], dashed: bool) {
        walk(pts, clip, |x, y, d| {
            if !dashed || d % (DASH + GAP) < DASH {
                let (ix, iy) = ((x - 0.5).round() as i64, (y - 0.5).round() as i64);
                let (l, t) = (ix.max(clip.l), iy.max(clip.t));
                let (r, b) = ((ix + 1).min(clip.r), (iy + 1).min(clip.b));
                self.fill(Rect::new(l, t, r, b), c);
            }
        });
    }
}

/// Visits the polyline in half-pixel steps inside `clip` as `f(x, y, arc_length)`. Clipping first
/// keeps the work bounded however far outside the window a point lies.
fn walk(pts: &[(f64, f64)], clip: Rect, mut f: impl FnMut(f64, f64, f64)) {
    let ok = |p: (f64, f64)| p.0.is_finite() && p.1.is_finite();
    if let [p] = pts {
        if ok(*p) && clip_segment(*p, *p, clip).is_some() {
            f(p.0, p.1, 0.0);
        }
    }
    let mut dist = 0.0;
    for s in pts.windows(2) {
        let (a, b) = (s[0], s[1]);
        if !(ok(a) && ok(b)) {
            continue;
        }
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = dx.hypot(dy);
        if let Some((t0, t1)) = clip_segment(a, b, clip) {
            let n = ((t1 - t0) * len * 2.0).ceil().clamp(1.0, 1e6) as usize;
            for i in 0..=n {
                let t = t0 + (t1 - t0) * i as f64 / n as f64;
                f(a.0 + dx * t, a.1 + dy * t, dist + len * t);
            }
        }
        dist += len;
    }
}

/// Liang-Barsky: parameter interval of segment `a`-`b` inside `r`.
fn clip_segment(a: (f64, f64), b: (f64, f64), r: Rect) -> Option<(f64, f64)> {
    let ((x, y), (dx, dy)) = (a, (b.0 - a.0, b.1 - a.1));
    let (l, t, r, b) = (r.l as f64, r.t as f64, r.r as f64, r.b as f64);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-dx, x - l), (dx, r - x), (-dy, y - t), (dy, b - y)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else if p < 0.0 {
            t0 = t0.max(q / p);
        } else {
            t1 = t1.min(q / p);
        }
    }
    (t0 <= t1).then_some((t0, t1))
}

/// 5x7 glyphs, 8 bytes each: the character, then its 7 rows as base-32 digits of 5 bits (MSB =
/// leftmost column). Packed because a bitmap table is unreadable either way. Unknown characters
/// fall back to the first, '?'. Descender letters (g p q y) start at x-height and are drawn two
/// rows lower, below the baseline.
const FONT: &str = concat!(
    "?eh124040ehjlphe14c4444e2eh1248v3v2421he426aiv225vgu11he668guhhe7v1248888ehhehhe",
    "9ehhf12c 0000000-000v000.00000cc+044v440(2488842)8422248/01248g0=00v0v00,0000c48",
    ":0cc0cc0_000000v%op248j3^4ah0000AehhhvhhBuhhuhhuCehgggheDsihhhisEvgguggvFvgguggg",
    "GehgnhhfHhhhvhhhIe44444eJ72222icKhikokihLggggggvMhrllhhhNhhpljhhOehhhhhePuhhuggg",
    "QehhhlidRuhhukihSfgge11uTv444444UhhhhhheVhhhhha4WhhhlllaXhha4ahhYhhha444Zv1248gv",
    "a00e1fhfbggmphhuc00egghed11djhhfe00ehvgef698s888gfhhhf1ehggmphhhi40c444ej20622ic",
    "kggikokilc44444em00qllhhn00mphhho00ehhhepuhhhuggqfhhhf11r00mpgggs00ege1ut88s8896",
    "u00hhhjdv00hhha4w00hhllax00ha4ahyhhhhf1ez00v248v",
);

fn glyph(ch: char) -> [u8; 7] {
    let mut glyphs = FONT.as_bytes().chunks_exact(8);
    let g = glyphs
        .find(|g| char::from(g[0]) == ch)
        .unwrap_or(&FONT.as_bytes()[..8]);
    std::array::from_fn(|i| char::from(g[i + 1]).to_digit(32).map_or(0, |d| d as u8))
}

fn text_width(s: &str, scale: i64) -> i64 {
    (s.chars().count() as i64 * 6 - 1).max(0) * scale
}

fn widest<S: AsRef<str>>(labels: impl IntoIterator<Item = S>) -> i64 {
    let widths = labels.into_iter().map(|s| text_width(s.as_ref(), SCALE));
    widths.max().unwrap_or(0)
}

/// PNG of 8-bit RGB. Stored deflate blocks trade file size (~2.5 MB at 1200x700) for having no
/// compression code at all; `rgb` must be `width * height * 3` bytes.
pub fn encode_png(width: u32, height: u32, rgb: &[u8]) -> Vec<u8> {
    let row = width as usize * 3;
    let n = row * height as usize;
    assert_eq!(rgb.len(), n, "rgb must be width*height*3 bytes");
    let mut raw = Vec::with_capacity(n + height as usize);
    for y in 0..height as usize {
        raw.push(0); // filter type None
        raw.extend_from_slice(&rgb[y * row..(y + 1) * row]);
    }
    let mut z = vec![0x78, 0x01];
    if raw.is_empty() {
        z.extend([1, 0, 0, 0xff, 0xff]);
    }
    let mut blocks = raw.chunks(65535).peekable();
    while let Some(b) = blocks.next() {
        z.push(u8::from(blocks.peek().is_none()));
        let n = b.len() as u16;
        z.extend(n.to_le_bytes());
        z.extend((!n).to_le_bytes());
        z.extend_from_slice(b);
    }
    z.extend(adler32(&raw).to_be_bytes());
    let mut ihdr = Vec::with_capacity(13);
    ihdr.extend(width.to_be_bytes());
    ihdr.extend(height.to_be_bytes());
    // Depth 8, colour type 2 (RGB), deflate, standard filters, no interlace.
    ihdr.extend([8, 2, 0, 0, 0]);
    let mut out = vec![0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];
    for (ty, data) in [(b"IHDR", &ihdr[..]), (b"IDAT", &z[..]), (b"IEND", &[][..])] {
        out.extend((data.len() as u32).to_be_bytes());
        out.extend_from_slice(ty);
        out.extend_from_slice(data);
        out.extend((crc32_update(crc32_update(!0, ty), data) ^ !0).to_be_bytes());
    }
    out
}

const CRC_TABLE: [u32; 256] = {
    let mut t = [0u32; 256];
    let mut n = 0;
    while n < 256 {
        let mut c = n as u32;
        let mut k = 0;
        while k < 8 {
            c = (c >> 1) ^ (0xEDB8_8320 & (c & 1).wrapping_neg());
            k += 1;
        }
        t[n] = c;
        n += 1;
    }
    t
};

/// Raw (pre/post-inverted by the caller) update so a chunk's type and data need not be joined.
fn crc32_update(mut c: u32, data: &[u8]) -> u32 {
    for &b in data {
        c = CRC_TABLE[((c ^ u32::from(b)) & 0xff) as usize] ^ (c >> 8);
    }
    c
}

/// Sums are reduced every 5552 bytes, the longest run that cannot overflow u32.
fn adler32(data: &[u8]) -> u32 {
    let (mut a, mut b) = (1u32, 0u32);
    for chunk in data.chunks(5552) {
        for &x in chunk {
            a += u32::from(x);
            b += a;
        }
        (a, b) = (a % 65521, b % 65521);
    }
    (b << 16) | a
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Plot {
        let mut p = Plot::new("Tip displacement uy", "time (s)", "uy (m)");
        let curve = |label: &str, rgb, dashed, f: &dyn Fn(f64) -> f64| {
            let points = (0..=400).map(|i| f64::from(i) * 0.005).map(|t| (t, f(t)));
            let (label, points) = (label.to_string(), points.collect());
            Series {
                label,
                rgb,
                points,
                dashed,
            }
        };
        let sph = curve("SPH", [31, 119, 180], false, &|t| -0.03 * (6.0 * t).sin());
        let r = curve("reference", [255, 127, 14], true, &|t| {
            -0.025 * (6.0 * t).sin() * (-0.3 * t).exp()
        });
        p.series = vec![sph, r];
        p
    }

    /// Inflates a zlib stream of stored blocks only, checking NLEN and Adler-32 on the way.
    fn inflate_stored(z: &[u8]) -> Vec<u8> {
        assert_eq!((u16::from(z[0]) << 8 | u16::from(z[1])) % 31, 0);
        let (mut i, mut out) = (2, Vec::new());
        loop {
            let hdr = z[i];
            let len = u16::from_le_bytes([z[i + 1], z[i + 2]]);
            let nlen = u16::from_le_bytes([z[i + 3], z[i + 4]]);
            assert_eq!(hdr & 6, 0, "not a stored block");
            assert_eq!(len, !nlen);
            out.extend_from_slice(&z[i + 5..i + 5 + len as usize]);
            i += 5 + len as usize;
            if hdr & 1 == 1 {
                break;
            }
        }
        assert_eq!(z[i..].to_vec(), adler32(&out).to_be_bytes());
        out
    }

    #[test]
    fn checksums_match_known_values() {
        assert_eq!(crc32_update(!0, b"IEND") ^ !0, 0xAE42_6082);
        assert_eq!(adler32(b"Wikipedia"), 0x11E6_0398);
    }

    #[test]
    fn png_structure_is_valid() {
        let p = sample();
        let rgb = p.render();
        let png = encode_png(p.width, p.height, &rgb);
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        let (mut i, mut idat, mut types) = (8, Vec::new(), Vec::new());
        while i < png.len() {
            let len = u32::from_be_bytes(png[i..i + 4].try_into().unwrap()) as usize;
            let body = &png[i + 4..i + 8 + len];
            let crc = u32::from_be_bytes(png[i + 8 + len..i + 12 + len].try_into().unwrap());
            assert_eq!(crc32_update(!0, body) ^ !0, crc, "chunk CRC");
            if &body[..4] == b"IDAT" {
                idat.extend_from_slice(&body[4..]);
            }
            types.push(String::from_utf8(body[..4].to_vec()).unwrap());
            i += 12 + len;
        }
        assert_eq!(types, ["IHDR", "IDAT", "IEND"]);
        let raw = inflate_stored(&idat);
        let (w, h) = (p.width as usize, p.height as usize);
        assert_eq!(raw.len(), h * (1 + 3 * w));
        for (y, row) in raw.chunks(1 + 3 * w).enumerate() {
            assert_eq!(row[0], 0);
            assert_eq!(&row[1..], &rgb[y * 3 * w..(y + 1) * 3 * w]);
        }
    }

    #[test]
    fn series_colour_is_drawn() {
        let rgb = sample().render();
        for c in [[31, 119, 180], [255, 127, 14]] {
            assert!(rgb.chunks(3).filter(|px| *px == c).count() > 500);
        }
    }

    #[test]
    fn nice_ticks_use_round_steps() {
        let (step, ticks) = nice_ticks(0.0, 0.35, 6);
        assert!((step - 0.05).abs() < 1e-12 || (step - 0.1).abs() < 1e-12);
        assert!(ticks[0] <= 0.0 && *ticks.last().unwrap() >= 0.35);
        for v in ticks {
            assert!((v / 0.05 - (v / 0.05).round()).abs() < 1e-9, "{v}");
        }
        assert_eq!(tick_labels(&[-1e-18, 0.1 * 3.0], 0.05), ["0.00", "0.30"]);
        let sci = tick_labels(&[0.0, 2e-5, 1.2e-4], 1e-5);
        assert_eq!(sci, ["0", "2e-5", "1.2e-4"]);
        assert_eq!(tick_labels(&[5e4, 1e5], 5e4), ["5e4", "1.0e5"]);
    }

    #[test]
    fn degenerate_inputs_do_not_panic() {
        let mut p = Plot::new("", "", "");
        p.render();
        let points = vec![(1.0, 2.0), (f64::NAN, 1.0)];
        let (label, rgb, dashed) = ("x".to_string(), [0, 0, 0], true);
        p.series.push(Series {
            label,
            rgb,
            points,
            dashed,
        });
        p.render();
        for (w, h) in [(0, 0), (1, 1), (40, 30)] {
            (p.width, p.height) = (w, h);
            assert!(encode_png(w, h, &p.render()).len() > 40);
        }
    }

    #[test]
    fn write_png_replaces_atomically() {
        let path = std::env::temp_dir().join("plot_sample.png");
        std::fs::write(&path, b"stale").unwrap();
        sample().write_png(&path).unwrap();
        assert_eq!(&std::fs::read(&path).unwrap()[..4], b"\x89PNG");
        assert!(!path.with_file_name("plot_sample.png.tmp").exists());
        // A target that cannot be replaced (a non-empty directory) fails without leftovers.
        let dir = std::env::temp_dir().join(format!("plot_dir_{}.png", std::process::id()));
        std::fs::create_dir_all(dir.join("keep")).unwrap();
        assert!(sample().write_png(&dir).is_err());
        assert!(dir.join("keep").is_dir());
        assert!(!dir
            .with_file_name(format!("plot_dir_{}.png.tmp", std::process::id()))
            .exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
