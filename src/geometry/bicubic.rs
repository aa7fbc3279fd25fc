//! The bicubic patch: `bicubic_patch { type T [flatness F] [u_steps U] [v_steps V]
//! [uv_vectors ...] <16 points> }`, a Bézier patch cut into flat triangles as POV-Ray 3.7 cuts it
//! (its `trace()` matched to 1e-14 by a reference built from these rules):
//!
//! - The patch is halved (de Casteljau) in u and v while a piece is not flat enough (its 16
//!   points farther than `flatness` from the plane of three corners) and its depth is below
//!   `u_steps` (`v_steps`): steps are a most, not a least. Flatness is measured where the patch
//!   is drawn, after every transform, so a scaled patch is cut finer.
//! - Each piece is two flat triangles through its corners, cut from the first corner to the
//!   last; a hit is on them (the outline shows facets), its normal the blend by the hit's
//!   barycentric weights of the true surface's normals at the three corners (smooth shading).
//! - u runs along the written rows of four, v down them; `uv_mapping` reads `(v, u)` through
//!   the `uv_vectors`. A patch has no inside. Types 0 and 1 are the same.

use std::sync::{Arc, OnceLock};

use glam::{DVec2, DVec3};

use super::mesh::{Mesh, MeshTriangle, TriAttr};
use super::transform::Transform;
use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

type Points = [[DVec3; 4]; 4];

#[derive(Clone, Debug)]
pub struct Bicubic {
    points: Points,
    flatness: f64,
    u_steps: u32,
    v_steps: u32,
    uv_vectors: [DVec2; 4],
    /// The triangles, cut as the patch is seen through `cut_for`: made when the object's
    /// transform is known (`seen_through`, at prepare), or when first needed.
    mesh: OnceLock<Arc<Mesh>>,
    cut_for: Transform,
}

impl PartialEq for Bicubic {
    fn eq(&self, o: &Bicubic) -> bool {
        self.points == o.points
            && self.flatness == o.flatness
            && self.u_steps == o.u_steps
            && self.v_steps == o.v_steps
            && self.uv_vectors == o.uv_vectors
            && self.cut_for == o.cut_for
    }
}

/// One cubic halved at ½: the first half's points and the second's.
fn halve(a: [DVec3; 4]) -> ([DVec3; 4], [DVec3; 4]) {
    let l1 = (a[0] + a[1]) / 2.0;
    let h = (a[1] + a[2]) / 2.0;
    let r2 = (a[2] + a[3]) / 2.0;
    let l2 = (l1 + h) / 2.0;
    let r1 = (h + r2) / 2.0;
    let m = (l2 + r1) / 2.0;
    ([a[0], l1, l2, m], [m, r1, r2, a[3]])
}

/// The patch halved in u (across rows: each column is a cubic).
fn halve_u(q: &Points) -> (Points, Points) {
    let (mut a, mut b) = (*q, *q);
    for j in 0..4 {
        let (x, y) = halve([q[0][j], q[1][j], q[2][j], q[3][j]]);
        for i in 0..4 {
            a[i][j] = x[i];
            b[i][j] = y[i];
        }
    }
    (a, b)
}

/// The patch halved in v (each row is a cubic).
fn halve_v(q: &Points) -> (Points, Points) {
    let (mut a, mut b) = (*q, *q);
    for i in 0..4 {
        (a[i], b[i]) = halve(q[i]);
    }
    (a, b)
}

/// How far the piece's points stray from the plane of three of its corners; `None` where the
/// corners make no plane (such a piece is never flat).
fn unflatness(q: &Points) -> Option<f64> {
    let close = |a: DVec3, b: DVec3| (a - b).length() < 1e-10;
    let (c00, c03, c30, c33) = (q[0][0], q[0][3], q[3][0], q[3][3]);
    let (a, b, c) = if close(c00, c03) {
        if close(c00, c33) || close(c33, c30) {
            return None;
        }
        (c00, c33, c30)
    } else {
        if close(c03, c30) {
            return None;
        }
        (c00, c03, c30)
    };
    let (e1, e2) = (a - b, c - b);
    let m = e1.cross(e2);
    if m.length_squared() <= 1e-10 * e1.length_squared() * e2.length_squared() {
        return None;
    }
    let n = m.normalize();
    Some(
        q.iter()
            .flatten()
            .map(|x| n.dot(*x - a).abs())
            .fold(0.0, f64::max),
    )
}

fn bernstein(t: f64) -> [f64; 4] {
    let s = 1.0 - t;
    [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t]
}

