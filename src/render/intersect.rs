//! Ray against prepared primitives: one shape under its transform (a `Leaf`), or solid geometry
//! over parts (`Csg`), as POV-Ray defines it: a part's crossing counts for an intersection when it
//! lies inside every other part, for a merge when it lies inside no other part, for a union
//! always. A difference is prepared as an intersection with the later parts inverted.

use glam::DVec3;

use super::stats::Stats;
use crate::geometry::transform::Transform;
use crate::geometry::{LocalHit, Shape};
use crate::math::Ray;
use crate::scene::CsgOp;

/// One shape with its transform and the material of its surface.
#[derive(Clone, Debug)]
pub struct Leaf {
    pub shape: Shape,
    /// `None` when the shape is already in world space.
    pub xform: Option<Transform>,
    pub material: u32,
    /// `interior_texture`: the material of the surface seen from inside (the ray leaving
    /// through it), where it differs.
    pub inside_material: Option<u32>,
    /// The materials of a mesh's own textures (mesh2 `texture_list`, per-triangle textures).
    pub slot_materials: Vec<u32>,
    pub interior: u32,
    pub inverse: bool,
    /// Some material of the leaf reads surface coordinates (`uv_mapping`): only then are
    /// they computed.
    pub needs_uv: bool,
}

/// Solid geometry over parts. Differences are prepared as intersections with the later parts
/// inverted, and an inverted CSG by De Morgan's laws (POV-Ray's rule): an inverted union is the
/// intersection of its inverted parts, an inverted intersection their merge.
#[derive(Clone, Debug)]
pub struct Csg {
    /// Union, Merge or Intersection.
    pub op: CsgOp,
    pub parts: Vec<Part>,
}

// A leaf is the common case and lives inline; boxing it would cost a pointer chase per test.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub enum Part {
    Leaf(Leaf),
    Csg(Csg),
}

/// A crossing in world space.
#[derive(Clone, Copy, Debug)]
pub struct Hit {
    pub t: f64,
    pub point: DVec3,
    /// Geometric normal, unit, out of the solid (inverted parts turn it around).
    pub normal: DVec3,
    /// The normal to shade with (interpolated on smooth triangles), same orientation.
    pub shading: DVec3,
    pub material: u32,
    pub interior: u32,
    /// The top-level primitive, set by the caller.
    pub prim: u32,
    pub uv: glam::DVec2,
}

impl Leaf {
    /// The material of a mesh triangle's texture slot (0: the object's own).
    fn material_of(&self, slot: u16) -> u32 {
        if slot == 0 {
            self.material
        } else {
            self.slot_materials
                .get(slot as usize - 1)
                .copied()
                .unwrap_or(self.material)
        }
    }

    fn local_ray(&self, ray: &Ray) -> (Ray, f64) {
        match &self.xform {
            None => (*ray, 1.0),
            Some(x) => {
                let r = x.inv_ray(ray);
                let scale = r.dir.length();
                (Ray::new(r.origin, r.dir / scale), scale)
            }
        }
    }

    /// The hit in world space, for a ray along `dir`.
    fn to_world(&self, h: LocalHit, scale: f64, dir: DVec3) -> Hit {
        let sign = if self.inverse { -1.0 } else { 1.0 };
        let (point, normal, shading) = match &self.xform {
            None => (h.point, h.normal, h.shading),
            Some(x) => (
                x.point(h.point),
                x.normal(h.normal).normalize(),
                if h.shading == h.normal {
                    x.normal(h.normal).normalize()
                } else {
                    match self.shape.shading_in(&h, &|n| x.normal(n)) {
                        Some(s) => s,
                        None => x.normal(h.shading).normalize(),
                    }
                },
            ),
        };
        let normal = normal * sign;
        // POV-Ray's interior texture: where the ray meets the surface from behind.
        let material = match self.inside_material {
            Some(m) if dir.dot(normal) > 0.0 => m,
            _ => self.material_of(h.texture),
        };
        Hit {
            t: h.t / scale,
            point,
            normal,
            shading: shading * sign,
            material,
            interior: self.interior,
            prim: 0,
            uv: if !self.needs_uv {
                glam::DVec2::ZERO
            } else {
                self.shape
                    .surface_uv(&h)
                    .unwrap_or(glam::DVec2::new(point.x, point.y))
            },
        }
    }

