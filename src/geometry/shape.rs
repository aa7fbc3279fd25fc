//! What a primitive shape is: the `Primitive` operations, and `Shape`, the closed set of them.
//!
//! A new shape is its own file implementing `Primitive`, one line in the `shapes!` list below
//! (its variant and the name `--stats` counts it under) and its reader in the language's
//! registry (`lang/eval/build/shape.rs`). The list makes the enum, the names and every dispatch,
//! so `match` still checks each shape has each operation and the per-ray path has no dynamic
//! dispatch.

use std::sync::Arc;

use glam::{DVec2, DVec3};

use super::{
    Bicubic, Blob, HeightField, Isosurface, Julia, Lathe, Ovus, Polygon, Sor, SphereSweep,
    Superellipsoid, Torus, Triangle, mesh::Mesh,
};
use super::{BoxShape, Cone, Crossings, Disc, LocalHit, Plane, Poly, Prism, Quadric, Sphere, Text};
use crate::math::{Aabb, Ray};

/// A shape in its own space. Rays have unit direction.
pub trait Primitive {
    /// Every crossing along the whole line of the ray (any `t`), up to four.
    fn crossings(&self, ray: &Ray) -> Crossings;

    /// The nearest crossing with `tmin < t < tmax`.
    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        self.crossings(ray).nearest(tmin, tmax)
    }

    /// Every crossing along the whole line, however many (solid geometry needs them all).
    fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        for h in self.crossings(ray).iter() {
            f(h);
        }
    }

    /// Whether `p` is inside, points on the surface counted as POV-Ray counts them for this
    /// shape.
    fn inside(&self, p: DVec3) -> bool;

    /// Whether `p` is inside the shape, or inside its inverse: for most shapes the plain test
    /// negated; a shape whose surface is outside both, or which has no inside, says so here.
    fn inside_as(&self, p: DVec3, inverse: bool) -> bool {
        self.inside(p) != inverse
    }

    /// Bounds in the shape's space; infinite for unbounded shapes.
    fn bounds(&self) -> Aabb;

    /// Bounds of the shape's inside, where it reaches beyond its surface (a height field's
    /// goes down without end): what an intersection it is part of may show.
    fn solid_bounds(&self) -> Aabb {
        self.bounds()
    }

    /// The surface coordinates of a hit (POV-Ray's `uv_mapping`), for shapes that have them.
    fn surface_uv(&self, _hit: &LocalHit) -> Option<DVec2> {
        None
    }

    /// The shading normal of a hit in another space, for a shape that blends normals there
    /// (as POV-Ray blends a smooth height field's, each corner's taken to the world first):
    /// `to` takes an object-space normal across. `None`: the hit's own `shading`, taken across.
    fn shading_in(&self, _hit: &LocalHit, _to: &dyn Fn(DVec3) -> DVec3) -> Option<DVec3> {
        None
    }
}

