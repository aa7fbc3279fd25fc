//! Objects: the registry of object keywords (shapes in `shape`, CSG in `csg`, and here
//! `object { ... }` copies), and the modifiers every object takes (transforms, texture parts,
//! interior, flags, a CSG's children).

use std::sync::Arc;

use super::super::expr::type_error;
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::transform::transform_names;
use super::unsupported::{UNSUPPORTED, unsupported};
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::{Block, Element};
use crate::scene::{Geometry, Light, Object, Texture};

/// What every object takes besides the transforms, for its errors.
pub(super) const OBJECT_MODIFIERS: &[&str] = &[
    "pigment",
    "normal",
    "finish",
    "texture",
    "interior_texture",
    "interior",
    "material",
    "no_shadow",
    "no_image",
    "no_reflection",
    "inverse",
    "hollow",
    "double_illuminate",
    "bounded_by",
    "clipped_by",
];

/// Everything an object takes, for its errors.
fn object_takes() -> Vec<&'static str> {
    transform_names()
        .chain(OBJECT_MODIFIERS.iter().copied())
        .collect()
}

/// Reads an object block, modifiers and all.
pub(super) type ObjectReader = fn(&mut Evaluator<'_>, &Block) -> EResult<ObjectOrLight>;

/// One object keyword of the registry.
pub(super) struct ObjectEntry {
    pub keyword: &'static str,
    pub read: ObjectReader,
}

impl ObjectEntry {
    pub(super) const fn new(keyword: &'static str, read: ObjectReader) -> Self {
        ObjectEntry { keyword, read }
    }
}

/// Every object keyword: the shapes, CSG and `object { ... }`. Statements, CSG children and
/// `bounded_by` all take an object by this list.
pub(super) const OBJECTS: &[&[ObjectEntry]] = &[
    super::shape::SHAPES,
    super::csg::CSG,
    &[ObjectEntry::new("object", |ev, b| ev.object_copy(b))],
];

/// Every entry of `OBJECTS`.
pub(super) fn object_entries() -> impl Iterator<Item = &'static ObjectEntry> {
    OBJECTS.iter().flat_map(|t| t.iter())
}

pub(super) fn is_object_keyword(k: &str) -> bool {
    object_entries().any(|e| e.keyword == k)
}

