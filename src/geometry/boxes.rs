//! The box: `box { corner, corner }`, axis-aligned in its own space.

use glam::{DVec2, DVec3};

use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxShape {
    pub min: DVec3,
    pub max: DVec3,
}

impl BoxShape {
    /// POV-Ray sorts the corners per axis.
    pub fn new(a: DVec3, b: DVec3) -> BoxShape {
        BoxShape {
            min: a.min(b),
            max: a.max(b),
        }
    }

    /// Entry and exit of the ray's line through the box: (t, axis) each.
    fn slabs(&self, ray: &Ray) -> Option<((f64, usize), (f64, usize))> {
        let mut near = (f64::NEG_INFINITY, 0);
        let mut far = (f64::INFINITY, 0);
        for a in 0..3 {
            let (o, d) = (ray.origin[a], ray.dir[a]);
            if d == 0.0 {
                if o < self.min[a] || o > self.max[a] {
                    return None;
                }
                continue;
            }
            let mut t0 = (self.min[a] - o) / d;
            let mut t1 = (self.max[a] - o) / d;
            if t0 > t1 {
                std::mem::swap(&mut t0, &mut t1);
            }
            if t0 > near.0 {
                near = (t0, a);
            }
            if t1 < far.0 {
                far = (t1, a);
            }
        }
        (near.0 <= far.0 && near.0.is_finite() && far.0.is_finite()).then_some((near, far))
    }

    fn hit(&self, ray: &Ray, t: f64, axis: usize, entering: bool) -> LocalHit {
        let mut point = ray.at(t);
        let d = ray.dir[axis];
        // Entering through the face the ray points into; leaving through the one it points to.
        let face_max = (d > 0.0) != entering;
        point[axis] = if face_max {
            self.max[axis]
        } else {
            self.min[axis]
        };
        let mut normal = DVec3::ZERO;
        normal[axis] = if face_max { 1.0 } else { -1.0 };
        LocalHit::new(t, point, normal, DVec2::ZERO, axis as u32)
    }

    /// POV-Ray's uv on a box: the faces unfolded into a cross over the unit square, u in
    /// quarters and v in thirds: -x, +z, +x, -z across the middle band, +y above +z, -y below.
    pub fn uv(&self, p: DVec3, axis: usize, face_max: bool) -> DVec2 {
        let e = (self.max - self.min).max(DVec3::splat(f64::MIN_POSITIVE));
        let s = ((p - self.min) / e).clamp(DVec3::ZERO, DVec3::ONE);
        let (u, v) = match (axis, face_max) {
            (0, false) => (s.z / 4.0, (1.0 + s.y) / 3.0),
            (0, true) => ((3.0 - s.z) / 4.0, (1.0 + s.y) / 3.0),
            (2, true) => ((1.0 + s.x) / 4.0, (1.0 + s.y) / 3.0),
            (2, false) => ((4.0 - s.x) / 4.0, (1.0 + s.y) / 3.0),
            (1, true) => ((1.0 + s.x) / 4.0, (3.0 - s.z) / 3.0),
            _ => ((1.0 + s.x) / 4.0, s.z / 3.0),
        };
        DVec2::new(u, v)
    }
}

impl Primitive for BoxShape {
    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::default();
        if let Some(((t0, a0), (t1, a1))) = self.slabs(ray) {
            out.push(self.hit(ray, t0, a0, true));
            out.push(self.hit(ray, t1, a1, false));
        }
        out
    }

    /// The faces count as inside (POV-Ray's rule), to within 1e-9 of the box's size so that a
    /// face shared with another box (three rotated boxes cut to one prism) survives the rounding
    /// of the transforms.
    fn inside(&self, p: DVec3) -> bool {
        let tol = 1e-9
            * (self.max - self.min)
                .max_element()
                .max(self.max.abs().max(self.min.abs()).max_element());
        p.cmpge(self.min - tol).all() && p.cmple(self.max + tol).all()
    }

    fn bounds(&self) -> Aabb {
        Aabb::new(self.min, self.max)
    }

    fn surface_uv(&self, h: &LocalHit) -> Option<DVec2> {
        let axis = (h.part as usize).min(2);
        Some(self.uv(h.point, axis, h.normal[axis] > 0.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit() -> BoxShape {
        BoxShape::new(DVec3::splat(1.0), DVec3::splat(-1.0))
    }

    #[test]
    fn corners_are_sorted() {
        let b = BoxShape::new(DVec3::new(1.0, -2.0, 3.0), DVec3::new(-1.0, 2.0, -3.0));
        assert_eq!(b.min, DVec3::new(-1.0, -2.0, -3.0));
    }

    #[test]
    fn hit_from_outside_along_an_axis() {
        let c = unit().crossings(&Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z));
        assert_eq!(c.len(), 2);
        assert_eq!(c.get(0).t, 4.0);
        assert_eq!(c.get(0).normal, -DVec3::Z);
        assert_eq!(c.get(1).t, 6.0);
        assert_eq!(c.get(1).normal, DVec3::Z);
    }

    #[test]
    fn ray_from_inside_leaves_through_a_face() {
        let c = unit().crossings(&Ray::new(DVec3::ZERO, DVec3::X));
        assert_eq!(c.get(1).t, 1.0);
        assert_eq!(c.get(1).normal, DVec3::X);
    }

    #[test]
    fn grazing_along_a_face_and_missing_outside() {
        // In the plane of the top face: the slab test keeps it (t from -1 to 1 in x).
        let r = Ray::new(DVec3::new(-5.0, 1.0, 0.0), DVec3::X);
        assert_eq!(unit().crossings(&r).len(), 2);
        let r = Ray::new(DVec3::new(-5.0, 1.0 + 1e-9, 0.0), DVec3::X);
        assert_eq!(unit().crossings(&r).len(), 0);
    }

    #[test]
    fn inside_includes_the_surface_and_its_rounding() {
        assert!(unit().inside(DVec3::new(1.0, 0.0, 0.0)));
        assert!(unit().inside(DVec3::new(1.0 + 1e-12, 0.0, 0.0)));
        assert!(!unit().inside(DVec3::new(1.0 + 1e-6, 0.0, 0.0)));
    }

    #[test]
    fn uv_unfolds_the_faces_into_a_cross() {
        let b = BoxShape::new(DVec3::new(-1.0, -1.0, -1.0), DVec3::new(1.0, 1.0, 3.0));
        // The centre of each face, seen from outside along its normal.
        let uv = |n: DVec3| {
            let c = DVec3::new(0.0, 0.0, 1.0);
            let o = c + n * 10.0;
            let h = b
                .crossings(&Ray::new(o, -n))
                .nearest(0.0, f64::INFINITY)
                .unwrap();
            let axis = h.part as usize;
            b.uv(h.point, axis, h.normal[axis] > 0.0)
        };
        let close = |a: DVec2, b: DVec2| (a - b).length() < 1e-12;
        // Middle band, v in 1/3..2/3: -x, +z, +x, -z across u.
        assert!(close(uv(-DVec3::X), DVec2::new(0.125, 0.5)));
        assert!(close(uv(DVec3::Z), DVec2::new(0.375, 0.5)));
        assert!(close(uv(DVec3::X), DVec2::new(0.625, 0.5)));
        assert!(close(uv(-DVec3::Z), DVec2::new(0.875, 0.5)));
        // +y above +z, -y below it.
        assert!(close(uv(DVec3::Y), DVec2::new(0.375, 2.5 / 3.0)));
        assert!(close(uv(-DVec3::Y), DVec2::new(0.375, 0.5 / 3.0)));
    }
}
