//! `global_settings { ... }`: gamma, ambient light, trace depth and bailout.

use super::super::{EResult, Evaluator};
use super::table::{Entry, Table};
use super::unsupported::{UNSUPPORTED, unsupported};
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::{Block, Element, Keyword};

/// The settings' keywords; what they set is the scene's, so the table's value is `()`.
pub(super) const GLOBAL_SETTINGS: Table<()> = Table {
    block: "global_settings",
    transforms: false,
    entries: &[
        Entry::takes("assumed_gamma", |ev, k, _| {
            let g = ev.expect_float("the assumed gamma")?;
            if g <= 0.0 {
                return Err(Diagnostic::error(
                    Code::EvalGamma,
                    format!("assumed_gamma must be positive, found {g}"),
                )
                .at(k.span, "here")
                .help("use assumed_gamma 1.0 for linear, physically based colours"));
            }
            ev.scene.settings.assumed_gamma = Some(g);
            Ok(())
        }),
        Entry::takes("ambient_light", |ev, _, _| {
            let c = ev.expect_colour("the ambient light colour")?;
            ev.scene.settings.ambient_light = c.rgb;
            Ok(())
        }),
        Entry::takes("max_trace_level", |ev, k, _| {
            let n = ev.expect_float("the maximum trace level")?;
            if n.is_nan() || n < 1.0 {
                return Err(Diagnostic::error(
                    Code::EvalTraceLevel,
                    format!("max_trace_level must be at least 1, found {n}"),
                )
                .at(k.span, "here"));
            }
            ev.scene.settings.max_trace_level = n.min(256.0) as u32;
            Ok(())
        }),
        Entry::takes("adc_bailout", |ev, _, _| {
            ev.scene.settings.adc_bailout = ev.expect_float("the bailout weight")?;
            Ok(())
        }),
        Entry::takes("charset", |ev, k, _| {
            // Its argument is a keyword: `charset utf8`.
            if let Some(Element::Keyword(w)) = ev.peek()?
                && matches!(w.name, "ascii" | "utf8" | "sys")
            {
                ev.advance();
            }
            ignored(ev, k, &mut ())
        }),
        Entry::takes("hf_gray_16", ignored),
        Entry::takes("irid_wavelength", |ev, _, _| {
            let e = ev.expect_expr("the wavelengths", "rgb <0.70, 0.52, 0.48>")?;
            ev.scene.settings.irid_wavelength =
                super::super::expr::colour_of(ev.eval(&e)?, e.span())?.rgb;
            Ok(())
        }),
        Entry::takes("max_intersections", ignored),
        Entry::takes("number_of_waves", ignored),
        Entry::takes("noise_generator", |ev, k, _| {
            let n = ev.expect_float("the noise generator (1, 2 or 3)")?;
            ev.set_noise_generator(n, k.span)
        }),
        // The scale of `subsurface` (itself unsupported): nothing else uses it.
        Entry::takes("mm_per_unit", ignored),
    ],
};

/// A setting that changes nothing Prism draws: read and ignored.
fn ignored(ev: &mut Evaluator<'_>, k: &Keyword, _: &mut ()) -> EResult<()> {
    if let Some(Element::Expr(_)) = ev.peek()? {
        ev.advance();
    }
    ev.warn(
        Diagnostic::warning(
            Code::EvalIgnoredSetting,
            format!("`{}` is ignored by Prism", k.name),
        )
        .at(k.span, "ignored"),
    );
    Ok(())
}

impl Evaluator<'_> {
    pub(super) fn global_settings(&mut self, b: &Block) -> EResult<()> {
        self.in_block(b, |ev| {
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Keyword(k) => match GLOBAL_SETTINGS.get(k.name) {
                        Some(read) => read(ev, k, &mut ())?,
                        None => return Err(ev.unexpected_in(&el, &GLOBAL_SETTINGS)),
                    },
                    Element::Block(bb) if UNSUPPORTED.contains(&bb.keyword.name) => {
                        ev.report(unsupported(&bb.keyword));
                    }
                    _ => return Err(ev.unexpected_in(&el, &GLOBAL_SETTINGS)),
                }
            }
            Ok(())
        })
    }
}
