//! `finish { ... }` and its `reflection { ... }`.

use glam::DVec3;

use super::super::expr::colour_of;
use super::super::value::{Value, truthy};
use super::super::{EResult, Evaluator};
use super::table::{Declared, Entry, Table};
use super::unsupported::{UNSUPPORTED, unsupported};
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::{Block, Element};
use crate::scene::material::Irid;
use crate::scene::{Finish, Reflection};

/// The finish's keywords.
pub(super) const FINISH: Table<Finish> = Table {
    block: "finish",
    transforms: false,
    entries: &[
        Entry::takes("ambient", |ev, _, f| {
            let e = ev.expect_expr("the ambient amount", "0.1 or rgb <0.1, 0, 0>")?;
            f.ambient = colour_of(ev.eval(&e)?, e.span())?.rgb;
            Ok(())
        }),
        Entry::takes("diffuse", |ev, k, f| {
            f.diffuse = ev.expect_float("the diffuse amount")?;
            // POV-Ray 3.7's `diffuse Front, Back`: light through the surface from behind.
            if let Some(Element::Comma(_)) = ev.peek()? {
                ev.advance();
                let e = ev.expect_expr("the backside diffuse amount", "0.2")?;
                ev.float(&e, "the backside diffuse amount")?;
                ev.report(
                    Diagnostic::error(
                        Code::UnsupportedFeature,
                        "`diffuse`'s backside amount is a POV-Ray feature Prism does not support",
                    )
                    .at(k.span.to(e.span()), "not supported")
                    .feature("diffuse backside")
                    .help("see docs/porting.md for what Prism supports"),
                );
            }
            Ok(())
        }),
        Entry::takes("brilliance", |ev, _, f| {
            f.brilliance = ev.expect_float("the brilliance")?;
            Ok(())
        }),
        Entry::takes("phong", |ev, _, f| {
            f.phong = ev.expect_float("the phong amount")?;
            Ok(())
        }),
        Entry::takes("phong_size", |ev, _, f| {
            f.phong_size = ev.expect_float("the phong size")?;
            Ok(())
        }),
        Entry::takes("specular", |ev, _, f| {
            f.specular = ev.expect_float("the specular amount")?;
            Ok(())
        }),
        Entry::takes("roughness", |ev, k, f| {
            let r = ev.expect_float("the roughness")?;
            if r <= 0.0 {
                return Err(Diagnostic::error(
                    Code::EvalRoughness,
                    format!("roughness must be greater than 0, found {r}"),
                )
                .at(k.span, "here")
                .help("small values (0.001) give tight highlights, large (0.5) broad ones"));
            }
            f.roughness = r;
            Ok(())
        }),
        Entry::takes("metallic", |ev, _, f| {
            f.metallic = ev.optional_float(1.0)?;
            Ok(())
        }),
        Entry::takes("reflection", |ev, _, f| {
            let e = ev.expect_expr("the reflection", "0.3 or rgb <0.3, 0.3, 0.3>")?;
            let c = colour_of(ev.eval(&e)?, e.span())?.rgb;
            f.reflection.min = c;
            f.reflection.max = c;
            Ok(())
        }),
        Entry::takes("conserve_energy", |ev, _, f| {
            f.conserve_energy = ev.optional_float(1.0).map(truthy)?;
            Ok(())
        }),
        Entry::takes("emission", |ev, _, f| {
            let e = ev.expect_expr("the emission", "0.5 or rgb <1, 0.5, 0>")?;
            f.emission = colour_of(ev.eval(&e)?, e.span())?.rgb;
            Ok(())
        }),
        Entry::takes("crand", |ev, k, _| {
            ev.expect_float("the crand amount")?;
            ev.warn(
                Diagnostic::warning(Code::EvalIgnored, "`crand` is ignored by Prism")
                    .at(k.span, "ignored"),
            );
            Ok(())
        }),
        Entry::takes("reflection_exponent", |ev, _, f| {
            f.reflection.exponent = ev.expect_float("the reflection exponent")?;
            Ok(())
        }),
    ],
};

/// The keywords of a finish's `reflection { ... }`.
pub(super) const REFLECTION: Table<Reflection> = Table {
    block: "reflection",
    transforms: false,
    entries: &[
        Entry::takes("fresnel", |ev, _, r| {
            r.fresnel = ev.optional_float(1.0).map(truthy)?;
            Ok(())
        }),
        Entry::takes("falloff", |ev, _, r| {
            r.falloff = ev.expect_float("the falloff")?;
            Ok(())
        }),
        Entry::takes("exponent", |ev, _, r| {
            r.exponent = ev.expect_float("the exponent")?;
            Ok(())
        }),
        Entry::takes("metallic", |ev, _, r| {
            r.metallic = ev.optional_float(1.0)?;
            Ok(())
        }),
    ],
};

impl Evaluator<'_> {
    pub(in crate::lang::eval) fn finish_block(
        &mut self,
        b: &Block,
        base: Finish,
    ) -> EResult<Finish> {
        self.in_block(b, |ev| {
            let mut f = base;
            let declared: Declared<Finish> = ("a finish", |v| match v {
                Value::Finish(f) => Ok(*f),
                other => Err(other),
            });
            ev.read_by_table(&FINISH, &mut f, declared, |ev, el, f| {
                match el {
                    Element::Block(bb) if bb.keyword.name == "reflection" => {
                        f.reflection = ev.reflection_block(bb, f.reflection)?;
                    }
                    Element::Block(bb) if bb.keyword.name == "irid" => {
                        f.irid = Some(ev.irid_block(bb)?);
                    }
                    Element::Block(bb) if UNSUPPORTED.contains(&bb.keyword.name) => {
                        ev.report(unsupported(&bb.keyword));
                    }
                    _ => return Ok(false),
                }
                Ok(true)
            })?;
            Ok(f)
        })
    }

    /// `irid { amount [thickness T] [turbulence V] }` (the amount first; of a vector
    /// turbulence only x counts, as in POV-Ray).
    fn irid_block(&mut self, b: &Block) -> EResult<Irid> {
        self.in_block(b, |ev| {
            let mut irid = Irid {
                amount: ev.expect_float("the iridescence's amount")? as f32 as f64,
                thickness: 0.0,
                turbulence: 0.0,
            };
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Keyword(k) if k.name == "thickness" => {
                        irid.thickness = ev.expect_float("the film's thickness")? as f32 as f64;
                    }
                    Element::Keyword(k) if k.name == "turbulence" => {
                        irid.turbulence =
                            ev.float_or_vector("the film's turbulence")?.x as f32 as f64;
                    }
                    _ => {
                        return Err(ev.unexpected(&el, "irid", &["thickness", "turbulence"]));
                    }
                }
            }
            Ok(irid)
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
                    Element::Keyword(k) => match REFLECTION.get(k.name) {
                        Some(read) => read(ev, k, &mut r)?,
                        None => return Err(ev.unexpected_in(&el, &REFLECTION)),
                    },
                    _ => return Err(ev.unexpected_in(&el, &REFLECTION)),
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
