//! An image file read as a height field's heights, as POV-Ray 3.7 reads each kind (measured
//! with its `trace()` on small images of every kind): integers 0 to 65535, with no gamma unless
//! the scene gives one.
//!
//! | the file | the height |
//! |---|---|
//! | a palette (PNG, GIF) | 256 × the index; the colours do not count |
//! | POT (a GIF twice as wide) | 256 × the left half's index + the right half's |
//! | 8-bit colour (PNG, TGA, PPM, JPEG) | 256 × red + green |
//! | 16-bit colour | 65535 × grey, by POV-Ray's weights 0.297, 0.589, 0.114 |
//! | 16-bit grey (PNG, PGM) | the value |
//! | 8-bit grey | 257 × the value (a grey PNG through POV-Ray's single-precision grey, which is one step low for some values) |

use std::path::Path;

use super::image::{Decode, ImageError, MAX_TEXELS};

/// The file kinds a height field reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HeightFormat {
    Png,
    Gif,
    Pot,
    Tga,
    Ppm,
    Pgm,
    Jpeg,
}

impl HeightFormat {
    pub fn from_keyword(k: &str) -> Option<HeightFormat> {
        Some(match k {
            "png" => HeightFormat::Png,
            "gif" => HeightFormat::Gif,
            "pot" => HeightFormat::Pot,
            "tga" => HeightFormat::Tga,
            "ppm" => HeightFormat::Ppm,
            "pgm" => HeightFormat::Pgm,
            "jpeg" => HeightFormat::Jpeg,
            _ => return None,
        })
    }

    /// The kind a file name's extension says, as POV-Ray takes it when the scene names none
    /// (a POT file must be named: its extension is not enough).
    pub fn from_extension(name: &str) -> Option<HeightFormat> {
        let ext = Path::new(name).extension()?.to_str()?.to_ascii_lowercase();
        Some(match ext.as_str() {
            "png" => HeightFormat::Png,
            "gif" => HeightFormat::Gif,
            "tga" => HeightFormat::Tga,
            "ppm" | "pnm" => HeightFormat::Ppm,
            "pgm" => HeightFormat::Pgm,
            "jpg" | "jpeg" => HeightFormat::Jpeg,
            _ => return None,
        })
    }
}

/// Heights on a grid of `width` × `height` points, rows from the image's bottom up.
#[derive(Clone, Debug, PartialEq)]
pub struct Heights {
    pub width: usize,
    pub height: usize,
    pub values: Vec<u16>,
}

impl Heights {
    /// Samples in file order (rows from the top), each already a height.
    fn from_top_rows(width: usize, height: usize, top_down: Vec<u16>) -> Heights {
        let mut values = Vec::with_capacity(top_down.len());
        for row in top_down.chunks(width).rev() {
            values.extend_from_slice(row);
        }
        Heights {
            width,
            height,
            values,
        }
    }
}

fn err(e: impl std::fmt::Display) -> ImageError {
    ImageError(e.to_string())
}

fn check_size(w: usize, h: usize) -> Result<(), ImageError> {
    if w == 0 || h == 0 {
        return Err(ImageError("the image is empty".into()));
    }
    if w as u64 * h as u64 > MAX_TEXELS {
        return Err(ImageError(format!(
            "{w}×{h} is more than Prism's {MAX_TEXELS} texels"
        )));
    }
    Ok(())
}

/// 8-bit red and green as one 16-bit height.
fn red_green(r: u8, g: u8) -> u16 {
    (u16::from(r) << 8) | u16::from(g)
}

/// A 16-bit colour's height: its grey by POV-Ray's weights, each channel read in single
/// precision.
pub(crate) fn grey16(r: u16, g: u16, b: u16) -> u16 {
    let n = |v: u16| f64::from(v as f32 / 65535.0f32);
    (65535.0 * (0.297 * n(r) + 0.589 * n(g) + 0.114 * n(b))) as u16
}

/// An 8-bit (or fewer) grey PNG's height: its grey through POV-Ray's single-precision weights,
/// which for 84 of the 256 values comes out one below, times 257.
fn grey_png(v: u16, bits: u8) -> u16 {
    let g = f32::from(v) / ((1u32 << bits) - 1) as f32;
    let b = (255.0f32 * ((g * 0.297f32 + g * 0.589f32) + g * 0.114f32)) as u16;
    257 * b.min(255)
}

