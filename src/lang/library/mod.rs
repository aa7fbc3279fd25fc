//! Prism's bundled include files, searched after the scene's folder and the include paths, and
//! where an installed POV-Ray keeps its own (`installed`).

pub mod installed;

/// The text of a bundled include file, by the name a scene includes it with.
pub fn file(name: &str) -> Option<&'static str> {
    match name {
        "colors.inc" => Some(include_str!("colors.inc")),
        _ => None,
    }
}

/// The names of the bundled files.
pub const FILES: &[&str] = &["colors.inc"];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_file_is_there() {
        for f in FILES {
            assert!(file(f).is_some(), "{f}");
        }
        assert!(file("nope.inc").is_none());
    }
}
