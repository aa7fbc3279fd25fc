//! The scene language: text to syntax tree (`parser`), syntax tree to `scene::Scene` (`eval`),
//! and the diagnostics of both. Knows nothing of rendering.

pub mod ast;
pub mod diagnostic;
pub mod eval;
pub mod keywords;
pub mod lexer;
pub mod library;
pub mod lists;
pub mod source;
pub mod token_cache;
