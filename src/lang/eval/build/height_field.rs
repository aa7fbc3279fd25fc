//! `height_field { [png | gif | pot | tga | ppm | pgm | jpeg] "file" [gamma G] | function W, H
//! { float of x, y | pigment { } } [smooth] [water_level L] [hierarchy B] modifiers }`: the
//! heights from an image, or sampled from a function or a pigment as POV-Ray samples them.

use glam::{DVec2, DVec3};

use super::super::function::FunctionValue;
use super::super::{EResult, Evaluator};
use crate::diag::{Code, Diagnostic, Span};
use crate::geometry::{HeightField, Shape};
use crate::lang::ast::{Block, Element};
use crate::lang::eval::value::Value;
use crate::scene::Geometry;
use crate::scene::heights::{self, HeightFormat, Heights};
use crate::scene::image::{Decode, MAX_TEXELS};

const HELP: &str = "write height_field { png \"heights.png\" } or height_field { function 100, 100 { pigment { ... } } }";

/// POV-Ray's 16-bit height of a function's value: `v × 65535` cut to an integer in single
/// precision, wrapped (not clamped) to 16 bits.
fn quantise(v: f64) -> u16 {
    let q = (v as f32 * 65535.0f32) as f64;
    if q.is_finite() {
        (q.trunc() as i64).rem_euclid(65536) as u16
    } else {
        0
    }
}

/// A pigment's height: each channel quantised, then their grey as a 16-bit colour file's.
fn pigment_height(rgb: DVec3) -> u16 {
    heights::grey16(quantise(rgb.x), quantise(rgb.y), quantise(rgb.z))
}

