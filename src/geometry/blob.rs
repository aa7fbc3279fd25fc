//! The blob: a surface where a sum of fields reaches a threshold, `blob { threshold T
//! sphere { <c>, r, strength S } cylinder { <a>, <b>, r, S } ... }`.
//!
//! Each component's field is POV-Ray's `S (1 - (d / r)²)²` within its radius `r` of its centre
//! (a sphere) or of its axis segment (a cylinder, whose ends are half spheres), zero outside.
//! Along a ray the squared distance `d²` is a quadratic in `t`, so each component adds a
//! quartic on each stretch of the ray inside it; between the places where components begin and
//! end the sum is one quartic, and the surface's crossings are its roots there. Components
//! that are turned or stretched are met in their own space, where `d²` is still a quadratic.

use glam::{DVec2, DVec3};

use super::poly::each_root_in;
use super::transform::Transform;
use super::{Crossings, LocalHit, Primitive};
use crate::accel::bvh::{Bvh, Visit};
use crate::math::{Aabb, Ray};

#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    Sphere {
        centre: DVec3,
    },
    /// From `a` along the unit `axis` for `length`.
    Cylinder {
        a: DVec3,
        axis: DVec3,
        length: f64,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    pub kind: Kind,
    pub radius: f64,
    pub strength: f64,
    /// From the component's space to the blob's, when it has been moved on its own.
    pub transform: Option<Transform>,
}

impl Component {
    pub fn sphere(centre: DVec3, radius: f64, strength: f64) -> Component {
        Component {
            kind: Kind::Sphere { centre },
            radius,
            strength,
            transform: None,
        }
    }

    /// `None` when the ends coincide.
    pub fn cylinder(a: DVec3, b: DVec3, radius: f64, strength: f64) -> Option<Component> {
        let length = (b - a).length();
        let axis = (b - a).try_normalize()?;
        Some(Component {
            kind: Kind::Cylinder { a, axis, length },
            radius,
            strength,
            transform: None,
        })
    }

    /// Moves the component (after any transform it has).
    pub fn transform(&mut self, t: &Transform) {
        self.transform = Some(match &self.transform {
            Some(old) => old.then(t),
            None => *t,
        });
    }

    fn bounds(&self) -> Aabb {
        let r = DVec3::splat(self.radius.abs());
        let local = match &self.kind {
            Kind::Sphere { centre } => Aabb::new(*centre - r, *centre + r),
            Kind::Cylinder { a, axis, length } => {
                let b = *a + *axis * *length;
                Aabb::new(a.min(b) - r, a.max(b) + r)
            }
        };
        match &self.transform {
            Some(t) => t.bounds(&local),
            None => local,
        }
    }

    fn local(&self, p: DVec3) -> DVec3 {
        match &self.transform {
            Some(t) => t.inv_point(p),
            None => p,
        }
    }

    /// The squared distance of `p` (in the component's space) from its centre or axis.
    fn distance2(&self, p: DVec3) -> (f64, DVec3) {
        match &self.kind {
            Kind::Sphere { centre } => {
                let w = p - *centre;
                (w.length_squared(), w)
            }
            Kind::Cylinder { a, axis, length } => {
                let w = p - *a;
                let h = w.dot(*axis).clamp(0.0, *length);
                let off = w - *axis * h;
                (off.length_squared(), off)
            }
        }
    }

    /// The field at `p` (in the blob's space), and its gradient.
    fn field(&self, p: DVec3) -> (f64, DVec3) {
        let (q, off) = self.distance2(self.local(p));
        let r2 = self.radius * self.radius;
        if q >= r2 {
            return (0.0, DVec3::ZERO);
        }
        let u = 1.0 - q / r2;
        // d/dp of S u² = S 2u (-1/r²) 2 off.
        let g = off * (-4.0 * self.strength * u / r2);
        let g = match &self.transform {
            Some(t) => t.normal(g),
            None => g,
        };
        (self.strength * u * u, g)
    }

