//! `normal { PATTERN [bump_size] modifiers }`: the shared pattern reader (pattern.rs) with the
//! normal's own words, `bump_size`, `accuracy`, `no_bump_scale`, `uv_mapping`.

use std::rc::Rc;
use std::sync::Arc;

use super::super::expr::type_error;
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::pattern::{self, MODIFIERS, Mods, Read};
use super::transform::transform_names;
use crate::diag::{Code, Diagnostic, Span};
use crate::lang::ast::{Block, Element};
use crate::scene::normal::{Normal, NormalMap};
use crate::scene::pattern::{Kind, Pattern};

/// What `normal { ... }` takes besides its patterns, their modifiers and transforms.
pub(super) const NORMAL_WORDS: &[&str] = &[
    "bump_size",
    "accuracy",
    "no_bump_scale",
    "uv_mapping",
    "bump_map",
    "normal_map",
    "slope_map",
];

fn normal_takes() -> Vec<&'static str> {
    pattern::supported_patterns()
        .chain(NORMAL_WORDS.iter().copied())
        .chain(MODIFIERS.iter().copied())
        .chain(transform_names())
        .chain(["warp"])
        .collect()
}

/// A normal as far as it is written. POV-Ray reads a `normal { }` on top of the one before it:
/// a texture's own, or else `#default`'s, which may be no more than a bump size
/// (`#default { normal { bump_size 1.5 } }`) that every normal written after it starts with.
#[derive(Clone, Debug, Default)]
pub(crate) struct NormalStart {
    /// The normal, once it has a pattern.
    pub normal: Option<Normal>,
    /// Without a pattern: the bump size and accuracy written, for the pattern that comes.
    pub bump_size: Option<f64>,
    pub accuracy: Option<f64>,
}

impl NormalStart {
    pub fn of(normal: Option<Normal>) -> NormalStart {
        NormalStart {
            normal,
            ..Default::default()
        }
    }
}

/// `n` from here on has pattern `p`, and keeps what was written before it.
fn start_pattern(n: &mut Option<Normal>, p: Pattern) {
    let mut nn = Normal::new(p);
    if let Some(old) = n.take() {
        nn.warps = old.warps;
        nn.bump_size = old.bump_size;
        nn.accuracy = old.accuracy;
        nn.uv = old.uv;
    }
    *n = Some(nn);
}

