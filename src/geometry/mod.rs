//! Shapes in their own (object) space: intersection with a ray, every crossing (for solid
//! geometry), the inside test and the bounds. Knows nothing of textures, scenes or the language.
//!
//! Rays given to shapes have unit direction; `Shape` callers in other spaces convert `t`.

pub mod plane;
pub mod sphere;
pub mod transform;

use glam::{DVec2, DVec3};

use crate::math::{Aabb, Ray};

pub use plane::Plane;
pub use sphere::Sphere;

/// A ray's crossing of a shape's surface, in the shape's space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocalHit {
    pub t: f64,
    /// On the surface (refined where the shape can do better than `origin + t * dir`).
    pub point: DVec3,
    /// Geometric normal, unit length, pointing out of the shape.
    pub normal: DVec3,
    pub uv: DVec2,
    /// Which part was hit, where a shape has parts (a mesh's triangle, a box's face).
    pub part: u32,
}

/// The primitive shapes Prism knows. A closed set: `match` checks every shape handles every
/// operation, and there is no dynamic dispatch on the per-ray path.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    Sphere(Sphere),
    Plane(Plane),
}

impl Shape {
    /// The nearest crossing with `tmin < t < tmax`.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        match self {
            Shape::Sphere(s) => s.intersect(ray, tmin, tmax),
            Shape::Plane(p) => p.intersect(ray, tmin, tmax),
        }
    }

    /// Every crossing along the whole line of the ray (any `t`), appended unsorted.
    pub fn intersect_all(&self, ray: &Ray, out: &mut Vec<LocalHit>) {
        match self {
            Shape::Sphere(s) => s.intersect_all(ray, out),
            Shape::Plane(p) => p.intersect_all(ray, out),
        }
    }

    /// Whether `p` is inside (points on the surface count as inside).
    pub fn inside(&self, p: DVec3) -> bool {
        match self {
            Shape::Sphere(s) => s.inside(p),
            Shape::Plane(pl) => pl.inside(p),
        }
    }

    /// Object-space bounds; infinite for unbounded shapes.
    pub fn bounds(&self) -> Aabb {
        match self {
            Shape::Sphere(s) => s.bounds(),
            Shape::Plane(p) => p.bounds(),
        }
    }

    pub fn name(&self) -> &'static str {
        match self {
            Shape::Sphere(_) => "sphere",
            Shape::Plane(_) => "plane",
        }
    }
}