impl Evaluator<'_> {
    /// The height field's arguments: its heights and the words that shape them, before its
    /// object modifiers.
    pub(super) fn height_field(&mut self, b: &Block) -> EResult<Geometry> {
        let heights = self.height_source(b)?;
        let (mut smooth, mut water) = (false, 0.0);
        loop {
            match self.peek()? {
                Some(Element::Keyword(k)) if k.name == "smooth" => {
                    self.advance();
                    smooth = true;
                }
                Some(Element::Keyword(k)) if k.name == "water_level" => {
                    self.advance();
                    water = self.expect_float("the water level, 0 to 1")?;
                }
                Some(Element::Keyword(k)) if k.name == "hierarchy" => {
                    // POV-Ray's own acceleration, on or off: the image is the same.
                    self.advance();
                    if let Some(Element::Expr(_)) = self.peek()? {
                        self.expect_float("on or off")?;
                    }
                }
                _ => break,
            }
        }
        let Heights {
            width,
            height,
            values,
        } = heights;
        let field = HeightField::new(width, height, values, water, smooth).ok_or_else(|| {
            Diagnostic::error(
                Code::EvalDegenerateShape,
                format!("a height field needs 2 points or more each way, found {width}×{height}"),
            )
            .at(b.keyword.span, "this height field")
            .help(HELP)
        })?;
        Ok(Geometry::Shape(Shape::HeightField(std::sync::Arc::new(
            field,
        ))))
    }

    fn height_source(&mut self, b: &Block) -> EResult<Heights> {
        let (format, name, span) = match self.peek()? {
            Some(Element::Keyword(k)) if k.name == "function" => {
                self.advance();
                return self.height_function(k.span);
            }
            Some(Element::Keyword(k)) if HeightFormat::from_keyword(k.name).is_some() => {
                self.advance();
                let e = self.expect_expr("the height field's image", "\"heights.png\"")?;
                let name = self.string(&e, "the height field's image")?;
                (HeightFormat::from_keyword(k.name), name, e.span())
            }
            Some(Element::Keyword(k))
                if matches!(k.name, "exr" | "hdr" | "iff" | "sys" | "tiff" | "bmp") =>
            {
                return Err(Diagnostic::error(
                    Code::UnsupportedImageFormat,
                    format!(
                        "`{}` height fields are not supported by this build of Prism",
                        k.name
                    ),
                )
                .at(k.span, "not supported")
                .feature(format!("{} images", k.name))
                .help("Prism reads height fields from png, gif, pot, tga, ppm, pgm and jpeg"));
            }
            Some(Element::Expr(e)) => {
                self.advance();
                let name = self.string(&e, "the height field's image")?;
                (HeightFormat::from_extension(&name), name, e.span())
            }
            _ => {
                return Err(Diagnostic::error(
                    Code::EvalImageFile,
                    "a height field starts with its image or its function",
                )
                .at(b.keyword.span, "this height field")
                .help(HELP));
            }
        };
        let Some(format) = format else {
            return Err(Diagnostic::error(
                Code::EvalImageFormat,
                format!("cannot tell the format of `{name}`"),
            )
            .at(span, "this file")
            .help("name it: `height_field { png \"file\" }` (a POT file always needs `pot`)"));
        };
        let gamma = self.height_gamma()?;
        self.load_heights(&name, span, format, gamma)
    }

    /// `gamma G` or `gamma srgb` after the file name, and `premultiplied B` (read, as it
    /// changes nothing in heights).
    fn height_gamma(&mut self) -> EResult<Option<Decode>> {
        let mut gamma = None;
        loop {
            match self.peek()? {
                Some(Element::Keyword(k)) if k.name == "gamma" => {
                    self.advance();
                    if self.take_flag("srgb")? {
                        gamma = Some(Decode::Srgb);
                        continue;
                    }
                    gamma = Some(self.image_gamma(k.span)?);
                }
                Some(Element::Keyword(k)) if k.name == "premultiplied" => {
                    self.advance();
                    self.expect_float("on or off")?;
                }
                _ => return Ok(gamma),
            }
        }
    }

    fn load_heights(
        &mut self,
        name: &str,
        span: Span,
        format: HeightFormat,
        gamma: Option<Decode>,
    ) -> EResult<Heights> {
        let path = self.image_path(name, span)?;
        heights::load(&path, format, gamma)
            .map_err(|e| self.image_read_error(name, span, &path, &e, &format!("{format:?}")))
    }

    /// `function W, H { ... }`: the function (of x and y) or pigment sampled on a `W × H` grid,
    /// grid point `(i, j)` at `x = i / (W − 1)`, `y = 1 − j / (H − 1)` (the image's rows, from
    /// the top), `z = 0`.
    fn height_function(&mut self, at: Span) -> EResult<Heights> {
        let size = |ev: &mut Self, what: &str| -> EResult<(usize, Span)> {
            let e = ev.expect_expr(what, "100")?;
            let v = ev.float(&e, what)?;
            // POV-Ray rounds to the nearest whole number.
            let n = (v + 0.5).floor();
            if !(2.0..=65536.0).contains(&n) {
                return Err(Diagnostic::error(
                    Code::EvalDegenerateShape,
                    format!(
                        "a height field's function needs 2 to 65536 points each way, found {v}"
                    ),
                )
                .at(e.span(), "this number of points")
                .help(HELP));
            }
            Ok((n as usize, e.span()))
        };
        let (w, wspan) = size(self, "the grid's points along x")?;
        self.skip_comma()?;
        let (h, _) = size(self, "the grid's points along z")?;
        if (w * h) as u64 > MAX_TEXELS {
            return Err(Diagnostic::error(
                Code::LimitMesh,
                format!("a {w}×{h} height field is more than Prism's {MAX_TEXELS} points"),
            )
            .at(wspan, "this size")
            .help("use fewer points: the function is sampled once per point"));
        }
        let point = |i: usize, j: usize| {
            DVec3::new(
                i as f64 / (w - 1) as f64,
                (h - 1 - j) as f64 / (h - 1) as f64,
                0.0,
            )
        };
        let mut values = Vec::with_capacity(w * h);
        let before = self.unsupported_uses;
        let Value::Function(f) = self.function_value(at)? else {
            unreachable!("a function's value is a function");
        };
        if self.unsupported_uses > before {
            // The function uses a feature Prism lacks, reported already: no heights to take.
            return Ok(Heights {
                width: w,
                height: h,
                values: vec![0; w * h],
            });
        }
        for j in 0..h {
            for i in 0..w {
                let p = point(i, j);
                values.push(match &*f {
                    FunctionValue::Float(f) => quantise(f.at(p)),
                    FunctionValue::Pigment(pg) => pigment_height(pg.colour_at(p, DVec2::ZERO).rgb),
                    FunctionValue::Transform(_) => {
                        return Err(Diagnostic::error(
                            Code::EvalFunction,
                            "a height field's function gives heights, not points",
                        )
                        .at(at, "this function is a transform")
                        .help("write a float function of x and y, or a pigment"));
                    }
                });
            }
        }
        Ok(Heights {
            width: w,
            height: h,
            values,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_wrap_and_pigments_weigh_their_channels_as_povray_does() {
        // POV-Ray's heights, read with trace() on function height fields.
        assert_eq!(quantise(1.0), 65535);
        assert_eq!(quantise(0.3), 19660);
        assert_eq!(quantise(1.5), 32766);
        assert_eq!(quantise(2.0), 65534);
        assert_eq!(quantise(-0.25), 49153);
        assert_eq!(pigment_height(DVec3::ONE), 65534);
        assert_eq!(pigment_height(DVec3::X), 19463);
        assert_eq!(pigment_height(DVec3::Y), 38600);
        assert_eq!(pigment_height(DVec3::Z), 7470);
    }
}