    /// Calls `f` with each stretch `(t0, t1)` of the ray inside the component and the field's
    /// quartic along it (ascending coefficients).
    fn stretches(&self, ray: &Ray, f: &mut impl FnMut(f64, f64, [f64; 5])) {
        let (o, d) = match &self.transform {
            Some(t) => (t.inv_point(ray.origin), t.inv_vector(ray.dir)),
            None => (ray.origin, ray.dir),
        };
        let r2 = self.radius * self.radius;
        let s = self.strength;
        // S (1 - q / r²)² for q = c + b t + a t².
        let quartic = |a: f64, b: f64, c: f64| -> [f64; 5] {
            let (a, b, c) = (a / r2, b / r2, c / r2);
            let u = [1.0 - c, -b, -a];
            [
                s * u[0] * u[0],
                s * 2.0 * u[0] * u[1],
                s * (u[1] * u[1] + 2.0 * u[0] * u[2]),
                s * 2.0 * u[1] * u[2],
                s * u[2] * u[2],
            ]
        };
        // The stretch where a ball of the radius about `c` holds the ray, within (lo, hi).
        let ball = |c: DVec3, lo: f64, hi: f64, f: &mut dyn FnMut(f64, f64, [f64; 5])| {
            let w = o - c;
            let (a, b, cc) = (d.dot(d), 2.0 * w.dot(d), w.length_squared());
            if let Some((t0, t1)) = crate::math::solve_quadratic(a, b, cc - r2) {
                let (t0, t1) = (t0.max(lo), t1.min(hi));
                if t0 < t1 {
                    f(t0, t1, quartic(a, b, cc));
                }
            }
        };
        match &self.kind {
            Kind::Sphere { centre } => {
                ball(*centre, f64::NEG_INFINITY, f64::INFINITY, &mut |a, b, q| {
                    f(a, b, q)
                });
            }
            Kind::Cylinder { a, axis, length } => {
                // Where the ray's foot on the axis is before, along and after the segment.
                let w = o - *a;
                let (h0, hd) = (w.dot(*axis), d.dot(*axis));
                let (before, after) = if hd != 0.0 {
                    let (ta, tb) = (-h0 / hd, (length - h0) / hd);
                    if hd > 0.0 { (ta, tb) } else { (tb, ta) }
                } else if h0 < 0.0 {
                    (f64::INFINITY, f64::INFINITY)
                } else if h0 > *length {
                    (f64::NEG_INFINITY, f64::NEG_INFINITY)
                } else {
                    (f64::NEG_INFINITY, f64::INFINITY)
                };
                // Before `before` the foot is past one end, after `after` past the other.
                let (first, last) = if hd >= 0.0 {
                    (*a, *a + *axis * *length)
                } else {
                    (*a + *axis * *length, *a)
                };
                ball(first, f64::NEG_INFINITY, before, &mut |a, b, q| f(a, b, q));
                ball(last, after, f64::INFINITY, &mut |a, b, q| f(a, b, q));
                // Along the segment: the distance from the axis line.
                let wp = w - *axis * h0;
                let dp = d - *axis * hd;
                let (qa, qb, qc) = (dp.dot(dp), 2.0 * wp.dot(dp), wp.length_squared());
                let inside = if qa > 0.0 {
                    crate::math::solve_quadratic(qa, qb, qc - r2)
                } else if qc < r2 {
                    Some((f64::NEG_INFINITY, f64::INFINITY))
                } else {
                    None
                };
                if let Some((t0, t1)) = inside {
                    let (t0, t1) = (t0.max(before), t1.min(after));
                    if t0 < t1 {
                        f(t0, t1, quartic(qa, qb, qc));
                    }
                }
            }
        }
    }
}

#[derive(Clone, Debug)]
pub struct Blob {
    components: Vec<Component>,
    threshold: f64,
    bvh: Bvh,
    aabb: Aabb,
}

impl PartialEq for Blob {
    fn eq(&self, o: &Self) -> bool {
        self.components == o.components && self.threshold == o.threshold
    }
}

/// Where a component's stretch begins (`enter`) or ends, along a ray.
#[derive(Clone, Copy)]
struct Event {
    t: f64,
    enter: bool,
    stretch: usize,
}

