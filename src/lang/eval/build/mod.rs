//! Blocks to scene types, one file per family: camera, lights, objects and their modifiers,
//! pigments, finishes, textures, interiors, global settings. Each builder reads its block's
//! elements in order through the cursor, so directives and macro calls may stand between any two
//! of them. This file dispatches a statement or a block value to its builder.

use std::rc::Rc;
use std::sync::Arc;

mod args;
mod camera;
mod csg;
mod finish;
mod fog;
mod global_settings;
mod height_field;
mod image;
mod interior;
mod light;
mod material;
mod normal;
mod object;
mod pattern;
mod pigment;
mod shape;
mod sky;
mod table;
mod text;
mod texture;
mod transform;
mod unsupported;

pub(super) use normal::NormalStart;

use super::value::Value;
use super::{EResult, Evaluator};
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::{Block, Element, Keyword};
use crate::scene::{Interior, Light, Object};
use object::{ObjectOrLight, is_object_keyword, object_entries};

pub(super) use args::describe;
pub use camera::CameraSpec;
pub(super) use unsupported::{UNSUPPORTED, unsupported};

/// Runs a statement block.
type Statement = fn(&mut Evaluator<'_>, &Block) -> EResult<()>;

/// The blocks that are statements, besides the objects (`object::OBJECTS`).
const STATEMENTS: &[(&str, Statement)] = &[
    ("camera", |ev, b| {
        let spec = ev.camera_block(b, None)?;
        ev.set_camera(&spec, b.span)
    }),
    ("light_source", |ev, b| {
        let l = ev.light_block(b, None)?;
        ev.place_light(l);
        Ok(())
    }),
    ("background", |ev, b| {
        ev.scene.background = ev.in_block(b, |ev| {
            let c = ev.expect_colour("the background colour")?;
            ev.expect_end("background")?;
            Ok(c)
        })?;
        Ok(())
    }),
    ("sky_sphere", |ev, b| {
        // A later sky_sphere takes the place of an earlier one, as in POV-Ray.
        ev.scene.sky_sphere = Some(ev.sky_sphere_block(b)?);
        Ok(())
    }),
    ("fog", |ev, b| {
        let f = ev.fog_block(b)?;
        ev.scene.fogs.push(f);
        Ok(())
    }),
    ("global_settings", |ev, b| ev.global_settings(b)),
];

impl Evaluator<'_> {
    /// Puts an object in the scene, with the default texture if it has none.
    fn place_object(&mut self, mut o: Object) {
        if o.texture.is_none() {
            o.texture = self.defaults.texture.clone();
        }
        self.scene.objects.push(o);
    }

    /// Puts a light in the scene, and the object it looks like among the objects.
    fn place_light(&mut self, mut l: Light) {
        if let Some(o) = l.looks_like.take() {
            self.place_object(Arc::unwrap_or_clone(o));
        }
        self.scene.lights.push(l);
    }

    /// One top-level element of the scene.
    pub(super) fn statement(&mut self, el: Element) -> EResult<()> {
        match &el {
            Element::Block(b) => {
                let k = b.keyword.name;
                if let Some((_, run)) = STATEMENTS.iter().find(|(name, _)| *name == k) {
                    return run(self, b);
                }
                if !is_object_keyword(k) {
                    return Err(self.unknown_statement(&b.keyword));
                }
                match self.object_or_light(b)? {
                    ObjectOrLight::Object(mut o) => {
                        let mut lights = Vec::new();
                        o.take_lights(&mut lights);
                        self.place_object(*o);
                        for l in lights {
                            self.place_light(l);
                        }
                    }
                    ObjectOrLight::Light(l) => self.place_light(l),
                }
                Ok(())
            }
            Element::Keyword(k) => Err(self.unknown_statement(k)),
            Element::Expr(e) => {
                // A declared camera or light on its own is not POV-Ray either; say what is.
                let v = self.eval(e)?;
                Err(Diagnostic::error(
                    Code::EvalStrayValue,
                    format!("{} cannot stand on its own here", v.kind()),
                )
                .at(e.span(), "a value where a statement is expected")
                .help(match v {
                    Value::Object(_) => "place a declared object with `object { Name }`",
                    _ => "a statement is an object, a camera, a light_source, a #declare, ...",
                }))
            }
            Element::Comma(s) | Element::Semicolon(s) => Err(Diagnostic::error(
                Code::ParseStrayPunctuation,
                format!("unexpected `{}`", self.source_text(*s)),
            )
            .at(*s, "nothing expects this here")
            .help("a `;` ends a #declare of a number, vector or colour; commas separate values inside a block")),
            Element::Bracket(b) => Err(Diagnostic::error(
                Code::ParseStrayBracket,
                "a `[ ... ]` entry outside a map",
            )
            .at(b.span, "not inside a color_map")),
            Element::Numbers(n) => Err(Diagnostic::error(
                Code::EvalStrayValue,
                "a list of vectors cannot stand on its own here",
            )
            .at(n.span, "vectors where a statement is expected")),
        }
    }

    fn unknown_statement(&self, k: &Keyword) -> Diagnostic {
        if UNSUPPORTED.contains(&k.name) {
            return unsupported(k);
        }
        let mut d = Diagnostic::error(
            Code::EvalUnexpectedKeyword,
            format!("`{}` cannot start a statement", k.name),
        )
        .at(k.span, "not a statement");
        let starts = STATEMENTS
            .iter()
            .map(|(name, _)| *name)
            .chain(object_entries().map(|e| e.keyword));
        if let Some(s) = crate::diag::suggest(k.name, starts) {
            d = d.help(format!("did you mean `{s}`?"));
        } else {
            d = d.help("a statement is an object (sphere, plane, union, ...), a camera, a light_source, a background, global_settings or a directive");
        }
        d
    }

    /// Any block where a value is expected (`#declare X = block`, a macro argument).
    pub(super) fn block_value(&mut self, b: &Rc<Block>) -> EResult<Value> {
        let k = b.keyword.name;
        Ok(match k {
            "pigment" => Value::Pigment(Rc::new(self.pigment_block(b)?)),
            "normal" => self.normal_value(b)?,
            "color_map" | "colour_map" => Value::ColourMap(self.colour_map_block(b)?),
            "finish" => Value::Finish(Rc::new(self.finish_block(b, self.defaults.finish)?)),
            "texture" => Value::Texture(Rc::new(self.texture_block(b, None)?)),
            "interior" => Value::Interior(Rc::new(self.interior_block(b, Interior::default())?)),
            "camera" => Value::Camera(Rc::new(self.camera_block(b, None)?)),
            "light_source" => Value::Light(Rc::new(self.light_block(b, None)?)),
            "transform" => Value::Transform(Rc::new(self.transform_block(b)?)),
            "material" => Value::Material(Rc::new(self.material_value(b, None)?)),
            "sky_sphere" => self.sky_value(b)?,
            "fog" => self.fog_value(b)?,
            "color" | "colour" => {
                return Err(Diagnostic::error(
                    Code::ParseColourBlock,
                    "a colour is written without braces",
                )
                .at(b.span, "not a block")
                .help("write `color rgb <1, 0, 0>`"));
            }
            _ if is_object_keyword(k) => match self.object_or_light(b)? {
                ObjectOrLight::Object(o) => Value::Object(Rc::new(*o)),
                ObjectOrLight::Light(l) => Value::Light(Rc::new(l)),
            },
            _ => return Err(self.unknown_statement(&b.keyword)),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lang::keywords::reserved;

    /// Every word a reader dispatches on, by the list it comes from.
    fn registries() -> Vec<(&'static str, Vec<&'static str>)> {
        let mut out = vec![
            ("statements", STATEMENTS.iter().map(|(w, _)| *w).collect()),
            ("objects", object_entries().map(|e| e.keyword).collect()),
            ("patterns", pattern::pattern_words().collect()),
            ("transforms", transform::transform_names().collect()),
            ("unsupported", UNSUPPORTED.to_vec()),
            ("object modifiers", object::OBJECT_MODIFIERS.to_vec()),
            ("texture", texture::TEXTURE_WORDS.to_vec()),
            ("pigment", pigment::PIGMENT_WORDS.to_vec()),
            ("normal", normal::NORMAL_WORDS.to_vec()),
            ("pattern modifiers", pattern::MODIFIERS.to_vec()),
        ];
        for (block, words) in table::block_words() {
            out.push((block, words.iter().map(|(w, _)| *w).collect()));
        }
        out
    }

    #[test]
    fn every_registered_word_is_a_reserved_word() {
        // A word that is not reserved lexes as a name and can never reach a keyword's reader.
        for (list, words) in registries() {
            for w in words {
                assert_eq!(
                    reserved(w),
                    Some(w),
                    "`{w}` in {list} is not a reserved word"
                );
            }
        }
    }

    #[test]
    fn no_registry_lists_a_word_twice() {
        for (list, words) in registries() {
            for (i, w) in words.iter().enumerate() {
                assert!(!words[..i].contains(w), "`{w}` twice in {list}");
            }
        }
    }

    #[test]
    fn no_word_is_both_taken_and_unsupported() {
        let taken = object_entries()
            .map(|e| e.keyword)
            .chain(STATEMENTS.iter().map(|(w, _)| *w))
            .chain(transform::transform_names())
            // Not the patterns: they are read only where a pattern may stand, before any
            // lookup in the unsupported list (`cubic` is a pattern and an unsupported shape).
            .chain(pattern::MODIFIERS.iter().copied())
            .chain(pigment::PIGMENT_WORDS.iter().copied())
            .chain(texture::TEXTURE_WORDS.iter().copied())
            .chain(object::OBJECT_MODIFIERS.iter().copied());
        for w in taken {
            assert!(
                !UNSUPPORTED.contains(&w),
                "`{w}` is read and also unsupported"
            );
        }
        for (block, words) in table::block_words() {
            for (w, reported) in words {
                assert!(
                    reported || !UNSUPPORTED.contains(&w),
                    "`{w}` is taken by {block} and also unsupported"
                );
            }
        }
    }

    #[test]
    fn every_counted_shape_is_an_object_keyword() {
        // `--stats` names its counters by `Shape::NAMES`; each must be a word a scene writes.
        for name in crate::geometry::Shape::NAMES {
            assert!(
                is_object_keyword(name),
                "`{name}` is counted but not an object keyword"
            );
        }
    }
}
