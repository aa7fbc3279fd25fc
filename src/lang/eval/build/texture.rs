//! `texture { ... }`: a pigment and a finish with their transforms; one layer per surface.

use std::sync::Arc;

use super::super::expr::type_error;
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::pattern::{MODIFIERS, Mods, Read};
use super::transform::transform_names;
use super::unsupported::{UNSUPPORTED, unsupported};
use crate::diag::{Code, Diagnostic, Span};
use crate::lang::ast::{Block, Element};
use crate::scene::Texture;
use crate::scene::pattern::{Kind, Pattern, Warps};
use crate::scene::texture::TextureMap;

/// What `texture { ... }` takes besides the transforms: its two blocks and `uv_mapping`.
pub(super) const TEXTURE_WORDS: &[&str] = &["pigment", "normal", "uv_mapping", "finish", "tiles"];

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
        self.in_block(b, |ev| ev.texture_body(base))
    }

    /// What a texture's braces hold (a texture map's entries hold the same, without braces).
    fn texture_body(&mut self, base: Option<Texture>) -> EResult<Texture> {
        {
            let ev = self;
            let mut t = base.unwrap_or_else(|| ev.defaults.plain_texture());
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
                    Element::Block(bb) if was_first && bb.keyword.name == "tiles" => {
                        let tiles = ev.tiles_block(bb)?;
                        return ev.patterned_rest(tiles, bb.keyword.span);
                    }
                    Element::Block(bb) if was_first && bb.keyword.name == "material_map" => {
                        let (image, textures) = ev.material_map_block(bb)?;
                        let count = textures.len();
                        let map = TextureMap {
                            pattern: Pattern::new(Kind::MaterialMap {
                                image: Arc::new(image),
                                count,
                            }),
                            warps: Warps::default(),
                            entries: textures
                                .into_iter()
                                .enumerate()
                                .map(|(i, t)| (i as f64, t))
                                .collect(),
                        };
                        return ev.patterned_rest(map, bb.keyword.span);
                    }
                    // A patterned texture (`texture { gradient x texture_map { ... } }`)
                    // starts with its pattern; the rest of the block is its.
                    Element::Keyword(_) | Element::Block(_)
                        if was_first && super::pattern::starts_pattern(&el) =>
                    {
                        return match ev.read_pattern_at(&el)? {
                            Read::Pattern(p) => ev.patterned_texture(p, el.span()),
                            _ => {
                                while ev.next()?.is_some() {}
                                Ok(t)
                            }
                        };
                    }
                    Element::Block(bb) => match bb.keyword.name {
                        "transform" => {
                            let m = ev.transform_block(bb)?;
                            t.transform(&m);
                        }
                        "pigment" => t.pigment = ev.pigment_over(bb, &t.pigment)?,
                        "normal" => t.normal = ev.normal_over(bb, t.normal.as_deref())?,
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
        }
    }

    /// The rest of a patterned texture's block after its pattern: the list of textures after an
    /// index pattern, `texture_map`, the pattern's modifiers, transforms and warps.
    fn patterned_texture(&mut self, pattern: Pattern, at: Span) -> EResult<Texture> {
        let mut list = Vec::new();
        if let Some(n) = pattern.entries() {
            while list.len() < n {
                match self.peek()? {
                    Some(Element::Comma(_)) if !list.is_empty() => self.advance(),
                    Some(Element::Block(b)) if b.keyword.name == "texture" => {
                        self.advance();
                        list.push(self.texture_block(&b, None)?);
                    }
                    _ => break,
                }
            }
        }
        let mut map = TextureMap {
            pattern,
            warps: Warps::default(),
            entries: list
                .into_iter()
                .enumerate()
                .map(|(i, t)| (i as f64, t))
                .collect(),
        };
        let given = !map.entries.is_empty();
        if given {
            // The entries a list leaves out are the default texture.
            let n = map.pattern.entries().unwrap_or(0);
            while map.entries.len() < n {
                let i = map.entries.len() as f64;
                map.entries.push((i, self.defaults.plain_texture()));
            }
        }
        self.patterned_rest(map, at)
    }

    /// A patterned texture's modifiers, up to the end of its block; `at` is where its pattern
    /// was named, for the error when it has no entries.
    fn patterned_rest(&mut self, mut map: TextureMap, at: Span) -> EResult<Texture> {
        let mut mods = Mods::default();
        let takes = || {
            ["texture_map"]
                .into_iter()
                .chain(MODIFIERS.iter().copied())
                .chain(transform_names())
                .chain(["warp"])
                .collect::<Vec<_>>()
        };
        while let Some(el) = self.next()? {
            match &el {
                Element::Block(bb) => match bb.keyword.name {
                    "texture_map" => {
                        if map.pattern.entries().is_some() {
                            return Err(Diagnostic::error(
                                Code::EvalMapWithBlockPattern,
                                "a map cannot be used with this pattern",
                            )
                            .at(bb.keyword.span, "this map")
                            .help("checker, hexagon, brick and the other index patterns take their textures as a list: `checker texture { A } texture { B }`"));
                        }
                        let average = map.pattern.kind == Kind::Average;
                        map.entries = self.map_entries(
                            bb,
                            "texture_map",
                            "[0 T_Stone1] [1 T_Wood2]",
                            |ev| {
                                let v = if average {
                                    ev.optional_weight(1.0)?
                                } else {
                                    ev.expect_float("the entry's value")?
                                };
                                ev.skip_comma()?;
                                Ok((v as f32 as f64, ev.texture_body(None)?))
                            },
                        )?;
                    }
                    "transform" => {
                        let t = self.transform_block(bb)?;
                        map.warps.transform(&t);
                    }
                    "warp" => {
                        if let Some(w) = self.warp_block(bb)? {
                            map.warps.push(w);
                        }
                    }
                    _ => return Err(self.unexpected(&el, "texture", &takes())),
                },
                Element::Keyword(k) => {
                    if k.name == "no_bump_scale" || self.read_pattern_modifier(k, &mut mods)? {
                        continue;
                    }
                    match self.transform_modifier(k)? {
                        Some(t) => map.warps.transform(&t),
                        None => return Err(self.unexpected(&el, "texture", &takes())),
                    }
                }
                _ => return Err(self.unexpected(&el, "texture", &takes())),
            }
        }
        mods.apply(&mut map.pattern);
        if map.entries.is_empty() {
            return Err(Diagnostic::error(
                Code::EvalMapWithoutPattern,
                "a patterned texture needs a texture_map",
            )
            .at(at, "this pattern picks no textures")
            .help("write `texture { gradient x texture_map { [0 T1] [1 T2] } }`"));
        }
        Ok(Texture {
            map: Some(Arc::new(map)),
            ..Texture::default()
        })
    }

    /// `tiles { texture { A } ... tile2 texture { B } ... }`: a checker of two textures, A
    /// where the checker is 1 (several textures in a tile are its layers).
    fn tiles_block(&mut self, b: &Block) -> EResult<TextureMap> {
        self.in_block(b, |ev| {
            let mut tiles: [Option<Texture>; 2] = [None, None];
            let mut second = false;
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Keyword(k) if k.name == "tile2" && !second => second = true,
                    Element::Block(bb) if bb.keyword.name == "texture" => {
                        let t = ev.texture_block(bb, None)?;
                        let slot = &mut tiles[second as usize];
                        *slot = Some(match slot.take() {
                            Some(under) => t.over(under),
                            None => t,
                        });
                    }
                    _ => return Err(ev.unexpected(&el, "tiles", &["texture", "tile2"])),
                }
            }
            let [Some(first), Some(other)] = tiles else {
                return Err(Diagnostic::error(
                    Code::EvalMapEntry,
                    "tiles needs a texture for each tile",
                )
                .at(b.span, "a tile has no texture")
                .help("write `tiles { texture { A } tile2 texture { B } }`"));
            };
            Ok(TextureMap {
                pattern: Pattern::new(Kind::Block(crate::scene::pattern::Block::Checker)),
                warps: Warps::default(),
                entries: vec![(0.0, other), (1.0, first)],
            })
        })
    }
}