impl Evaluator<'_> {
    /// An object block (its keyword one of `OBJECTS`'s).
    pub(super) fn object_or_light(&mut self, b: &Block) -> EResult<ObjectOrLight> {
        let k = b.keyword.name;
        match object_entries().find(|e| e.keyword == k) {
            Some(entry) => (entry.read)(self, b),
            None => unreachable!("object keyword {k}"),
        }
    }

    /// `object { Name modifiers }` or `object { sphere { ... } modifiers }`.
    fn object_copy(&mut self, b: &Block) -> EResult<ObjectOrLight> {
        self.in_block(b, |ev| {
            // `object { sphere { ... } modifiers }`: an object written out in place.
            if matches!(ev.peek()?, Some(Element::Block(inner)) if is_object_keyword(inner.keyword.name))
            {
                let Some(Element::Block(inner)) = ev.next()? else {
                    unreachable!("peeked a block");
                };
                return match ev.object_or_light(&inner)? {
                    ObjectOrLight::Object(mut o) => {
                        ev.object_modifiers(&mut o, "object")?;
                        Ok(ObjectOrLight::Object(o))
                    }
                    ObjectOrLight::Light(l) => {
                        Ok(ObjectOrLight::Light(ev.light_modifiers_from_object(l)?))
                    }
                };
            }
            // `object { height_field { ... } }`: named as the unsupported feature it is.
            if let Some(Element::Block(inner)) = ev.peek()?
                && UNSUPPORTED.contains(&inner.keyword.name)
            {
                return Err(unsupported(&inner.keyword));
            }
            let e = ev.expect_expr("a declared object", "`object { MyObject }`")?;
            match ev.eval(&e)? {
                Value::Object(o) => {
                    // A copy costs what it holds: the limit counts its primitives, so a
                    // loop that nests a declared object in itself ends.
                    ev.count_objects(o.primitive_count().max(1), b.span)?;
                    let mut o = (*o).clone();
                    ev.object_modifiers(&mut o, "object")?;
                    Ok(ObjectOrLight::Object(Box::new(o)))
                }
                Value::Light(l) => {
                    let l = ev.light_modifiers_from_object((*l).clone())?;
                    Ok(ObjectOrLight::Light(l))
                }
                other => Err(type_error("an object", &other, e.span())
                    .help("`object { Name }` takes a name declared as an object, like `#declare Name = sphere { 0, 1 }`")),
            }
        })
    }

    pub(super) fn light_modifiers_from_object(&mut self, mut l: Light) -> EResult<Light> {
        while let Some(el) = self.next()? {
            match &el {
                Element::Block(b) if b.keyword.name == "transform" => {
                    let t = self.transform_block(b)?;
                    l.transform(&t);
                }
                Element::Keyword(k) => match self.transform_modifier(k)? {
                    Some(t) => l.transform(&t),
                    None => {
                        return Err(self.unexpected(
                            &el,
                            "object",
                            &transform_names().collect::<Vec<_>>(),
                        ));
                    }
                },
                _ => {
                    return Err(self.unexpected(
                        &el,
                        "object",
                        &transform_names().collect::<Vec<_>>(),
                    ));
                }
            }
        }
        Ok(l)
    }

    /// The modifiers of any object (and, in CSG, its child objects), to the end of the block.
    pub(in crate::lang::eval) fn object_modifiers(
        &mut self,
        obj: &mut Object,
        block: &str,
    ) -> EResult<()> {
        while let Some(el) = self.next()? {
            match &el {
                Element::Block(b) => {
                    let k = b.keyword.name;
                    match k {
                        "transform" => {
                            let t = self.transform_block(b)?;
                            obj.transform(&t);
                        }
                        // Changes the pigment the object's texture has, as in a texture.
                        "pigment" => {
                            let base = match obj.texture.as_ref() {
                                Some(t) => t.pigment.clone(),
                                None => self.defaults.plain_texture().pigment,
                            };
                            let p = self.pigment_over(b, &base)?;
                            self.texture_mut(obj).pigment = p;
                        }
                        "normal" => {
                            let under = obj.texture.as_ref().and_then(|t| t.normal.clone());
                            let n = self.normal_over(b, under.as_deref())?;
                            self.texture_mut(obj).normal = n;
                        }
                        "finish" => {
                            let base = obj
                                .texture
                                .as_ref()
                                .map_or(self.defaults.finish, |t| t.finish);
                            let f = self.finish_block(b, base)?;
                            self.texture_mut(obj).finish = f;
                        }
                        // A texture on an object that has one (a second one written, or a
                        // declared object's) is a layer over it, as POV-Ray links them; so is
                        // an interior texture over the interior texture.
                        "texture" => {
                            let t = self.texture_block(b, None)?;
                            lay_over(&mut obj.texture, t);
                        }
                        "interior_texture" => {
                            let t = self.texture_block(b, None)?;
                            lay_over(&mut obj.interior_texture, t);
                        }
                        "interior" => {
                            let base = obj.interior.unwrap_or_default();
                            obj.interior = Some(self.interior_block(b, base)?);
                        }
                        "material" => self.material_block(b, obj)?,
                        "clipped_by" => {
                            // `clipped_by { bounded_by }`: clipped by what bounds it.
                            let clips = self.bounding_objects(b, "clipped_by", "bounded_by")?;
                            match clips {
                                Some(c) => obj.clip.extend(c),
                                None => obj.clip.extend(obj.bound.clone()),
                            }
                        }
                        "bounded_by" => {
                            // `bounded_by { clipped_by }`: bounded by what clips it.
                            let bounds = self.bounding_objects(b, "bounded_by", "clipped_by")?;
                            match bounds {
                                Some(c) => obj.bound.extend(c),
                                None => obj.bound.extend(obj.clip.clone()),
                            }
                        }
                        _ if is_object_keyword(k) => {
                            let Geometry::Csg(_, children) = &mut obj.geometry else {
                                return Err(Diagnostic::error(
                                    Code::EvalNestedObject,
                                    format!("a `{k}` cannot stand inside a `{block}`"),
                                )
                                .at(b.keyword.span, "an object inside an object")
                                .help(
                                    "combine objects with union { ... }, difference { ... }, ...",
                                ));
                            };
                            match self.object_or_light(b)? {
                                ObjectOrLight::Object(o) => children.push(*o),
                                // A light in a union moves with it, as in POV-Ray.
                                ObjectOrLight::Light(l) => obj.lights.push(l),
                            }
                        }
                        "light_source" if matches!(obj.geometry, Geometry::Csg(..)) => {
                            let l = self.light_block(b, None)?;
                            obj.lights.push(l);
                        }
                        "light_source" => {
                            return Err(Diagnostic::error(
                                Code::EvalLightInShape,
                                format!("a light_source cannot stand inside a `{block}`"),
                            )
                            .at(b.span, "here")
                            .help("put the light and the shape in a union to move them together"));
                        }
                        _ if UNSUPPORTED.contains(&k) => self.report(unsupported(&b.keyword)),
                        _ => {
                            return Err(self.unexpected(
                                &Element::Keyword(b.keyword),
                                block,
                                &object_takes(),
                            ));
                        }
                    }
                }
                Element::Keyword(k) => match k.name {
                    "cutaway_textures" => self.report(unsupported(k)),
                    "no_shadow" => obj.flags.no_shadow = true,
                    "no_image" => obj.flags.no_image = true,
                    "no_reflection" => obj.flags.no_reflection = true,
                    "inverse" => obj.flags.inverse = !obj.flags.inverse,
                    "hollow" => {
                        obj.flags.hollow =
                            self.optional_float(1.0).map(super::super::value::truthy)?;
                    }
                    "double_illuminate" => obj.flags.double_illuminate = true,
                    name if super::shape::is_shape_flag(name) => {
                        if !super::shape::set_shape_flag(&mut obj.geometry, name) {
                            return Err(self.unexpected(&el, block, &object_takes()));
                        }
                    }
                    _ => match self.transform_modifier(k)? {
                        Some(t) => obj.transform(&t),
                        None => return Err(self.unexpected(&el, block, &object_takes())),
                    },
                },
                _ => return Err(self.unexpected(&el, block, &object_takes())),
            }
        }
        Ok(())
    }

    /// The object's own texture, made from the defaults if it has none yet.
    pub(super) fn texture_mut<'o>(&self, obj: &'o mut Object) -> &'o mut Texture {
        Arc::make_mut(
            obj.texture
                .get_or_insert_with(|| Arc::new(self.defaults.plain_texture())),
        )
    }
}

