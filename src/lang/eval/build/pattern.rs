//! The pattern reader pigments, normals and (later) textures and densities share: the registry
//! of POV-Ray's pattern keywords, each pattern's own arguments, and the modifiers that shape a
//! pattern wherever it is (`frequency`, waves, turbulence, `noise_generator`, `brick_size`, ...).

use std::sync::Arc;

use glam::DVec3;

use super::super::expr::type_error;
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use crate::diag::{Code, Diagnostic, Span};
use crate::lang::ast::{Block, Element, Keyword};
use crate::scene::pattern::fractal::{self, Colouring, Fractal, Set};
use crate::scene::pattern::noise::Octaves;
use crate::scene::pattern::{
    Block as Blocks, Crackle, Generator, Kind, MAX_MAP_ENTRIES, Pattern, Wave,
};

/// What a pattern keyword makes.
#[derive(Clone)]
enum Entry {
    /// A pattern with no arguments of its own.
    Plain(Kind),
    /// `gradient V`.
    Gradient,
    /// `spiral1 N`, `spiral2 N`.
    Spiral {
        second: bool,
    },
    /// `mandel N`, `julia <c>, N`, `magnet 1|2 mandel N`, `magnet 1|2 julia <c>, N`.
    Mandel,
    Julia,
    Magnet,
    /// A pattern written as a block (`pigment_pattern { ... }`): read by
    /// `read_pattern_at`; the bare word is an error.
    InBraces,
    /// A pattern POV-Ray has and Prism does not.
    Unsupported,
}

const fn block(b: Blocks) -> Entry {
    Entry::Plain(Kind::Block(b))
}

/// Every pattern keyword of POV-Ray 3.7, and what Prism makes of it. Pigments, normals, the
/// unsupported report and the errors all go by this list.
const PATTERNS: &[(&str, Entry)] = &[
    ("checker", block(Blocks::Checker)),
    ("hexagon", block(Blocks::Hexagon)),
    (
        "brick",
        block(Blocks::Brick {
            size: DVec3::new(8.0, 3.0, 4.5),
            mortar: 0.5,
        }),
    ),
    ("square", block(Blocks::Square)),
    ("triangular", block(Blocks::Triangular)),
    ("cubic", block(Blocks::Cubic)),
    ("gradient", Entry::Gradient),
    ("radial", Entry::Plain(Kind::Radial)),
    ("onion", Entry::Plain(Kind::Onion)),
    ("boxed", Entry::Plain(Kind::Boxed)),
    ("spherical", Entry::Plain(Kind::Spherical)),
    ("cylindrical", Entry::Plain(Kind::Cylindrical)),
    ("planar", Entry::Plain(Kind::Planar)),
    ("leopard", Entry::Plain(Kind::Leopard)),
    (
        "quilted",
        Entry::Plain(Kind::Quilted {
            control0: 1.0,
            control1: 1.0,
        }),
    ),
    ("marble", Entry::Plain(Kind::Marble)),
    ("wood", Entry::Plain(Kind::Wood)),
    ("bozo", Entry::Plain(Kind::Bozo)),
    ("spotted", Entry::Plain(Kind::Spotted)),
    ("bumps", Entry::Plain(Kind::Bumps)),
    ("dents", Entry::Plain(Kind::Dents)),
    ("granite", Entry::Plain(Kind::Granite)),
    ("wrinkles", Entry::Plain(Kind::Wrinkles)),
    ("agate", Entry::Plain(Kind::Agate { amount: 1.0 })),
    ("spiral1", Entry::Spiral { second: false }),
    ("spiral2", Entry::Spiral { second: true }),
    ("ripples", Entry::Plain(Kind::Ripples)),
    ("waves", Entry::Plain(Kind::Waves)),
    ("cells", Entry::Plain(Kind::Cells)),
    (
        "crackle",
        Entry::Plain(Kind::Crackle(Crackle {
            form: DVec3::new(-1.0, 1.0, 0.0),
            metric: 2.0,
            offset: 0.0,
            solid: false,
        })),
    ),
    ("mandel", Entry::Mandel),
    ("julia", Entry::Julia),
    ("magnet", Entry::Magnet),
    ("facets", Entry::Unsupported),
    ("average", Entry::Plain(Kind::Average)),
    ("object", Entry::Unsupported),
    ("tiling", Entry::Unsupported),
    ("pavement", Entry::Unsupported),
    ("function", Entry::InBraces),
    ("density_file", Entry::Unsupported),
    ("slope", Entry::Unsupported),
    ("aoi", Entry::Unsupported),
    ("image_pattern", Entry::InBraces),
    ("pigment_pattern", Entry::InBraces),
];

