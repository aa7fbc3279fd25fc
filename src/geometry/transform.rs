//! Affine transforms with their inverses: POV-Ray's `translate`, `rotate`, `scale` and `matrix`.
//! Points go through the forward map, normals through the inverse transpose.

use glam::{DAffine3, DMat3, DVec3};

use crate::math::Ray;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// Object space to world space.
    pub fwd: DAffine3,
    /// World space to object space.
    pub inv: DAffine3,
}

impl Default for Transform {
    fn default() -> Self {
        Transform::IDENTITY
    }
}

impl Transform {
    pub const IDENTITY: Transform = Transform {
        fwd: DAffine3::IDENTITY,
        inv: DAffine3::IDENTITY,
    };

    /// A transform from its forward map; `None` if it cannot be inverted.
    pub fn from_affine(fwd: DAffine3) -> Option<Transform> {
        let det = fwd.matrix3.determinant();
        if !det.is_finite() || det.abs() < 1e-300 {
            return None;
        }
        Some(Transform {
            fwd,
            inv: fwd.inverse(),
        })
    }

    pub fn translate(v: DVec3) -> Transform {
        Transform {
            fwd: DAffine3::from_translation(v),
            inv: DAffine3::from_translation(-v),
        }
    }

    /// Scaling by `v`; every component must be non-zero (the evaluator replaces zeros).
    pub fn scale(v: DVec3) -> Transform {
        Transform {
            fwd: DAffine3::from_scale(v),
            inv: DAffine3::from_scale(v.recip()),
        }
    }

    /// POV-Ray's `rotate <a, b, c>`: degrees about x, then y, then z.
    pub fn rotate(deg: DVec3) -> Transform {
        let r = DVec3::new(deg.x.to_radians(), deg.y.to_radians(), deg.z.to_radians());
        let m =
            DMat3::from_rotation_z(r.z) * DMat3::from_rotation_y(r.y) * DMat3::from_rotation_x(r.x);
        Transform {
            fwd: DAffine3::from_mat3(m),
            inv: DAffine3::from_mat3(m.transpose()),
        }
    }

    /// A rotation of `deg` degrees about the unit axis `axis` (POV-Ray's `vaxis_rotate`).
    pub fn axis_rotate(axis: DVec3, deg: f64) -> Transform {
        let m = DMat3::from_axis_angle(axis, deg.to_radians());
        Transform {
            fwd: DAffine3::from_mat3(m),
            inv: DAffine3::from_mat3(m.transpose()),
        }
    }

    /// POV-Ray's `matrix <m00, m01, m02, m10, ..., m32>`: rows of a row-vector matrix, the last
    /// row the translation.
    pub fn matrix(m: [f64; 12]) -> Option<Transform> {
        let fwd = DAffine3 {
            matrix3: DMat3::from_cols(
                DVec3::new(m[0], m[1], m[2]),
                DVec3::new(m[3], m[4], m[5]),
                DVec3::new(m[6], m[7], m[8]),
            ),
            translation: DVec3::new(m[9], m[10], m[11]),
        };
        Transform::from_affine(fwd)
    }

    /// `self` first, then `then`.
    pub fn then(&self, then: &Transform) -> Transform {
        Transform {
            fwd: then.fwd * self.fwd,
            inv: self.inv * then.inv,
        }
    }

    pub fn inverse(&self) -> Transform {
        Transform {
            fwd: self.inv,
            inv: self.fwd,
        }
    }

    pub fn is_identity(&self) -> bool {
        self.fwd == DAffine3::IDENTITY
    }

    pub fn point(&self, p: DVec3) -> DVec3 {
        self.fwd.transform_point3(p)
    }

    pub fn vector(&self, v: DVec3) -> DVec3 {
        self.fwd.transform_vector3(v)
    }

    /// An object-space normal to world space (not normalised).
    pub fn normal(&self, n: DVec3) -> DVec3 {
        self.inv.matrix3.transpose() * n
    }

    pub fn inv_point(&self, p: DVec3) -> DVec3 {
        self.inv.transform_point3(p)
    }

    pub fn inv_vector(&self, v: DVec3) -> DVec3 {
        self.inv.transform_vector3(v)
    }

    /// A world-space ray in object space. The direction keeps its scale so `t` is unchanged.
    pub fn inv_ray(&self, r: &Ray) -> Ray {
        Ray::new(self.inv_point(r.origin), self.inv_vector(r.dir))
    }

    /// The world box of an object-space box: the box of its eight transformed corners, widened
    /// by the rounding of the transform.
    pub fn bounds(&self, b: &crate::math::Aabb) -> crate::math::Aabb {
        use crate::math::Aabb;
        if self.is_identity() {
            return *b;
        }
        if !b.is_finite() {
            return self.unbounded_bounds(b);
        }
        let mut out = Aabb::EMPTY;
        for i in 0..8 {
            let p = DVec3::new(
                if i & 1 == 0 { b.min.x } else { b.max.x },
                if i & 2 == 0 { b.min.y } else { b.max.y },
                if i & 4 == 0 { b.min.z } else { b.max.z },
            );
            let q = self.point(p);
            out = out.union(Aabb::new(q, q));
        }
        let pad = out.min.abs().max(out.max.abs()).max_element() * 1e-12;
        Aabb::new(out.min - DVec3::splat(pad), out.max + DVec3::splat(pad))
    }