impl Evaluator<'_> {
    /// A `normal { ... }` on top of `#default`'s; None when it has no pattern or uses what
    /// Prism lacks (reported).
    pub(in crate::lang::eval) fn normal_block(&mut self, b: &Block) -> EResult<Option<Normal>> {
        let start = self.defaults.normal.clone();
        Ok(self.normal_block_over(b, start)?.normal)
    }

    /// A texture's `normal { ... }`, on top of the normal it has (or else `#default`'s).
    pub(super) fn normal_over(
        &mut self,
        b: &Block,
        under: Option<&Normal>,
    ) -> EResult<Option<Arc<Normal>>> {
        let start = match under {
            Some(n) => NormalStart::of(Some(n.clone())),
            None => self.defaults.normal.clone(),
        };
        Ok(self.normal_block_over(b, start)?.normal.map(Arc::new))
    }

    /// A `normal { ... }` read on top of `start`.
    pub(in crate::lang::eval) fn normal_block_over(
        &mut self,
        b: &Block,
        start: NormalStart,
    ) -> EResult<NormalStart> {
        self.in_block(b, |ev| ev.normal_body(start))
    }

    /// What a normal's braces hold (a normal map's entries hold the same, without braces).
    fn normal_body(&mut self, start: NormalStart) -> EResult<NormalStart> {
        {
            let ev = self;
            let unsupported_before = ev.unsupported_uses;
            let mut map: Option<(NormalMap, Span)> = None;
            let mut list: Option<Vec<Option<Normal>>> = None;
            let mut average_at = Span::default();
            let mut n: Option<Normal> = start.normal;
            let mut mods = Mods::default();
            let mut bump_size: Option<f64> = start.bump_size;
            let mut accuracy: Option<f64> = start.accuracy;
            let mut first = true;
            while let Some(el) = ev.next()? {
                let was_first = std::mem::replace(&mut first, false);
                match ev.read_pattern_at(&el)? {
                    Read::Pattern(p) => {
                        average_at = el.span();
                        // A list of normals after an index pattern is a map of them; without
                        // one the pattern's slope tilts the normal.
                        list = match p.entries() {
                            Some(n) => ev.normal_entries(n)?,
                            None => None,
                        };
                        // The bump size may follow the pattern, after a comma or not.
                        ev.skip_comma()?;
                        if let Some(Element::Expr(_)) = ev.peek()? {
                            bump_size = Some(ev.expect_float("the bump size")?);
                        }
                        start_pattern(&mut n, p);
                        continue;
                    }
                    Read::Unsupported => {
                        while ev.next()?.is_some() {}
                        return Ok(NormalStart::default());
                    }
                    Read::No => {}
                }
                match &el {
                    Element::Expr(e) if was_first && !ev.is_undeclared(e) => match ev.eval(e)? {
                        Value::Normal(d) => n = Some((*d).clone()),
                        other => return Err(type_error("a normal", &other, e.span())),
                    },
                    Element::Keyword(k) => match k.name {
                        "bump_size" => bump_size = Some(ev.expect_float("the bump size")?),
                        "accuracy" => accuracy = Some(ev.expect_float("the accuracy")?),
                        "no_bump_scale" => {}
                        "uv_mapping" => {
                            if let Some(nn) = &mut n {
                                nn.uv = true;
                            }
                        }
                        _ => {
                            if ev.read_pattern_modifier(k, &mut mods)? {
                                continue;
                            }
                            match ev.transform_modifier(k)? {
                                Some(t) => {
                                    if let Some(nn) = &mut n {
                                        nn.transform(&t);
                                    }
                                }
                                None => {
                                    return Err(ev.unexpected(&el, "normal", &normal_takes()));
                                }
                            }
                        }
                    },
                    Element::Block(bb) => match bb.keyword.name {
                        "transform" => {
                            let t = ev.transform_block(bb)?;
                            if let Some(nn) = &mut n {
                                nn.transform(&t);
                            }
                        }
                        "warp" => {
                            if let Some(w) = ev.warp_block(bb)?
                                && let Some(nn) = &mut n
                            {
                                nn.warps.push(w);
                            }
                        }
                        "normal_map" => {
                            let average =
                                n.as_ref().is_some_and(|n| n.pattern.kind == Kind::Average);
                            map = Some((ev.normal_map_block(bb, average)?, bb.keyword.span));
                        }
                        "slope_map" => map = Some((ev.slope_map_block(bb)?, bb.keyword.span)),
                        "bump_map" => {
                            let (image, size) = ev.image_pattern_block(bb)?;
                            start_pattern(&mut n, Pattern::new(Kind::BumpMap(Arc::new(image))));
                            if size.is_some() {
                                bump_size = size;
                            }
                        }
                        _ => return Err(ev.unexpected(&el, "normal", &normal_takes())),
                    },
                    _ => return Err(ev.unexpected(&el, "normal", &normal_takes())),
                }
            }
            if ev.unsupported_uses > unsupported_before {
                return Ok(NormalStart::default());
            }
            let Some(mut nn) = n else {
                // `normal { }` with no pattern tilts nothing, but what it sets waits for one.
                return Ok(NormalStart {
                    normal: None,
                    bump_size,
                    accuracy,
                });
            };
            mods.apply(&mut nn.pattern);
            if let Some(l) = list {
                nn.map = Some(NormalMap::Normals(Arc::new(
                    l.into_iter()
                        .enumerate()
                        .map(|(i, e)| (i as f64, e))
                        .collect(),
                )));
            }
            if let Some((m, span)) = map {
                if nn.pattern.entries().is_some() {
                    return Err(Diagnostic::error(
                        Code::EvalMapWithBlockPattern,
                        "a map cannot be used with this pattern",
                    )
                    .at(span, "this map")
                    .help("checker, hexagon, brick and the other index patterns take their normals as a list: `checker normal { bumps } normal { dents }`"));
                }
                if nn.pattern.kind == Kind::Average && matches!(m, NormalMap::Slopes(_)) {
                    return Err(Diagnostic::error(
                        Code::EvalMapWithBlockPattern,
                        "`average` takes a normal_map, not a slope_map",
                    )
                    .at(span, "this map"));
                }
                nn.map = Some(m);
            }
            if nn.pattern.kind == Kind::Average && !matches!(nn.map, Some(NormalMap::Normals(_))) {
                return Err(Diagnostic::error(
                    Code::EvalMapWithoutPattern,
                    "`average` needs a normal_map to average",
                )
                .at(average_at, "this average has no map")
                .help("write `normal { average normal_map { [1 bumps] [1 dents] } }`"));
            }
            // POV-Ray keeps both in single precision.
            if let Some(b) = bump_size {
                nn.bump_size = b as f32 as f64;
            }
            if let Some(a) = accuracy.filter(|a| *a > 0.0) {
                nn.accuracy = a as f32 as f64;
            }
            Ok(NormalStart::of(Some(nn)))
        }
    }

    /// The normals after an index pattern (`checker normal { A } normal { B }`), commas
    /// optional; None if there are none. The entries not given tilt nothing (POV-Ray 3.7 fails
    /// on them).
    fn normal_entries(&mut self, n: usize) -> EResult<Option<Vec<Option<Normal>>>> {
        let mut out = Vec::new();
        while out.len() < n {
            match self.peek()? {
                Some(Element::Comma(_)) if !out.is_empty() => self.advance(),
                Some(Element::Block(b)) if b.keyword.name == "normal" => {
                    self.advance();
                    out.push(self.normal_block(&b)?);
                }
                _ => break,
            }
        }
        if out.is_empty() {
            return Ok(None);
        }
        out.resize(n, None);
        Ok(Some(out))
    }

    /// `normal_map { [v normal] ... }`; for `average` the value is a weight, 1 unless written.
    fn normal_map_block(&mut self, b: &Block, average: bool) -> EResult<NormalMap> {
        let entries = self.map_entries(b, "normal_map", "[0.5 bumps 0.4]", |ev| {
            let v = if average {
                ev.optional_weight(1.0)?
            } else {
                ev.expect_float("the entry's value")?
            };
            ev.skip_comma()?;
            let start = ev.defaults.normal.clone();
            Ok((v as f32 as f64, ev.normal_body(start)?.normal))
        })?;
        Ok(NormalMap::Normals(Arc::new(entries)))
    }

    /// `slope_map { [v <height, slope>] ... }` (a float is both).
    fn slope_map_block(&mut self, b: &Block) -> EResult<NormalMap> {
        let entries = self.map_entries(b, "slope_map", "[0.5 <0.5, 1>]", |ev| {
            let v = ev.expect_float("the entry's value")?;
            ev.skip_comma()?;
            let hs = ev.float_or_vector("the height and slope <h, s>")?;
            ev.expect_end("slope_map entry")?;
            Ok((v as f32 as f64, glam::DVec2::new(hs.x, hs.y)))
        })?;
        Ok(NormalMap::Slopes(Arc::new(entries)))
    }

    /// A `normal { }` as a value (`#declare N = normal { ... }`).
    pub(super) fn normal_value(&mut self, b: &Block) -> EResult<Value> {
        Ok(match self.normal_block(b)? {
            Some(n) => Value::Normal(Rc::new(n)),
            None => Value::Normal(Rc::new(Normal {
                bump_size: 0.0,
                ..Normal::new(Pattern::new(Kind::Bumps))
            })),
        })
    }
}
