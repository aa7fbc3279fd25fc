//! Triangle meshes: POV-Ray's `mesh` and `mesh2`, and OBJ files. The triangles are stored in the
//! order of their BVH's leaves, their corners inline (so a leaf's triangles are read together),
//! with indices into shared normal and uv arrays for interpolation. Corners are stored in
//! single precision, as POV-Ray stores mesh vertices: half the memory a ray reads, and the
//! intersection still runs in f64 on the (exactly widened) f32 values, so it stays watertight.
//! One `Mesh` behind an `Arc` is shared by every object that uses it: instancing costs a
//! transform, not a copy.

use glam::{DVec2, DVec3, Vec3};

use super::tri4::Tri4;
use super::triangle::{Shear, intersect, smooth_normal};
use super::{Crossings, LocalHit, Primitive};
use crate::accel::octree::Octree;
use crate::accel::tri_bvh::TriBvh;
use crate::math::{Aabb, Ray};

/// No index.
pub const NONE: u32 = u32::MAX;

/// What a triangle refers to besides its corners.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriAttr {
    /// Indices into `normals`, or `NONE` for a flat triangle.
    pub normals: [u32; 3],
    /// Indices into `uvs`, or `NONE`.
    pub uvs: [u32; 3],
    /// Which of the mesh's textures (0: the object's own).
    pub texture: u16,
}

/// A triangle as a mesh is given it, before building.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshTriangle {
    pub corners: [DVec3; 3],
    pub attr: TriAttr,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum AccelKind {
    /// The BVH, traversed four children at a time.
    #[default]
    Bvh,
    /// The same BVH traversed as a binary tree (for the benchmark's comparison).
    Bvh2,
    Octree,
}

#[derive(Debug)]
pub struct Mesh {
    /// Corners, in leaf order, in f32 (see `corners`).
    tris: Vec<[Vec3; 3]>,
    /// The same corners four at a time, a leaf taking one or two blocks (`bvh.wide.leaves`
    /// order): what rays test.
    blocks: Vec<Tri4>,
    /// Each block's first triangle.
    block_first: Vec<u32>,
    pub attrs: Vec<TriAttr>,
    pub normals: Vec<DVec3>,
    pub uvs: Vec<DVec2>,
    pub bvh: TriBvh,
    /// The report's octree, built only when asked for (the benchmark baseline).
    pub octree: Option<Octree>,
    pub accel: AccelKind,
    /// `inside_vector`: a mesh with one is solid (inside by the parity of crossings).
    pub inside_vector: Option<DVec3>,
    pub bounds: Aabb,
}

impl PartialEq for Mesh {
    fn eq(&self, other: &Mesh) -> bool {
        std::ptr::eq(self, other)
    }
}

/// A triangle hit: parameter, stored triangle index, barycentric weights of its corners.
#[derive(Clone, Copy, Debug)]
pub struct TriHit {
    pub t: f64,
    pub tri: u32,
    pub bary: DVec3,
}

/// A leaf's blocks and how many triangles each holds: four in all but the last.
#[inline(always)]
fn leaf_blocks(block: usize, count: usize) -> impl Iterator<Item = (usize, usize)> {
    (0..count.div_ceil(4)).map(move |j| (block + j, (count - 4 * j).min(4)))
}

impl Mesh {
    /// Builds the mesh's BVH; zero-area triangles are dropped (they could never be hit).
    pub fn new(
        mut triangles: Vec<MeshTriangle>,
        normals: Vec<DVec3>,
        uvs: Vec<DVec2>,
        inside_vector: Option<DVec3>,
    ) -> Mesh {
        for t in &mut triangles {
            t.corners = t.corners.map(|p| p.as_vec3().as_dvec3());
        }
        triangles.retain(|t| {
            let [a, b, c] = t.corners;
            let n = (c - a).cross(b - a);
            n.length_squared() > 0.0 && n.is_finite()
        });
        let corners: Vec<[DVec3; 3]> = triangles.iter().map(|t| t.corners).collect();
        let (bvh, order) = TriBvh::build(&corners);
        let tris: Vec<[Vec3; 3]> = order
            .iter()
            .map(|&i| corners[i as usize].map(|p| p.as_vec3()))
            .collect();
        let mut blocks = Vec::with_capacity(bvh.wide.blocks as usize);
        let mut block_first = Vec::with_capacity(bvh.wide.blocks as usize);
        for l in &bvh.wide.leaves {
            let (first, end) = (l.first as usize, (l.first + l.count) as usize);
            for start in (first..end).step_by(4) {
                block_first.push(start as u32);
                blocks.push(Tri4::pack(&tris[start..(start + 4).min(end)]));
            }
        }
        let attrs = order.iter().map(|&i| triangles[i as usize].attr).collect();
        let bounds = bvh.bounds();
        Mesh {
            tris,
            blocks,
            block_first,
            attrs,
            normals,
            uvs,
            bvh,
            octree: None,
            accel: AccelKind::Bvh,
            inside_vector: inside_vector
                .and_then(|v| (v.length_squared() > 0.0).then(|| v.normalize())),
            bounds,
        }
    }

