//! Image files: the film encoded as POV-Ray encodes it (clamped, gamma per `assumed_gamma`,
//! rounded to 8 bits) and written atomically: to a temporary file beside the target, then
//! renamed, so no error or interruption leaves a half-written image or clobbers the old one.

use std::io::Write;
use std::path::{Path, PathBuf};

use image::{ImageEncoder, RgbImage};

use crate::render::Film;
use crate::scene::OutputEncoding;
use crate::scene::colour::srgb_encode;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Png,
    Ppm,
    Tga,
    Exr,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OutputError {
    pub message: String,
    pub help: String,
}

impl std::fmt::Display for OutputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for OutputError {}

/// The format an output path asks for, by its extension.
pub fn format_for(path: &Path) -> Result<Format, OutputError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("png") => Ok(Format::Png),
        Some("ppm") => Ok(Format::Ppm),
        Some("tga") => Ok(Format::Tga),
        Some("exr") => Ok(Format::Exr),
        other => Err(OutputError {
            message: match other {
                Some(e) => format!("cannot write `.{e}` images"),
                None => format!(
                    "`{}` has no extension to choose a format by",
                    path.display()
                ),
            },
            help: "name the output with .png, .ppm, .tga or .exr".into(),
        }),
    }
}

/// One channel, clamped and encoded to 8 bits: `floor(255 * E(clamp(c)^g) + 0.5)`.
pub fn encode_channel(c: f32, enc: OutputEncoding) -> u8 {
    let c = (c as f64).clamp(0.0, 1.0);
    let v = match enc {
        OutputEncoding::Srgb { assumed_gamma } => srgb_encode(if assumed_gamma == 1.0 {
            c
        } else {
            c.powf(assumed_gamma)
        }),
        OutputEncoding::Linear => c,
    };
    (v * 255.0 + 0.5).floor().clamp(0.0, 255.0) as u8
}

/// The film as 8-bit RGB.
pub fn to_rgb8(film: &Film, enc: OutputEncoding) -> RgbImage {
    let mut img = RgbImage::new(film.width, film.height);
    for (px, c) in img.pixels_mut().zip(&film.pixels) {
        px.0 = [
            encode_channel(c.x, enc),
            encode_channel(c.y, enc),
            encode_channel(c.z, enc),
        ];
    }
    img
}

/// Writes the film to `path` in the format its extension names.
pub fn write_image(film: &Film, enc: OutputEncoding, path: &Path) -> Result<(), OutputError> {
    let format = format_for(path)?;
    let bytes = encode(film, enc, format)?;
    write_atomically(path, &bytes)
}

fn encode(film: &Film, enc: OutputEncoding, format: Format) -> Result<Vec<u8>, OutputError> {
    let mut out = Vec::new();
    let fail = |e: image::ImageError| OutputError {
        message: format!("cannot encode the image: {e}"),
        help: "this is a bug in Prism; please report it".into(),
    };
    match format {
        Format::Png => {
            let img = to_rgb8(film, enc);
            image::codecs::png::PngEncoder::new(&mut out)
                .write_image(
                    img.as_raw(),
                    film.width,
                    film.height,
                    image::ExtendedColorType::Rgb8,
                )
                .map_err(fail)?;
        }
        Format::Tga => {
            let img = to_rgb8(film, enc);
            image::codecs::tga::TgaEncoder::new(&mut out)
                .write_image(
                    img.as_raw(),
                    film.width,
                    film.height,
                    image::ExtendedColorType::Rgb8,
                )
                .map_err(fail)?;
        }
        Format::Ppm => {
            let img = to_rgb8(film, enc);
            image::codecs::pnm::PnmEncoder::new(&mut out)
                .with_subtype(image::codecs::pnm::PnmSubtype::Pixmap(
                    image::codecs::pnm::SampleEncoding::Binary,
                ))
                .write_image(
                    img.as_raw(),
                    film.width,
                    film.height,
                    image::ExtendedColorType::Rgb8,
                )
                .map_err(fail)?;
        }
        Format::Exr => {
            // Linear radiance, unclamped: what the film holds, as native-endian f32 bytes.
            let bytes: Vec<u8> = film
                .pixels
                .iter()
                .flat_map(|c| [c.x, c.y, c.z])
                .flat_map(f32::to_ne_bytes)
                .collect();
            image::codecs::openexr::OpenExrEncoder::new(std::io::Cursor::new(&mut out))
                .write_image(
                    &bytes,
                    film.width,
                    film.height,
                    image::ExtendedColorType::Rgb32F,
                )
                .map_err(fail)?;
        }
    }
    Ok(out)
}

/// The temporary file an output is written to before it is renamed into place.
pub fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "image".into());
    path.with_file_name(format!(".{name}.prism-{}.tmp", std::process::id()))
}

/// Writes `bytes` to a temporary file beside `path`, syncs it, and renames it over `path`.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    let tmp = temp_path(path);
    let result = (|| -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        drop(f);
        std::fs::rename(&tmp, path)
    })();
    result.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        OutputError {
            message: format!("cannot write `{}`: {e}", path.display()),
            help: "check that the folder exists and is writable".into(),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_encoding_rounds_like_pov_ray() {
        let enc = OutputEncoding::Srgb { assumed_gamma: 1.0 };
        assert_eq!(encode_channel(0.5, enc), 188);
        assert_eq!(encode_channel(1.5, enc), 255);
        assert_eq!(encode_channel(-0.1, enc), 0);
        // assumed_gamma 2.2: 0.5 -> 128 and 0.2 -> 48 (measured on POV-Ray 3.7).
        let g = OutputEncoding::Srgb { assumed_gamma: 2.2 };
        assert_eq!(encode_channel(0.5, g), 128);
        assert_eq!(encode_channel(0.2, g), 48);
        assert_eq!(encode_channel(0.2, OutputEncoding::Linear), 51);
    }

    #[test]
    fn format_follows_the_extension() {
        assert_eq!(format_for(Path::new("a.PNG")).unwrap(), Format::Png);
        assert_eq!(format_for(Path::new("a.tga")).unwrap(), Format::Tga);
        assert!(format_for(Path::new("a.bmp")).is_err());
        assert!(format_for(Path::new("a")).is_err());
    }
}
