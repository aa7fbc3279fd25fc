//! The POV-Ray features Prism does not support, and the error that names one.

use crate::diag::{Code, Diagnostic};
use crate::lang::ast::Keyword;

/// POV-Ray features Prism does not support: a clear error instead of a syntax error.
pub(in crate::lang::eval) const UNSUPPORTED: &[&str] = &[
    "media",
    "radiosity",
    "photons",
    "rainbow",
    "parametric",
    "spline",
    "light_group",
    "subsurface",
    "scattering",
    "density",
    "projected_through",
    "lemon",
];

pub(in crate::lang::eval) fn unsupported(k: &Keyword) -> Diagnostic {
    Diagnostic::error(
        Code::UnsupportedFeature,
        format!("`{}` is a POV-Ray feature Prism does not support", k.name),
    )
    .at(k.span, "not supported")
    .feature(k.name)
    .help("see docs/porting.md for what Prism supports and how to work around the rest")
}
