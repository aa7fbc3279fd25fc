//! `finish { ... }` and its `reflection { ... }`.

use glam::DVec3;

use super::super::expr::{colour_of, type_error};
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::unsupported::{UNSUPPORTED, unsupported};
use crate::lang::ast::{Block, Element};
use crate::lang::diagnostic::Diagnostic;
use crate::scene::{Finish, Reflection};

pub(super) const FINISH_KEYWORDS: &[&str] = &[
    "ambient",
    "diffuse",
    "brilliance",
    "phong",
    "phong_size",
    "specular",
    "roughness",
    "metallic",
    "reflection",
    "conserve_energy",
    "emission",
    "crand",
    "reflection_exponent",
];

impl Evaluator<'_> {
    pub(in crate::lang::eval) fn finish_block(
        &mut self,
        b: &Block,
        base: Finish,
    ) -> EResult<Finish> {
        self.in_block(b, |ev| {
            let mut f = base;
            let mut first = true;
            while let Some(el) = ev.next()? {
                let was_first = std::mem::replace(&mut first, false);
                match &el {
                    Element::Expr(e) if ev.is_undeclared(e) => {
                        return Err(ev.unexpected(&el, "finish", FINISH_KEYWORDS));
                    }
                    Element::Expr(e) if was_first => match ev.eval(e)? {
                        Value::Finish(fin) => f = *fin,
                        other => return Err(type_error("a finish", &other, e.span())),
                    },
                    Element::Keyword(k) => match k.name {
                        "ambient" => {
                            let e = ev.expect_expr("the ambient amount", "0.1 or rgb <0.1, 0, 0>")?;
                            f.ambient = colour_of(ev.eval(&e)?, e.span())?.rgb;
                        }
                        "emission" => {
                            let e = ev.expect_expr("the emission", "0.5 or rgb <1, 0.5, 0>")?;
                            f.emission = colour_of(ev.eval(&e)?, e.span())?.rgb;
                        }
                        "diffuse" => f.diffuse = ev.expect_float("the diffuse amount")?,
                        "brilliance" => f.brilliance = ev.expect_float("the brilliance")?,
                        "phong" => f.phong = ev.expect_float("the phong amount")?,
                        "phong_size" => f.phong_size = ev.expect_float("the phong size")?,
                        "specular" => f.specular = ev.expect_float("the specular amount")?,
                        "roughness" => {
                            let r = ev.expect_float("the roughness")?;
                            if r <= 0.0 {
                                return Err(Diagnostic::error(
                                    "prism::eval::roughness",
                                    format!("roughness must be greater than 0, found {r}"),
                                )
                                .at(k.span, "here")
                                .help("small values (0.001) give tight highlights, large (0.5) broad ones"));
                            }
                            f.roughness = r;
                        }
                        "metallic" => f.metallic = ev.optional_float(1.0)?,
                        "conserve_energy" => {
                            f.conserve_energy = ev.optional_float(1.0).map(super::super::value::truthy)?;
                        }
                        "crand" => {
                            ev.expect_float("the crand amount")?;
                            ev.warn(
                                Diagnostic::warning("prism::eval::ignored", "`crand` is ignored by Prism")
                                    .at(k.span, "ignored"),
                            );
                        }
                        "reflection_exponent" => f.reflection.exponent = ev.expect_float("the reflection exponent")?,
                        "reflection" => {
                            let e = ev.expect_expr("the reflection", "0.3 or rgb <0.3, 0.3, 0.3>")?;
                            let c = colour_of(ev.eval(&e)?, e.span())?.rgb;
                            f.reflection.min = c;
                            f.reflection.max = c;
                        }
                        _ => return Err(ev.unexpected(&el, "finish", FINISH_KEYWORDS)),
                    },
                    Element::Block(bb) if bb.keyword.name == "reflection" => {
                        f.reflection = ev.reflection_block(bb, f.reflection)?;
                    }
                    Element::Block(bb) if UNSUPPORTED.contains(&bb.keyword.name) => {
                        ev.report(unsupported(&bb.keyword));
                    }
                    _ => return Err(ev.unexpected(&el, "finish", FINISH_KEYWORDS)),
                }
            }
            Ok(f)
        })
    }

    /// `reflection { [min,] max [fresnel [on]] [falloff F] [exponent E] [metallic [M]] }`.
    pub(super) fn reflection_block(&mut self, b: &Block, base: Reflection) -> EResult<Reflection> {
        self.in_block(b, |ev| {
            let mut r = base;
            let mut colours = Vec::new();
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Comma(_) => {}
                    Element::Expr(e) if colours.len() < 2 => {
                        colours.push(colour_of(ev.eval(e)?, e.span())?.rgb);
                    }
                    Element::Keyword(k) => match k.name {
                        "fresnel" => {
                            r.fresnel = ev.optional_float(1.0).map(super::super::value::truthy)?
                        }
                        "falloff" => r.falloff = ev.expect_float("the falloff")?,
                        "exponent" => r.exponent = ev.expect_float("the exponent")?,
                        "metallic" => r.metallic = ev.optional_float(1.0)?,
                        _ => {
                            return Err(ev.unexpected(
                                &el,
                                "reflection",
                                &["fresnel", "falloff", "exponent", "metallic"],
                            ));
                        }
                    },
                    _ => {
                        return Err(ev.unexpected(
                            &el,
                            "reflection",
                            &["fresnel", "falloff", "exponent", "metallic"],
                        ));
                    }
                }
            }
            match colours.as_slice() {
                [max] if r.fresnel => {
                    r.min = DVec3::ZERO;
                    r.max = *max;
                }
                [only] => {
                    r.min = *only;
                    r.max = *only;
                }
                [min, max] => {
                    r.min = *min;
                    r.max = *max;
                }
                _ => {}
            }
            Ok(r)
        })
    }
}