fn entry(word: &str) -> Option<Entry> {
    PATTERNS
        .iter()
        .find(|(w, _)| *w == word)
        .map(|(_, p)| p.clone())
}

/// Whether `word` names a pattern (one Prism has, or one it knows it lacks).
pub(in crate::lang::eval) fn is_pattern_keyword(word: &str) -> bool {
    entry(word).is_some()
}

/// Whether `el` starts a pattern: a pattern keyword, or a pattern written as a block.
pub(super) fn starts_pattern(el: &Element) -> bool {
    match el {
        Element::Keyword(k) => is_pattern_keyword(k.name),
        // A pattern Prism lacks that takes braces (`slope { ... }`): reported as that.
        Element::Block(b) => matches!(
            entry(b.keyword.name),
            Some(Entry::InBraces | Entry::Unsupported)
        ),
        _ => false,
    }
}

/// The patterns Prism has, in the registry's order.
pub(super) fn supported_patterns() -> impl Iterator<Item = &'static str> {
    PATTERNS
        .iter()
        .filter(|(_, p)| !matches!(p, Entry::Unsupported))
        .map(|(w, _)| *w)
}

/// Every pattern keyword, for the registry's tests.
#[cfg(test)]
pub(super) fn pattern_words() -> impl Iterator<Item = &'static str> {
    PATTERNS.iter().map(|(w, _)| *w)
}

/// What a pattern keyword read.
pub(super) enum Read {
    Pattern(Pattern),
    /// A pattern Prism lacks: reported.
    Unsupported,
    /// Not a pattern keyword.
    No,
}

/// The modifiers of a pattern, gathered over its block and applied at its end (POV-Ray takes
/// them in any order after the pattern).
#[derive(Default)]
pub(super) struct Mods {
    wave: Option<Wave>,
    frequency: Option<f64>,
    phase: Option<f64>,
    turbulence: Option<DVec3>,
    octaves: Option<f64>,
    omega: Option<f64>,
    lambda: Option<f64>,
    generator: Option<Generator>,
    brick_size: Option<DVec3>,
    mortar: Option<f64>,
    agate_turb: Option<f64>,
    control: [Option<f64>; 2],
    form: Option<DVec3>,
    metric: Option<f64>,
    offset: Option<f64>,
    solid: bool,
    exponent: Option<u32>,
    exterior: Option<Colouring>,
    interior: Option<Colouring>,
}

/// The words `Mods` reads, for the lists of what a block takes.
pub(super) const MODIFIERS: &[&str] = &[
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
    "agate_turb",
    "control0",
    "control1",
    "form",
    "metric",
    "offset",
    "solid",
    "exponent",
    "exterior",
    "interior",
];

impl Mods {
    fn has_turbulence(&self) -> bool {
        self.turbulence.is_some()
            || self.octaves.is_some()
            || self.omega.is_some()
            || self.lambda.is_some()
    }

    /// What the block said, applied to the pattern it ended with.
    pub(super) fn apply(&self, p: &mut Pattern) {
        if let Some(w) = self.wave {
            p.shaping.wave = w;
        }
        // POV-Ray keeps these in single precision.
        if let Some(f) = self.frequency {
            p.shaping.frequency = f as f32 as f64;
        }
        if let Some(ph) = self.phase {
            p.shaping.phase = ph as f32 as f64;
        }
        if let Some(g) = self.generator {
            p.generator = g;
        }
        if self.has_turbulence() {
            let mut t = p.turbulence.unwrap_or_default();
            if let Some(a) = self.turbulence {
                t.amount = a;
            }
            let o = t.octaves;
            t.octaves = Octaves::new(
                self.octaves.unwrap_or(o.octaves as f64).clamp(1.0, 10.0),
                self.omega.unwrap_or(o.omega),
                self.lambda.unwrap_or(o.lambda),
            );
            p.turbulence = Some(t);
        }
        match &mut p.kind {
            Kind::Block(Blocks::Brick { size, mortar }) => {
                if let Some(s) = self.brick_size {
                    *size = s;
                }
                if let Some(m) = self.mortar {
                    *mortar = m as f32 as f64;
                }
            }
            Kind::Agate { amount } => {
                if let Some(a) = self.agate_turb {
                    *amount = a as f32 as f64;
                }
            }
            Kind::Quilted { control0, control1 } => {
                if let Some(c) = self.control[0] {
                    *control0 = c as f32 as f64;
                }
                if let Some(c) = self.control[1] {
                    *control1 = c as f32 as f64;
                }
            }
            Kind::Crackle(c) => {
                if let Some(f) = self.form {
                    c.form = f;
                }
                if let Some(m) = self.metric {
                    c.metric = m;
                }
                if let Some(o) = self.offset {
                    c.offset = o;
                }
                c.solid |= self.solid;
            }
            Kind::Fractal(f) => {
                if let Some(e) = self.exponent {
                    f.exponent = e;
                }
                if let Some(c) = self.exterior {
                    f.exterior = c;
                }
                if let Some(c) = self.interior {
                    f.interior = c;
                }
            }
            _ => {}
        }
    }
}

