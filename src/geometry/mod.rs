//! Shapes in their own (object) space: intersection with a ray, every crossing (for solid
//! geometry), the inside test and the bounds. Knows nothing of textures, scenes or the language.
//!
//! Rays given to shapes have unit direction; callers in other spaces convert `t`.

pub mod boxes;
pub mod cylinder;
pub mod disc;
pub mod mesh;
pub mod plane;
pub mod poly;
pub mod polynomial;
pub mod quadric;
pub mod sphere;
pub mod text;
pub mod torus;
pub mod transform;
pub mod tri4;
pub mod triangle;

use glam::{DVec2, DVec3};

use crate::math::{Aabb, Ray};

pub use boxes::BoxShape;
pub use cylinder::Cone;
pub use disc::Disc;
pub use plane::Plane;
pub use polynomial::Poly;
pub use quadric::Quadric;
pub use sphere::Sphere;
pub use text::Text;
pub use torus::Torus;
pub use triangle::Triangle;

/// A ray's crossing of a shape's surface, in the shape's space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocalHit {
    pub t: f64,
    /// On the surface (refined where the shape can do better than `origin + t * dir`).
    pub point: DVec3,
    /// Geometric normal, unit length, pointing out of the shape.
    pub normal: DVec3,
    /// The normal for shading: the geometric one, or an interpolated one (smooth triangles).
    pub shading: DVec3,
    pub uv: DVec2,
    /// Which part was hit, where a shape has parts (a mesh's triangle, a box's face).
    pub part: u32,
    /// Which of a mesh's textures the part has (0: the object's own).
    pub texture: u16,
}

impl LocalHit {
    pub fn new(t: f64, point: DVec3, normal: DVec3, uv: DVec2, part: u32) -> LocalHit {
        LocalHit {
            t,
            point,
            normal,
            shading: normal,
            uv,
            part,
            texture: 0,
        }
    }
}

/// Up to four crossings of one ray with one primitive shape, without allocating.
#[derive(Clone, Copy, Debug, Default)]
pub struct Crossings {
    hits: [Option<LocalHit>; 4],
    len: usize,
}

impl Crossings {
    pub fn push(&mut self, h: LocalHit) {
        if self.len < 4 {
            self.hits[self.len] = Some(h);
            self.len += 1;
        }
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn get(&self, i: usize) -> LocalHit {
        self.hits[i].expect("index below len")
    }

    pub fn iter(&self) -> impl Iterator<Item = LocalHit> + '_ {
        self.hits[..self.len].iter().map(|h| h.expect("below len"))
    }

    /// Ascending `t`.
    pub fn sort(&mut self) {
        self.hits[..self.len].sort_by(|a, b| {
            let (a, b) = (a.expect("below len"), b.expect("below len"));
            a.t.total_cmp(&b.t)
        });
    }

    /// The nearest crossing with `tmin < t < tmax`.
    pub fn nearest(&self, tmin: f64, tmax: f64) -> Option<LocalHit> {
        self.iter()
            .filter(|h| h.t > tmin && h.t < tmax)
            .min_by(|a, b| a.t.total_cmp(&b.t))
    }
}

/// The primitive shapes Prism knows. A closed set: `match` checks every shape handles every
/// operation, and there is no dynamic dispatch on the per-ray path.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    Sphere(Sphere),
    Plane(Plane),
    Box(BoxShape),
    Cone(Cone),
    Torus(Torus),
    Disc(Disc),
    Quadric(Quadric),
    /// Boxed: a smooth triangle is the largest shape by far.
    Triangle(Box<Triangle>),
    /// Shared: every object made from one mesh uses the same triangles and tree.
    Mesh(std::sync::Arc<mesh::Mesh>),
    /// Shared, as a mesh is: a declared text may be used many times.
    Text(std::sync::Arc<Text>),
    /// `poly`, `cubic`, `quartic`: shared, as its terms may be many.
    Poly(std::sync::Arc<Poly>),
}

impl Shape {
    /// Whether the shape has surface coordinates of its own (POV-Ray's uv_mapping); on the
    /// others uv is the world x and y of the hit.
    pub fn has_uv(&self) -> bool {
        matches!(
            self,
            Shape::Sphere(_) | Shape::Box(_) | Shape::Torus(_) | Shape::Mesh(_)
        )
    }

