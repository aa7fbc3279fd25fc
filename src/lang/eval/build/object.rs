//! Objects: the shapes, CSG and `object { ... }` copies, and the modifiers every object takes
//! (transforms, texture parts, interior, flags).

use std::sync::Arc;

use glam::DVec3;

use super::super::expr::type_error;
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::texture::layered_texture;
use super::unsupported::{UNSUPPORTED, unsupported};
use crate::geometry::{BoxShape, Cone, Disc, Plane, Shape, Sphere, Torus, Triangle};
use crate::lang::ast::{Block, Element};
use crate::lang::diagnostic::Diagnostic;
use crate::lang::source::SourceRef;
use crate::scene::{CsgOp, Geometry, Light, Object, Texture};

pub(super) const OBJECT_MODIFIERS: &[&str] = &[
    "translate",
    "rotate",
    "scale",
    "matrix",
    "transform",
    "pigment",
    "finish",
    "texture",
    "interior",
    "material",
    "no_shadow",
    "no_image",
    "no_reflection",
    "inverse",
    "hollow",
    "double_illuminate",
    "bounded_by",
];

pub(super) fn is_object_keyword(k: &str) -> bool {
    matches!(
        k,
        "sphere"
            | "plane"
            | "box"
            | "cylinder"
            | "cone"
            | "torus"
            | "disc"
            | "triangle"
            | "smooth_triangle"
            | "mesh"
            | "mesh2"
            | "object"
            | "union"
            | "merge"
            | "intersection"
            | "difference"
    )
}

