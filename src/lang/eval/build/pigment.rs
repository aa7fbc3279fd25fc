//! `pigment { ... }`: solid colours, block patterns with their pigment lists, value patterns
//! with colour maps, waves and turbulence, image maps, warps, `uv_mapping`.

use std::path::PathBuf;
use std::sync::Arc;

use glam::DVec3;

use super::super::expr::{colour_of, type_error};
use super::super::value::Value;
use super::super::{EResult, Evaluator, Resolved};
use super::transform::transform_names;
use crate::diag::Span;
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::{Block, Element};
use crate::scene::Pigment;
use crate::scene::image::{Decode, Image, ImageFormat, ImageMap, Interpolation, MapType};
use crate::scene::pattern::{
    BlockPattern, ColourMap, MAX_MAP_ENTRIES, Mapped, Turbulence, ValuePattern, Wave,
};
use crate::scene::texture::{PigmentKind, Repeat};

/// What `pigment { ... }` takes besides its patterns and transforms.
pub(super) const PIGMENT_WORDS: &[&str] = &[
    "image_map",
    "color_map",
    "uv_mapping",
    "frequency",
    "phase",
    "ramp_wave",
    "triangle_wave",
    "sine_wave",
    "scallop_wave",
    "cubic_wave",
    "poly_wave",
    "turbulence",
    "octaves",
    "omega",
    "lambda",
    "noise_generator",
    "brick_size",
    "mortar",
    "warp",
];

/// Everything `pigment { ... }` takes, for its errors: a colour, the patterns Prism has, the
/// modifiers, the transforms.
fn pigment_takes() -> Vec<&'static str> {
    ["color", "rgb"]
        .into_iter()
        .chain(supported_patterns())
        .chain(PIGMENT_WORDS.iter().copied())
        .chain(transform_names())
        .chain(["quick_color"])
        .collect()
}

/// Modifiers a pigment's pattern takes, gathered over the block and applied at its end (POV-Ray
/// takes them in any order after the pattern).
#[derive(Default)]
struct Mods {
    map: Option<(Arc<ColourMap>, Span)>,
    wave: Option<Wave>,
    frequency: Option<f64>,
    phase: Option<f64>,
    turbulence: Option<DVec3>,
    octaves: Option<u32>,
    omega: Option<f64>,
    lambda: Option<f64>,
    brick_size: Option<DVec3>,
    mortar: Option<f64>,
}

impl Mods {
    fn turbulence(&self, base: Option<Turbulence>) -> Option<Turbulence> {
        if self.turbulence.is_none()
            && self.octaves.is_none()
            && self.omega.is_none()
            && self.lambda.is_none()
        {
            return base;
        }
        let mut t = base.unwrap_or_default();
        if let Some(a) = self.turbulence {
            t.amount = a;
        }
        if let Some(o) = self.octaves {
            t.octaves = o;
        }
        if let Some(o) = self.omega {
            t.omega = o;
        }
        if let Some(l) = self.lambda {
            t.lambda = l;
        }
        Some(t)
    }
}

/// What a pattern keyword makes.
#[derive(Clone, Copy)]
enum PatternKind {
    /// A block pattern, followed by its list of colours or pigments.
    Block(BlockPattern),
    /// `gradient V`.
    Gradient,
    /// A value pattern, coloured by a colour map.
    Value(ValuePattern),
    /// A pattern POV-Ray has and Prism does not.
    Unsupported,
}