    /// The surface coordinates of a hit on this shape (in its own space), computed only for
    /// the materials that read them: the hit itself carries a mesh's interpolated uv only.
    pub fn surface_uv(&self, h: &LocalHit) -> DVec2 {
        match self {
            Shape::Sphere(s) => s.uv(h.normal),
            Shape::Box(b) => {
                let axis = (h.part as usize).min(2);
                b.uv(h.point, axis, h.normal[axis] > 0.0)
            }
            Shape::Torus(t) => t.uv(h.point, h.normal),
            _ => h.uv,
        }
    }

    /// The nearest crossing with `tmin < t < tmax`.
    pub fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        match self {
            Shape::Sphere(s) => s.intersect(ray, tmin, tmax),
            Shape::Plane(p) => p.intersect(ray, tmin, tmax),
            Shape::Mesh(m) => m.intersect(ray, tmin, tmax).0,
            Shape::Text(t) => t.intersect(ray, tmin, tmax),
            Shape::Poly(p) => p.intersect(ray, tmin, tmax),
            _ => self.crossings(ray).nearest(tmin, tmax),
        }
    }

    /// Every crossing along the whole line of the ray (any `t`).
    pub fn crossings(&self, ray: &Ray) -> Crossings {
        match self {
            Shape::Sphere(s) => s.crossings_all(ray),
            Shape::Plane(p) => p.crossings_all(ray),
            Shape::Box(b) => b.crossings(ray),
            Shape::Cone(c) => c.crossings(ray),
            Shape::Torus(t) => t.crossings(ray),
            Shape::Disc(d) => d.crossings(ray),
            Shape::Quadric(q) => q.crossings(ray),
            Shape::Triangle(t) => t.crossings(ray),
            Shape::Mesh(m) => m.crossings(ray),
            Shape::Text(t) => t.crossings(ray),
            Shape::Poly(p) => p.crossings(ray),
        }
    }

    /// Whether `p` is inside, with POV-Ray's rule for points on the surface per shape: a box, a
    /// torus and a plane count them inside, a closed cylinder or cone and a disc outside, and a
    /// sphere's surface is outside both the sphere and its inverse. Flat shapes (triangles) have
    /// no inside, inverted or not.
    pub fn inside(&self, p: DVec3, inverse: bool) -> bool {
        match self {
            Shape::Sphere(s) => s.inside(p, inverse),
            Shape::Plane(pl) => pl.inside(p) != inverse,
            Shape::Box(b) => b.inside(p) != inverse,
            Shape::Cone(c) => c.inside(p) != inverse,
            Shape::Torus(t) => t.inside(p) != inverse,
            Shape::Disc(d) => d.inside(p) != inverse,
            Shape::Quadric(q) => q.inside(p) != inverse,
            Shape::Triangle(_) => false,
            // Without an inside_vector a mesh has no inside, inverted or not.
            Shape::Mesh(m) => m.inside_vector.is_some() && m.inside(p) != inverse,
            Shape::Text(t) => t.inside(p) != inverse,
            Shape::Poly(q) => q.inside(p) != inverse,
        }
    }

    /// Object-space bounds; infinite for unbounded shapes.
    pub fn bounds(&self) -> Aabb {
        match self {
            Shape::Sphere(s) => s.bounds(),
            Shape::Plane(p) => p.bounds(),
            Shape::Box(b) => b.bounds(),
            Shape::Cone(c) => c.bounds(),
            Shape::Torus(t) => t.bounds(),
            Shape::Disc(d) => d.bounds(),
            Shape::Quadric(q) => q.bounds(),
            Shape::Triangle(t) => t.bounds(),
            Shape::Mesh(m) => m.bounds,
            Shape::Text(t) => t.bounds(),
            Shape::Poly(p) => p.bounds(),
        }
    }

    /// The shapes' names, by `index`: what `--stats` counts tests under.
    pub const NAMES: [&'static str; 11] = [
        "sphere", "plane", "box", "cone", "torus", "disc", "triangle", "mesh", "quadric", "text",
        "poly",
    ];

    /// The shape's place in `NAMES`.
    pub fn index(&self) -> usize {
        match self {
            Shape::Sphere(_) => 0,
            Shape::Plane(_) => 1,
            Shape::Box(_) => 2,
            Shape::Cone(_) => 3,
            Shape::Torus(_) => 4,
            Shape::Disc(_) => 5,
            Shape::Triangle(_) => 6,
            Shape::Mesh(_) => 7,
            Shape::Quadric(_) => 8,
            Shape::Text(_) => 9,
            Shape::Poly(_) => 10,
        }
    }

    pub fn name(&self) -> &'static str {
        Self::NAMES[self.index()]
    }
}
