//! Prism: a Whitted ray tracer for a POV-Ray-style scene language.
//!
//! Data flows one way: text → `lang` (syntax tree, then the interpreter) → `scene::Scene` →
//! `render::prepare` (accelerators, render plan) → `render::render` (a `Film`) → `output`.
// No unsafe code, but in `accel::simd` (SSE box tests and an uninitialised stack, with their
// safety argument).
#![deny(unsafe_code)]

pub mod accel;
pub mod bench;
pub mod diag;
pub mod geometry;
pub mod lang;
pub mod math;
pub mod obj;
pub mod output;
pub mod parity;
pub mod render;
pub mod scene;

pub use diag::{Diagnostic, Report};
pub use lang::eval::{Input, Limits, LoadFailure, LoadOptions, Loaded, load};
pub use output::write_image;
pub use render::{AaMethod, Antialias, Film, Prepared, RenderOptions, Stats, prepare, render};
pub use scene::Scene;
