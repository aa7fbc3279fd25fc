//! Objects: a geometry (a primitive shape, or solid geometry over child objects), the transform
//! from object to world space, the texture and interior, and POV-Ray's object flags.

use std::sync::Arc;

use glam::DVec3;

use super::light::Light;
use super::material::Interior;
use super::texture::Texture;
use crate::diag::SourceRef;
use crate::geometry::Shape;
use crate::geometry::transform::Transform;
use crate::math::Aabb;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CsgOp {
    Union,
    Merge,
    Intersection,
    Difference,
    /// `clipped_by` (prepared only): the first part's surface where it is inside every other
    /// part; the others add no surface of their own.
    Clip,
    /// `bounded_by` (prepared only): the first part, along rays that meet the second (a union of
    /// the bounding objects) or start inside it, as POV-Ray tests a bounded object; nothing
    /// along the others.
    Bound,
}

#[derive(Clone, Debug)]
pub enum Geometry {
    Shape(Shape),
    Csg(CsgOp, Vec<Object>),
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ObjectFlags {
    pub no_shadow: bool,
    pub no_image: bool,
    pub no_reflection: bool,
    pub inverse: bool,
    pub hollow: bool,
    pub double_illuminate: bool,
}

#[derive(Clone, Debug)]
pub struct Object {
    pub geometry: Geometry,
    /// Object space to world space. For CSG, the children carry it already (see `transform`).
    pub transform: Transform,
    /// `None`: inherit from the enclosing CSG, or the default texture.
    pub texture: Option<Arc<Texture>>,
    /// `interior_texture { }`: the texture of the surface's inner side; `None`: inherit, or the
    /// texture itself.
    pub interior_texture: Option<Arc<Texture>>,
    pub interior: Option<Interior>,
    /// `clipped_by { }`: the surface shows only inside every one of these; the transforms
    /// written after the clipped_by move them with the object.
    pub clip: Vec<Object>,
    /// `bounded_by { }`: the object is seen only along rays that meet one of these or start
    /// inside one (POV-Ray's bound); moved like `clip`.
    pub bound: Vec<Object>,
    pub flags: ObjectFlags,
    pub source: SourceRef,
    /// Light sources inside a union: they move with it, and join the scene's lights when the
    /// object is placed.
    pub lights: Vec<Light>,
    /// A mesh's own textures (mesh2 `texture_list`, textures of its triangles): texture slot
    /// `k` of a triangle is `mesh_textures[k - 1]`.
    pub mesh_textures: Vec<Arc<Texture>>,
}

impl Object {
    pub fn new(geometry: Geometry, source: SourceRef) -> Object {
        Object {
            geometry,
            transform: Transform::IDENTITY,
            texture: None,
            interior_texture: None,
            interior: None,
            clip: Vec::new(),
            bound: Vec::new(),
            flags: ObjectFlags::default(),
            source,
            lights: Vec::new(),
            mesh_textures: Vec::new(),
        }
    }

    /// Applies `t` after everything so far: to the shape, to the textures already attached
    /// (POV-Ray: a pattern follows the transforms written after it) and to CSG children.
    pub fn transform(&mut self, t: &Transform) {
        self.transform = self.transform.then(t);
        for tex in self.texture.iter_mut().chain(&mut self.interior_texture) {
            Arc::make_mut(tex).follow(t);
        }
        for l in &mut self.lights {
            l.transform(t);
        }
        for tex in &mut self.mesh_textures {
            Arc::make_mut(tex).follow(t);
        }
        if let Geometry::Csg(_, children) = &mut self.geometry {
            for c in children {
                c.transform(t);
            }
        }
        for c in self.clip.iter_mut().chain(&mut self.bound) {
            c.transform(t);
        }
    }

    /// Moves the lights of this object and its parts into `out`. An object a light looks like
    /// without a texture of its own takes the texture of the innermost part holding the light,
    /// as POV-Ray's parts take their union's.
    pub fn take_lights(&mut self, out: &mut Vec<Light>) {
        self.take_lights_under(None, out);
    }

    fn take_lights_under(&mut self, outer: Option<&Arc<Texture>>, out: &mut Vec<Light>) {
        let texture = self.texture.as_ref().or(outer);
        for mut l in self.lights.drain(..) {
            if let (Some(o), Some(t)) = (&mut l.looks_like, texture)
                && o.texture.is_none()
            {
                Arc::make_mut(o).texture = Some(t.clone());
            }
            out.push(l);
        }
        if let Geometry::Csg(_, children) = &mut self.geometry {
            for c in children {
                c.take_lights_under(texture, out);
            }
        }
    }