    /// The nearest crossing with `0 < t < tmax`.
    pub fn nearest(&self, ray: &Ray, tmax: f64, stats: &mut Stats) -> Option<Hit> {
        stats.count_test(&self.shape);
        let (local, scale) = self.local_ray(ray);
        let h = match &self.shape {
            Shape::Mesh(m) => {
                let (h, tests) = m.intersect_counting(&local, 0.0, tmax * scale);
                stats.triangle_tests += tests;
                h
            }
            shape => shape.intersect(&local, 0.0, tmax * scale),
        }?;
        Some(self.to_world(h, scale, ray.dir))
    }

    /// Whether the shape lies on the ray before `tmax` (shadow rays: any hit will do).
    pub fn any_hit(&self, ray: &Ray, tmax: f64, stats: &mut Stats) -> bool {
        match &self.shape {
            Shape::Mesh(m) => {
                stats.count_test(&self.shape);
                let (local, scale) = self.local_ray(ray);
                m.any_hit(&local, 0.0, tmax * scale)
            }
            _ => self.nearest(ray, tmax, stats).is_some(),
        }
    }

    fn all(&self, ray: &Ray, out: &mut Vec<Hit>, stats: &mut Stats) {
        stats.count_test(&self.shape);
        let (local, scale) = self.local_ray(ray);
        // Every crossing: a mesh, a text or a polynomial in solid geometry may have many.
        self.shape.all(&local, &mut |h| {
            out.push(self.to_world(h, scale, ray.dir));
        });
    }

    pub fn inside(&self, p: DVec3) -> bool {
        let local = match &self.xform {
            None => p,
            Some(x) => x.inv_point(p),
        };
        self.shape.inside(local, self.inverse)
    }
}

impl Part {
    /// Every crossing of the ray's line with the part's surface, appended to `out`.
    pub fn all(&self, ray: &Ray, out: &mut Vec<Hit>, stats: &mut Stats) {
        match self {
            Part::Leaf(l) => l.all(ray, out, stats),
            Part::Csg(c) => c.all(ray, out, stats),
        }
    }

    pub fn inside(&self, p: DVec3) -> bool {
        match self {
            Part::Leaf(l) => l.inside(p),
            Part::Csg(c) => c.inside(p),
        }
    }

    /// Whether the part lies on the ray before `tmax`.
    pub fn any_hit(&self, ray: &Ray, tmax: f64, scratch: &mut Vec<Hit>, stats: &mut Stats) -> bool {
        match self {
            Part::Leaf(l) => l.any_hit(ray, tmax, stats),
            Part::Csg(_) => self.nearest(ray, tmax, scratch, stats).is_some(),
        }
    }

    /// The nearest crossing with `0 < t < tmax`; `scratch` holds the crossings of solid
    /// geometry (reused across rays, so no allocation per ray).
    pub fn nearest(
        &self,
        ray: &Ray,
        tmax: f64,
        scratch: &mut Vec<Hit>,
        stats: &mut Stats,
    ) -> Option<Hit> {
        match self {
            Part::Leaf(l) => l.nearest(ray, tmax, stats),
            // A bound asks only whether the ray is in it, then the nearest of what it bounds.
            Part::Csg(c) if c.op == CsgOp::Bound => {
                let bound = &c.parts[1];
                let in_bound = bound.inside(ray.origin)
                    || bound.nearest(ray, f64::INFINITY, scratch, stats).is_some();
                if in_bound {
                    c.parts[0].nearest(ray, tmax, scratch, stats)
                } else {
                    None
                }
            }
            Part::Csg(c) => {
                scratch.clear();
                c.all(ray, scratch, stats);
                scratch
                    .iter()
                    .filter(|h| h.t > 0.0 && h.t < tmax)
                    .min_by(|a, b| a.t.total_cmp(&b.t))
                    .copied()
            }
        }
    }

