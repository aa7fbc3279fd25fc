//! Images as patterns read them: `image_map`, and the blocks that name an image file the same
//! way (`bump_map`, `image_pattern`, `material_map`), loaded once per file and decoding.

use std::path::PathBuf;
use std::sync::Arc;

use super::super::{EResult, Evaluator, Resolved};
use crate::diag::Span;
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::{Block, Element};
use crate::scene::image::{
    Decode, Image, ImageError, ImageFormat, ImageMap, Interpolation, MapType,
};
use crate::scene::pattern::image_pattern::{ImagePattern, ImageUse};

impl Evaluator<'_> {
    /// `image_map { png "file" map_type N interpolate N once filter all F transmit all T }`,
    /// and the blocks that read an image the same way (`bump_map`, `image_pattern`,
    /// `material_map`): `extra` takes the words and blocks of their own, named in `extra_words`, and says
    /// whether it took one.
    /// `data`: the file holds data, not colours (a bump map's, an image pattern's): POV-Ray
    /// reads it undecoded unless it is given a gamma.
    pub(super) fn image_block(
        &mut self,
        b: &Block,
        data: bool,
        extra_words: &[&'static str],
        mut extra: impl FnMut(&mut Self, &Element) -> EResult<bool>,
    ) -> EResult<ImageMap> {
        let what = b.keyword.name;
        self.in_block(b, |ev| {
            let mut format: Option<ImageFormat> = None;
            let mut file: Option<(String, Span)> = None;
            let mut map_type = MapType::Planar;
            let mut interpolation = Interpolation::Nearest;
            let mut once = false;
            let mut filter_all = 0.0;
            let mut transmit_all = 0.0;
            let mut gamma: Option<Decode> = None;
            let valid: Vec<&str> = [
                "png", "jpeg", "tga", "ppm", "exr", "map_type", "interpolate", "once", "filter",
                "transmit", "gamma",
            ]
            .into_iter()
            .chain(extra_words.iter().copied())
            .collect();
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Keyword(k) => match k.name {
                        name if file.is_none() && ImageFormat::from_keyword(name).is_some() => {
                            format = ImageFormat::from_keyword(name);
                            let e = ev.expect_expr("the image's file name", "\"image.png\"")?;
                            file = Some((ev.string(&e, "the image's file name")?, e.span()));
                        }
                        "gif" | "tiff" | "iff" | "sys" | "hdr" | "bmp" | "pgm" => {
                            return Err(Diagnostic::error(
                                Code::UnsupportedImageFormat,
                                format!("`{}` images are not supported by this build of Prism", k.name),
                            )
                            .at(k.span, "not supported")
                            .feature(format!("{} images", k.name))
                            .help("Prism reads png, jpeg, tga, ppm and exr"));
                        }
                        "map_type" => {
                            let e = ev.expect_expr("the map type", "0")?;
                            let n = ev.float(&e, "the map type")?;
                            map_type = MapType::from_number(n).ok_or_else(|| {
                                Diagnostic::error(
                                    Code::UnsupportedMapType,
                                    format!("map_type {n} is not supported"),
                                )
                                .at(e.span(), "this map type")
                                .feature(format!("map_type {n}"))
                                .help("0 planar, 1 spherical, 2 cylindrical, 5 toroidal")
                            })?;
                        }
                        "interpolate" => {
                            let e = ev.expect_expr("the interpolation", "2")?;
                            let n = ev.float(&e, "the interpolation")?;
                            interpolation = match n as i64 {
                                0 => Interpolation::Nearest,
                                2 => Interpolation::Bilinear,
                                4 => Interpolation::NormalizedDistance,
                                _ => {
                                    return Err(Diagnostic::error(
                                        Code::UnsupportedInterpolate,
                                        format!("interpolate {n} is not supported"),
                                    )
                                    .at(e.span(), "this interpolation")
                                    .feature(format!("interpolate {n}"))
                                    .help("0 none, 2 bilinear, 4 normalized distance"));
                                }
                            };
                        }
                        "once" => once = true,
                        "filter" | "transmit" => {
                            let is_filter = k.name == "filter";
                            if ev.take_flag("all")? {
                                let v = ev.expect_float("the amount")?;
                                if is_filter {
                                    filter_all = v;
                                } else {
                                    transmit_all = v;
                                }
                            } else {
                                return Err(Diagnostic::error(
                                    Code::UnsupportedPalette,
                                    format!("`{} N, amount` needs a palette image, which Prism does not read", k.name),
                                )
                                .at(k.span, "for one palette index")
                                .feature(format!("{} N (a palette index)", k.name))
                                .help(format!("write `{} all amount` for the whole image", k.name)));
                            }
                        }
                        "gamma" => gamma = Some(ev.image_gamma(k.span)?),
                        _ => {
                            if !extra(ev, &el)? {
                                return Err(ev.unexpected(&el, what, &valid));
                            }
                        }
                    },
                    Element::Expr(e) if file.is_none() => {
                        // No format keyword: POV-Ray takes it from the file name's extension.
                        let name = ev.string(e, "the image's file name")?;
                        let ext = name.rsplit('.').next().unwrap_or("").to_ascii_lowercase();
                        format = match ext.as_str() {
                            "png" => Some(ImageFormat::Png),
                            "jpg" | "jpeg" => Some(ImageFormat::Jpeg),
                            "tga" => Some(ImageFormat::Tga),
                            "ppm" | "pnm" => Some(ImageFormat::Ppm),
                            "exr" => Some(ImageFormat::Exr),
                            _ => {
                                return Err(Diagnostic::error(
                                    Code::EvalImageFormat,
                                    format!("cannot tell the format of `{name}`"),
                                )
                                .at(e.span(), "this file")
                                .help(format!("name it: `{what} {{ png \"file\" }}`")));
                            }
                        };
                        file = Some((name, e.span()));
                    }
                    _ => {
                        if !extra(ev, &el)? {
                            return Err(ev.unexpected(&el, what, &valid));
                        }
                    }
                }
            }
            let (Some(format), Some((name, span))) = (format, file) else {
                return Err(Diagnostic::error(
                    Code::EvalImageFile,
                    format!("`{what}` without a file"),
                )
                .at(b.keyword.span, format!("this {what}"))
                .help(format!("write `{what} {{ png \"image.png\" }}`")));
            };
            let image = ev.load_image(&name, span, format, gamma, data)?;
            Ok(ImageMap {
                image,
                map_type,
                interpolation,
                once,
                filter_all,
                transmit_all,
            })
        })
    }

    /// Finds, reads and decodes an image once per file and decoding.
    fn load_image(
        &mut self,
        name: &str,
        span: Span,
        format: ImageFormat,
        gamma: Option<Decode>,
        data: bool,
    ) -> EResult<Arc<Image>> {
        let path = self.image_path(name, span)?;
        let (gamma, assumed) = if data {
            (gamma.or(Some(Decode::Linear)), 1.0)
        } else {
            (gamma, self.scene.settings.assumed_gamma.unwrap_or(1.0))
        };
        let legacy = self.language_version().is_some_and(|v| v < 3.7);
        let key = (
            std::fs::canonicalize(&path).unwrap_or_else(|_| path.clone()),
            format!("{format:?} {gamma:?} {assumed} {legacy}"),
        );
        if let Some(img) = self.images.get(&key) {
            return Ok(img.clone());
        }
        let img = Image::load(&path, format, gamma, assumed, legacy)
            .map_err(|e| self.image_read_error(name, span, &path, &e, &format!("{format:?}")))?;
        let img = Arc::new(img);
        self.images.insert(key, img.clone());
        Ok(img)
    }
}

