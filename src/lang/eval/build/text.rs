//! `text { ttf "font.ttf" "string" thickness, offset ... }`: the font found like an include,
//! read once per run, the string laid out by `scene::font`.

use std::path::PathBuf;
use std::sync::Arc;

use glam::DVec3;

use super::super::{EResult, Evaluator, Resolved};
use super::object::ObjectOrLight;
use crate::diag::{Code, Diagnostic, SourceRef, Span};
use crate::geometry::transform::Transform;
use crate::geometry::{Shape, Text};
use crate::lang::ast::{Block, Element};
use crate::scene::font::Font;
use crate::scene::{Geometry, Object};

/// POV-Ray turns every text object by this much (degrees about x, y and z) before anything
/// else, so that rays do not line up with the glyphs' straight edges.
const TILT: f64 = 0.001;

const FONT_HELP: &str = "POV-Ray's fonts (timrom.ttf, cyrvetic.ttf, crystal.ttf, povlogo.ttf) are in its include folder; put a font beside the scene or in an --include-path folder";

impl Evaluator<'_> {
    pub(super) fn text_block(&mut self, b: &Block) -> EResult<ObjectOrLight> {
        self.count_object(b.span)?;
        let obj = self.in_block(b, |ev| {
            match ev.peek()? {
                Some(Element::Keyword(k)) if k.name == "ttf" => ev.advance(),
                Some(el) => {
                    return Err(Diagnostic::error(
                        Code::EvalExpectedValue,
                        "a text object starts with `ttf` and its font file",
                    )
                    .at(el.span(), "`ttf \"font.ttf\"` is expected here")
                    .help("write text { ttf \"timrom.ttf\" \"Hello\" 1, 0 }"));
                }
                None => {
                    return Err(Diagnostic::error(
                        Code::EvalExpectedValue,
                        "a text object needs `ttf`, its font file, the string, thickness and offset",
                    )
                    .at(ev.end_span(), "the font is missing")
                    .help("write text { ttf \"timrom.ttf\" \"Hello\" 1, 0 }"));
                }
            }
            let name_expr = ev.expect_expr("the font file", "\"timrom.ttf\"")?;
            let name = ev.string(&name_expr, "the font file")?;
            let font = ev.load_font(&name, name_expr.span())?;
            ev.skip_comma()?;
            let text_expr = ev.expect_expr("the string to write", "\"Hello\"")?;
            let text = ev.string(&text_expr, "the string to write")?;
            ev.skip_comma()?;
            let thickness = ev.expect_float("the text's thickness")?;
            ev.skip_comma()?;
            let offset = ev.expect_vector("the offset between characters")?;
            let layout = font.layout(&text, offset.truncate());
            if layout.replaced > 0 {
                ev.warn(
                    Diagnostic::warning(
                        Code::EvalNonAsciiText,
                        "characters beyond ASCII are drawn as spaces, one a byte, as POV-Ray 3.7 draws them",
                    )
                    .at(text_expr.span(), format!("{} bytes beyond ASCII", layout.replaced)),
                );
            }
            let shape = Shape::Text(Arc::new(Text::new(layout.glyphs, thickness, (layout.min, layout.max))));
            let mut obj = Object::new(Geometry::Shape(shape), SourceRef(b.span));
            obj.transform(&Transform::rotate(DVec3::splat(TILT)));
            ev.object_modifiers(&mut obj, "text")?;
            Ok(obj)
        })?;
        Ok(ObjectOrLight::Object(Box::new(obj)))
    }

    /// The font `name`, found as an include is (with `.ttf` added to a name without an
    /// extension, as POV-Ray adds it), read once.
    fn load_font(&mut self, name: &str, span: Span) -> EResult<Arc<Font>> {
        let bare = std::path::Path::new(name).extension().is_none();
        let path: PathBuf = match self.resolve_file(name, span) {
            Ok(Resolved::File(p)) => p,
            first => {
                let second = bare.then(|| self.resolve_file(&format!("{name}.ttf"), span));
                match (first, second) {
                    (_, Some(Ok(Resolved::File(p)))) => p,
                    // A refusal or a read error of the name with `.ttf` says more than that the
                    // bare name is missing.
                    (_, Some(Err(e))) if e.code != Code::IoNotFound => return Err(e),
                    (Err(e), _) => return Err(e),
                    (Ok(_), _) => {
                        return Err(Diagnostic::error(
                            Code::IoNotFound,
                            format!("cannot find the font `{name}`"),
                        )
                        .at(span, "this file")
                        .help(FONT_HELP));
                    }
                }
            }
        };
        let key = std::fs::canonicalize(&path).unwrap_or_else(|_| path.clone());
        if let Some(f) = self.fonts.get(&key) {
            return Ok(f.clone());
        }
        let font = std::fs::read(&path)
            .map_err(|e| e.to_string())
            .and_then(Font::new)
            .map_err(|e| {
                // Where it was found, if not beside the scene.
                let found = self.found_as(name, span, &path);
                Diagnostic::error(
                    Code::IoFont,
                    format!("cannot read the font `{name}`{found}: {e}"),
                )
                .at(span, "this font")
                .help("the file must be a TrueType (.ttf) font")
            })?;
        let font = Arc::new(font);
        self.fonts.insert(key, font.clone());
        Ok(font)
    }
}