/// Every pattern keyword of POV-Ray 3.7, and what Prism makes of it. Pigments, patterned
/// textures, the unsupported report and the pigment's errors all go by this list.
const PATTERNS: &[(&str, PatternKind)] = &[
    ("checker", PatternKind::Block(BlockPattern::Checker)),
    ("hexagon", PatternKind::Block(BlockPattern::Hexagon)),
    (
        "brick",
        PatternKind::Block(BlockPattern::Brick {
            size: DVec3::new(8.0, 3.0, 4.5),
            mortar: 0.5,
        }),
    ),
    ("gradient", PatternKind::Gradient),
    ("radial", PatternKind::Value(ValuePattern::Radial)),
    ("marble", PatternKind::Value(ValuePattern::Marble)),
    ("wood", PatternKind::Value(ValuePattern::Wood)),
    ("bozo", PatternKind::Value(ValuePattern::Bozo)),
    ("spotted", PatternKind::Value(ValuePattern::Bozo)),
    ("granite", PatternKind::Value(ValuePattern::Granite)),
    ("agate", PatternKind::Unsupported),
    ("bumps", PatternKind::Unsupported),
    ("dents", PatternKind::Unsupported),
    ("leopard", PatternKind::Unsupported),
    ("onion", PatternKind::Unsupported),
    ("wrinkles", PatternKind::Unsupported),
    ("ripples", PatternKind::Unsupported),
    ("waves", PatternKind::Unsupported),
    ("crackle", PatternKind::Unsupported),
    ("spiral1", PatternKind::Unsupported),
    ("spiral2", PatternKind::Unsupported),
    ("mandel", PatternKind::Unsupported),
    ("julia", PatternKind::Unsupported),
    ("boxed", PatternKind::Unsupported),
    ("cylindrical", PatternKind::Unsupported),
    ("spherical", PatternKind::Unsupported),
    ("planar", PatternKind::Unsupported),
    ("cells", PatternKind::Unsupported),
    ("facets", PatternKind::Unsupported),
    ("average", PatternKind::Unsupported),
    ("object", PatternKind::Unsupported),
    ("tiling", PatternKind::Unsupported),
    ("pavement", PatternKind::Unsupported),
    ("quilted", PatternKind::Unsupported),
    ("function", PatternKind::Unsupported),
    ("density_file", PatternKind::Unsupported),
    ("slope", PatternKind::Unsupported),
    ("magnet", PatternKind::Unsupported),
    ("image_pattern", PatternKind::Unsupported),
    ("pigment_pattern", PatternKind::Unsupported),
];

fn pattern(word: &str) -> Option<PatternKind> {
    PATTERNS.iter().find(|(w, _)| *w == word).map(|(_, p)| *p)
}

/// Whether `word` names a pattern (one Prism has, or one it knows it lacks).
pub(super) fn is_pattern_keyword(word: &str) -> bool {
    pattern(word).is_some()
}

/// The patterns Prism has, in the registry's order.
pub(super) fn supported_patterns() -> impl Iterator<Item = &'static str> {
    PATTERNS
        .iter()
        .filter(|(_, p)| !matches!(p, PatternKind::Unsupported))
        .map(|(w, _)| *w)
}

/// Every pattern keyword, for the registry's tests.
#[cfg(test)]
pub(super) fn pattern_words() -> impl Iterator<Item = &'static str> {
    PATTERNS.iter().map(|(w, _)| *w)
}

