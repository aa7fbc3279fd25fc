//! `sky_sphere { [Declared] pigment { } ... [emission C] [transforms] }`: the layers of the
//! sky, the last written on top; its transforms turn the whole sky, each pigment's its own.

use std::rc::Rc;

use super::super::expr::type_error;
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::transform::transform_names;
use crate::lang::ast::{Block, Element};
use crate::scene::sky::SkySphere;

fn sky_takes() -> Vec<&'static str> {
    ["pigment", "emission"]
        .into_iter()
        .chain(transform_names())
        .collect()
}

impl Evaluator<'_> {
    pub(super) fn sky_sphere_block(&mut self, b: &Block) -> EResult<SkySphere> {
        self.in_block(b, |ev| {
            let mut sky = SkySphere::default();
            let mut first = true;
            while let Some(el) = ev.next()? {
                let was_first = std::mem::replace(&mut first, false);
                match &el {
                    Element::Expr(e) if was_first && !ev.is_undeclared(e) => match ev.eval(e)? {
                        Value::Sky(s) => sky = (*s).clone(),
                        other => return Err(type_error("a sky_sphere", &other, e.span())),
                    },
                    Element::Block(bb) if bb.keyword.name == "pigment" => {
                        sky.pigments.push(ev.pigment_block(bb)?);
                    }
                    Element::Block(bb) if bb.keyword.name == "transform" => {
                        let t = ev.transform_block(bb)?;
                        sky.transform(&t);
                    }
                    Element::Keyword(k) if k.name == "emission" => {
                        sky.emission = ev.expect_colour("the sky's emission")?.rgb;
                    }
                    Element::Keyword(k) => match ev.transform_modifier(k)? {
                        Some(t) => sky.transform(&t),
                        None => return Err(ev.unexpected(&el, "sky_sphere", &sky_takes())),
                    },
                    _ => return Err(ev.unexpected(&el, "sky_sphere", &sky_takes())),
                }
            }
            Ok(sky)
        })
    }

    /// `#declare S = sky_sphere { ... }`.
    pub(super) fn sky_value(&mut self, b: &Block) -> EResult<Value> {
        Ok(Value::Sky(Rc::new(self.sky_sphere_block(b)?)))
    }
}