    /// The bounds of a box infinite along some axis: axis by axis where the transform moves and
    /// scales each axis on its own (an infinite cylinder translated keeps its finite sides),
    /// everything otherwise.
    fn unbounded_bounds(&self, b: &crate::math::Aabb) -> crate::math::Aabb {
        use crate::math::Aabb;
        let m = self.fwd.matrix3;
        let diagonal = m.x_axis.y == 0.0
            && m.x_axis.z == 0.0
            && m.y_axis.x == 0.0
            && m.y_axis.z == 0.0
            && m.z_axis.x == 0.0
            && m.z_axis.y == 0.0;
        if !diagonal || b.is_empty() {
            return Aabb::new(DVec3::NEG_INFINITY, DVec3::INFINITY);
        }
        let s = DVec3::new(m.x_axis.x, m.y_axis.y, m.z_axis.z);
        let t = self.fwd.translation;
        // Each end scaled and moved: infinite ends stay infinite (a finite scale is not 0).
        let end = |v: DVec3| v * s + t;
        let (p, q) = (end(b.min), end(b.max));
        Aabb::new(p.min(q), p.max(q))
    }

    /// True when the linear part is a rotation times a uniform scale (angles are preserved).
    pub fn is_similarity(&self) -> bool {
        let m = self.fwd.matrix3;
        let (a, b, c) = (m.x_axis, m.y_axis, m.z_axis);
        let s = a.length_squared();
        let tol = 1e-12 * s;
        (b.length_squared() - s).abs() <= tol
            && (c.length_squared() - s).abs() <= tol
            && a.dot(b).abs() <= tol
            && b.dot(c).abs() <= tol
            && a.dot(c).abs() <= tol
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_box_infinite_along_one_axis_keeps_its_finite_sides_when_moved_or_scaled() {
        use crate::math::Aabb;
        let tube = Aabb::new(
            DVec3::new(-1.0, f64::NEG_INFINITY, -1.0),
            DVec3::new(1.0, f64::INFINITY, 1.0),
        );
        let t = Transform::translate(DVec3::new(3.0, 1.0, 0.0))
            .then(&Transform::scale(DVec3::new(2.0, 1.0, -1.0)));
        let b = t.bounds(&tube);
        assert_eq!((b.min.x, b.max.x), (4.0, 8.0));
        assert_eq!((b.min.z, b.max.z), (-1.0, 1.0));
        assert!(b.min.y == f64::NEG_INFINITY && b.max.y == f64::INFINITY);
        // Turned, it reaches everywhere.
        let r = Transform::rotate(DVec3::new(0.0, 0.0, 30.0)).bounds(&tube);
        assert!(r.min.x == f64::NEG_INFINITY);
    }

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn rotate_turns_x_then_y_then_z() {
        // 90 about x sends y to z; then 90 about y sends z to x.
        let t = Transform::rotate(DVec3::new(90.0, 90.0, 0.0));
        assert!(close(t.point(DVec3::Y), DVec3::X));
    }

    #[test]
    fn rotate_about_y_follows_the_left_hand_rule_of_pov_ray() {
        // POV-Ray: rotate 90*y takes +x to -z (thumb up, fingers curl from x to -z).
        let t = Transform::rotate(DVec3::new(0.0, 90.0, 0.0));
        assert!(close(t.point(DVec3::X), -DVec3::Z));
    }

    #[test]
    fn composition_applies_in_written_order() {
        let t = Transform::scale(DVec3::splat(2.0)).then(&Transform::translate(DVec3::X));
        assert!(close(t.point(DVec3::X), DVec3::new(3.0, 0.0, 0.0)));
        assert!(close(t.inv_point(DVec3::new(3.0, 0.0, 0.0)), DVec3::X));
    }

    #[test]
    fn normals_stay_perpendicular_under_non_uniform_scale() {
        let t = Transform::scale(DVec3::new(4.0, 1.0, 1.0));
        // The plane x + y = 0 has normal (1,1,0); tangent (1,-1,0) maps to (4,-1,0).
        let n = t.normal(DVec3::new(1.0, 1.0, 0.0));
        let tangent = t.vector(DVec3::new(1.0, -1.0, 0.0));
        assert!(n.dot(tangent).abs() < 1e-12);
    }

    #[test]
    fn matrix_rows_are_images_of_the_axes() {
        let t = Transform::matrix([0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 5.0, 0.0, 0.0])
            .unwrap();
        assert!(close(t.point(DVec3::X), DVec3::new(5.0, 1.0, 0.0)));
        assert!(close(t.point(DVec3::Y), DVec3::new(4.0, 0.0, 0.0)));
    }

    #[test]
    fn a_negative_scale_mirrors_and_keeps_normals_outward() {
        let t = Transform::scale(DVec3::new(-1.0, 1.0, 1.0));
        assert!(close(t.point(DVec3::X), -DVec3::X));
        // The outward normal at +x of a unit sphere lands at -x, pointing out (-x).
        let n = t.normal(DVec3::X).normalize();
        assert!(close(n, -DVec3::X));
    }

    #[test]
    fn a_declared_transform_and_its_inverse_cancel() {
        let t =
            Transform::rotate(DVec3::new(10.0, 20.0, 30.0)).then(&Transform::translate(DVec3::ONE));
        let id = t.then(&t.inverse());
        assert!(close(
            id.point(DVec3::new(1.0, 2.0, 3.0)),
            DVec3::new(1.0, 2.0, 3.0)
        ));
    }
}