impl Evaluator<'_> {
    /// An image file's path, found as an include is (a file, never the bundled library).
    pub(super) fn image_path(&self, name: &str, span: Span) -> EResult<PathBuf> {
        match self.resolve_file(name, span)? {
            Resolved::File(p) => Ok(p),
            Resolved::Library(_) => Err(Diagnostic::error(
                Code::IoNotFound,
                format!("cannot find the image `{name}`"),
            )
            .at(span, "this file")
            .help("put the image beside the scene or in an --include-path folder")),
        }
    }

    /// The error for the image `name`, found at `path`, that a reader of `kind` could not read:
    /// the name as the scene wrote it, and where it was found if not beside the scene.
    pub(super) fn image_read_error(
        &self,
        name: &str,
        span: Span,
        path: &std::path::Path,
        e: &ImageError,
        kind: &str,
    ) -> Diagnostic {
        let found = self.found_as(name, span, path);
        Diagnostic::error(
            Code::IoImage,
            format!("cannot read the image `{name}`{found}: {}", e.0),
        )
        .at(span, "this image")
        .help(format!(
            "the file must be a readable {} image",
            kind.to_ascii_uppercase()
        ))
    }

    /// An image's `gamma G`, after the keyword at `at`: a positive number.
    pub(super) fn image_gamma(&mut self, at: Span) -> EResult<Decode> {
        let g = self.expect_float("the image's gamma")?;
        if g <= 0.0 || !g.is_finite() {
            return Err(
                Diagnostic::error(Code::EvalGamma, "an image gamma must be positive")
                    .at(at, "this gamma"),
            );
        }
        Ok(Decode::Power(g))
    }
}