impl Blob {
    /// `None` without components.
    pub fn new(components: Vec<Component>, threshold: f64) -> Option<Blob> {
        if components.is_empty() {
            return None;
        }
        let bounds: Vec<Aabb> = components.iter().map(Component::bounds).collect();
        let bvh = Bvh::build(&bounds);
        let aabb = bounds.iter().fold(Aabb::EMPTY, |a, b| a.union(*b));
        Some(Blob {
            components,
            threshold,
            bvh,
            aabb,
        })
    }

    pub fn threshold(&self) -> f64 {
        self.threshold
    }

    /// The sum of the fields at `p`, and its gradient.
    pub fn field(&self, p: DVec3) -> (f64, DVec3) {
        let mut sum = (0.0, DVec3::ZERO);
        self.bvh.traverse(p, DVec3::X, 0.0, 0.0, |i, _| {
            let (v, g) = self.components[i as usize].field(p);
            sum = (sum.0 + v, sum.1 + g);
            Visit::Continue
        });
        sum
    }

    /// Calls `f` on the surface's crossings with `tmin < t < tmax`, in ascending order, until
    /// it returns false.
    fn crossings_in(&self, ray: &Ray, tmin: f64, tmax: f64, f: &mut dyn FnMut(LocalHit) -> bool) {
        // The quartics are written in the distance from the middle of the ray's stretch in the
        // bounds, so that their roots keep their digits however far away the ray starts.
        let Some((ta, tb)) = self.aabb.ray_range(ray.origin, ray.dir.recip(), tmin, tmax) else {
            return;
        };
        let mid = 0.5 * (ta + tb);
        // A ray that starts on the surface (shadows, reflections) finds the surface again at
        // its start, within the quartic's rounding: crossings this near the start are dropped.
        let start = 1e-7 * self.aabb.extent().max_element();
        let near = Ray::new(ray.at(mid), ray.dir);
        let (tmin, tmax) = (tmin - mid, tmax - mid);
        let mut stretches: Vec<(f64, f64, [f64; 5], usize)> = Vec::new();
        self.bvh
            .traverse(near.origin, near.dir, tmin, tmax, |i, _| {
                self.components[i as usize].stretches(&near, &mut |t0, t1, q| {
                    if t1 > tmin && t0 < tmax {
                        stretches.push((t0.max(tmin), t1.min(tmax), q, i as usize));
                    }
                });
                Visit::Continue
            });
        if stretches.is_empty() {
            return;
        }
        let mut events: Vec<Event> = Vec::with_capacity(2 * stretches.len());
        for (k, s) in stretches.iter().enumerate() {
            events.push(Event {
                t: s.0,
                enter: true,
                stretch: k,
            });
            events.push(Event {
                t: s.1,
                enter: false,
                stretch: k,
            });
        }
        events.sort_by(|a, b| a.t.total_cmp(&b.t));
        let mut active: Vec<usize> = Vec::new();
        for w in 0..events.len() {
            let e = events[w];
            if e.enter {
                active.push(e.stretch);
            } else if let Some(i) = active.iter().position(|&k| k == e.stretch) {
                active.swap_remove(i);
            }
            let Some(next) = events.get(w + 1) else { break };
            let (t0, t1) = (e.t, next.t);
            if t1 <= t0 || active.is_empty() {
                continue;
            }
            let mut sum = [-self.threshold, 0.0, 0.0, 0.0, 0.0];
            for &k in &active {
                for (s, q) in sum.iter_mut().zip(stretches[k].2) {
                    *s += q;
                }
            }
            // Roots at a stretch's start belong to the stretch before (counted once).
            let mut go = true;
            each_root_in(&sum, t0, t1, |t| {
                if !go || t <= t0 && w > 0 {
                    return;
                }
                if (t + mid).abs() <= start {
                    return;
                }
                if let Some(mut h) = self.hit(&near, t, &active, &stretches) {
                    h.t += mid;
                    go = f(h);
                }
            });
            if !go {
                return;
            }
        }
    }

    fn hit(
        &self,
        ray: &Ray,
        t: f64,
        active: &[usize],
        stretches: &[(f64, f64, [f64; 5], usize)],
    ) -> Option<LocalHit> {
        let p = ray.at(t);
        let grad = active.iter().fold(DVec3::ZERO, |g, &k| {
            g + self.components[stretches[k].3].field(p).1
        });
        let normal = (-grad).try_normalize()?;
        Some(LocalHit::new(t, p, normal, DVec2::ZERO, 0))
    }
}

