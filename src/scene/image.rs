//! `image_map`: an image file decoded to linear colour as POV-Ray 3.7 decodes each format, and
//! looked up by POV-Ray's map types and interpolations (measured against POV-Ray point by point;
//! docs/language.md has the table).

use std::path::Path;
use std::sync::Arc;

use glam::DVec3;

use super::colour::{Rgbft, srgb_decode};

/// The file formats `image_map` names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    Png,
    Jpeg,
    Tga,
    Ppm,
    Exr,
}

impl ImageFormat {
    pub fn from_keyword(k: &str) -> Option<ImageFormat> {
        Some(match k {
            "png" => ImageFormat::Png,
            "jpeg" => ImageFormat::Jpeg,
            "tga" => ImageFormat::Tga,
            "ppm" => ImageFormat::Ppm,
            "exr" => ImageFormat::Exr,
            _ => return None,
        })
    }

    fn image_format(self) -> image::ImageFormat {
        match self {
            ImageFormat::Png => image::ImageFormat::Png,
            ImageFormat::Jpeg => image::ImageFormat::Jpeg,
            ImageFormat::Tga => image::ImageFormat::Tga,
            ImageFormat::Ppm => image::ImageFormat::Pnm,
            ImageFormat::Exr => image::ImageFormat::OpenExr,
        }
    }
}

/// How a file's values become linear light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Decode {
    Srgb,
    /// `c^e`.
    Power(f64),
    Linear,
}

impl Decode {
    pub(crate) fn apply(self, c: f64) -> f64 {
        match self {
            Decode::Srgb => srgb_decode(c),
            Decode::Power(e) => c.max(0.0).powf(e),
            Decode::Linear => c,
        }
    }
}

/// A decoded image: linear rgb and transmit (1 − alpha) per texel, rows from the bottom.
#[derive(Debug)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    /// Whether any texel lets light through.
    pub has_transparency: bool,
    texels: Vec<[f32; 4]>,
    /// A palette image's colour indices, in the texels' order: what `bump_map`,
    /// `image_pattern` and `material_map` read from it unless told to read the colours.
    indices: Option<Vec<u8>>,
}

/// What went wrong reading an image.
#[derive(Debug)]
pub struct ImageError(pub String);

/// The most texels an image map may have (a 16k × 16k image).
pub const MAX_TEXELS: u64 = 1 << 28;