/// Puts `top` over the texture in `slot`, or in it when it is empty.
impl Evaluator<'_> {
    /// The objects of a `clipped_by { }` or `bounded_by { }` block, or `None` for the block
    /// that holds only the other keyword (`bounded_by { clipped_by }`).
    fn bounding_objects(
        &mut self,
        b: &Block,
        block: &'static str,
        other: &'static str,
    ) -> EResult<Option<Vec<Object>>> {
        self.in_block(b, |ev| {
            let mut objects = Vec::new();
            let mut the_other = false;
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Block(inner) if is_object_keyword(inner.keyword.name) => {
                        if let ObjectOrLight::Object(o) = ev.object_or_light(inner)? {
                            objects.push(*o);
                        }
                    }
                    Element::Keyword(k) if k.name == other && objects.is_empty() => {
                        the_other = true;
                    }
                    _ => {
                        return Err(ev.unexpected(
                            &el,
                            block,
                            &["an object (sphere, box, plane, ...)", other],
                        ));
                    }
                }
            }
            Ok((!the_other || !objects.is_empty()).then_some(objects))
        })
    }
}

fn lay_over(slot: &mut Option<Arc<Texture>>, top: Texture) {
    let t = match slot.take() {
        // Not a copy of the layers below where nothing else holds them: a loop may lay
        // thousands of textures on one object.
        Some(under) => top.over(Arc::try_unwrap(under).unwrap_or_else(|a| (*a).clone())),
        None => top,
    };
    *slot = Some(Arc::new(t));
}

pub(super) enum ObjectOrLight {
    Object(Box<Object>),
    Light(Light),
}
