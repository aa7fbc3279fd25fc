//! Rays, bounding boxes, robust spawned-ray offsets and numerically stable root solvers. glam's
//! `DVec3` is used directly: all geometry is in f64, so scenes at 1e-4 and 1e5 keep their digits.

use glam::DVec3;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    pub origin: DVec3,
    /// Unit length for rays the tracer spawns; object-space rays may be scaled.
    pub dir: DVec3,
}

impl Ray {
    pub fn new(origin: DVec3, dir: DVec3) -> Ray {
        Ray { origin, dir }
    }

    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + self.dir * t
    }
}

/// Relative size of the offset that lifts a spawned ray off the surface it leaves. f64 hit points
/// carry errors near 1e-15 of their magnitude; 1e-9 clears them by six orders while staying far
/// below anything visible (a micrometre at a kilometre).
pub const OFFSET_SCALE: f64 = 1e-9;

/// The offset distance for a spawned ray at `p`: proportional to the magnitude of the point (and
/// of the ray that found it), never one fixed epsilon.
pub fn offset_distance(p: DVec3, from: DVec3) -> f64 {
    let m = p.abs().max_element().max(from.abs().max_element() * 1e-3);
    (m * OFFSET_SCALE).max(f64::MIN_POSITIVE * 1e20)
}

/// `p` moved off its surface to the side `toward` points to (relative to the normal `n`).
pub fn offset_point(p: DVec3, n: DVec3, toward: DVec3, from: DVec3) -> DVec3 {
    let d = offset_distance(p, from);
    if n.dot(toward) >= 0.0 {
        p + n * d
    } else {
        p - n * d
    }
}

/// Axis-aligned bounding box. An empty box has min > max.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: DVec3,
    pub max: DVec3,
}

impl Aabb {
    pub const EMPTY: Aabb = Aabb {
        min: DVec3::splat(f64::INFINITY),
        max: DVec3::splat(f64::NEG_INFINITY),
    };

    /// All of space: the bounds of a plane, or of any inverted object.
    pub const EVERYTHING: Aabb = Aabb {
        min: DVec3::splat(f64::NEG_INFINITY),
        max: DVec3::splat(f64::INFINITY),
    };

    pub fn new(min: DVec3, max: DVec3) -> Aabb {
        Aabb { min, max }
    }

    pub fn from_points(points: impl IntoIterator<Item = DVec3>) -> Aabb {
        points
            .into_iter()
            .fold(Aabb::EMPTY, |b, p| b.union(Aabb::new(p, p)))
    }

    pub fn union(self, o: Aabb) -> Aabb {
        Aabb::new(self.min.min(o.min), self.max.max(o.max))
    }

    pub fn is_empty(&self) -> bool {
        self.min.x > self.max.x || self.min.y > self.max.y || self.min.z > self.max.z
    }

    pub fn is_finite(&self) -> bool {
        self.min.is_finite() && self.max.is_finite()
    }

    pub fn centre(&self) -> DVec3 {
        (self.min + self.max) * 0.5
    }

    pub fn extent(&self) -> DVec3 {
        self.max - self.min
    }

    pub fn surface_area(&self) -> f64 {
        if self.is_empty() {
            return 0.0;
        }
        let e = self.extent();
        2.0 * (e.x * e.y + e.y * e.z + e.z * e.x)
    }

    pub fn intersect(self, o: Aabb) -> Aabb {
        Aabb::new(self.min.max(o.min), self.max.min(o.max))
    }

    /// The parametric range `[t0, t1]` of the ray inside the box, if any, within `[tmin, tmax]`.
    pub fn ray_range(
        &self,
        origin: DVec3,
        inv_dir: DVec3,
        tmin: f64,
        tmax: f64,
    ) -> Option<(f64, f64)> {
        let t_lo = (self.min - origin) * inv_dir;
        let t_hi = (self.max - origin) * inv_dir;
        // NaN (0 * inf on a slab's plane) must not widen the range: min/max of glam ignore NaN
        // operands the way we need because they compare with `<`.
        let t0 = t_lo.min(t_hi).max_element().max(tmin);
        let t1 = t_lo.max(t_hi).min_element().min(tmax);
        // Widen by the rounding of the slab tests so a ray grazing a face is kept.
        let t1 = t1 * (1.0 + 4.0 * f64::EPSILON);
        (t0 <= t1).then_some((t0, t1))
    }
}

/// Real roots of `a t^2 + b t + c = 0`, ascending, computed without catastrophic cancellation.
pub fn solve_quadratic(a: f64, b: f64, c: f64) -> Option<(f64, f64)> {
    if a == 0.0 {
        if b == 0.0 {
            return None;
        }
        let t = -c / b;
        return Some((t, t));
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    let (t0, t1) = if q == 0.0 { (0.0, 0.0) } else { (q / a, c / q) };
    Some(if t0 <= t1 { (t0, t1) } else { (t1, t0) })
}

/// A vector perpendicular to `n` (any one), unit length if `n` is.
pub fn any_perpendicular(n: DVec3) -> DVec3 {
    let a = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
    n.cross(a).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadratic_roots_keep_precision_when_b_dominates() {
        // Roots 1e-8 and 1e8: the naive formula loses the small one entirely.
        let (t0, t1) = solve_quadratic(1.0, -(1e8 + 1e-8), 1.0).unwrap();
        assert!((t0 - 1e-8).abs() / 1e-8 < 1e-12, "{t0}");
        assert!((t1 - 1e8).abs() / 1e8 < 1e-12, "{t1}");
    }

    #[test]
    fn quadratic_without_real_roots_is_none() {
        assert!(solve_quadratic(1.0, 0.0, 1.0).is_none());
    }

    #[test]
    fn offset_scales_with_magnitude() {
        let small = offset_distance(DVec3::splat(1e-4), DVec3::ZERO);
        let big = offset_distance(DVec3::splat(1e5), DVec3::ZERO);
        assert!((big / small - 1e9).abs() < 1.0);
    }

    #[test]
    fn ray_range_of_a_box() {
        let b = Aabb::new(DVec3::splat(-1.0), DVec3::splat(1.0));
        let (t0, t1) = b
            .ray_range(
                DVec3::new(0.0, 0.0, -5.0),
                DVec3::new(f64::INFINITY, f64::INFINITY, 1.0),
                0.0,
                f64::INFINITY,
            )
            .unwrap();
        assert!((t0 - 4.0).abs() < 1e-12 && (t1 - 6.0).abs() < 1e-9);
    }
}