impl Evaluator<'_> {
    /// A `pigment { ... }`.
    pub(in crate::lang::eval) fn pigment_block(&mut self, b: &Block) -> EResult<Pigment> {
        self.in_block(b, |ev| {
            let unsupported_before = ev.unsupported_uses;
            let mut p = Pigment::default();
            let mut mods = Mods::default();
            let mut first = true;
            while let Some(el) = ev.next()? {
                let was_first = std::mem::replace(&mut first, false);
                match &el {
                    Element::Expr(e) if ev.is_undeclared(e) => {
                        return Err(ev.unexpected(&el, "pigment", &pigment_takes()));
                    }
                    Element::Expr(e) if was_first => match ev.eval(e)? {
                        Value::Pigment(pg) => p = (*pg).clone(),
                        v @ (Value::Colour(_) | Value::Vector(_) | Value::Float(_)) => {
                            p = Pigment::solid(colour_of(v, e.span())?);
                        }
                        other => return Err(type_error("a pigment or a colour", &other, e.span())),
                    },
                    Element::Expr(e) => match ev.eval(e)? {
                        // `pigment { checker ... }` then a colour: POV-Ray replaces the pattern
                        // with a solid colour. Keep its transforms.
                        v @ Value::Colour(_) => {
                            p.kind = PigmentKind::Solid(colour_of(v, e.span())?);
                        }
                        other => {
                            return Err(ev.unexpected_value_in(
                                &other,
                                e.span(),
                                "pigment",
                                &pigment_takes(),
                            ));
                        }
                    },
                    Element::Keyword(k) => match k.name {
                        "uv_mapping" => p.uv = true,
                        name if let Some(kind) = pattern(name) => match kind {
                            PatternKind::Block(pattern) => {
                                let entries = ev.pattern_entries(pattern)?;
                                p.kind = PigmentKind::Block {
                                    pattern,
                                    entries,
                                    turbulence: None,
                                };
                            }
                            PatternKind::Gradient => {
                                let v = ev.expect_vector("the gradient's direction")?;
                                if v.length() == 0.0 || !v.is_finite() {
                                    return Err(Diagnostic::error(
                                        Code::EvalGradientZero,
                                        "a gradient needs a direction",
                                    )
                                    .at(k.span, "this gradient's vector is zero")
                                    .help("write `gradient x` or `gradient <1, 1, 0>`"));
                                }
                                p.kind = PigmentKind::Mapped(Mapped::new(ValuePattern::Gradient(
                                    v.normalize(),
                                )));
                            }
                            PatternKind::Value(pattern) => {
                                if pattern.uses_noise() {
                                    ev.warn_noise(k.name, k.span);
                                }
                                p.kind = PigmentKind::Mapped(Mapped::new(pattern));
                            }
                            PatternKind::Unsupported => {
                                ev.report(Diagnostic::error(
                                    Code::UnsupportedPattern,
                                    format!(
                                        "the `{name}` pattern is not supported by this build of Prism"
                                    ),
                                )
                                .at(k.span, "not supported yet")
                                .feature(name)
                                .help(format!(
                                    "supported: {} and image_map",
                                    supported_patterns().collect::<Vec<_>>().join(", ")
                                )));
                                // The pattern's own modifiers would only add errors of their
                                // own: the rest of the block is skipped, and the statement
                                // reads on so that check names every feature.
                                while ev.next()?.is_some() {}
                                return Ok(p);
                            }
                        },
                        "frequency" => mods.frequency = Some(ev.expect_float("the frequency")?),
                        "phase" => mods.phase = Some(ev.expect_float("the phase")?),
                        "ramp_wave" => mods.wave = Some(Wave::Ramp),
                        "triangle_wave" => mods.wave = Some(Wave::Triangle),
                        "sine_wave" => mods.wave = Some(Wave::Sine),
                        "scallop_wave" => mods.wave = Some(Wave::Scallop),
                        "cubic_wave" => mods.wave = Some(Wave::Cubic),
                        "poly_wave" => mods.wave = Some(Wave::Poly(ev.optional_float(1.0)?)),
                        "turbulence" => {
                            let e = ev.expect_expr("the turbulence", "0.5 or <0.5, 0.2, 0>")?;
                            let amount = match ev.eval(&e)? {
                                Value::Float(f) => DVec3::splat(f),
                                Value::Vector(v) => v.vec3(),
                                other => {
                                    return Err(type_error(
                                        "a float or a vector",
                                        &other,
                                        e.span(),
                                    ));
                                }
                            };
                            if amount != DVec3::ZERO {
                                ev.warn_noise("turbulence", k.span);
                            }
                            mods.turbulence = Some(amount);
                        }
                        "octaves" => {
                            let n = ev.expect_float("the octaves")?;
                            mods.octaves = Some(n.clamp(1.0, 10.0) as u32);
                        }
                        "noise_generator" => {
                            // Which of POV-Ray's noises: Prism has its own (one), so all three
                            // are it, as the noise warning says.
                            ev.expect_float("the noise generator (1, 2 or 3)")?;
                            ev.warn_noise("noise_generator", k.span);
                        }
                        "omega" => mods.omega = Some(ev.expect_float("omega")?),
                        "lambda" => mods.lambda = Some(ev.expect_float("lambda")?),
                        "brick_size" => {
                            let e = ev.expect_expr("the brick size", "<8, 3, 4.5>")?;
                            let v = match ev.eval(&e)? {
                                Value::Float(f) => DVec3::splat(f),
                                Value::Vector(v) => v.vec3(),
                                other => {
                                    return Err(type_error("a vector", &other, e.span()));
                                }
                            };
                            if v.min_element() <= 0.0 {
                                return Err(Diagnostic::error(
                                    Code::EvalBrickSize,
                                    "a brick's size must be positive on every axis",
                                )
                                .at(e.span(), "this size"));
                            }
                            mods.brick_size = Some(v);
                        }
                        "mortar" => mods.mortar = Some(ev.expect_float("the mortar's width")?),
                        "quick_color" | "quick_colour" => {
                            ev.expect_colour("the quick colour")?;
                        }
                        _ => match ev.transform_modifier(k)? {
                            Some(t) => p.transform(&t),
                            None => return Err(ev.unexpected(&el, "pigment", &pigment_takes())),
                        },
                    },
                    Element::Block(bb) => match bb.keyword.name {
                        "transform" => {
                            let t = ev.transform_block(bb)?;
                            p.transform(&t);
                        }
                        "color_map" | "colour_map" => {
                            mods.map = Some((ev.colour_map_block(bb)?, bb.keyword.span));
                        }
                        "image_map" => p.kind = PigmentKind::Image(ev.image_map_block(bb)?),
                        "warp" => p.warp(ev.warp_block(bb)?),
                        "pigment_map" | "pigment_pattern" | "image_pattern" => {
                            ev.report(Diagnostic::error(
                                Code::UnsupportedPattern,
                                format!(
                                    "`{}` is not supported by this build of Prism",
                                    bb.keyword.name
                                ),
                            )
                            .at(bb.keyword.span, "not supported yet")
                            .feature(bb.keyword.name)
                            .help("a pattern takes a color_map or a list of colours"));
                        }
                        "function" => ev.report(super::unsupported::unsupported(&bb.keyword)),
                        _ => return Err(ev.unexpected(&el, "pigment", &pigment_takes())),
                    },
                    _ => return Err(ev.unexpected(&el, "pigment", &pigment_takes())),
                }
            }
            if ev.unsupported_uses > unsupported_before {
                // Its pattern was a feature Prism lacks (`function { }`), reported already:
                // its map has nothing to follow.
                return Ok(p);
            }
            apply_mods(&mut p, mods)?;
            Ok(p)
        })
    }

    /// One warning per load that noise is Prism's own.
    fn warn_noise(&mut self, what: &str, span: Span) {
        if self.noise_warned {
            return;
        }
        self.noise_warned = true;
        self.warn(
            Diagnostic::warning(
                Code::CompatNoise,
                format!("`{what}` uses Prism's own noise, not POV-Ray's"),
            )
            .at(span, "looks alike, but not the same pattern as POV-Ray's")
            .help("docs/porting.md: bozo, granite, spotted and turbulence differ from POV-Ray"),
        );
    }

    /// The list after a block pattern keyword: colours or pigments, commas optional; missing
    /// ones are POV-Ray's defaults.
    fn pattern_entries(&mut self, pattern: BlockPattern) -> EResult<Vec<Pigment>> {
        let n = pattern.entries();
        let mut out = Vec::new();
        while out.len() < n {
            match self.peek()? {
                Some(Element::Comma(_)) if !out.is_empty() => self.advance(),
                Some(Element::Expr(e)) => {
                    let v = self.eval(&e)?;
                    match v {
                        Value::Colour(_) | Value::Vector(_) | Value::Float(_) => {
                            self.advance();
                            out.push(Pigment::solid(colour_of(v, e.span())?));
                        }
                        Value::Pigment(p) => {
                            self.advance();
                            out.push((*p).clone());
                        }
                        _ => break,
                    }
                }
                Some(Element::Block(b)) if b.keyword.name == "pigment" => {
                    self.advance();
                    out.push(self.pigment_block(&b)?);
                }
                _ => break,
            }
        }
        let defaults = pattern.default_colours();
        while out.len() < n {
            out.push(Pigment::solid(defaults[out.len()]));
        }
        Ok(out)
    }

    /// `color_map { [v colour] ... }`, the older `[v1, v2 colour colour]`, or a declared map.
    pub(in crate::lang::eval) fn colour_map_block(&mut self, b: &Block) -> EResult<Arc<ColourMap>> {
        self.in_block(b, |ev| {
            let mut entries = Vec::new();
            let mut first = true;
            while let Some(el) = ev.next()? {
                let was_first = std::mem::replace(&mut first, false);
                match &el {
                    Element::Expr(e) if was_first => match ev.eval(e)? {
                        Value::ColourMap(m) => entries = m.entries.clone(),
                        other => return Err(type_error("a color_map", &other, e.span())),
                    },
                    Element::Bracket(br) => {
                        let span = br.span;
                        ev.in_bracket(br, |ev| {
                            let v = ev.expect_float("the entry's value")?;
                            ev.skip_comma()?;
                            let e = ev.expect_expr("the entry's colour", "rgb <1, 0, 0>")?;
                            match ev.eval(&e)? {
                                Value::Float(v2)
                                    if matches!(ev.peek()?, Some(Element::Expr(_))) =>
                                {
                                    let c1 = ev.expect_colour("the first colour")?;
                                    let c2 = ev.expect_colour("the second colour")?;
                                    entries.push((v, c1));
                                    entries.push((v2, c2));
                                }
                                c => entries.push((v, colour_of(c, e.span())?)),
                            }
                            ev.expect_end("color_map entry")
                        })?;
                        if entries.len() > MAX_MAP_ENTRIES {
                            return Err(Diagnostic::error(
                                Code::EvalMapTooLong,
                                format!("a color_map holds at most {MAX_MAP_ENTRIES} entries"),
                            )
                            .at(span, "one too many"));
                        }
                    }
                    _ => {
                        return Err(Diagnostic::error(
                            Code::EvalMapEntry,
                            format!(
                                "expected a `[value colour]` entry, found {}",
                                super::args::describe(&el)
                            ),
                        )
                        .at(el.span(), "not a color_map entry")
                        .help("write `color_map { [0 rgb 0] [1 rgb 1] }`"));
                    }
                }
            }
            if entries.is_empty() {
                return Err(Diagnostic::error(Code::EvalMapEmpty, "an empty color_map")
                    .at(b.span, "no entries")
                    .help("write `color_map { [0 rgb 0] [1 rgb 1] }`"));
            }
            Ok(Arc::new(ColourMap { entries }))
        })
    }

    /// `warp { repeat V [offset V] [flip V] }`.
    fn warp_block(&mut self, b: &Block) -> EResult<Repeat> {
        self.in_block(b, |ev| {
            let mut repeat: Option<(Span, DVec3)> = None;
            let mut offset = DVec3::ZERO;
            let mut flip = DVec3::ZERO;
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Keyword(k) if k.name == "repeat" => {
                        repeat = Some((k.span, ev.expect_vector("the repeat vector")?));
                    }
                    Element::Keyword(k) if k.name == "offset" => {
                        offset = ev.expect_vector("the offset")?;
                    }
                    Element::Keyword(k) if k.name == "flip" => {
                        flip = ev.expect_vector("the flip vector")?;
                    }
                    Element::Keyword(k)
                        if matches!(
                            k.name,
                            "turbulence" | "black_hole" | "cylindrical" | "spherical" | "toroidal"
                                | "planar" | "cubic"
                        ) =>
                    {
                        return Err(Diagnostic::error(
                            Code::UnsupportedWarp,
                            format!("`warp {{ {} }}` is not supported by this build of Prism", k.name),
                        )
                        .at(k.span, "not supported yet")
                        .feature(format!("warp {{ {} }}", k.name))
                        .help("`warp { repeat ... }` is; for turbulence write `turbulence` in the pigment"));
                    }
                    _ => return Err(ev.unexpected(&el, "warp", &["repeat", "offset", "flip"])),
                }
            }
            let Some((span, v)) = repeat else {
                return Err(Diagnostic::error(Code::EvalWarpRepeat, "a warp without `repeat`")
                    .at(b.keyword.span, "this warp")
                    .help("write `warp { repeat x }`"));
            };
            let axes: Vec<usize> = (0..3).filter(|&a| v[a] != 0.0).collect();
            if axes.len() != 1 || !v.is_finite() {
                return Err(Diagnostic::error(
                    Code::EvalWarpRepeat,
                    "`repeat` takes a vector along one axis",
                )
                .at(span, "this repeat")
                .help("write `repeat x*2` or `repeat -z`"));
            }
            Ok(Repeat {
                axis: axes[0],
                width: v[axes[0]],
                offset,
                flip,
            })
        })
    }

    /// `image_map { png "file" map_type N interpolate N once filter all F transmit all T }`.
    fn image_map_block(&mut self, b: &Block) -> EResult<ImageMap> {
        self.in_block(b, |ev| {
            let mut format: Option<ImageFormat> = None;
            let mut file: Option<(String, Span)> = None;
            let mut map_type = MapType::Planar;
            let mut interpolation = Interpolation::Nearest;
            let mut once = false;
            let mut filter_all = 0.0;
            let mut transmit_all = 0.0;
            let mut gamma: Option<Decode> = None;
            const VALID: &[&str] = &[
                "png", "jpeg", "tga", "ppm", "exr", "map_type", "interpolate", "once", "filter",
                "transmit", "gamma",
            ];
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
                        "gamma" => {
                            let g = ev.expect_float("the image's gamma")?;
                            if g <= 0.0 || !g.is_finite() {
                                return Err(Diagnostic::error(
                                    Code::EvalGamma,
                                    "an image gamma must be positive",
                                )
                                .at(k.span, "this gamma"));
                            }
                            gamma = Some(Decode::Power(g));
                        }
                        _ => return Err(ev.unexpected(&el, "image_map", VALID)),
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
                                .help("name it: `image_map { png \"file\" }`"));
                            }
                        };
                        file = Some((name, e.span()));
                    }
                    _ => return Err(ev.unexpected(&el, "image_map", VALID)),
                }
            }
            let (Some(format), Some((name, span))) = (format, file) else {
                return Err(Diagnostic::error(Code::EvalImageFile, "an image_map without a file")
                    .at(b.keyword.span, "this image_map")
                    .help("write `image_map { png \"image.png\" }`"));
            };
            let image = ev.load_image(&name, span, format, gamma)?;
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
    ) -> EResult<Arc<Image>> {
        let path: PathBuf = match self.resolve_file(name, span)? {
            Resolved::File(p) => p,
            Resolved::Library(_) => {
                return Err(Diagnostic::error(
                    Code::IoNotFound,
                    format!("cannot find the image `{name}`"),
                )
                .at(span, "this file")
                .help("put the image beside the scene or in an --include-path folder"));
            }
        };
        let assumed = self.scene.settings.assumed_gamma.unwrap_or(1.0);
        let legacy = self.language_version().is_some_and(|v| v < 3.7);
        let key = (
            std::fs::canonicalize(&path).unwrap_or_else(|_| path.clone()),
            format!("{format:?} {gamma:?} {assumed} {legacy}"),
        );
        if let Some(img) = self.images.get(&key) {
            return Ok(img.clone());
        }
        let img = Image::load(&path, format, gamma, assumed, legacy).map_err(|e| {
            // The name as the scene wrote it, and where it was found if not beside the scene.
            let beside = self
                .sources
                .file(span.file)
                .path
                .parent()
                .map(|d| d.join(name));
            let found = if beside.as_deref() == Some(path.as_path()) {
                String::new()
            } else {
                format!(" (found as {})", path.display())
            };
            Diagnostic::error(
                Code::IoImage,
                format!("cannot read the image `{name}`{found}: {}", e.0),
            )
            .at(span, "this image")
            .help(format!(
                "the file must be a readable {} image",
                format!("{format:?}").to_ascii_uppercase()
            ))
        })?;
        let img = Arc::new(img);
        self.images.insert(key, img.clone());
        Ok(img)
    }
}

