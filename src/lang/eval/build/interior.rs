//! `interior { ... }`: the index of refraction and the fading of light through the object.

use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::table::{Declared, Entry, Table};
use super::unsupported::{UNSUPPORTED, unsupported};
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::{Block, Element, Keyword};
use crate::scene::Interior;

/// The interior's keywords.
pub(super) const INTERIOR: Table<Interior> = Table {
    block: "interior",
    transforms: false,
    entries: &[
        Entry::takes("ior", |ev, k, i| {
            let v = ev.expect_float("the index of refraction")?;
            if v <= 0.0 {
                return Err(Diagnostic::error(
                    Code::EvalIor,
                    format!("an index of refraction must be positive, found {v}"),
                )
                .at(k.span, "here")
                .help("glass is about 1.5, water 1.33, air 1.0"));
            }
            i.ior = v;
            Ok(())
        }),
        Entry::takes("fade_distance", |ev, _, i| {
            i.fade_distance = ev.expect_float("the fade distance")?;
            Ok(())
        }),
        Entry::takes("fade_power", |ev, _, i| {
            i.fade_power = ev.expect_float("the fade power")?;
            Ok(())
        }),
        Entry::takes("fade_color", fade_colour),
        Entry::takes("fade_colour", fade_colour),
        Entry::takes("caustics", |ev, _, i| {
            i.caustics = ev.expect_float("the caustics")? * 45.0;
            Ok(())
        }),
        Entry::takes("dispersion", ignored),
        Entry::takes("dispersion_samples", ignored),
    ],
};

fn fade_colour(ev: &mut Evaluator<'_>, _: &Keyword, i: &mut Interior) -> EResult<()> {
    i.fade_colour = ev.expect_colour("the fade colour")?.rgb;
    Ok(())
}

/// A photon setting, which changes nothing Prism draws: its value is read and ignored.
fn ignored(ev: &mut Evaluator<'_>, k: &Keyword, _: &mut Interior) -> EResult<()> {
    ev.expect_float("a value")?;
    ev.warn(
        Diagnostic::warning(
            Code::EvalIgnored,
            format!("`{}` is ignored by Prism", k.name),
        )
        .at(k.span, "ignored"),
    );
    Ok(())
}

impl Evaluator<'_> {
    pub(in crate::lang::eval) fn interior_block(
        &mut self,
        b: &Block,
        base: Interior,
    ) -> EResult<Interior> {
        self.in_block(b, |ev| {
            let mut i = base;
            let declared: Declared<Interior> = ("an interior", |v| match v {
                Value::Interior(i) => Ok(*i),
                other => Err(other),
            });
            ev.read_by_table(&INTERIOR, &mut i, declared, |ev, el, _| match el {
                Element::Block(bb) if UNSUPPORTED.contains(&bb.keyword.name) => {
                    ev.report(unsupported(&bb.keyword));
                    Ok(true)
                }
                _ => Ok(false),
            })?;
            Ok(i)
        })
    }
}
