//! `pigment { ... }`: solid colours, block patterns with their pigment lists, value patterns
//! with colour maps, waves and turbulence, image maps, warps, `uv_mapping`.

use std::sync::Arc;

use glam::DVec3;

use super::super::expr::{colour_of, type_error};
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::pattern::{self, MODIFIERS, Mods, Read};
use super::transform::transform_names;
use crate::diag::Span;
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::{Block, Element};
use crate::scene::Pigment;
use crate::scene::pattern::warp::{BlackHole, Mapping};
use crate::scene::pattern::{
    ColourMap, Kind, MAX_MAP_ENTRIES, Repeat, Turbulence, Warp, noise::Octaves,
};
use crate::scene::texture::{PigmentKind, PigmentMap};

/// What `pigment { ... }` takes besides its patterns, their modifiers and transforms.
pub(super) const PIGMENT_WORDS: &[&str] = &[
    "image_map",
    "color_map",
    "pigment_map",
    "uv_mapping",
    "warp",
];

/// Everything `pigment { ... }` takes, for its errors: a colour, the patterns Prism has, the
/// modifiers, the transforms.
fn pigment_takes() -> Vec<&'static str> {
    ["color", "rgb"]
        .into_iter()
        .chain(pattern::supported_patterns())
        .chain(PIGMENT_WORDS.iter().copied())
        .chain(MODIFIERS.iter().copied())
        .chain(transform_names())
        .chain(["quick_color"])
        .collect()
}

/// A pigment's map as the block gave it.
enum MapGiven {
    Colours(Arc<ColourMap>),
    Pigments(Arc<Vec<(f64, Pigment)>>),
}

