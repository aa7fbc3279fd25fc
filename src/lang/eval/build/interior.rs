//! `interior { ... }`: the index of refraction and the fading of light through the object.

use super::super::expr::type_error;
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::unsupported::{UNSUPPORTED, unsupported};
use crate::lang::ast::{Block, Element};
use crate::lang::diagnostic::Diagnostic;
use crate::scene::Interior;

pub(super) const INTERIOR_KEYWORDS: &[&str] = &["ior", "fade_distance", "fade_power", "fade_color"];

impl Evaluator<'_> {
    pub(in crate::lang::eval) fn interior_block(
        &mut self,
        b: &Block,
        base: Interior,
    ) -> EResult<Interior> {
        self.in_block(b, |ev| {
            let mut i = base;
            let mut first = true;
            while let Some(el) = ev.next()? {
                let was_first = std::mem::replace(&mut first, false);
                match &el {
                    Element::Expr(e) if ev.is_undeclared(e) => {
                        return Err(ev.unexpected(&el, "interior", INTERIOR_KEYWORDS));
                    }
                    Element::Expr(e) if was_first => match ev.eval(e)? {
                        Value::Interior(int) => i = *int,
                        other => return Err(type_error("an interior", &other, e.span())),
                    },
                    Element::Keyword(k) => match k.name {
                        "ior" => {
                            let v = ev.expect_float("the index of refraction")?;
                            if v <= 0.0 {
                                return Err(Diagnostic::error(
                                    "prism::eval::ior",
                                    format!("an index of refraction must be positive, found {v}"),
                                )
                                .at(k.span, "here")
                                .help("glass is about 1.5, water 1.33, air 1.0"));
                            }
                            i.ior = v;
                        }
                        "fade_distance" => {
                            i.fade_distance = ev.expect_float("the fade distance")?
                        }
                        "fade_power" => i.fade_power = ev.expect_float("the fade power")?,
                        "fade_color" | "fade_colour" => {
                            i.fade_colour = ev.expect_colour("the fade colour")?.rgb
                        }
                        "caustics" | "dispersion" | "dispersion_samples" => {
                            ev.expect_float("a value")?;
                            ev.warn(
                                Diagnostic::warning(
                                    "prism::eval::ignored",
                                    format!("`{}` is ignored by Prism", k.name),
                                )
                                .at(k.span, "ignored"),
                            );
                        }
                        _ => {
                            return Err(ev.unexpected(&el, "interior", INTERIOR_KEYWORDS));
                        }
                    },
                    Element::Block(bb) if UNSUPPORTED.contains(&bb.keyword.name) => {
                        ev.report(unsupported(&bb.keyword));
                    }
                    _ => {
                        return Err(ev.unexpected(&el, "interior", INTERIOR_KEYWORDS));
                    }
                }
            }
            Ok(i)
        })
    }
}