/// Reads `path` as heights. `gamma`, when the scene gives one, decodes the values first.
pub fn load(
    path: &Path,
    format: HeightFormat,
    gamma: Option<Decode>,
) -> Result<Heights, ImageError> {
    let bytes = std::fs::read(path).map_err(err)?;
    let heights = match format {
        HeightFormat::Png => png_heights(&bytes, gamma)?,
        HeightFormat::Gif => gif_heights(&bytes, false)?,
        HeightFormat::Pot => gif_heights(&bytes, true)?,
        HeightFormat::Tga | HeightFormat::Ppm | HeightFormat::Pgm | HeightFormat::Jpeg => {
            other_heights(&bytes, format, gamma)?
        }
    };
    Ok(heights)
}

/// A height read through a gamma the scene gave: the value decoded, to the same resolution.
fn decoded(v: u16, max: u16, gamma: Option<Decode>) -> u16 {
    match gamma {
        None => v,
        Some(d) => {
            let x = d.apply(f64::from(v) / f64::from(max));
            (x.clamp(0.0, 1.0) * f64::from(max)) as u16
        }
    }
}

fn png_heights(bytes: &[u8], gamma: Option<Decode>) -> Result<Heights, ImageError> {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::IDENTITY);
    let mut reader = decoder.read_info().map_err(err)?;
    let info = reader.info();
    let (w, h) = (info.width as usize, info.height as usize);
    check_size(w, h)?;
    let (colour, bits) = (info.color_type, info.bit_depth as u8);
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| ImageError("the image is too large".into()))?;
    let mut buf = vec![0; size];
    let frame = reader.next_frame(&mut buf).map_err(err)?;
    let line = frame.line_size;
    // The n-th sample of a row, of `bits` bits.
    let sample = |row: &[u8], n: usize| -> u16 {
        match bits {
            16 => u16::from_be_bytes([row[2 * n], row[2 * n + 1]]),
            8 => u16::from(row[n]),
            _ => {
                let per = 8 / bits as usize;
                let shift = 8 - bits as usize * (n % per + 1);
                u16::from((row[n / per] >> shift) & ((1u16 << bits) - 1) as u8)
            }
        }
    };
    let channels = match colour {
        png::ColorType::Grayscale | png::ColorType::Indexed => 1,
        png::ColorType::GrayscaleAlpha => 2,
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
    };
    let mut top_down = Vec::with_capacity(w * h);
    for r in 0..h {
        let row = &buf[r * line..(r + 1) * line];
        for c in 0..w {
            let s = |k: usize| sample(row, c * channels + k);
            top_down.push(match (colour, bits) {
                (png::ColorType::Indexed, _) => s(0) << 8,
                (png::ColorType::Grayscale, 16) | (png::ColorType::GrayscaleAlpha, 16) => {
                    decoded(s(0), 65535, gamma)
                }
                (png::ColorType::Grayscale, _) => {
                    let max = (1u16 << bits) - 1;
                    grey_png(decoded(s(0), max, gamma), bits)
                }
                (png::ColorType::GrayscaleAlpha, _) => 257 * decoded(s(0), 255, gamma),
                (_, 16) => grey16(
                    decoded(s(0), 65535, gamma),
                    decoded(s(1), 65535, gamma),
                    decoded(s(2), 65535, gamma),
                ),
                _ => red_green(
                    decoded(s(0), 255, gamma) as u8,
                    decoded(s(1), 255, gamma) as u8,
                ),
            });
        }
    }
    Ok(Heights::from_top_rows(w, h, top_down))
}