impl Evaluator<'_> {
    pub(super) fn object_or_light(&mut self, b: &Block) -> EResult<ObjectOrLight> {
        let k = b.keyword.name;
        let src = SourceRef(b.span);
        if k == "object" {
            return self.in_block(b, |ev| {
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
                        let l = ev.light_modifiers_from_object(*l)?;
                        Ok(ObjectOrLight::Light(l))
                    }
                    other => Err(type_error("an object", &other, e.span())
                        .help("`object { Name }` takes a name declared as an object, like `#declare Name = sphere { 0, 1 }`")),
                }
            });
        }
        self.count_object(b.span)?;
        if k == "mesh" {
            return Ok(ObjectOrLight::Object(Box::new(self.mesh_block(b)?)));
        }
        if k == "mesh2" {
            return Ok(ObjectOrLight::Object(Box::new(self.mesh2_block(b)?)));
        }
        let obj = self.in_block(b, |ev| {
            let mut obj = match k {
                "sphere" => {
                    let c = ev.expect_vector("the sphere's centre")?;
                    ev.skip_comma()?;
                    let r = ev.expect_float("the sphere's radius")?;
                    Object::new(Geometry::Shape(Shape::Sphere(Sphere::new(c, r))), src)
                }
                "plane" => {
                    let e = ev.expect_expr("the plane's normal", "y or <0, 1, 0>")?;
                    let n = ev.vector(&e, "the plane's normal")?;
                    ev.skip_comma()?;
                    let d = ev.expect_float("the plane's distance from the origin")?;
                    let plane = Plane::new(n, d).ok_or_else(|| {
                        Diagnostic::error(
                            "prism::eval::plane_normal",
                            "a plane's normal cannot be <0, 0, 0>",
                        )
                        .at(e.span(), "zero normal")
                        .help("give the direction the plane faces, like y")
                    })?;
                    Object::new(Geometry::Shape(Shape::Plane(plane)), src)
                }
                "box" => {
                    let a = ev.expect_vector("the box's first corner")?;
                    ev.skip_comma()?;
                    let b = ev.expect_vector("the box's opposite corner")?;
                    Object::new(Geometry::Shape(Shape::Box(BoxShape::new(a, b))), src)
                }
                "cylinder" | "cone" => {
                    let (pa, ra, pb, rb) = if k == "cylinder" {
                        let pa = ev.expect_vector("the cylinder's base point")?;
                        ev.skip_comma()?;
                        let pb = ev.expect_vector("the cylinder's cap point")?;
                        ev.skip_comma()?;
                        let r = ev.expect_float("the cylinder's radius")?;
                        (pa, r, pb, r)
                    } else {
                        let pa = ev.expect_vector("the cone's base point")?;
                        ev.skip_comma()?;
                        let ra = ev.expect_float("the cone's base radius")?;
                        ev.skip_comma()?;
                        let pb = ev.expect_vector("the cone's cap point")?;
                        ev.skip_comma()?;
                        let rb = ev.expect_float("the cone's cap radius")?;
                        (pa, ra, pb, rb)
                    };
                    let open = ev.take_flag("open")?;
                    let cone = Cone::new(pa, ra, pb, rb, open).ok_or_else(|| {
                        Diagnostic::error(
                            "prism::eval::degenerate_shape",
                            format!("a {k}'s two ends are the same point"),
                        )
                        .at(b.keyword.span, format!("this {k}"))
                        .help("give the base and the cap different points")
                    })?;
                    Object::new(Geometry::Shape(Shape::Cone(cone)), src)
                }
                "torus" => {
                    let major = ev.expect_float("the torus's major radius")?;
                    ev.skip_comma()?;
                    let minor = ev.expect_float("the torus's minor radius")?;
                    Object::new(Geometry::Shape(Shape::Torus(Torus::new(major, minor))), src)
                }
                "disc" => {
                    let c = ev.expect_vector("the disc's centre")?;
                    ev.skip_comma()?;
                    let e = ev.expect_expr("the disc's normal", "y")?;
                    let n = ev.vector(&e, "the disc's normal")?;
                    ev.skip_comma()?;
                    let r = ev.expect_float("the disc's radius")?;
                    let mut hole = 0.0;
                    if let Some(Element::Comma(_)) = ev.peek()? {
                        ev.advance();
                        hole = ev.expect_float("the disc's hole radius")?;
                    } else if let Some(Element::Expr(_)) = ev.peek()? {
                        hole = ev.expect_float("the disc's hole radius")?;
                    }
                    let disc = Disc::new(c, n, r, hole).ok_or_else(|| {
                        Diagnostic::error(
                            "prism::eval::disc_normal",
                            "a disc's normal cannot be <0, 0, 0>",
                        )
                        .at(e.span(), "zero normal")
                        .help("give the direction the disc faces, like y")
                    })?;
                    Object::new(Geometry::Shape(Shape::Disc(disc)), src)
                }
                "triangle" | "smooth_triangle" => {
                    let smooth = k == "smooth_triangle";
                    let mut corners = [DVec3::ZERO; 3];
                    let mut normals = [DVec3::ZERO; 3];
                    for i in 0..3 {
                        if i > 0 {
                            ev.skip_comma()?;
                        }
                        corners[i] = ev.expect_vector("a corner")?;
                        if smooth {
                            ev.skip_comma()?;
                            normals[i] = ev.expect_vector("the corner's normal")?;
                        }
                    }
                    let tri = Triangle::new(
                        corners[0],
                        corners[1],
                        corners[2],
                        smooth.then_some(normals),
                    )
                    .filter(|t| {
                        let ok = t.normals_consistent();
                        if !ok {
                            ev.warn(
                                Diagnostic::warning(
                                    "prism::eval::inconsistent_normals",
                                    "a smooth_triangle whose normals point to both sides is left out, as POV-Ray leaves it",
                                )
                                .at(b.keyword.span, "inconsistent normals"),
                            );
                        }
                        ok
                    });
                    match tri {
                        Some(t) => Object::new(Geometry::Shape(Shape::Triangle(Box::new(t))), src),
                        None => {
                            // POV-Ray drops a degenerate triangle with a warning.
                            ev.warn(
                                Diagnostic::warning(
                                    "prism::eval::degenerate_triangle",
                                    "a triangle with no area is left out",
                                )
                                .at(b.keyword.span, "degenerate"),
                            );
                            Object::new(Geometry::Csg(CsgOp::Union, Vec::new()), src)
                        }
                    }
                }
                "union" | "merge" | "intersection" | "difference" => {
                    let op = match k {
                        "union" => CsgOp::Union,
                        "merge" => CsgOp::Merge,
                        "intersection" => CsgOp::Intersection,
                        _ => CsgOp::Difference,
                    };
                    Object::new(Geometry::Csg(op, Vec::new()), src)
                }
                _ => unreachable!("object keyword {k}"),
            };
            ev.object_modifiers(&mut obj, k)?;
            if let Geometry::Csg(op, children) = &mut obj.geometry {
                if children.is_empty() && matches!(k, "triangle" | "smooth_triangle") {
                    return Ok(obj);
                }
                if children.is_empty() {
                    return Err(Diagnostic::error(
                        "prism::eval::empty_csg",
                        format!("`{k}` needs at least one object"),
                    )
                    .at(b.keyword.span, "empty")
                    .help(format!(
                        "put objects inside: `{k} {{ sphere {{ 0, 1 }} box {{ 0, 1 }} }}`"
                    )));
                }
                if matches!(op, CsgOp::Intersection | CsgOp::Difference)
                    && children.len() < 2
                    && *op == CsgOp::Difference
                {
                    // A difference of one object is that object, as in POV-Ray.
                }
            }
            Ok(obj)
        })?;
        Ok(ObjectOrLight::Object(Box::new(obj)))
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
                            &["translate", "rotate", "scale", "matrix", "transform"],
                        ));
                    }
                },
                _ => {
                    return Err(self.unexpected(
                        &el,
                        "object",
                        &["translate", "rotate", "scale", "matrix", "transform"],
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
        let mut texture_seen = false;
        while let Some(el) = self.next()? {
            match &el {
                Element::Block(b) => {
                    let k = b.keyword.name;
                    match k {
                        "transform" => {
                            let t = self.transform_block(b)?;
                            obj.transform(&t);
                        }
                        "pigment" => {
                            let p = self.pigment_block(b)?;
                            self.texture_mut(obj).pigment = p;
                        }
                        "finish" => {
                            let base = obj
                                .texture
                                .as_ref()
                                .map_or(self.defaults.finish, |t| t.finish);
                            let f = self.finish_block(b, base)?;
                            self.texture_mut(obj).finish = f;
                        }
                        "texture" => {
                            if std::mem::replace(&mut texture_seen, true) {
                                // POV-Ray layers a second texture over the first; Prism's
                                // shading has one texture per surface.
                                self.warn(layered_texture(b.keyword.span));
                            }
                            let t = self.texture_block(b, None)?;
                            obj.texture = Some(Arc::new(t));
                        }
                        "interior" => {
                            let base = obj.interior.unwrap_or_default();
                            obj.interior = Some(self.interior_block(b, base)?);
                        }
                        "material" => self.material_block(b, obj)?,
                        "bounded_by" => {
                            // A bounding hint for POV-Ray's own intersection tests; Prism
                            // builds its own bounds. The contents are read and dropped.
                            self.in_block(b, |ev| {
                                while let Some(el) = ev.next()? {
                                    if let Element::Block(inner) = &el
                                        && is_object_keyword(inner.keyword.name)
                                    {
                                        ev.object_or_light(inner)?;
                                    }
                                }
                                Ok(())
                            })?;
                        }
                        _ if is_object_keyword(k) => {
                            let Geometry::Csg(_, children) = &mut obj.geometry else {
                                return Err(Diagnostic::error(
                                    "prism::eval::nested_object",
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
                                "prism::eval::light_in_shape",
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
                                OBJECT_MODIFIERS,
                            ));
                        }
                    }
                }
                Element::Keyword(k) => match k.name {
                    "no_shadow" => obj.flags.no_shadow = true,
                    "no_image" => obj.flags.no_image = true,
                    "no_reflection" => obj.flags.no_reflection = true,
                    "inverse" => obj.flags.inverse = !obj.flags.inverse,
                    "hollow" => {
                        obj.flags.hollow =
                            self.optional_float(1.0).map(super::super::value::truthy)?;
                    }
                    "double_illuminate" => {
                        obj.flags.double_illuminate = true;
                        self.warn(
                            Diagnostic::warning(
                                "prism::compat::double_illuminate",
                                "`double_illuminate` has no effect in Prism",
                            )
                            .at(k.span, "ignored")
                            .help("Prism lights a surface only on the side that faces the light; POV-Ray also lights the shadow side"),
                        );
                    }
                    "sturm" if matches!(block, "torus") => {}
                    "open" if matches!(obj.geometry, Geometry::Shape(Shape::Cone(_))) => {
                        if let Geometry::Shape(Shape::Cone(c)) = &mut obj.geometry {
                            c.open = true;
                        }
                    }
                    "open" | "sturm" | "smooth" => {
                        return Err(self.unexpected(&el, block, OBJECT_MODIFIERS));
                    }
                    _ => match self.transform_modifier(k)? {
                        Some(t) => obj.transform(&t),
                        None => return Err(self.unexpected(&el, block, OBJECT_MODIFIERS)),
                    },
                },
                _ => return Err(self.unexpected(&el, block, OBJECT_MODIFIERS)),
            }
        }
        Ok(())
    }

    /// The object's own texture, made from the defaults if it has none yet.
    pub(super) fn texture_mut<'o>(&self, obj: &'o mut Object) -> &'o mut Texture {
        let defaults = &self.defaults;
        Arc::make_mut(obj.texture.get_or_insert_with(|| {
            Arc::new(Texture {
                pigment: defaults.pigment.clone().unwrap_or_default(),
                finish: defaults.finish,
            })
        }))
    }
}

pub(super) enum ObjectOrLight {
    Object(Box<Object>),
    Light(Light),
}