    /// The world-space bounds (infinite for unbounded shapes, and for inverted objects: they
    /// are everything outside the shape).
    pub fn bounds(&self) -> Aabb {
        self.bounds_of(false)
    }

    /// The world-space bounds of the object's inside, which for a height field reaches below
    /// its surface without end: what an intersection the object is part of may show.
    pub fn solid_bounds(&self) -> Aabb {
        self.bounds_of(true)
    }

    fn bounds_of(&self, solid: bool) -> Aabb {
        let own = self.unbounded_bounds_of(solid);
        if self.bound.is_empty() {
            return own;
        }
        let bound = self
            .bound
            .iter()
            .map(Object::bounds)
            .fold(Aabb::EMPTY, Aabb::union);
        own.intersect(bound)
    }

    /// The bounds of what the object shows, before its `bounded_by`.
    pub fn unbounded_bounds(&self) -> Aabb {
        self.unbounded_bounds_of(false)
    }

    /// Clipping objects bound by their surfaces' bounds, as POV-Ray's do (a shape clipped by a
    /// height field stops at the field's lowest point).
    ///
    /// POV-Ray takes the box of the (non-inverted) clipping objects in place of the object's
    /// own where it is the smaller by volume; it does not intersect the two, except for a
    /// quadric, whose box it fits inside the clipping box. (A sphere clipped by a height field
    /// keeps the field's box; a cylinder smaller than the field keeps its own, and shows below
    /// the field.)
    fn unbounded_bounds_of(&self, solid: bool) -> Aabb {
        let own = self.unclipped_bounds(solid);
        if self.clip.is_empty() {
            return own;
        }
        let clip = self
            .clip
            .iter()
            .filter(|c| !c.flags.inverse)
            .map(Object::bounds)
            .fold(Aabb::EVERYTHING, Aabb::intersect);
        if matches!(&self.geometry, Geometry::Shape(Shape::Quadric(_))) {
            return own.intersect(clip);
        }
        let volume = |b: &Aabb| {
            let d = b.max - b.min;
            if d.x < 0.0 || d.y < 0.0 || d.z < 0.0 {
                0.0
            } else {
                d.x * d.y * d.z
            }
        };
        if volume(&clip) < volume(&own) {
            clip
        } else {
            own
        }
    }

    fn unclipped_bounds(&self, solid: bool) -> Aabb {
        if self.flags.inverse {
            return Aabb::EVERYTHING;
        }
        match &self.geometry {
            Geometry::Shape(s) if solid => self.transform.bounds(&s.solid_bounds()),
            Geometry::Shape(s) => self.transform.bounds(&s.bounds()),
            Geometry::Csg(op, children) => {
                // An intersection shows its children's surfaces where they are inside the others.
                let of = |c: &Object| match op {
                    CsgOp::Intersection => c.solid_bounds(),
                    _ => c.bounds_of(solid),
                };
                let mut it = children.iter().map(of);
                let first = it.next().unwrap_or(Aabb::EMPTY);
                match op {
                    CsgOp::Union | CsgOp::Merge => it.fold(first, Aabb::union),
                    CsgOp::Intersection | CsgOp::Clip => it.fold(first, Aabb::intersect),
                    CsgOp::Difference | CsgOp::Bound => first,
                }
            }
        }
    }

    /// Whether world point `p` is inside the object (and inside what clips it, as POV-Ray has
    /// it).
    pub fn inside(&self, p: DVec3) -> bool {
        self.clip.iter().all(|c| c.inside(p)) && self.unclipped_inside(p)
    }

    fn unclipped_inside(&self, p: DVec3) -> bool {
        let inside = match &self.geometry {
            Geometry::Shape(s) => return s.inside(self.transform.inv_point(p), self.flags.inverse),
            Geometry::Csg(op, children) => match op {
                CsgOp::Union | CsgOp::Merge => children.iter().any(|c| c.inside(p)),
                CsgOp::Intersection | CsgOp::Clip => children.iter().all(|c| c.inside(p)),
                CsgOp::Bound => children.first().is_some_and(|c| c.inside(p)),
                CsgOp::Difference => {
                    children.first().is_some_and(|c| c.inside(p))
                        && !children[1..].iter().any(|c| c.inside(p))
                }
            },
        };
        inside != self.flags.inverse
    }

    /// The number of primitives below this object (1 for a shape).
    pub fn primitive_count(&self) -> usize {
        match &self.geometry {
            Geometry::Shape(_) => 1,
            Geometry::Csg(_, children) => children.iter().map(Object::primitive_count).sum(),
        }
    }
}