impl Image {
    /// Reads `path` as `format`. `gamma` is the scene's `gamma` override for this map; the
    /// scene's assumed gamma and language version change the decoding as they do POV-Ray's.
    pub fn load(
        path: &Path,
        format: ImageFormat,
        gamma: Option<Decode>,
        assumed_gamma: f64,
        legacy: bool,
    ) -> Result<Image, ImageError> {
        let bytes = std::fs::read(path).map_err(|e| ImageError(e.to_string()))?;
        // The PNG chunks that say how the file is encoded.
        let mut file_decode = match format {
            ImageFormat::Png => png_decode(&bytes)?,
            ImageFormat::Jpeg | ImageFormat::Tga => Decode::Srgb,
            ImageFormat::Ppm | ImageFormat::Exr => Decode::Linear,
        };
        // Before 3.7, files without a gamma of their own were taken as they are.
        if legacy && file_decode == Decode::Srgb && format != ImageFormat::Png {
            file_decode = Decode::Linear;
        }
        let decode = gamma.unwrap_or(file_decode);
        let reader =
            image::ImageReader::with_format(std::io::Cursor::new(&bytes), format.image_format());
        let img = reader.decode().map_err(|e| ImageError(e.to_string()))?;
        let (w, h) = (img.width(), img.height());
        if w == 0 || h == 0 {
            return Err(ImageError("the image is empty".into()));
        }
        if w as u64 * h as u64 > MAX_TEXELS {
            return Err(ImageError(format!(
                "{w}×{h} is more than Prism's {MAX_TEXELS} texels"
            )));
        }
        let has_alpha = img.color().has_alpha();
        // POV-Ray keeps an 8-bit grey PNG at 8 bits after decoding.
        let grey8 = format == ImageFormat::Png && img.color() == image::ColorType::L8;
        let out_exp = if (assumed_gamma - 1.0).abs() > 1e-9 {
            Some(1.0 / assumed_gamma)
        } else {
            None
        };
        let channel = |c: f64| {
            let mut v = decode.apply(c);
            if grey8 {
                v = (v * 255.0).floor() / 255.0;
            }
            if let Some(e) = out_exp {
                v = v.max(0.0).powf(e);
            }
            v as f32
        };
        let mut texels = Vec::with_capacity((w * h) as usize);
        if format == ImageFormat::Exr {
            let rgba = img.to_rgba32f();
            for y in (0..h).rev() {
                for x in 0..w {
                    let p = rgba.get_pixel(x, y).0;
                    let t = if has_alpha { 1.0 - p[3] } else { 0.0 };
                    texels.push([
                        channel(p[0] as f64),
                        channel(p[1] as f64),
                        channel(p[2] as f64),
                        t,
                    ]);
                }
            }
        } else {
            // 8 or 16 bits per channel; build a table for 8-bit files.
            let sixteen = matches!(
                img.color(),
                image::ColorType::L16
                    | image::ColorType::La16
                    | image::ColorType::Rgb16
                    | image::ColorType::Rgba16
            );
            if sixteen {
                let rgba = img.to_rgba16();
                for y in (0..h).rev() {
                    for x in 0..w {
                        let p = rgba.get_pixel(x, y).0;
                        let n = |v: u16| v as f64 / 65535.0;
                        let t = if has_alpha { 1.0 - n(p[3]) as f32 } else { 0.0 };
                        texels.push([channel(n(p[0])), channel(n(p[1])), channel(n(p[2])), t]);
                    }
                }
            } else {
                let table: Vec<f32> = (0..256).map(|v| channel(v as f64 / 255.0)).collect();
                let rgba = img.to_rgba8();
                for y in (0..h).rev() {
                    for x in 0..w {
                        let p = rgba.get_pixel(x, y).0;
                        let t = if has_alpha {
                            1.0 - p[3] as f32 / 255.0
                        } else {
                            0.0
                        };
                        texels.push([
                            table[p[0] as usize],
                            table[p[1] as usize],
                            table[p[2] as usize],
                            t,
                        ]);
                    }
                }
            }
        }
        let has_transparency = texels.iter().any(|t| t[3] != 0.0);
        let indices = match format {
            ImageFormat::Png => png_indices(&bytes, w, h)?,
            _ => None,
        };
        Ok(Image {
            width: w,
            height: h,
            has_transparency,
            texels,
            indices,
        })
    }

    /// Whether the image is a palette image (its texels have indices).
    pub fn is_indexed(&self) -> bool {
        self.indices.is_some()
    }

    /// A texel by column and row from the bottom.
    fn at(&self, col: i64, row: i64) -> [f32; 4] {
        self.texels[row as usize * self.width as usize + col as usize]
    }

    /// A texel's palette index (0 for an image without a palette).
    fn index_at(&self, col: i64, row: i64) -> f64 {
        self.indices.as_ref().map_or(0.0, |ix| {
            f64::from(ix[row as usize * self.width as usize + col as usize])
        })
    }
}

/// A palette PNG's indices, rows from the bottom; None for a PNG of another colour type.
fn png_indices(bytes: &[u8], w: u32, h: u32) -> Result<Option<Vec<u8>>, ImageError> {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::IDENTITY);
    let mut reader = decoder.read_info().map_err(|e| ImageError(e.to_string()))?;
    let info = reader.info();
    if info.color_type != png::ColorType::Indexed || (info.width, info.height) != (w, h) {
        return Ok(None);
    }
    let bits = info.bit_depth as usize;
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| ImageError("the image is too large".into()))?;
    let mut buf = vec![0; size];
    let frame = reader
        .next_frame(&mut buf)
        .map_err(|e| ImageError(e.to_string()))?;
    let (w, h) = (w as usize, h as usize);
    let mut out = Vec::with_capacity(w * h);
    let per_byte = 8 / bits;
    let mask = ((1u16 << bits) - 1) as u8;
    for row in (0..h).rev() {
        let line = &buf[row * frame.line_size..(row + 1) * frame.line_size];
        for col in 0..w {
            let byte = line[col / per_byte];
            let shift = 8 - bits * (col % per_byte + 1);
            out.push((byte >> shift) & mask);
        }
    }
    Ok(Some(out))
}

