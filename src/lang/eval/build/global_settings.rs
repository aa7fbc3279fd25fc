//! `global_settings { ... }`: gamma, ambient light, trace depth and bailout.

use super::super::{EResult, Evaluator};
use super::unsupported::{UNSUPPORTED, unsupported};
use crate::lang::ast::{Block, Element};
use crate::lang::diagnostic::Diagnostic;

pub(super) const GLOBAL_KEYWORDS: &[&str] = &[
    "assumed_gamma",
    "ambient_light",
    "max_trace_level",
    "adc_bailout",
];

impl Evaluator<'_> {
    pub(super) fn global_settings(&mut self, b: &Block) -> EResult<()> {
        self.in_block(b, |ev| {
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Keyword(k) => match k.name {
                        "assumed_gamma" => {
                            let g = ev.expect_float("the assumed gamma")?;
                            if g <= 0.0 {
                                return Err(Diagnostic::error(
                                    "prism::eval::gamma",
                                    format!("assumed_gamma must be positive, found {g}"),
                                )
                                .at(k.span, "here")
                                .help(
                                    "use assumed_gamma 1.0 for linear, physically based colours",
                                ));
                            }
                            ev.scene.settings.assumed_gamma = Some(g);
                        }
                        "ambient_light" => {
                            let c = ev.expect_colour("the ambient light colour")?;
                            ev.scene.settings.ambient_light = c.rgb;
                        }
                        "max_trace_level" => {
                            let n = ev.expect_float("the maximum trace level")?;
                            if n.is_nan() || n < 1.0 {
                                return Err(Diagnostic::error(
                                    "prism::eval::trace_level",
                                    format!("max_trace_level must be at least 1, found {n}"),
                                )
                                .at(k.span, "here"));
                            }
                            ev.scene.settings.max_trace_level = n.min(256.0) as u32;
                        }
                        "adc_bailout" => {
                            ev.scene.settings.adc_bailout =
                                ev.expect_float("the bailout weight")?;
                        }
                        "charset" | "hf_gray_16" | "irid_wavelength" | "max_intersections"
                        | "number_of_waves" | "noise_generator" => {
                            // Settings that change nothing Prism draws: read and ignore.
                            if let Some(Element::Expr(_)) = ev.peek()? {
                                ev.advance();
                            }
                            ev.warn(
                                Diagnostic::warning(
                                    "prism::eval::ignored_setting",
                                    format!("`{}` is ignored by Prism", k.name),
                                )
                                .at(k.span, "ignored"),
                            );
                        }
                        _ => return Err(ev.unexpected(&el, "global_settings", GLOBAL_KEYWORDS)),
                    },
                    Element::Block(bb) if UNSUPPORTED.contains(&bb.keyword.name) => {
                        ev.report(unsupported(&bb.keyword));
                    }
                    _ => return Err(ev.unexpected(&el, "global_settings", GLOBAL_KEYWORDS)),
                }
            }
            Ok(())
        })
    }
}