impl Evaluator<'_> {
    /// `image_pattern { png "file" [use_index | use_color | use_alpha] ... }`, and a normal's
    /// `bump_map { ... }`, which also takes `bump_size` (given back).
    pub(super) fn image_pattern_block(
        &mut self,
        b: &Block,
    ) -> EResult<(ImagePattern, Option<f64>)> {
        let bump = b.keyword.name == "bump_map";
        // Colours unless told otherwise (POV-Ray's default, measured; an image pattern reads
        // colours even when told `use_index`).
        let mut use_ = ImageUse::Colour;
        let mut bump_size = None;
        const WORDS: &[&str] = &[
            "use_color",
            "use_colour",
            "use_index",
            "use_alpha",
            "bump_size",
        ];
        let words = if bump { WORDS } else { &WORDS[..4] };
        let map = self.image_block(b, true, words, |ev, el| {
            let Element::Keyword(k) = el else {
                return Ok(false);
            };
            match k.name {
                "use_color" | "use_colour" => use_ = ImageUse::Colour,
                "use_index" => use_ = ImageUse::Index,
                "use_alpha" => use_ = ImageUse::Alpha,
                "bump_size" if bump => bump_size = Some(ev.expect_float("the bump size")?),
                _ => return Ok(false),
            }
            Ok(true)
        })?;
        Ok((ImagePattern { map, use_ }, bump_size))
    }
}

impl Evaluator<'_> {
    /// `material_map { png "file" [map_type, once, interpolate] texture { } ... }`: the
    /// textures, and the image that picks them.
    pub(super) fn material_map_block(
        &mut self,
        b: &Block,
    ) -> EResult<(ImagePattern, Vec<crate::scene::Texture>)> {
        let mut textures = Vec::new();
        let map = self.image_block(b, false, &["texture"], |ev, el| match el {
            Element::Block(t) if t.keyword.name == "texture" => {
                textures.push(ev.texture_block(t, None)?);
                Ok(true)
            }
            _ => Ok(false),
        })?;
        if textures.is_empty() {
            return Err(Diagnostic::error(
                Code::EvalMapEntry,
                "a material_map needs textures to pick from",
            )
            .at(b.keyword.span, "this material_map has none")
            .help("write `material_map { png \"map.png\" texture { T0 } texture { T1 } }`"));
        }
        Ok((
            ImagePattern {
                map,
                use_: ImageUse::Index,
            },
            textures,
        ))
    }
}
