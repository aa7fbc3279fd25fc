//! Prism's bundled include files, searched after the scene's folder and the include paths.

/// The text of a bundled include file, by the name a scene includes it with.
pub fn file(_name: &str) -> Option<&'static str> {
    None
}