    /// The first leaf's interior (the interior a CSG presents to the rays inside it).
    pub fn first_interior(&self) -> u32 {
        match self {
            Part::Leaf(l) => l.interior,
            Part::Csg(c) => c.parts.first().map_or(0, Part::first_interior),
        }
    }

    /// Calls `f` on every leaf.
    pub fn for_each_leaf(&self, f: &mut impl FnMut(&Leaf)) {
        match self {
            Part::Leaf(l) => f(l),
            Part::Csg(c) => {
                for p in &c.parts {
                    p.for_each_leaf(f);
                }
            }
        }
    }
}

impl Csg {
    fn all(&self, ray: &Ray, out: &mut Vec<Hit>, stats: &mut Stats) {
        if self.op == CsgOp::Bound {
            // POV-Ray's `bounded_by`: the object is tested only along rays that meet its bound
            // ahead or start inside it; then all of it is.
            let bound = &self.parts[1];
            let start = out.len();
            let in_bound = bound.inside(ray.origin) || {
                bound.all(ray, out, stats);
                let ahead = out[start..].iter().any(|h| h.t > 0.0);
                out.truncate(start);
                ahead
            };
            if in_bound {
                self.parts[0].all(ray, out, stats);
            }
            return;
        }
        for (i, part) in self.parts.iter().enumerate() {
            // What clips a surface has none of its own.
            if self.op == CsgOp::Clip && i > 0 {
                break;
            }
            let start = out.len();
            part.all(ray, out, stats);
            if self.op != CsgOp::Union {
                let mut keep = start;
                for r in start..out.len() {
                    let h = out[r];
                    let others = self.parts.iter().enumerate().filter(|&(j, _)| j != i);
                    let ok = match self.op {
                        CsgOp::Intersection | CsgOp::Clip => {
                            others.into_iter().all(|(_, p)| p.inside(h.point))
                        }
                        _ => !others.into_iter().any(|(_, p)| p.inside(h.point)),
                    };
                    if ok {
                        out[keep] = h;
                        keep += 1;
                    }
                }
                out.truncate(keep);
            }
        }
    }

