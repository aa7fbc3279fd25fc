//! `texture { ... }`: a pigment and a finish with their transforms; one layer per surface.

use std::sync::Arc;

use super::super::expr::type_error;
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::transform::transform_names;
use super::unsupported::{UNSUPPORTED, unsupported};
use crate::lang::ast::{Block, Element};
use crate::scene::Texture;

/// What `texture { ... }` takes besides the transforms: its two blocks and `uv_mapping`.
pub(super) const TEXTURE_WORDS: &[&str] = &["pigment", "normal", "uv_mapping", "finish"];

/// Everything `texture { ... }` takes, for its errors.
fn texture_takes() -> Vec<&'static str> {
    TEXTURE_WORDS
        .iter()
        .copied()
        .chain(transform_names())
        .collect()
}

impl Evaluator<'_> {
    pub(in crate::lang::eval) fn texture_block(
        &mut self,
        b: &Block,
        base: Option<Texture>,
    ) -> EResult<Texture> {
        self.in_block(b, |ev| {
            let mut t = base.unwrap_or_else(|| Texture {
                pigment: ev.defaults.pigment.clone().unwrap_or_default(),
                finish: ev.defaults.finish,
                normal: None,
                below: Vec::new(),
            });
            let mut first = true;
            let mut uv = false;
            while let Some(el) = ev.next()? {
                let was_first = std::mem::replace(&mut first, false);
                match &el {
                    Element::Keyword(k) if k.name == "uv_mapping" => uv = true,
                    Element::Expr(e) if ev.is_undeclared(e) => {
                        return Err(ev.unexpected(&el, "texture", &texture_takes()));
                    }
                    Element::Expr(e) if was_first => match ev.eval(e)? {
                        Value::Texture(tex) => t = (*tex).clone(),
                        other => return Err(type_error("a texture", &other, e.span())),
                    },
                    Element::Block(bb) => match bb.keyword.name {
                        "transform" => {
                            let m = ev.transform_block(bb)?;
                            t.transform(&m);
                        }
                        "pigment" => t.pigment = ev.pigment_block(bb)?,
                        "normal" => t.normal = ev.normal_block(bb)?.map(Arc::new),
                        "finish" => t.finish = ev.finish_block(bb, t.finish)?,
                        k if UNSUPPORTED.contains(&k) => ev.report(unsupported(&bb.keyword)),
                        _ => {
                            return Err(ev.unexpected(
                                &Element::Keyword(bb.keyword),
                                "texture",
                                &texture_takes(),
                            ));
                        }
                    },
                    // A patterned texture (`texture { gradient x texture_map { ... } }`)
                    // starts with its pattern: reported as the texture_map it leads to, with
                    // the rest of the block skipped.
                    Element::Keyword(k)
                        if was_first && super::pattern::is_pattern_keyword(k.name) =>
                    {
                        let mut map = None;
                        while let Some(el) = ev.next()? {
                            if let Element::Block(bb) = &el
                                && bb.keyword.name == "texture_map"
                            {
                                map.get_or_insert(bb.keyword);
                            }
                        }
                        ev.report(match map {
                            Some(m) => unsupported(&m),
                            None => unsupported(k).feature("texture_map"),
                        });
                        return Ok(t);
                    }
                    Element::Keyword(k) => match ev.transform_modifier(k)? {
                        Some(m) => t.transform(&m),
                        None => {
                            return Err(ev.unexpected(&el, "texture", &texture_takes()));
                        }
                    },
                    _ => {
                        return Err(ev.unexpected(&el, "texture", &texture_takes()));
                    }
                }
            }
            if uv {
                t.pigment.uv = true;
                if let Some(n) = &mut t.normal {
                    Arc::make_mut(n).uv = true;
                }
            }
            Ok(t)
        })
    }
}
