//! `normal { PATTERN [bump_size] modifiers }`: the shared pattern reader (pattern.rs) with the
//! normal's own words, `bump_size`, `accuracy`, `no_bump_scale`, `uv_mapping`.

use std::rc::Rc;

use super::super::expr::type_error;
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::pattern::{self, MODIFIERS, Mods, Read};
use super::transform::transform_names;
use super::unsupported::unsupported;
use crate::lang::ast::{Block, Element};
use crate::scene::normal::Normal;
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
        self.in_block(b, |ev| {
            let unsupported_before = ev.unsupported_uses;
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
                                if p.entries().is_some() {
                                    // A list of normals after an index pattern is a map of
                                    // normals, which Prism lacks; without one the pattern's
                                    // slope tilts the normal.
                                    if let Some(Element::Block(bb)) = ev.peek()?
                                        && bb.keyword.name == "normal"
                                    {
                                        ev.report(unsupported(&bb.keyword).feature("normal_map"));
                                        while ev.next()?.is_some() {}
                                        return Ok(None);
                                    }
                                }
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
                        "normal_map" | "slope_map" | "bump_map" | "function" => {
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
            // POV-Ray keeps both in single precision.
            if let Some(b) = bump_size {
                nn.bump_size = b as f32 as f64;
            }
            if let Some(a) = accuracy.filter(|a| *a > 0.0) {
                nn.accuracy = a as f32 as f64;
            }
            Ok(Some(nn))
        })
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