    /// The same triangles and tree, traversed as `accel` says (for benchmarks and tests).
    pub fn traversed_by(&self, accel: AccelKind) -> Mesh {
        if accel == AccelKind::Octree {
            return self.with_octree();
        }
        Mesh {
            tris: self.tris.clone(),
            blocks: self.blocks.clone(),
            block_first: self.block_first.clone(),
            attrs: self.attrs.clone(),
            normals: self.normals.clone(),
            uvs: self.uvs.clone(),
            bvh: self.bvh.clone(),
            octree: None,
            accel,
            inside_vector: self.inside_vector,
            bounds: self.bounds,
        }
    }

    /// The same triangles traced with the report's octree (for the benchmark baseline).
    pub fn with_octree(&self) -> Mesh {
        Mesh {
            octree: Some(Octree::build(&self.all_corners())),
            accel: AccelKind::Octree,
            ..self.traversed_by(AccelKind::Bvh)
        }
    }

    /// Triangle `i`'s corners (in leaf order), exactly as stored.
    #[inline(always)]
    pub fn corners(&self, i: usize) -> [DVec3; 3] {
        self.tris[i].map(|p| p.as_dvec3())
    }

    /// Every triangle's corners, in leaf order.
    pub fn all_corners(&self) -> Vec<[DVec3; 3]> {
        (0..self.tris.len()).map(|i| self.corners(i)).collect()
    }

    pub fn len(&self) -> usize {
        self.tris.len()
    }

    pub fn is_empty(&self) -> bool {
        self.tris.is_empty()
    }

    /// The nearest triangle hit with `tmin < t < tmax`, and the number of triangles tested.
    pub fn nearest(&self, ray: &Ray, tmin: f64, tmax: f64) -> (Option<TriHit>, u64) {
        let shear = Shear::new(ray.dir);
        let mut best: Option<TriHit> = None;
        let mut tests = 0u64;
        let mut test = |first: usize, count: usize, tmax: f64, best: &mut Option<TriHit>| {
            let mut tmax = tmax;
            for i in first..first + count {
                tests += 1;
                let [a, b, c] = self.corners(i);
                if let Some((t, bary)) = intersect(ray.origin, &shear, a, b, c, tmin, tmax) {
                    tmax = t;
                    *best = Some(TriHit {
                        t,
                        tri: i as u32,
                        bary,
                    });
                }
            }
            tmax
        };
        match (&self.octree, self.accel) {
            (Some(o), AccelKind::Octree) => {
                o.traverse(ray.origin, ray.dir, tmax, |tri, tmax| {
                    test(tri, 1, tmax, &mut best)
                });
            }
            (_, AccelKind::Bvh2) => {
                self.bvh
                    .traverse_binary(ray.origin, ray.dir, tmax, |first, count, tmax| {
                        Some(test(first, count, tmax, &mut best))
                    });
            }
            _ => {
                let o = ray.origin.to_array();
                let mut found = None;
                self.bvh
                    .traverse(ray.origin, ray.dir, tmax, |block, count, mut tmax| {
                        tests += count as u64;
                        for (b, n) in leaf_blocks(block, count) {
                            if let Some((lane, t, bary)) =
                                self.blocks[b].nearest(n, o, &shear, tmin, tmax)
                            {
                                found = Some((b, lane, t, bary));
                                tmax = t;
                            }
                        }
                        Some(tmax)
                    });
                best = found.map(|(b, lane, t, bary)| TriHit {
                    t,
                    tri: self.block_first[b] + lane as u32,
                    bary,
                });
            }
        }
        (best, tests)
    }