fn bernstein_slope(t: f64) -> [f64; 4] {
    let s = 1.0 - t;
    [
        -3.0 * s * s,
        3.0 * s * s - 6.0 * t * s,
        6.0 * t * s - 3.0 * t * t,
        3.0 * t * t,
    ]
}

/// A piece of the patch: its points where it is measured and where it is stored, and its
/// parameters.
struct Piece {
    seen: Points,
    own: Points,
    u: (f64, f64),
    v: (f64, f64),
}

impl Bicubic {
    pub fn new(
        points: Points,
        flatness: f64,
        u_steps: u32,
        v_steps: u32,
        uv_vectors: [DVec2; 4],
    ) -> Bicubic {
        Bicubic {
            points,
            flatness,
            u_steps: u_steps.min(16),
            v_steps: v_steps.min(16),
            uv_vectors,
            mesh: OnceLock::new(),
            cut_for: Transform::IDENTITY,
        }
    }

    fn mesh(&self) -> &Mesh {
        self.mesh.get_or_init(|| Arc::new(self.cut(&self.cut_for)))
    }

    /// The same patch cut as it is seen through `to_world` (POV-Ray measures flatness there),
    /// or `None` where it is cut so already.
    pub fn seen_through(&self, to_world: &Transform) -> Option<Bicubic> {
        if *to_world == self.cut_for && self.mesh.get().is_some() {
            return None;
        }
        let b = Bicubic {
            mesh: OnceLock::from(Arc::new(self.cut(to_world))),
            cut_for: *to_world,
            ..self.clone()
        };
        Some(b)
    }

    /// The true surface's unit normal at `(u, v)`, in the patch's space (+x where it has
    /// none, as POV-Ray has it).
    fn surface_normal(&self, u: f64, v: f64) -> DVec3 {
        let (bu, bv) = (bernstein(u), bernstein(v));
        let (du, dv) = (bernstein_slope(u), bernstein_slope(v));
        let (mut su, mut sv) = (DVec3::ZERO, DVec3::ZERO);
        for i in 0..4 {
            for j in 0..4 {
                su += self.points[i][j] * (du[i] * bv[j]);
                sv += self.points[i][j] * (bu[i] * dv[j]);
            }
        }
        let n = su.cross(sv);
        if n.length_squared() > 1e-10 * su.length_squared() * sv.length_squared() {
            n.normalize()
        } else {
            DVec3::X
        }
    }

    /// `uv_mapping`'s coordinates at `(u, v)`: the uv vectors blended, s along v, t along u.
    fn uv_at(&self, u: f64, v: f64) -> DVec2 {
        let st = &self.uv_vectors;
        let a = st[0] + (st[1] - st[0]) * v;
        let b = st[3] + (st[2] - st[3]) * v;
        a + (b - a) * u
    }

    fn cut(&self, to_world: &Transform) -> Mesh {
        let seen = self.points.map(|row| row.map(|p| to_world.point(p)));
        let mut leaves = Vec::new();
        self.split(
            Piece {
                seen,
                own: self.points,
                u: (0.0, 1.0),
                v: (0.0, 1.0),
            },
            0,
            &mut leaves,
        );
        let (mut tris, mut normals, mut uvs) = (Vec::new(), Vec::new(), Vec::new());
        for leaf in &leaves {
            let q = &leaf.own;
            let corner =
                |c: DVec3, u: f64, v: f64, normals: &mut Vec<DVec3>, uvs: &mut Vec<DVec2>| {
                    normals.push(self.surface_normal(u, v));
                    uvs.push(self.uv_at(u, v));
                    (c, normals.len() as u32 - 1)
                };
            let ((u0, u1), (v0, v1)) = (leaf.u, leaf.v);
            let a = corner(q[0][0], u0, v0, &mut normals, &mut uvs);
            let b = corner(q[0][3], u0, v1, &mut normals, &mut uvs);
            let c = corner(q[3][3], u1, v1, &mut normals, &mut uvs);
            let d = corner(q[3][0], u1, v0, &mut normals, &mut uvs);
            for [x, y, z] in [[a, b, c], [a, c, d]] {
                tris.push(MeshTriangle {
                    corners: [x.0, y.0, z.0],
                    attr: TriAttr {
                        normals: [x.1, y.1, z.1],
                        uvs: [x.1, y.1, z.1],
                        texture: 0,
                    },
                });
            }
        }
        Mesh::new(tris, normals, uvs, None)
    }