/// POV-Ray's reading of a PNG's gAMA and sRGB chunks: sRGB wins, a gamma g decodes as c^(1/g),
/// no chunk is sRGB.
fn png_decode(bytes: &[u8]) -> Result<Decode, ImageError> {
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let reader = decoder.read_info().map_err(|e| ImageError(e.to_string()))?;
    let info = reader.info();
    Ok(if info.srgb.is_some() {
        Decode::Srgb
    } else if let Some(g) = info.gama_chunk {
        let g = g.into_value() as f64;
        if g > 0.0 {
            Decode::Power(1.0 / g)
        } else {
            Decode::Srgb
        }
    } else {
        Decode::Srgb
    })
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapType {
    Planar,
    Spherical,
    Cylindrical,
    Toroidal,
}

impl MapType {
    pub fn from_number(n: f64) -> Option<MapType> {
        Some(match n as i64 {
            0 => MapType::Planar,
            1 => MapType::Spherical,
            2 => MapType::Cylindrical,
            5 => MapType::Toroidal,
            _ => return None,
        })
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    Nearest,
    Bilinear,
    /// POV-Ray's "normalized distance": the four nearest texels weighted by 1/d².
    NormalizedDistance,
}

#[derive(Clone, Debug)]
pub struct ImageMap {
    pub image: Arc<Image>,
    pub map_type: MapType,
    pub interpolation: Interpolation,
    pub once: bool,
    pub filter_all: f64,
    pub transmit_all: f64,
}

impl PartialEq for ImageMap {
    fn eq(&self, o: &ImageMap) -> bool {
        Arc::ptr_eq(&self.image, &o.image)
            && self.map_type == o.map_type
            && self.interpolation == o.interpolation
            && self.once == o.once
            && self.filter_all == o.filter_all
            && self.transmit_all == o.transmit_all
    }
}

/// What `once` gives outside the image: fully transparent white.
const OUTSIDE: Rgbft = Rgbft {
    rgb: DVec3::ONE,
    filter: 0.0,
    transmit: 1.0,
};

impl ImageMap {
    /// The image's (u, v) at pattern point `p`, or `None` where the map has no value.
    pub fn uv(&self, p: DVec3) -> Option<(f64, f64)> {
        let around = |p: DVec3| (p.z.atan2(p.x) / std::f64::consts::TAU).rem_euclid(1.0);
        match self.map_type {
            MapType::Planar => Some((p.x, p.y)),
            MapType::Spherical => {
                let len = p.length();
                if len == 0.0 {
                    return None;
                }
                Some((
                    around(p),
                    0.5 + (p.y / len).clamp(-1.0, 1.0).asin() / std::f64::consts::PI,
                ))
            }
            MapType::Cylindrical => {
                if p.x == 0.0 && p.z == 0.0 {
                    return None;
                }
                Some((around(p), p.y))
            }
            MapType::Toroidal => {
                let r = (p.x * p.x + p.z * p.z).sqrt();
                if r == 0.0 {
                    return None;
                }
                let v = (p.y.atan2(r - 1.0) / std::f64::consts::TAU + 0.5).rem_euclid(1.0);
                Some((around(p), v))
            }
        }
    }

    pub fn colour(&self, p: DVec3) -> Rgbft {
        match self.on_image(p) {
            Some((u, v)) => self.finish(self.sample(u, v).0),
            None => OUTSIDE,
        }
    }

    /// The image's (u, v) at pattern point `p`, where the map covers it (with `once`, only the
    /// unit square).
    pub fn on_image(&self, p: DVec3) -> Option<(f64, f64)> {
        let (u, v) = self.uv(p)?;
        if !(u.is_finite() && v.is_finite()) {
            return None;
        }
        if self.once && !((0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v)) {
            return None;
        }
        Some((u, v))
    }

    /// The texel (rgb and transmit) and the palette index at image coordinates (u, v), by the
    /// map's interpolation; u and v wrap. The index is interpolated as the colour is and then
    /// truncated, as POV-Ray does.
    pub fn sample(&self, u: f64, v: f64) -> ([f64; 4], f64) {
        let (fu, fv) = (u - u.floor(), v - v.floor());
        let img = &*self.image;
        let (w, h) = (img.width as i64, img.height as i64);
        match self.interpolation {
            Interpolation::Nearest => {
                let c = ((fu * w as f64) as i64).clamp(0, w - 1);
                let r = ((fv * h as f64) as i64).clamp(0, h - 1);
                (img.at(c, r).map(f64::from), img.index_at(c, r))
            }
            interp => {
                let x = fu * w as f64 - 0.5;
                let y = fv * h as f64 - 0.5;
                let (x0, y0) = (x.floor(), y.floor());
                let (a, b) = (x - x0, y - y0);
                let (x0, y0) = (x0 as i64, y0 as i64);
                let idx = |i: i64, n: i64| {
                    if self.once {
                        i.clamp(0, n - 1)
                    } else {
                        i.rem_euclid(n)
                    }
                };
                let corners = [(0, 0), (1, 0), (0, 1), (1, 1)];
                let at = |(dx, dy): (i64, i64)| (idx(x0 + dx, w), idx(y0 + dy, h));
                let weights: [f64; 4] = match interp {
                    Interpolation::Bilinear => {
                        [(1.0 - a) * (1.0 - b), a * (1.0 - b), (1.0 - a) * b, a * b]
                    }
                    _ => {
                        let d2 = |(dx, dy): (i64, i64)| {
                            (a - dx as f64).powi(2) + (b - dy as f64).powi(2)
                        };
                        if let Some(&k) = corners.iter().find(|&&k| d2(k) == 0.0) {
                            let (c, r) = at(k);
                            return (img.at(c, r).map(f64::from), img.index_at(c, r));
                        }
                        let w = corners.map(|k| 1.0 / d2(k));
                        let s: f64 = w.iter().sum();
                        w.map(|x| x / s)
                    }
                };
                let mut acc = [0.0f64; 4];
                let mut index = 0.0;
                for (k, wt) in corners.iter().zip(weights) {
                    let (c, r) = at(*k);
                    let t = img.at(c, r);
                    for ch in 0..4 {
                        acc[ch] += wt * t[ch] as f64;
                    }
                    index += wt * img.index_at(c, r);
                }
                (acc, index.trunc())
            }
        }
    }

    fn finish(&self, t: [f64; 4]) -> Rgbft {
        Rgbft {
            rgb: DVec3::new(t[0], t[1], t[2]),
            filter: self.filter_all,
            transmit: t[3] + self.transmit_all,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 4 x 2 image whose texel (col, row-from-bottom) has red = col/4 and green = row/2.
    fn map(interpolation: Interpolation, once: bool) -> ImageMap {
        let mut texels = Vec::new();
        for r in 0..2 {
            for c in 0..4 {
                texels.push([c as f32 / 4.0, r as f32 / 2.0, 0.0, 0.0]);
            }
        }
        ImageMap {
            image: Arc::new(Image {
                width: 4,
                height: 2,
                has_transparency: false,
                texels,
                indices: None,
            }),
            map_type: MapType::Planar,
            interpolation,
            once,
            filter_all: 0.0,
            transmit_all: 0.0,
        }
    }

    fn rg(m: &ImageMap, x: f64, y: f64) -> (f64, f64) {
        let c = m.colour(DVec3::new(x, y, 5.0));
        (c.rgb.x, c.rgb.y)
    }

    #[test]
    fn planar_maps_the_unit_square_with_v_up_and_repeats() {
        let m = map(Interpolation::Nearest, false);
        assert_eq!(rg(&m, 0.1, 0.1), (0.0, 0.0));
        assert_eq!(rg(&m, 0.25, 0.1), (0.25, 0.0)); // a cell owns its lower edge
        assert_eq!(rg(&m, 0.9, 0.9), (0.75, 0.5));
        assert_eq!(rg(&m, 1.0, 1.0), (0.0, 0.0)); // wraps
        assert_eq!(rg(&m, -0.1, -0.1), (0.75, 0.5)); // negatives wrap too
        assert_eq!(rg(&m, -0.25, 0.1), (0.75, 0.0));
    }

    #[test]
    fn once_is_transparent_outside_the_square_ends_included_inside() {
        let m = map(Interpolation::Nearest, true);
        assert_eq!(m.colour(DVec3::new(1.0, 1.0, 0.0)).transmit, 0.0);
        let out = m.colour(DVec3::new(1.000001, 0.5, 0.0));
        assert_eq!((out.rgb, out.transmit), (DVec3::ONE, 1.0));
        assert_eq!(m.colour(DVec3::new(-1e-12, 0.5, 0.0)).transmit, 1.0);
    }

    #[test]
    fn bilinear_blends_texel_centres_and_wraps() {
        let m = map(Interpolation::Bilinear, false);
        // At a texel centre: that texel.
        let (r, g) = rg(&m, 0.125, 0.25);
        assert!(r.abs() < 1e-12 && g.abs() < 1e-12);
        // Halfway between columns 0 and 1.
        let (r, _) = rg(&m, 0.25, 0.25);
        assert!((r - 0.125).abs() < 1e-12);
        // u = 0: the mean of the last and the first column.
        let (r, _) = rg(&m, 0.0, 0.25);
        assert!((r - 0.375).abs() < 1e-12);
        // With once, edges clamp instead.
        let m = map(Interpolation::Bilinear, true);
        let (r, _) = rg(&m, 0.0, 0.25);
        assert!(r.abs() < 1e-12);
    }

    #[test]
    fn normalized_distance_weights_by_inverse_square_distance() {
        let m = map(Interpolation::NormalizedDistance, false);
        // A quarter of the way from texel (0,0) toward (1,0), on the row centre: a = 0.25, b = 0.
        let (r, _) = rg(&m, 0.125 + 0.0625, 0.25);
        // Squared distances from (a, b) to the four texels: 0.0625, 0.5625, 1.0625, 1.5625,
        // whose reds are 0, 0.25, 0, 0.25.
        let w = [1.0 / 0.0625, 1.0 / 0.5625, 1.0 / 1.0625, 1.0 / 1.5625];
        let want = (w[1] * 0.25 + w[3] * 0.25) / w.iter().sum::<f64>();
        assert!((r - want).abs() < 1e-9, "{r} {want}");
        // Exactly on a texel centre: that texel.
        let (r, _) = rg(&m, 0.375, 0.25);
        assert!((r - 0.25).abs() < 1e-12);
    }

    #[test]
    fn spherical_cylindrical_and_toroidal_uv() {
        let m = |t| ImageMap {
            map_type: t,
            ..map(Interpolation::Nearest, false)
        };
        let s = m(MapType::Spherical);
        let (u, v) = s.uv(DVec3::new(0.0, 0.0, 2.0)).unwrap();
        assert!((u - 0.25).abs() < 1e-12 && (v - 0.5).abs() < 1e-12);
        let (u, v) = s.uv(DVec3::new(-1.0, 1.0, 0.0)).unwrap();
        assert!((u - 0.5).abs() < 1e-12 && (v - 0.75).abs() < 1e-12);
        assert_eq!(s.uv(DVec3::ZERO), None);
        let c = m(MapType::Cylindrical);
        let (u, v) = c.uv(DVec3::new(0.0, 1.3, -1.0)).unwrap();
        assert!((u - 0.75).abs() < 1e-12 && (v - 1.3).abs() < 1e-12);
        let t = m(MapType::Toroidal);
        // Outer equator 0.5, top of the tube 0.75, inner equator 0.
        let (_, v) = t.uv(DVec3::new(1.5, 0.0, 0.0)).unwrap();
        assert!((v - 0.5).abs() < 1e-12);
        let (_, v) = t.uv(DVec3::new(1.0, 0.3, 0.0)).unwrap();
        assert!((v - 0.75).abs() < 1e-12);
        let (_, v) = t.uv(DVec3::new(0.6, 0.0, 0.0)).unwrap();
        assert!(v.abs() < 1e-12 || (v - 1.0).abs() < 1e-12);
    }

    #[test]
    fn transmit_all_adds_to_alpha_and_filter_all_sets_filter() {
        let mut m = map(Interpolation::Nearest, false);
        m.transmit_all = 0.3;
        m.filter_all = 0.6;
        let c = m.colour(DVec3::new(0.1, 0.1, 0.0));
        assert_eq!((c.filter, c.transmit), (0.6, 0.3));
    }
}
