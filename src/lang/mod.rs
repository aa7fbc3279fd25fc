//! The scene language: text to syntax tree (`parser`), syntax tree to `scene::Scene` (`eval`),
//! reporting through `crate::diag`. Knows nothing of rendering.

pub mod ast;
pub mod directives;
pub mod eval;
pub mod keywords;
pub mod lexer;
pub mod library;
pub mod lists;
pub mod token_cache;