    /// Whether any triangle lies on the ray with `tmin < t < tmax` (stops at the first).
    pub fn any_hit(&self, ray: &Ray, tmin: f64, tmax: f64) -> bool {
        let shear = Shear::new(ray.dir);
        let o = ray.origin.to_array();
        let mut hit = false;
        self.bvh
            .traverse(ray.origin, ray.dir, tmax, |block, count, tmax| {
                for (b, n) in leaf_blocks(block, count) {
                    if self.blocks[b].nearest(n, o, &shear, tmin, tmax).is_some() {
                        hit = true;
                        return None;
                    }
                }
                Some(tmax)
            });
        hit
    }

    /// Every triangle the ray's line crosses (for solid geometry and inside tests).
    pub fn each_triangle(&self, ray: &Ray, tmin: f64, mut f: impl FnMut(TriHit)) {
        let shear = Shear::new(ray.dir);
        // The BVH clips at t >= 0; for the whole line, start from a point behind the mesh.
        let back = if tmin.is_finite() {
            0.0
        } else {
            self.bounds_distance(ray)
        };
        let origin = ray.origin - ray.dir * back;
        let o = origin.to_array();
        self.bvh
            .traverse(origin, ray.dir, f64::INFINITY, |block, count, tmax| {
                for (b, n) in leaf_blocks(block, count) {
                    let first = self.block_first[b];
                    self.blocks[b].each(
                        n,
                        o,
                        &shear,
                        tmin.max(0.0),
                        f64::INFINITY,
                        |lane, t, bary| {
                            f(TriHit {
                                t: t - back,
                                tri: first + lane as u32,
                                bary,
                            })
                        },
                    );
                }
                Some(tmax)
            });
    }

    /// How far back along the ray the mesh's bounds could reach.
    fn bounds_distance(&self, ray: &Ray) -> f64 {
        let corner_far = (self.bounds.max - ray.origin)
            .abs()
            .max((self.bounds.min - ray.origin).abs());
        corner_far.length() + 1.0
    }

    /// The surface data of a triangle hit, in the mesh's space.
    pub fn local_hit(&self, ray: &Ray, h: TriHit) -> LocalHit {
        let [a, b, c] = self.corners(h.tri as usize);
        let attr = &self.attrs[h.tri as usize];
        let point = a * h.bary.x + b * h.bary.y + c * h.bary.z;
        let geo = (c - a).cross(b - a).normalize();
        // POV-Ray: a triangle without uv vectors has uv (0, 0).
        let mut hit = LocalHit::new(h.t, point, geo, DVec2::ZERO, h.tri);
        if attr.normals[0] != NONE {
            let n = |k: usize| self.normals[attr.normals[k] as usize];
            hit.shading = smooth_normal(n(0), n(1), n(2), h.bary, geo);
        }
        if attr.uvs[0] != NONE {
            let uv = |k: usize| self.uvs[attr.uvs[k] as usize];
            hit.uv = uv(0) * h.bary.x + uv(1) * h.bary.y + uv(2) * h.bary.z;
        }
        hit.texture = attr.texture;
        let _ = ray;
        hit
    }

    /// The nearest crossing, and how many triangles were tested to find it.
    pub fn intersect_counting(&self, ray: &Ray, tmin: f64, tmax: f64) -> (Option<LocalHit>, u64) {
        let (h, tests) = self.nearest(ray, tmin, tmax);
        (h.map(|h| self.local_hit(ray, h)), tests)
    }
}