    fn inside(&self, p: DVec3) -> bool {
        match self.op {
            CsgOp::Intersection | CsgOp::Clip => self.parts.iter().all(|c| c.inside(p)),
            CsgOp::Bound => self.parts[0].inside(p),
            _ => self.parts.iter().any(|c| c.inside(p)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{BoxShape, Sphere};

    fn leaf(shape: Shape, inverse: bool) -> Part {
        Part::Leaf(Leaf {
            shape,
            xform: None,
            material: 0,
            inside_material: None,
            slot_materials: Vec::new(),
            interior: 0,
            inverse,
            needs_uv: true,
        })
    }

    /// POV-Ray's `bounded_by`: a unit sphere bounded by a thin box across its middle is seen
    /// along rays through the box, all of it (its crossings outside the box too), and not at
    /// all along rays that miss the box.
    #[test]
    fn a_bound_passes_the_rays_through_it_and_only_those() {
        let sphere = leaf(Shape::Sphere(Sphere::new(DVec3::ZERO, 1.0)), false);
        let slab = leaf(
            Shape::Box(BoxShape::new(
                DVec3::new(-2.0, -0.1, -0.1),
                DVec3::new(2.0, 0.1, 0.1),
            )),
            false,
        );
        let bounded = Part::Csg(Csg {
            op: CsgOp::Bound,
            parts: vec![sphere, slab],
        });
        let mut scratch = Vec::new();
        let mut stats = Stats::default();
        // Through the slab's middle at 45 degrees: it meets the sphere far above the slab, at
        // y = 0.707.
        let through = Ray::new(
            DVec3::new(0.0, 2.0, -2.0),
            DVec3::new(0.0, -1.0, 1.0).normalize(),
        );
        let near = bounded.nearest(&through, f64::INFINITY, &mut scratch, &mut stats);
        assert!(
            near.is_some_and(|h| (h.point.y - 0.5f64.sqrt()).abs() < 1e-9),
            "{near:?}"
        );
        assert_eq!(ts(&bounded, &through).len(), 2);
        // Above the slab, parallel to it: it would meet the sphere, but not the bound.
        let above = Ray::new(DVec3::new(0.0, 0.5, -5.0), DVec3::Z);
        assert!(
            bounded
                .nearest(&above, f64::INFINITY, &mut scratch, &mut stats)
                .is_none()
        );
        assert!(ts(&bounded, &above).is_empty());
        // From inside the bound, it is in it.
        let inside = Ray::new(DVec3::new(1.5, 0.0, 0.0), -DVec3::X);
        assert!(
            bounded
                .nearest(&inside, f64::INFINITY, &mut scratch, &mut stats)
                .is_some()
        );
    }

    fn ts(part: &Part, ray: &Ray) -> Vec<f64> {
        let mut out = Vec::new();
        part.all(ray, &mut out, &mut Stats::default());
        let mut t: Vec<f64> = out.iter().map(|h| h.t).collect();
        t.sort_by(f64::total_cmp);
        t
    }

    fn spheres(op: CsgOp, second_inverse: bool) -> Part {
        Part::Csg(Csg {
            op,
            parts: vec![
                leaf(
                    Shape::Sphere(Sphere::new(DVec3::new(-0.5, 0.0, 0.0), 1.0)),
                    false,
                ),
                leaf(
                    Shape::Sphere(Sphere::new(DVec3::new(0.5, 0.0, 0.0), 1.0)),
                    second_inverse,
                ),
            ],
        })
    }

    #[test]
    fn union_keeps_every_surface_merge_drops_the_inner_ones() {
        let r = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        assert_eq!(ts(&spheres(CsgOp::Union, false), &r), [3.5, 4.5, 5.5, 6.5]);
        assert_eq!(ts(&spheres(CsgOp::Merge, false), &r), [3.5, 6.5]);
    }

    #[test]
    fn intersection_keeps_the_lens_difference_the_crescent() {
        let r = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        assert_eq!(ts(&spheres(CsgOp::Intersection, false), &r), [4.5, 5.5]);
        // A minus B: from A's left surface to B's left surface.
        let diff = spheres(CsgOp::Intersection, true);
        assert_eq!(ts(&diff, &r), [3.5, 4.5]);
        let mut out = Vec::new();
        diff.all(&r, &mut out, &mut Stats::default());
        // The cut surface (B's, inverted) faces out of the crescent: toward +x.
        let cut = out.iter().find(|h| (h.t - 4.5).abs() < 1e-12).unwrap();
        assert!((cut.normal - DVec3::X).length() < 1e-12);
    }

    #[test]
    fn inside_tests_follow_the_operation() {
        let p = DVec3::new(0.0, 0.0, 0.0);
        let q = DVec3::new(-1.2, 0.0, 0.0);
        assert!(spheres(CsgOp::Union, false).inside(q));
        assert!(spheres(CsgOp::Intersection, false).inside(p));
        assert!(!spheres(CsgOp::Intersection, false).inside(q));
        assert!(spheres(CsgOp::Intersection, true).inside(q));
        assert!(!spheres(CsgOp::Intersection, true).inside(p));
    }

    #[test]
    fn nested_differences() {
        // (box minus sphere) minus a smaller box through the middle.
        let outer = Part::Csg(Csg {
            op: CsgOp::Intersection,
            parts: vec![
                leaf(
                    Shape::Box(BoxShape::new(DVec3::splat(-1.0), DVec3::splat(1.0))),
                    false,
                ),
                leaf(Shape::Sphere(Sphere::new(DVec3::ZERO, 1.2)), true),
            ],
        });
        let nested = Part::Csg(Csg {
            op: CsgOp::Intersection,
            parts: vec![
                outer,
                leaf(
                    Shape::Box(BoxShape::new(
                        DVec3::new(-2.0, -0.1, -2.0),
                        DVec3::new(2.0, 0.1, 2.0),
                    )),
                    true,
                ),
            ],
        });
        // Along a corner diagonal the box's corners remain outside the sphere.
        let d = DVec3::ONE.normalize();
        let r = Ray::new(-d * 5.0, d);
        let t = ts(&nested, &r);
        assert_eq!(t.len(), 4, "{t:?}");
        assert!(!nested.inside(DVec3::ZERO));
        assert!(nested.inside(DVec3::splat(0.95)));
    }
}
