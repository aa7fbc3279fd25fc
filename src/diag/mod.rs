//! Spans, the source map and diagnostics: what every stage uses to point back at the scene text
//! and to report a problem. Below every other module of the crate: it imports none of them.

mod code;
pub mod diagnostic;
pub mod source;
mod suggest;

pub use code::Code;
pub use diagnostic::{Diagnostic, Report, Severity, TraceStep, unsupported_features};
pub use source::{SourceFile, SourceMap, SourceRef, Span};
pub use suggest::{edit_distance, suggest};