impl Primitive for Blob {
    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::default();
        self.crossings_in(ray, f64::NEG_INFINITY, f64::INFINITY, &mut |h| {
            out.push(h);
            out.len() < 4
        });
        out
    }

    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        let mut best = None;
        self.crossings_in(ray, tmin, tmax, &mut |h| {
            best = Some(h);
            false
        });
        best
    }

    fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        self.crossings_in(ray, f64::NEG_INFINITY, f64::INFINITY, &mut |h| {
            f(h);
            true
        });
    }

    /// Inside where the fields sum to more than the threshold.
    fn inside(&self, p: DVec3) -> bool {
        self.field(p).0 > self.threshold
    }

    fn bounds(&self) -> Aabb {
        self.aabb
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_sphere_is_a_sphere_where_its_field_meets_the_threshold() {
        // S (1 - d²)² = 0.25 at d² = 0.5.
        let b = Blob::new(vec![Component::sphere(DVec3::ZERO, 1.0, 1.0)], 0.25).unwrap();
        let r = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        let c = b.crossings(&r);
        assert_eq!(c.len(), 2);
        let want = 0.5f64.sqrt();
        assert!((c.get(0).t - (5.0 - want)).abs() < 1e-12);
        assert!((c.get(1).t - (5.0 + want)).abs() < 1e-12, "{}", c.get(1).t);
        assert!((c.get(0).normal - -DVec3::X).length() < 1e-12);
        assert!(b.inside(DVec3::ZERO) && !b.inside(DVec3::new(0.8, 0.0, 0.0)));
    }

    #[test]
    fn two_spheres_merge_and_a_negative_one_cuts() {
        let two = vec![
            Component::sphere(DVec3::new(-0.6, 0.0, 0.0), 1.0, 1.0),
            Component::sphere(DVec3::new(0.6, 0.0, 0.0), 1.0, 1.0),
        ];
        let b = Blob::new(two.clone(), 0.5).unwrap();
        // Between them each gives (1 - 0.36)² = 0.4096: together above the threshold.
        assert!(b.inside(DVec3::ZERO));
        let r = Ray::new(DVec3::new(0.0, -5.0, 0.0), DVec3::Y);
        assert!(b.intersect(&r, 0.0, 1e9).is_some());
        let mut cut = two;
        cut.push(Component::sphere(DVec3::ZERO, 0.5, -4.0));
        let c = Blob::new(cut, 0.5).unwrap();
        assert!(!c.inside(DVec3::ZERO));
    }

    #[test]
    fn a_cylinder_has_round_ends() {
        let c = Component::cylinder(DVec3::ZERO, DVec3::new(2.0, 0.0, 0.0), 1.0, 1.0).unwrap();
        let b = Blob::new(vec![c], 0.25).unwrap();
        let want = 0.5f64.sqrt();
        // Across the middle, and along the axis past the end.
        let across = b.intersect(&Ray::new(DVec3::new(1.0, 5.0, 0.0), -DVec3::Y), 0.0, 1e9);
        assert!((across.unwrap().t - (5.0 - want)).abs() < 1e-12);
        let along = b.intersect(&Ray::new(DVec3::new(9.0, 0.0, 0.0), -DVec3::X), 0.0, 1e9);
        assert!((along.unwrap().t - (7.0 - want)).abs() < 1e-12);
    }

    #[test]
    fn a_stretched_component_is_an_ellipsoid() {
        let mut c = Component::sphere(DVec3::ZERO, 1.0, 1.0);
        c.transform(&Transform::scale(DVec3::new(3.0, 1.0, 1.0)));
        let b = Blob::new(vec![c], 0.25).unwrap();
        let h = b.intersect(&Ray::new(DVec3::new(-9.0, 0.0, 0.0), DVec3::X), 0.0, 1e9);
        assert!((h.unwrap().t - (9.0 - 3.0 * 0.5f64.sqrt())).abs() < 1e-9);
        assert!(b.bounds().max.x >= 3.0 - 1e-12);
    }
}
