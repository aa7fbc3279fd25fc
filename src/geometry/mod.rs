//! Shapes in their own (object) space: intersection with a ray, every crossing (for solid
//! geometry), the inside test and the bounds. Knows nothing of textures, scenes or the language.
//!
//! Rays given to shapes have unit direction; callers in other spaces convert `t`.

pub mod bicubic;
pub mod blob;
pub mod boxes;
pub mod curve;
pub mod cylinder;
pub mod disc;
pub mod height_field;
pub mod isosurface;
pub mod julia;
pub mod lathe;
pub mod mesh;
pub mod ovus;
pub mod plane;
pub mod poly;
pub mod polygon;
pub mod polynomial;
pub mod prism;
pub mod quadric;
pub mod revolution;
pub mod shape;
pub mod sor;
pub mod sphere;
pub mod sphere_sweep;
pub mod superellipsoid;
pub mod text;
pub mod torus;
pub mod transform;
pub mod tri4;
pub mod triangle;

use glam::{DVec2, DVec3};

pub use bicubic::Bicubic;
pub use blob::Blob;
pub use boxes::BoxShape;
pub use cylinder::Cone;
pub use disc::Disc;
pub use height_field::HeightField;
pub use isosurface::Isosurface;
pub use julia::Julia;
pub use lathe::Lathe;
pub use ovus::Ovus;
pub use plane::Plane;
pub use polygon::Polygon;
pub use polynomial::Poly;
pub use prism::Prism;
pub use quadric::Quadric;
pub use shape::{Primitive, Shape};
pub use sor::Sor;
pub use sphere::Sphere;
pub use sphere_sweep::SphereSweep;
pub use superellipsoid::Superellipsoid;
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

    /// The nearest four of the crossings `each` calls back with: a shape's `crossings` from
    /// its `all` (`Crossings::gather(|f| self.all(ray, f))`).
    pub fn gather(each: impl FnOnce(&mut dyn FnMut(LocalHit))) -> Crossings {
        let mut hits = Vec::new();
        each(&mut |h| hits.push(h));
        Crossings::first_four(hits)
    }

    /// The nearest of the crossings `each` calls back with inside `tmin < t < tmax`: a shape's
    /// `intersect` from the walk its `all` makes.
    pub fn nearest_of(
        each: impl FnOnce(&mut dyn FnMut(LocalHit)),
        tmin: f64,
        tmax: f64,
    ) -> Option<LocalHit> {
        let mut best: Option<LocalHit> = None;
        each(&mut |h| {
            if h.t > tmin && h.t < best.map_or(tmax, |b| b.t) {
                best = Some(h);
            }
        });
        best
    }

    /// The nearest four of any number of crossings.
    pub fn first_four(mut hits: Vec<LocalHit>) -> Crossings {
        hits.sort_by(|a, b| a.t.total_cmp(&b.t));
        let mut out = Crossings::default();
        for h in hits.into_iter().take(4) {
            out.push(h);
        }
        out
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