impl Evaluator<'_> {
    /// The noise generator a pattern has unless it names one: the scene's, which is POV-Ray
    /// 3.5's range-corrected one, or the original for a scene of an older `#version`.
    pub(in crate::lang::eval) fn default_generator(&self) -> Generator {
        if let Some(g) = self.noise_generator {
            return g;
        }
        match self.language_version() {
            Some(v) if v < 3.5 => Generator::Original,
            _ => Generator::RangeCorrected,
        }
    }

    /// The pattern `el` starts, if it starts one: a pattern keyword and its own arguments, or a
    /// pattern written as a block (`pigment_pattern { ... }`).
    pub(super) fn read_pattern_at(&mut self, el: &Element) -> EResult<Read> {
        match el {
            Element::Keyword(k) => self.read_pattern(k),
            Element::Block(b) if b.keyword.name == "pigment_pattern" => {
                let pigment = self.pigment_block(b)?;
                Ok(Read::Pattern(Pattern::new(Kind::PigmentPattern(Arc::new(
                    pigment,
                )))))
            }
            Element::Block(b) if b.keyword.name == "function" => {
                let f = self.function_block(b)?;
                Ok(Read::Pattern(Pattern::new(Kind::Function(f))))
            }
            Element::Block(b) if b.keyword.name == "image_pattern" => {
                let (image, _) = self.image_pattern_block(b)?;
                Ok(Read::Pattern(Pattern::new(Kind::ImagePattern(Arc::new(
                    image,
                )))))
            }
            Element::Block(b) if matches!(entry(b.keyword.name), Some(Entry::Unsupported)) => {
                let read = self.read_pattern(&b.keyword)?;
                self.in_block(b, |ev| {
                    while ev.next()?.is_some() {}
                    Ok(())
                })?;
                Ok(read)
            }
            _ => Ok(Read::No),
        }
    }

    /// A pattern keyword and its own arguments (`gradient <0, 1, 0>`, `spiral1 5`).
    pub(super) fn read_pattern(&mut self, k: &Keyword) -> EResult<Read> {
        let Some(e) = entry(k.name) else {
            return Ok(Read::No);
        };
        let kind = match e {
            Entry::Plain(kind) => kind,
            Entry::Gradient => {
                let v = self.expect_vector("the gradient's direction")?;
                if v.length() == 0.0 || !v.is_finite() {
                    return Err(Diagnostic::error(
                        Code::EvalGradientZero,
                        "a gradient needs a direction",
                    )
                    .at(k.span, "this gradient's vector is zero")
                    .help("write `gradient x` or `gradient <1, 1, 0>`"));
                }
                Kind::Gradient(v.normalize())
            }
            Entry::Spiral { second } => {
                let arms = self.expect_float("the number of arms")?;
                Kind::Spiral {
                    arms: (arms as i16) as f64,
                    second,
                }
            }
            Entry::Mandel => Kind::Fractal(Fractal::new(Set::Mandel, self.iterations_arg()?)),
            Entry::Julia => {
                let c = self.julia_constant()?;
                Kind::Fractal(Fractal::new(Set::Julia(c), self.iterations_arg()?))
            }
            Entry::Magnet => {
                let which = self.expect_float("the magnet type (1 or 2)")? as i64;
                let next = self.next()?;
                let julia = match &next {
                    Some(Element::Keyword(m)) if m.name == "mandel" => None,
                    Some(Element::Keyword(m)) if m.name == "julia" => Some(self.julia_constant()?),
                    _ => {
                        return Err(Diagnostic::error(
                            Code::EvalFractal,
                            "`magnet` is followed by its type and `mandel` or `julia`",
                        )
                        .at(
                            next.as_ref().map_or(k.span, |e| e.span()),
                            "expected `mandel` or `julia` here",
                        )
                        .help("write `magnet 1 mandel 30` or `magnet 2 julia <0.3, 0.2>, 30`"));
                    }
                };
                if !(1..=2).contains(&which) {
                    return Err(Diagnostic::error(
                        Code::EvalFractal,
                        format!("magnet {which} does not exist: its types are 1 and 2"),
                    )
                    .at(k.span, "this magnet"));
                }
                let set = Set::Magnet {
                    second: which == 2,
                    julia,
                };
                Kind::Fractal(Fractal::new(set, self.iterations_arg()?))
            }
            Entry::InBraces => {
                return Err(Diagnostic::error(
                    Code::EvalUnexpected,
                    format!("`{}` takes what it reads in braces", k.name),
                )
                .at(k.span, "no `{` after this")
                .help(format!("write `{} {{ checker rgb 1 rgb 0 }}`", k.name)));
            }
            Entry::Unsupported => {
                self.report(
                    Diagnostic::error(
                        Code::UnsupportedPattern,
                        format!(
                            "the `{}` pattern is not supported by this build of Prism",
                            k.name
                        ),
                    )
                    .at(k.span, "not supported yet")
                    .feature(k.name)
                    .help(format!(
                        "supported: {}",
                        supported_patterns().collect::<Vec<_>>().join(", ")
                    )),
                );
                return Ok(Read::Unsupported);
            }
        };
        let mut p = Pattern::new(kind);
        p.generator = self.default_generator();
        Ok(Read::Pattern(p))
    }

    /// A pattern modifier into `mods`; false if `k` is none.
    pub(super) fn read_pattern_modifier(&mut self, k: &Keyword, mods: &mut Mods) -> EResult<bool> {
        match k.name {
            "frequency" => mods.frequency = Some(self.expect_float("the frequency")?),
            "phase" => mods.phase = Some(self.expect_float("the phase")?),
            "ramp_wave" => mods.wave = Some(Wave::Ramp),
            "triangle_wave" => mods.wave = Some(Wave::Triangle),
            "sine_wave" => mods.wave = Some(Wave::Sine),
            "scallop_wave" => mods.wave = Some(Wave::Scallop),
            "cubic_wave" => mods.wave = Some(Wave::Cubic),
            "poly_wave" => {
                let before = match mods.wave {
                    Some(Wave::Poly(e)) => e,
                    _ => 1.0,
                };
                mods.wave = Some(Wave::Poly(self.optional_float(before)? as f32 as f64));
            }
            "turbulence" => mods.turbulence = Some(self.float_or_vector("the turbulence")?),
            "octaves" => mods.octaves = Some(self.expect_float("the octaves")?),
            "omega" => mods.omega = Some(self.expect_float("omega")?),
            "lambda" => mods.lambda = Some(self.expect_float("lambda")?),
            "noise_generator" => {
                let n = self.expect_float("the noise generator (1, 2 or 3)")?;
                mods.generator = generator(n, k.span)?;
            }
            "brick_size" => {
                let v = self.float_or_vector("the brick size")?;
                if v.min_element() <= 0.0 {
                    return Err(Diagnostic::error(
                        Code::EvalBrickSize,
                        "a brick's size must be positive on every axis",
                    )
                    .at(k.span, "this size"));
                }
                mods.brick_size = Some(v);
            }
            "mortar" => mods.mortar = Some(self.expect_float("the mortar's width")?),
            "agate_turb" => mods.agate_turb = Some(self.expect_float("agate's turbulence")?),
            "control0" => mods.control[0] = Some(self.expect_float("control0")?),
            "control1" => mods.control[1] = Some(self.expect_float("control1")?),
            "form" => mods.form = Some(self.expect_vector("crackle's form")?),
            "metric" => mods.metric = Some(self.float_or_vector("crackle's metric")?.x),
            "offset" => mods.offset = Some(self.expect_float("crackle's offset")?),
            "solid" => mods.solid = true,
            "exponent" => {
                let e = self.expect_float("the exponent")? as i64;
                let mut e = e.clamp(0, i64::from(u32::MAX)) as u32;
                if !(2..=fractal::MAX_EXPONENT).contains(&e) {
                    self.report(
                        Diagnostic::warning(
                            Code::EvalFractal,
                            format!(
                                "a fractal's exponent runs from 2 to {}; POV-Ray uses 2 instead",
                                fractal::MAX_EXPONENT
                            ),
                        )
                        .at(k.span, "this exponent"),
                    );
                    e = 2;
                }
                mods.exponent = Some(e);
            }
            "exterior" => mods.exterior = Some(self.colouring(k.span, fractal::MAX_EXTERIOR)?),
            "interior" => mods.interior = Some(self.colouring(k.span, fractal::MAX_INTERIOR)?),
            _ => return Ok(false),
        }
        Ok(true)
    }

    /// The `[ ... ]` entries of a map block (`pigment_map`, `normal_map`, `slope_map`), each
    /// read by `entry` inside its brackets; at least one, at most `MAX_MAP_ENTRIES`.
    pub(super) fn map_entries<T>(
        &mut self,
        b: &Block,
        name: &str,
        example: &str,
        mut entry: impl FnMut(&mut Self) -> EResult<T>,
    ) -> EResult<Vec<T>> {
        self.in_block(b, |ev| {
            let mut out = Vec::new();
            while let Some(el) = ev.next()? {
                let Element::Bracket(br) = &el else {
                    return Err(Diagnostic::error(
                        Code::EvalMapEntry,
                        format!(
                            "expected a `[value ...]` entry, found {}",
                            super::args::describe(&el)
                        ),
                    )
                    .at(el.span(), format!("not a {name} entry"))
                    .help(format!("write `{name} {{ {example} }}`")));
                };
                out.push(ev.in_bracket(br, &mut entry)?);
                if out.len() > MAX_MAP_ENTRIES {
                    return Err(Diagnostic::error(
                        Code::EvalMapTooLong,
                        format!("a {name} holds at most {MAX_MAP_ENTRIES} entries"),
                    )
                    .at(br.span, "one too many"));
                }
            }
            if out.is_empty() {
                return Err(
                    Diagnostic::error(Code::EvalMapEmpty, format!("an empty {name}"))
                        .at(b.span, "no entries")
                        .help(format!("write `{name} {{ {example} }}`")),
                );
            }
            Ok(out)
        })
    }

    /// A fractal's most iterations.
    fn iterations_arg(&mut self) -> EResult<u32> {
        let n = self.expect_float("the most iterations")?;
        Ok((n as i64).clamp(0, 1 << 24) as u32)
    }

    /// `julia`'s constant: `<re, im>`, then a comma before the iterations.
    fn julia_constant(&mut self) -> EResult<glam::DVec2> {
        let v = self.expect_vector("the julia constant <re, im>")?;
        self.skip_comma()?;
        Ok(glam::DVec2::new(v.x, v.y))
    }

    /// `exterior T, F` or `interior T, F`.
    fn colouring(&mut self, at: Span, max: u8) -> EResult<Colouring> {
        let t = self.expect_float("the type")? as i64;
        if !(0..=max as i64).contains(&t) {
            return Err(Diagnostic::error(
                Code::EvalFractal,
                format!("a fractal's colouring type runs from 0 to {max}; {t} is none of them"),
            )
            .at(at, "this type"));
        }
        self.skip_comma()?;
        let factor = self.expect_float("the factor")?;
        Ok(Colouring {
            kind: t as u8,
            factor,
        })
    }

    /// A float (every component) or a vector: `turbulence 0.5`, `brick_size <1, 2, 3>`.
    pub(super) fn float_or_vector(&mut self, what: &str) -> EResult<DVec3> {
        let e = self.expect_expr(what, "0.5 or <0.5, 0.2, 0>")?;
        match self.eval(&e)? {
            Value::Float(f) => Ok(DVec3::splat(f)),
            Value::Vector(v) => Ok(v.vec3()),
            other => Err(type_error("a float or a vector", &other, e.span())),
        }
    }

    /// `global_settings { noise_generator N }`.
    pub(super) fn set_noise_generator(&mut self, n: f64, span: Span) -> EResult<()> {
        self.noise_generator = generator(n, span)?;
        self.scene.settings.noise_generator = self.noise_generator.unwrap_or_default();
        Ok(())
    }
}

/// `noise_generator N`: None for 0, which is the scene's (or POV-Ray's) default.
fn generator(n: f64, span: Span) -> EResult<Option<Generator>> {
    if n as i64 == 0 {
        return Ok(None);
    }
    Generator::from_number(n).map(Some).ok_or_else(|| {
        Diagnostic::error(
            Code::EvalNoiseGenerator,
            format!("noise_generator {n} does not exist"),
        )
        .at(span, "this generator")
        .help(
            "POV-Ray has three: 1 (before 3.5), 2 (the default) and 3 (Perlin's); 0 is the default",
        )
    })
}
