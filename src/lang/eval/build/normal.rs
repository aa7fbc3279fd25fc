//! `normal { PATTERN [bump_size] modifiers }`: the shared pattern reader (pattern.rs) with the
//! normal's own words, `bump_size`, `accuracy`, `no_bump_scale`, `uv_mapping`.

use std::rc::Rc;
use std::sync::Arc;

use super::super::expr::type_error;
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::pattern::{self, MODIFIERS, Mods, Read};
use super::transform::transform_names;
use super::unsupported::unsupported;
use crate::diag::{Code, Diagnostic, Span};
use crate::lang::ast::{Block, Element};
use crate::scene::normal::{Normal, NormalMap};
use crate::scene::pattern::{Kind, Pattern};

/// What `normal { ... }` takes besides its patterns, their modifiers and transforms.
pub(super) const NORMAL_WORDS: &[&str] = &["bump_size", "accuracy", "no_bump_scale", "uv_mapping"];

fn normal_takes() -> Vec<&'static str> {
    pattern::supported_patterns()
        .chain(NORMAL_WORDS.iter().copied())
        .chain(MODIFIERS.iter().copied())
        .chain(transform_names())
        .chain(["warp"])
        .collect()
}

impl Evaluator<'_> {
    /// A `normal { ... }`; None when it uses what Prism lacks (reported).
    pub(in crate::lang::eval) fn normal_block(&mut self, b: &Block) -> EResult<Option<Normal>> {
        self.in_block(b, |ev| ev.normal_body())
    }

    /// What a normal's braces hold (a normal map's entries hold the same, without braces).
    fn normal_body(&mut self) -> EResult<Option<Normal>> {
        {
            let ev = self;
            let unsupported_before = ev.unsupported_uses;
            let mut map: Option<(NormalMap, Span)> = None;
            let mut list: Option<Vec<Option<Normal>>> = None;
            let mut average_at = Span::default();
            let mut n: Option<Normal> = None;
            let mut mods = Mods::default();
            let mut bump_size: Option<f64> = None;
            let mut accuracy: Option<f64> = None;
            let mut first = true;
            while let Some(el) = ev.next()? {
                let was_first = std::mem::replace(&mut first, false);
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
                        _ => match ev.read_pattern(k)? {
                            Read::Pattern(p) => {
                                average_at = k.span;
                                // A list of normals after an index pattern is a map of them;
                                // without one the pattern's slope tilts the normal.
                                list = match p.entries() {
                                    Some(n) => ev.normal_entries(n)?,
                                    None => None,
                                };
                                // The bump size may follow the pattern, after a comma
                                // or not.
                                ev.skip_comma()?;
                                if let Some(Element::Expr(_)) = ev.peek()? {
                                    bump_size = Some(ev.expect_float("the bump size")?);
                                }
                                let warps = n.take().map(|o| o.warps).unwrap_or_default();
                                let mut nn = Normal::new(p);
                                nn.warps = warps;
                                n = Some(nn);
                            }
                            Read::Unsupported => {
                                while ev.next()?.is_some() {}
                                return Ok(None);
                            }
                            Read::No => {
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
                        "bump_map" | "function" => {
                            ev.report(unsupported(&bb.keyword));
                            while ev.next()?.is_some() {}
                            return Ok(None);
                        }
                        _ => return Err(ev.unexpected(&el, "normal", &normal_takes())),
                    },
                    _ => return Err(ev.unexpected(&el, "normal", &normal_takes())),
                }
            }
            if ev.unsupported_uses > unsupported_before {
                return Ok(None);
            }
            let Some(mut nn) = n else {
                // `normal { }` with no pattern tilts nothing.
                return Ok(None);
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
            Ok(Some(nn))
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
            Ok((v as f32 as f64, ev.normal_body()?))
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