/// Applies what the block said about the pattern to the pattern it ended with.
fn apply_mods(p: &mut Pigment, mods: Mods) -> EResult<()> {
    match &mut p.kind {
        PigmentKind::Mapped(m) => {
            if let Some((map, _)) = mods.map.clone() {
                m.map = map;
            }
            if let Some(w) = mods.wave {
                m.wave = w;
            }
            if let Some(f) = mods.frequency {
                m.frequency = f;
            }
            if let Some(ph) = mods.phase {
                m.phase = ph;
            }
            m.turbulence = mods.turbulence(m.turbulence);
        }
        PigmentKind::Block {
            pattern,
            turbulence,
            ..
        } => {
            if let Some((_, span)) = mods.map {
                return Err(Diagnostic::error(
                    Code::EvalMapWithBlockPattern,
                    "a color_map cannot be used with this pattern",
                )
                .at(span, "this color_map")
                .help("checker, hexagon and brick take their colours as a list: `checker color rgb 1 color rgb 0`"));
            }
            *turbulence = mods.turbulence(*turbulence);
            if let BlockPattern::Brick { size, mortar } = pattern {
                if let Some(s) = mods.brick_size {
                    *size = s;
                }
                if let Some(m) = mods.mortar {
                    *mortar = m;
                }
            }
        }
        PigmentKind::Solid(_) | PigmentKind::Image(_) => {
            if let Some((_, span)) = mods.map {
                return Err(Diagnostic::error(
                    Code::EvalMapWithoutPattern,
                    "a color_map needs a pattern",
                )
                .at(span, "this color_map")
                .help("name a pattern before it: `pigment { gradient y color_map { ... } }`"));
            }
        }
    }
    Ok(())
}