macro_rules! shapes {
    ($($(#[$doc:meta])* $variant:ident($ty:ty) $name:literal,)*) => {
        /// The primitive shapes Prism knows.
        #[derive(Clone, Debug, PartialEq)]
        pub enum Shape {
            $($(#[$doc])* $variant($ty),)*
        }

        /// The shapes' places in `Shape::NAMES`.
        #[derive(Clone, Copy)]
        enum Kind {
            $($variant,)*
        }

        impl Shape {
            /// The shapes' names, by `index`: what `--stats` counts tests under.
            pub const NAMES: [&'static str; [$($name),*].len()] = [$($name),*];

            /// The shape's place in `NAMES`.
            pub fn index(&self) -> usize {
                match self {
                    $(Shape::$variant(_) => Kind::$variant as usize,)*
                }
            }

            /// The nearest crossing with `tmin < t < tmax`.
            pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
                match self {
                    $(Shape::$variant(s) => s.intersect(ray, tmin, tmax),)*
                }
            }

            /// Up to four crossings along the whole line of the ray (any `t`).
            pub fn crossings(&self, ray: &Ray) -> Crossings {
                match self {
                    $(Shape::$variant(s) => s.crossings(ray),)*
                }
            }

            /// Every crossing along the whole line of the ray.
            pub fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
                match self {
                    $(Shape::$variant(s) => s.all(ray, f),)*
                }
            }

            /// Whether `p` is inside, with POV-Ray's rule for points on the surface per shape:
            /// a box, a torus and a plane count them inside, a closed cylinder or cone and a
            /// disc outside, and a sphere's surface is outside both the sphere and its inverse.
            /// Flat shapes (triangles) have no inside, inverted or not.
            pub fn inside(&self, p: DVec3, inverse: bool) -> bool {
                match self {
                    $(Shape::$variant(s) => s.inside_as(p, inverse),)*
                }
            }

            /// Object-space bounds; infinite for unbounded shapes.
            pub fn bounds(&self) -> Aabb {
                match self {
                    $(Shape::$variant(s) => s.bounds(),)*
                }
            }

            /// Object-space bounds of the inside: see `Primitive::solid_bounds`.
            pub fn solid_bounds(&self) -> Aabb {
                match self {
                    $(Shape::$variant(s) => s.solid_bounds(),)*
                }
            }

            /// The surface coordinates of a hit on this shape (in its own space) where it has
            /// its own (POV-Ray's uv_mapping); on the others uv is the hit's x and y.
            pub fn surface_uv(&self, h: &LocalHit) -> Option<DVec2> {
                match self {
                    $(Shape::$variant(s) => s.surface_uv(h),)*
                }
            }

            /// See `Primitive::shading_in`.
            pub fn shading_in(&self, h: &LocalHit, to: &dyn Fn(DVec3) -> DVec3) -> Option<DVec3> {
                match self {
                    $(Shape::$variant(s) => s.shading_in(h, to),)*
                }
            }
        }
    };
}

shapes! {
    Sphere(Sphere) "sphere",
    Plane(Plane) "plane",
    Box(BoxShape) "box",
    Cone(Cone) "cone",
    Torus(Torus) "torus",
    Disc(Disc) "disc",
    /// Boxed: a smooth triangle is the largest shape by far.
    Triangle(Box<Triangle>) "triangle",
    /// Shared: every object made from one mesh uses the same triangles and tree.
    Mesh(Arc<Mesh>) "mesh",
    Quadric(Quadric) "quadric",
    /// Shared, as a mesh is: a declared text may be used many times.
    Text(Arc<Text>) "text",
    /// `poly`, `cubic`, `quartic`: shared, as its terms may be many.
    Poly(Arc<Poly>) "poly",
    /// Shared, as its curve may be long.
    Prism(Arc<Prism>) "prism",
    /// Shared, as a prism is.
    Lathe(Arc<Lathe>) "lathe",
    /// Shared, as a lathe is.
    Sor(Arc<Sor>) "sor",
    /// Shared: its components may be thousands.
    Blob(Arc<Blob>) "blob",
    Superellipsoid(Superellipsoid) "superellipsoid",
    /// Shared, as its outline may be long.
    Polygon(Arc<Polygon>) "polygon",
    /// Shared: its heights may be millions.
    HeightField(Arc<HeightField>) "height_field",
    Julia(Julia) "julia_fractal",
    /// Shared: its triangles may be thousands.
    Bicubic(Arc<Bicubic>) "bicubic_patch",
    /// Shared, with what rendering learns of its function's slope.
    Isosurface(Arc<Isosurface>) "isosurface",
    Ovus(Ovus) "ovus",
    /// Shared, as a sor is.
    SphereSweep(Arc<SphereSweep>) "sphere_sweep",
}

impl Shape {
    pub fn name(&self) -> &'static str {
        Self::NAMES[self.index()]
    }

    /// The shape as it must be drawn seen through `to_world`, where that changes it (a
    /// bicubic patch is cut by how flat it looks there, as POV-Ray cuts it; a sphere sweep's
    /// tolerance is a world length); `None` for the rest.
    pub fn seen_through(&self, to_world: &super::transform::Transform) -> Option<Shape> {
        match self {
            Shape::Bicubic(b) => b
                .seen_through(to_world)
                .map(|b| Shape::Bicubic(Arc::new(b))),
            Shape::Isosurface(i) => i
                .seen_through(to_world)
                .map(|i| Shape::Isosurface(Arc::new(i))),
            Shape::SphereSweep(s) => s
                .seen_through(to_world)
                .map(|s| Shape::SphereSweep(Arc::new(s))),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_distinct_and_indexed_in_order() {
        let shapes = [
            Shape::Sphere(Sphere::new(DVec3::ZERO, 1.0)),
            Shape::Box(BoxShape::new(DVec3::ZERO, DVec3::ONE)),
            Shape::Quadric(Quadric {
                square: DVec3::ONE,
                mixed: DVec3::ZERO,
                linear: DVec3::ZERO,
                constant: -1.0,
            }),
        ];
        let names: Vec<_> = shapes.iter().map(Shape::name).collect();
        assert_eq!(names, ["sphere", "box", "quadric"]);
        for (i, a) in Shape::NAMES.iter().enumerate() {
            assert!(Shape::NAMES[i + 1..].iter().all(|b| a != b), "{a} twice");
        }
    }
}