/// A GIF's palette indices as heights; for POT, the halves of the image as the high and low
/// bytes of one height.
fn gif_heights(bytes: &[u8], pot: bool) -> Result<Heights, ImageError> {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::Indexed);
    let mut decoder = options
        .read_info(std::io::Cursor::new(bytes))
        .map_err(err)?;
    let (sw, sh) = (decoder.width() as usize, decoder.height() as usize);
    check_size(sw, sh)?;
    let info = decoder
        .next_frame_info()
        .map_err(err)?
        .ok_or_else(|| ImageError("the GIF has no image".into()))?;
    let (fl, ft, fw, fh, interlaced) = (
        info.left as usize,
        info.top as usize,
        info.width as usize,
        info.height as usize,
        info.interlaced,
    );
    let mut buffer = vec![0u8; decoder.buffer_size()];
    decoder.read_into_buffer(&mut buffer).map_err(err)?;
    // The first image, placed on the screen; what it leaves uncovered is index 0.
    let mut index = vec![0u8; sw * sh];
    // POV-Ray takes an interlaced GIF's rows in the order they are stored, not deinterlaced
    // (measured: its field of an interlaced file is the picture's rows shuffled by pass).
    let stored: Vec<usize> = if interlaced {
        [(0, 8), (4, 8), (2, 4), (1, 2)]
            .into_iter()
            .flat_map(|(start, step)| (start..fh).step_by(step))
            .collect()
    } else {
        (0..fh).collect()
    };
    // Where each row of the picture lands.
    let mut place = vec![0; fh];
    for (p, &r) in stored.iter().enumerate() {
        place[r] = p;
    }
    for (k, &ix) in buffer.iter().enumerate() {
        let (x, row) = (fl + k % fw.max(1), k / fw.max(1));
        let y = ft + place[row.min(fh - 1)];
        if x < sw && y < sh {
            index[y * sw + x] = ix;
        }
    }
    if !pot {
        let top_down = index.iter().map(|&i| u16::from(i) << 8).collect();
        return Ok(Heights::from_top_rows(sw, sh, top_down));
    }
    if sw % 2 != 0 {
        return Err(ImageError(format!(
            "a POT file is two halves side by side, so of even width, found {sw}"
        )));
    }
    let w = sw / 2;
    let mut top_down = Vec::with_capacity(w * sh);
    for row in index.chunks(sw) {
        for c in 0..w {
            top_down.push(red_green(row[c], row[c + w]));
        }
    }
    Ok(Heights::from_top_rows(w, sh, top_down))
}

/// TGA, PPM, PGM and JPEG, through the image decoder.
fn other_heights(
    bytes: &[u8],
    format: HeightFormat,
    gamma: Option<Decode>,
) -> Result<Heights, ImageError> {
    if format == HeightFormat::Tga && matches!(bytes.get(2), Some(1 | 9)) {
        // Its indices would be the heights, and the decoder gives only colours.
        return Err(ImageError(
            "a colour-mapped TGA as a height field is not supported; save it as a palette PNG"
                .into(),
        ));
    }
    let kind = match format {
        HeightFormat::Tga => image::ImageFormat::Tga,
        HeightFormat::Jpeg => image::ImageFormat::Jpeg,
        _ => image::ImageFormat::Pnm,
    };
    let img = image::ImageReader::with_format(std::io::Cursor::new(bytes), kind)
        .decode()
        .map_err(err)?;
    let (w, h) = (img.width() as usize, img.height() as usize);
    check_size(w, h)?;
    let top_down: Vec<u16> = match img.color() {
        image::ColorType::L8 | image::ColorType::La8 => img
            .to_luma8()
            .pixels()
            .map(|p| 257 * decoded(u16::from(p.0[0]), 255, gamma))
            .collect(),
        image::ColorType::L16 | image::ColorType::La16 => img
            .to_luma16()
            .pixels()
            .map(|p| decoded(p.0[0], 65535, gamma))
            .collect(),
        image::ColorType::Rgb16 | image::ColorType::Rgba16 => img
            .to_rgb16()
            .pixels()
            .map(|p| {
                let [r, g, b] = p.0.map(|v| decoded(v, 65535, gamma));
                grey16(r, g, b)
            })
            .collect(),
        _ => img
            .to_rgb8()
            .pixels()
            .map(|p| {
                let d = |v: u8| decoded(u16::from(v), 255, gamma) as u8;
                red_green(d(p.0[0]), d(p.0[1]))
            })
            .collect(),
    };
    Ok(Heights::from_top_rows(w, h, top_down))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grey_pngs_come_out_one_step_low_where_povray_rounds_down() {
        // POV-Ray's heights for 8-bit grey values, read with trace(): 3 and 254 one step low.
        assert_eq!(grey_png(0, 8), 0);
        assert_eq!(grey_png(3, 8), 257 * 2);
        assert_eq!(grey_png(4, 8), 257 * 4);
        assert_eq!(grey_png(254, 8), 257 * 253);
        assert_eq!(grey_png(255, 8), 65535);
        let low = (0..256u16).filter(|&v| grey_png(v, 8) != 257 * v).count();
        assert_eq!(low, 84);
    }

    #[test]
    fn colours_are_red_and_green_bytes_and_16_bits_grey() {
        assert_eq!(red_green(0x12, 0x34), 0x1234);
        assert_eq!(grey16(65535, 65535, 65535), 65534);
        assert_eq!(grey16(65535, 0, 0), 19463);
    }

    #[test]
    fn extensions_name_the_kind_but_not_pot() {
        assert_eq!(
            HeightFormat::from_extension("a/b.PNG"),
            Some(HeightFormat::Png)
        );
        assert_eq!(HeightFormat::from_extension("m.pot"), None);
        assert_eq!(HeightFormat::from_extension("noext"), None);
    }
}