impl Evaluator<'_> {
    /// A `pigment { ... }`.
    pub(in crate::lang::eval) fn pigment_block(&mut self, b: &Block) -> EResult<Pigment> {
        self.in_block(b, |ev| ev.pigment_body())
    }

    /// A `pigment { ... }` in a texture that has one already: as POV-Ray reads it, the block
    /// changes that pigment (`texture { T pigment { octaves 3 rotate 90*z } }`) unless it
    /// starts with a pigment or colour of its own.
    pub(in crate::lang::eval) fn pigment_over(
        &mut self,
        b: &Block,
        base: &Pigment,
    ) -> EResult<Pigment> {
        self.in_block(b, |ev| ev.pigment_body_from(base.clone()))
    }

    /// What a pigment's braces hold (a pigment map's entries hold the same, without braces).
    fn pigment_body(&mut self) -> EResult<Pigment> {
        self.pigment_body_from(Pigment::default())
    }

    fn pigment_body_from(&mut self, base: Pigment) -> EResult<Pigment> {
        let ev = self;
        let unsupported_before = ev.unsupported_uses;
        let mut p = base;
        let mut mods = Mods::default();
        let mut map: Option<(MapGiven, Span)> = None;
        // The list after an index pattern (`checker rgb 1 rgb 0`).
        let mut list: Option<Vec<Pigment>> = None;
        // Where the pattern was named, for what its map lacks.
        let mut pattern_at = Span::default();
        let mut first = true;
        while let Some(el) = ev.next()? {
            let was_first = std::mem::replace(&mut first, false);
            match ev.read_pattern_at(&el)? {
                Read::Pattern(pat) => {
                    pattern_at = el.span();
                    list = match pat.entries() {
                        Some(n) => Some(ev.pattern_entries(n)?),
                        None => None,
                    };
                    p.kind = PigmentKind::Pattern {
                        map: PigmentMap::Colours(Arc::new(pat.kind.default_map())),
                        pattern: Box::new(pat),
                    };
                    continue;
                }
                Read::Unsupported => {
                    // The pattern's own modifiers would only add errors of their own: the
                    // rest of the block is skipped, and the statement reads on so that check
                    // names every feature.
                    while ev.next()?.is_some() {}
                    return Ok(p);
                }
                Read::No => {}
            }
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
                    "quick_color" | "quick_colour" => {
                        ev.expect_colour("the quick colour")?;
                    }
                    _ => {
                        if ev.read_pattern_modifier(k, &mut mods)? {
                            continue;
                        }
                        match ev.transform_modifier(k)? {
                            Some(t) => p.transform(&t),
                            None => {
                                return Err(ev.unexpected(&el, "pigment", &pigment_takes()));
                            }
                        }
                    }
                },
                Element::Block(bb) => match bb.keyword.name {
                    "transform" => {
                        let t = ev.transform_block(bb)?;
                        p.transform(&t);
                    }
                    "color_map" | "colour_map" => {
                        map = Some((MapGiven::Colours(ev.colour_map_block(bb)?), bb.keyword.span));
                    }
                    "pigment_map" => {
                        let average = matches!(&p.kind, PigmentKind::Pattern { pattern, .. } if pattern.kind == Kind::Average);
                        map = Some((
                            MapGiven::Pigments(ev.pigment_map_block(bb, average)?),
                            bb.keyword.span,
                        ));
                    }
                    "image_map" => {
                        p.kind =
                            PigmentKind::Image(ev.image_block(bb, false, &[], |_, _| Ok(false))?)
                    }
                    "warp" => {
                        if let Some(w) = ev.warp_block(bb)? {
                            p.warp(w);
                        }
                    }
                    "pigment_pattern" | "image_pattern" => {
                        ev.report(super::unsupported::unsupported(&bb.keyword));
                    }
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
        finish_pigment(&mut p, mods, map, list, pattern_at)?;
        Ok(p)
    }

    /// `pigment_map { [v pigment] ... }`. For `average` an entry's value is its weight, 1
    /// unless written.
    fn pigment_map_block(&mut self, b: &Block, average: bool) -> EResult<Arc<Vec<(f64, Pigment)>>> {
        let entries = self.map_entries(b, "pigment_map", "[0 rgb 0] [1 gradient x]", |ev| {
            let v = if average {
                ev.optional_weight(1.0)?
            } else {
                ev.expect_float("the entry's value")?
            };
            ev.skip_comma()?;
            // A pigment's body, as between a pigment's braces.
            Ok((v as f32 as f64, ev.pigment_body()?))
        })?;
        Ok(Arc::new(entries))
    }

    /// The list after a block pattern keyword: colours or pigments, commas optional; missing
    /// ones are POV-Ray's defaults.
    fn pattern_entries(&mut self, n: usize) -> EResult<Vec<Pigment>> {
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

    /// `warp { ... }`: repeat, turbulence, black_hole, and the mapping warps. None for a
    /// warp Prism lacks (reported).
    pub(super) fn warp_block(&mut self, b: &Block) -> EResult<Option<Warp>> {
        const TAKES: &[&str] = &[
            "repeat",
            "offset",
            "flip",
            "turbulence",
            "octaves",
            "omega",
            "lambda",
            "black_hole",
            "strength",
            "falloff",
            "inverse",
            "type",
            "cylindrical",
            "spherical",
            "toroidal",
            "planar",
            "cubic",
            "orientation",
            "dist_exp",
            "major_radius",
        ];
        self.in_block(b, |ev| {
            let mut warp: Option<(Span, &'static str)> = None;
            let mut repeat: Option<(Span, DVec3)> = None;
            let (mut offset, mut flip) = (DVec3::ZERO, DVec3::ZERO);
            let mut turb = Turbulence::default();
            let (mut octaves, mut omega, mut lambda) = (6.0, 0.5, 2.0);
            let mut hole = BlackHole {
                centre: DVec3::ZERO,
                radius: 1.0,
                strength: 1.0,
                falloff: 2.0,
                inverse: false,
                repeat: DVec3::ZERO,
                turbulence: DVec3::ZERO,
            };
            let mut mapping = Mapping::default();
            let mut major_radius = 1.0;
            let mut planar_offset = 0.0;
            while let Some(el) = ev.next()? {
                let Element::Keyword(k) = &el else {
                    return Err(ev.unexpected(&el, "warp", TAKES));
                };
                let kind = warp.map(|w| w.1);
                match k.name {
                    "repeat" if kind == Some("black_hole") => {
                        hole.repeat = ev.float_or_vector("the repeat")?;
                    }
                    "repeat" => {
                        warp = Some((k.span, "repeat"));
                        repeat = Some((k.span, ev.expect_vector("the repeat vector")?));
                    }
                    "offset" => offset = ev.expect_vector("the offset")?,
                    "flip" => flip = ev.expect_vector("the flip vector")?,
                    "turbulence" if kind == Some("black_hole") => {
                        hole.turbulence = ev.float_or_vector("the turbulence")?;
                    }
                    "turbulence" => {
                        warp = Some((k.span, "turbulence"));
                        turb.amount = ev.float_or_vector("the turbulence")?;
                    }
                    "octaves" => octaves = ev.expect_float("the octaves")?,
                    "omega" => omega = ev.expect_float("omega")?,
                    "lambda" => lambda = ev.expect_float("lambda")?,
                    "black_hole" => {
                        warp = Some((k.span, "black_hole"));
                        hole.centre = ev.expect_vector("the black hole's centre")?;
                        ev.skip_comma()?;
                        hole.radius = ev.expect_float("the black hole's radius")?;
                    }
                    "strength" => hole.strength = ev.expect_float("the strength")?,
                    "falloff" => hole.falloff = ev.expect_float("the falloff")?,
                    "inverse" => hole.inverse = true,
                    "type" => {
                        ev.expect_float("the black hole's type")?;
                    }
                    "cylindrical" | "spherical" | "toroidal" | "cubic" => {
                        warp = Some((k.span, k.name));
                    }
                    "planar" => {
                        warp = Some((k.span, "planar"));
                        if let Some(Element::Expr(_)) = ev.peek()? {
                            mapping.orientation = ev.expect_vector("the plane's normal")?;
                            ev.skip_comma()?;
                            planar_offset = ev.expect_float("the plane's offset")?;
                        }
                    }
                    "orientation" => {
                        mapping.orientation =
                            ev.expect_vector("the orientation")?.normalize_or(DVec3::Z);
                    }
                    "dist_exp" => mapping.dist_exp = ev.expect_float("dist_exp")?,
                    "major_radius" => major_radius = ev.expect_float("the major radius")?,
                    _ => return Err(ev.unexpected(&el, "warp", TAKES)),
                }
            }
            let octaves = Octaves::new(octaves.clamp(1.0, 10.0), omega, lambda);
            let Some((span, kind)) = warp else {
                return Err(Diagnostic::error(Code::EvalWarpRepeat, "an empty warp")
                    .at(b.keyword.span, "this warp")
                    .help("write `warp { repeat x }` or `warp { turbulence 0.5 }`"));
            };
            Ok(Some(match kind {
                "repeat" => {
                    let Some((_, v)) = repeat else {
                        unreachable!("set with the kind")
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
                    Warp::Repeat(Repeat {
                        axis: axes[0],
                        width: v[axes[0]],
                        offset,
                        flip,
                    })
                }
                "turbulence" => Warp::Turbulence(Turbulence {
                    amount: turb.amount,
                    octaves,
                }),
                "black_hole" => Warp::BlackHole(hole.finish()),
                "cylindrical" => Warp::Cylindrical(mapping),
                "spherical" => Warp::Spherical(mapping),
                "toroidal" => Warp::Toroidal {
                    mapping,
                    major_radius,
                },
                "planar" => Warp::Planar {
                    orientation: mapping.orientation,
                    offset: planar_offset,
                },
                _ => Warp::Cubic,
            }))
        })
    }
}

/// Applies what the block said about the pattern to the pattern it ended with, and gives it
/// its map: the one written, the list after an index pattern (POV-Ray's colours for the
/// entries missing), or the pattern's own.
fn finish_pigment(
    p: &mut Pigment,
    mods: Mods,
    map: Option<(MapGiven, Span)>,
    list: Option<Vec<Pigment>>,
    pattern_at: Span,
) -> EResult<()> {
    match &mut p.kind {
        PigmentKind::Pattern { pattern, map: m } => {
            // A pattern with POV-Ray's map for it gets the map for what the modifiers made of
            // it (`mandel` has its own map, `mandel exponent 3` the grey one).
            let had_default =
                matches!(&*m, PigmentMap::Colours(c) if **c == pattern.kind.default_map());
            mods.apply(pattern);
            if had_default && map.is_none() {
                *m = PigmentMap::Colours(Arc::new(pattern.kind.default_map()));
            }
            if pattern.kind == Kind::Average {
                match map {
                    Some((MapGiven::Pigments(e), _)) => *m = PigmentMap::Pigments(e),
                    Some((MapGiven::Colours(_), span)) => {
                        return Err(Diagnostic::error(
                            Code::EvalMapWithBlockPattern,
                            "`average` takes a pigment_map, not a color_map",
                        )
                        .at(span, "this map")
                        .help("write `average pigment_map { [1 rgb <1, 0, 0>] [1 gradient x] }`"));
                    }
                    None if had_default => {
                        return Err(Diagnostic::error(
                            Code::EvalMapWithoutPattern,
                            "`average` needs a pigment_map to average",
                        )
                        .at(pattern_at, "this average has no map")
                        .help("write `average pigment_map { [1 rgb <1, 0, 0>] [1 gradient x] }`"));
                    }
                    None => {}
                }
                return Ok(());
            }
            if let Kind::Block(b) = pattern.kind {
                if let Some((_, span)) = map {
                    return Err(Diagnostic::error(
                        Code::EvalMapWithBlockPattern,
                        "a map cannot be used with this pattern",
                    )
                    .at(span, "this map")
                    .help("checker, hexagon, brick and the other index patterns take their colours as a list: `checker color rgb 1 color rgb 0`"));
                }
                // A declared pigment with its list, modified: its list stays.
                let Some(mut entries) = list else {
                    return Ok(());
                };
                let defaults = b.default_colours();
                while entries.len() < b.entries() {
                    entries.push(Pigment::solid(defaults[entries.len()]));
                }
                *m = index_map(entries);
            } else if let Some((given, _)) = map {
                *m = match given {
                    MapGiven::Colours(c) => PigmentMap::Colours(c),
                    MapGiven::Pigments(e) => PigmentMap::Pigments(e),
                };
            }
        }
        PigmentKind::Solid(_) | PigmentKind::Image(_) => {
            if let Some((_, span)) = map {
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

/// An index pattern's list as a map with entries at 0, 1, 2, ...: of colours when every entry
/// is one (the faster lookup), of pigments otherwise.
fn index_map(entries: Vec<Pigment>) -> PigmentMap {
    let colours: Option<Vec<(f64, crate::scene::Rgbft)>> = entries
        .iter()
        .enumerate()
        .map(|(i, p)| match (&p.kind, p.warps.is_empty()) {
            (PigmentKind::Solid(c), true) => Some((i as f64, *c)),
            _ => None,
        })
        .collect();
    match colours {
        Some(entries) => PigmentMap::Colours(Arc::new(ColourMap { entries })),
        None => PigmentMap::Pigments(Arc::new(
            entries
                .into_iter()
                .enumerate()
                .map(|(i, p)| (i as f64, p))
                .collect(),
        )),
    }
}