    fn split(&self, p: Piece, depth: u32, out: &mut Vec<Piece>) {
        let flat = unflatness(&p.seen).is_some_and(|f| f < self.flatness);
        let (more_u, more_v) = (depth < self.u_steps, depth < self.v_steps);
        if flat || (!more_u && !more_v) {
            out.push(p);
            return;
        }
        let (um, vm) = ((p.u.0 + p.u.1) / 2.0, (p.v.0 + p.v.1) / 2.0);
        let halves_u = |q: Piece| -> [Piece; 2] {
            let ((s0, s1), (o0, o1)) = (halve_u(&q.seen), halve_u(&q.own));
            [
                Piece {
                    seen: s0,
                    own: o0,
                    u: (q.u.0, um),
                    v: q.v,
                },
                Piece {
                    seen: s1,
                    own: o1,
                    u: (um, q.u.1),
                    v: q.v,
                },
            ]
        };
        let halves_v = |q: Piece| -> [Piece; 2] {
            let ((s0, s1), (o0, o1)) = (halve_v(&q.seen), halve_v(&q.own));
            [
                Piece {
                    seen: s0,
                    own: o0,
                    u: q.u,
                    v: (q.v.0, vm),
                },
                Piece {
                    seen: s1,
                    own: o1,
                    u: q.u,
                    v: (vm, q.v.1),
                },
            ]
        };
        let pieces: Vec<Piece> = match (more_u, more_v) {
            (true, true) => halves_u(p).into_iter().flat_map(halves_v).collect(),
            (true, false) => halves_u(p).into_iter().collect(),
            _ => halves_v(p).into_iter().collect(),
        };
        for q in pieces {
            self.split(q, depth + 1, out);
        }
    }

    /// The number of flat triangles the patch is cut into.
    pub fn triangles(&self) -> usize {
        self.mesh().attrs.len()
    }
}

impl Primitive for Bicubic {
    fn crossings(&self, ray: &Ray) -> Crossings {
        Crossings::gather(|f| self.all(ray, f))
    }

    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        self.mesh().intersect(ray, tmin, tmax)
    }

    fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        self.mesh().all(ray, f);
    }

    /// A patch has no inside.
    fn inside(&self, _p: DVec3) -> bool {
        false
    }

    fn inside_as(&self, _p: DVec3, _inverse: bool) -> bool {
        false
    }

    fn bounds(&self) -> Aabb {
        Aabb::from_points(self.points.iter().flatten().copied())
    }

    fn surface_uv(&self, h: &LocalHit) -> Option<DVec2> {
        Some(h.uv)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A flat patch: the unit square at z = 0, points evenly spaced.
    fn square() -> Points {
        let mut p = [[DVec3::ZERO; 4]; 4];
        for (i, row) in p.iter_mut().enumerate() {
            for (j, q) in row.iter_mut().enumerate() {
                *q = DVec3::new(j as f64 / 3.0, i as f64 / 3.0, 0.0);
            }
        }
        p
    }

    fn uv() -> [DVec2; 4] {
        [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y]
    }

    #[test]
    fn steps_are_a_most_and_flat_pieces_stop_early() {
        // Flat: one piece, two triangles, however many steps.
        assert_eq!(Bicubic::new(square(), 0.1, 4, 4, uv()).triangles(), 2);
        // Flatness 0 cuts to the full grid.
        assert_eq!(
            Bicubic::new(square(), 0.0, 2, 3, uv()).triangles(),
            2 * 4 * 8
        );
    }

    #[test]
    fn a_scale_cuts_a_curved_patch_finer() {
        let mut p = square();
        p[1][1].z = 0.6;
        p[2][2].z = -0.4;
        let b = Bicubic::new(p, 0.05, 6, 6, uv());
        let big = b
            .seen_through(&Transform::scale(DVec3::splat(4.0)))
            .unwrap();
        assert!(
            big.triangles() > b.triangles(),
            "{} {}",
            big.triangles(),
            b.triangles()
        );
        // The corners are on the patch, whatever the cut.
        let h = b
            .intersect(
                &Ray::new(DVec3::new(0.0001, 0.0001, 5.0), -DVec3::Z),
                0.0,
                1e9,
            )
            .unwrap();
        assert!((h.t - 5.0).abs() < 1e-3);
        assert!(!b.inside(DVec3::ZERO));
    }

    #[test]
    fn uv_mapping_reads_v_then_u() {
        let b = Bicubic::new(square(), 0.0, 1, 1, uv());
        // Along a written row (v) x grows; down the rows (u) y grows.
        let h = b
            .intersect(&Ray::new(DVec3::new(0.8, 0.2, 1.0), -DVec3::Z), 0.0, 1e9)
            .unwrap();
        let st = b.surface_uv(&h).unwrap();
        assert!((st - DVec2::new(0.8, 0.2)).length() < 1e-6, "{st:?}");
    }
}