impl Primitive for Mesh {
    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        self.intersect_counting(ray, tmin, tmax).0
    }

    fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        self.each_triangle(ray, f64::NEG_INFINITY, |h| f(self.local_hit(ray, h)));
    }

    /// The first four crossings along the whole line (solid geometry beyond that is rare;
    /// `Primitive::all` gives every one).
    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut hits = Vec::new();
        self.each_triangle(ray, f64::NEG_INFINITY, |h| hits.push(h));
        hits.sort_by(|a, b| a.t.total_cmp(&b.t));
        let mut out = Crossings::default();
        for h in hits.into_iter().take(4) {
            out.push(self.local_hit(ray, h));
        }
        out
    }

    /// Inside by POV-Ray's rule: with an `inside_vector`, an odd number of crossings along it;
    /// without one a mesh has no inside.
    fn inside(&self, p: DVec3) -> bool {
        let Some(v) = self.inside_vector else {
            return false;
        };
        if !(p.cmpge(self.bounds.min).all() && p.cmple(self.bounds.max).all()) {
            return false;
        }
        // Count crossings at distinct distances: a ray through an edge shared by two
        // triangles crosses the surface once, though both report it.
        let mut ts = Vec::new();
        self.each_triangle(&Ray::new(p, v), 0.0, |h| ts.push(h.t));
        ts.sort_by(f64::total_cmp);
        let scale = self.bounds.extent().max_element().max(f64::MIN_POSITIVE);
        ts.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * scale);
        ts.len() % 2 == 1
    }

    /// Without an inside_vector a mesh has no inside, inverted or not.
    fn inside_as(&self, p: DVec3, inverse: bool) -> bool {
        self.inside_vector.is_some() && self.inside(p) != inverse
    }

    fn bounds(&self) -> Aabb {
        self.bounds
    }

    /// Its uv vectors, interpolated (0, 0 where it has none).
    fn surface_uv(&self, h: &LocalHit) -> Option<DVec2> {
        Some(h.uv)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A closed octahedron around the origin.
    fn octahedron() -> Mesh {
        let v = [
            DVec3::X,
            -DVec3::X,
            DVec3::Y,
            -DVec3::Y,
            DVec3::Z,
            -DVec3::Z,
        ];
        let faces = [
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [3, 0, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
            [0, 3, 5],
        ];
        let tris = faces
            .iter()
            .map(|f| MeshTriangle {
                corners: [v[f[0]], v[f[1]], v[f[2]]],
                attr: TriAttr {
                    normals: [NONE; 3],
                    uvs: [NONE; 3],
                    texture: 0,
                },
            })
            .collect();
        Mesh::new(
            tris,
            Vec::new(),
            Vec::new(),
            Some(DVec3::new(0.3, 0.2, 1.0)),
        )
    }

    #[test]
    fn rays_through_vertices_and_edges_never_slip_through() {
        let m = octahedron();
        // Straight at the vertices and the midpoints of the edges, from outside.
        let targets = [
            DVec3::X,
            DVec3::Y,
            DVec3::Z,
            -DVec3::X,
            (DVec3::X + DVec3::Y) * 0.5,
            (DVec3::Y + DVec3::Z) * 0.5,
            (DVec3::Z - DVec3::X) * 0.5,
        ];
        // Rays that enter the solid exactly there, from several directions around the
        // outward one.
        for t in targets {
            let out = t.normalize();
            for wobble in [
                DVec3::ZERO,
                DVec3::new(0.1, 0.05, 0.0),
                DVec3::new(-0.05, 0.0, 0.1),
                DVec3::new(0.0, -0.1, -0.07),
            ] {
                let from = t + (out + wobble).normalize() * 3.0;
                let r = Ray::new(from, (t - from).normalize());
                let (h, _) = m.nearest(&r, 0.0, f64::INFINITY);
                assert!(h.is_some(), "slipped through at {t} from {from}");
            }
        }
    }

    #[test]
    fn inside_by_parity_along_the_inside_vector() {
        let mut m = octahedron();
        assert!(m.inside(DVec3::ZERO));
        // Along an axis the inside ray goes through a vertex shared by four faces: once.
        m.inside_vector = Some(DVec3::Z);
        assert!(m.inside(DVec3::ZERO));
        let m = octahedron();
        assert!(m.inside(DVec3::ZERO));
        assert!(m.inside(DVec3::new(0.2, 0.1, -0.3)));
        assert!(!m.inside(DVec3::new(0.9, 0.9, 0.0)));
        assert!(!m.inside(DVec3::new(5.0, 0.0, 0.0)));
    }

    #[test]
    fn a_line_crosses_a_closed_mesh_twice() {
        let m = octahedron();
        let c = m.crossings(&Ray::new(DVec3::new(0.1, 0.05, 0.03), DVec3::X));
        assert_eq!(c.len(), 2);
        assert!(c.get(0).t < 0.0 && c.get(1).t > 0.0);
    }

    #[test]
    fn degenerate_triangles_are_dropped() {
        let t = MeshTriangle {
            corners: [DVec3::ZERO, DVec3::X, DVec3::X * 2.0],
            attr: TriAttr {
                normals: [NONE; 3],
                uvs: [NONE; 3],
                texture: 0,
            },
        };
        let m = Mesh::new(vec![t], Vec::new(), Vec::new(), None);
        assert!(m.is_empty());
        let (h, _) = m.nearest(
            &Ray::new(DVec3::new(1.0, 0.0, -1.0), DVec3::Z),
            0.0,
            f64::INFINITY,
        );
        assert!(h.is_none());
    }
}
