//! `fog { [Declared] [fog_type 1|2] distance D COLOUR [turbulence T] [turb_depth d] [octaves N]
//! [omega o] [lambda l] [fog_offset h] [fog_alt a] [up <v>] [transforms] }`.

use std::rc::Rc;

use super::super::expr::{colour_of, type_error};
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::transform::transform_names;
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::{Block, Element};
use crate::scene::fog::Fog;
use crate::scene::pattern::noise::Octaves;

fn fog_takes() -> Vec<&'static str> {
    [
        "fog_type",
        "distance",
        "color",
        "rgb",
        "turbulence",
        "turb_depth",
        "octaves",
        "omega",
        "lambda",
        "fog_offset",
        "fog_alt",
        "up",
    ]
    .into_iter()
    .chain(transform_names())
    .collect()
}

impl Evaluator<'_> {
    pub(super) fn fog_block(&mut self, b: &Block) -> EResult<Fog> {
        self.in_block(b, |ev| {
            let mut fog = Fog::default();
            let (mut turb, mut octaves, mut omega, mut lambda) = (None, 6.0, 0.5, 2.0);
            let mut first = true;
            while let Some(el) = ev.next()? {
                let was_first = std::mem::replace(&mut first, false);
                match &el {
                    Element::Expr(e) if ev.is_undeclared(e) => {
                        return Err(ev.unexpected(&el, "fog", &fog_takes()));
                    }
                    Element::Expr(e) => match ev.eval(e)? {
                        Value::Fog(f) if was_first => {
                            fog = (*f).clone();
                            if let Some((t, o)) = fog.turbulence {
                                turb = Some(t);
                                (octaves, omega, lambda) = (f64::from(o.octaves), o.omega, o.lambda);
                            }
                        }
                        v @ (Value::Colour(_) | Value::Vector(_) | Value::Float(_)) => {
                            fog.colour = colour_of(v, e.span())?;
                        }
                        other => return Err(type_error("a fog or its colour", &other, e.span())),
                    },
                    Element::Keyword(k) => match k.name {
                        "fog_type" => {
                            let n = ev.expect_float("the fog type (1 or 2)")?;
                            fog.ground = match n as i64 {
                                1 => false,
                                2 => true,
                                _ => {
                                    return Err(Diagnostic::error(
                                        Code::EvalUnexpected,
                                        format!("fog_type {n} does not exist: 1 is constant fog, 2 ground fog"),
                                    )
                                    .at(k.span, "this fog type"));
                                }
                            };
                        }
                        "distance" => fog.distance = ev.expect_float("the fog's distance")?,
                        "turbulence" => turb = Some(ev.float_or_vector("the turbulence")?),
                        "turb_depth" => fog.turb_depth = ev.expect_float("the turbulence depth")?,
                        "octaves" => octaves = ev.expect_float("the octaves")?,
                        "omega" => omega = ev.expect_float("omega")?,
                        "lambda" => lambda = ev.expect_float("lambda")?,
                        "fog_offset" => fog.offset = ev.expect_float("the fog's offset")?,
                        "fog_alt" => fog.alt = ev.expect_float("the fog's altitude")?,
                        "up" => fog.up = ev.expect_vector("the fog's up direction")?,
                        _ => match ev.transform_modifier(k)? {
                            // A fog's transforms turn its up direction.
                            Some(t) => fog.up = t.vector(fog.up),
                            None => return Err(ev.unexpected(&el, "fog", &fog_takes())),
                        },
                    },
                    Element::Block(bb) if bb.keyword.name == "transform" => {
                        let t = ev.transform_block(bb)?;
                        fog.up = t.vector(fog.up);
                    }
                    _ => return Err(ev.unexpected(&el, "fog", &fog_takes())),
                }
            }
            fog.up = fog.up.normalize_or(glam::DVec3::Y);
            fog.turbulence = turb.map(|t| (t, Octaves::new(octaves, omega, lambda)));
            Ok(fog)
        })
    }

    /// `#declare F = fog { ... }`.
    pub(super) fn fog_value(&mut self, b: &Block) -> EResult<Value> {
        Ok(Value::Fog(Rc::new(self.fog_block(b)?)))
    }
}
