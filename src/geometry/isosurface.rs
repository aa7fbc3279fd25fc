//! The isosurface: `isosurface { function { F } [contained_by { box | sphere }] [threshold T]
//! [accuracy A] [max_gradient G] [evaluate P0, P1, P2] [open] [max_trace N | all_intersections] }`,
//! the surface `F(p) = T` inside its container, found as POV-Ray 3.7 finds it, so that the
//! images agree where the surface is found and where it is missed:
//!
//! - The material is where `F - T < 0`. Along a ray the container's stretch is halved again
//!   and again until a piece is shorter than the accuracy, **in world units**; a piece is
//!   dropped when its two end values are too far above zero for the function to reach zero
//!   between them at a slope of `max_gradient` (per unit of the object's own space). The hit is
//!   the far end of the first tiny piece whose value is below zero: never refined, so it lies up
//!   to one step past the true surface. A too-low `max_gradient` leaves holes, as in POV-Ray.
//! - After a hit the search goes on `5 A` further for the next change of sign, up to
//!   `max_trace` roots (`all_intersections` is 10).
//! - Unless `open`, the container's faces show where they cut the material: the entry face of a
//!   ray that comes in from outside, the exit face of a ray that starts inside.
//! - A ray starting within `4 G A` of the surface starts its search at `5 A` (self-shadowing).
//! - The normal is the forward difference of `F` with step `A`.
//!
//! Both of the last two take the accuracy, a world length, in the object's own units, so that a
//! scaled isosurface is the same surface at any scale. POV-Ray takes it as an object length
//! there, which is the same for an object not scaled; scaled by 1e5 with its accuracy, its
//! normals are differences over 50 units of a unit sphere (docs/porting.md).
//! - `evaluate` adapts the gradient along each ray and keeps the largest it needed.
//!
//! POV-Ray also skips a ray whose neighbour's search failed close by (a cache of the last miss
//! per thread): that makes its holes depend on the order rays are traced in. Prism does not keep
//! it, so where `max_gradient` is too low the holes differ (docs/porting.md).

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use glam::{DMat3, DVec2, DVec3};

use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};
use crate::scene::function::Function;

/// Directions closer than this to a box's face plane are taken as parallel to it.
const PARALLEL: f64 = 1e-10;
/// The box test's tolerance on depths.
const BOX_EPS: f64 = 1e-6;
/// The farthest a container's stretch reaches.
const FAR: f64 = 2e10;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Container {
    Box(Aabb),
    Sphere { centre: DVec3, radius: f64 },
}

/// `evaluate P0, P1, P2`: the least gradient, the factor it grows by, the factor it decays by.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluate {
    pub min: f64,
    pub grow: f64,
    pub decay: f64,
}

/// What rendering learns of the function's slope: the largest slope seen along rays, and (with
/// `evaluate`) the gradient the object has grown to. Shared by every copy of the object.
#[derive(Debug, Default)]
pub struct Gradients {
    seen: AtomicU64,
    grown: AtomicU64,
}

impl Gradients {
    fn raise(slot: &AtomicU64, v: f64) {
        let mut cur = slot.load(Ordering::Relaxed);
        while v > f64::from_bits(cur) {
            match slot.compare_exchange_weak(cur, v.to_bits(), Ordering::Relaxed, Ordering::Relaxed)
            {
                Ok(_) => return,
                Err(now) => cur = now,
            }
        }
    }

    /// The largest slope a ray's search met (0 before any).
    pub fn seen(&self) -> f64 {
        f64::from_bits(self.seen.load(Ordering::Relaxed))
    }

    fn grown(&self) -> f64 {
        f64::from_bits(self.grown.load(Ordering::Relaxed))
    }
}

#[derive(Clone, Debug)]
pub struct Isosurface {
    pub function: Arc<Function>,
    pub container: Container,
    pub threshold: f64,
    pub accuracy: f64,
    pub max_gradient: f64,
    pub evaluate: Option<Evaluate>,
    pub open: bool,
    pub max_trace: u32,
    /// The object's map to the world, without its translation: how long a unit of the object's
    /// space is in the world along each ray (the accuracy is a world length).
    pub to_world: DMat3,
    pub gradients: Arc<Gradients>,
}

impl PartialEq for Isosurface {
    fn eq(&self, o: &Isosurface) -> bool {
        Arc::ptr_eq(&self.function, &o.function)
            && self.container == o.container
            && self.threshold == o.threshold
            && self.accuracy == o.accuracy
            && self.max_gradient == o.max_gradient
            && self.evaluate == o.evaluate
            && self.open == o.open
            && self.max_trace == o.max_trace
            && self.to_world == o.to_world
    }
}

/// Which face of a box container a ray crosses: axis and sign.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Side {
    axis: usize,
    positive: bool,
}

/// The container's stretch of a ray, in world units, with the box faces it crosses.
struct Stretch {
    near: f64,
    far: f64,
    entry: Option<Side>,
    exit: Option<Side>,
}

/// What a search finds: a depth in world units, and whether it is a container face (a box's
/// side, or none for a sphere's) rather than the function's surface.
#[derive(Clone, Copy, Debug)]
struct Found {
    t: f64,
    face: Option<Option<Side>>,
}

/// One ray's search: its line in the object's space, in world units of depth.
struct Search<'a> {
    iso: &'a Isosurface,
    origin: DVec3,
    /// The object-space step per world unit along the ray.
    dir: DVec3,
    /// Object units per world unit along the ray.
    scale: f64,
    /// The gradient in force (it changes along the ray with `evaluate`).
    gradient: f64,
    /// The largest slope seen.
    seen: f64,
}

impl Search<'_> {
    /// `F - T` at depth `t`.
    fn value(&self, t: f64) -> f64 {
        let p = DVec3::new(
            self.origin.x + t * self.dir.x,
            self.origin.y + t * self.dir.y,
            self.origin.z + t * self.dir.z,
        );
        self.iso.function.at(p) - self.iso.threshold
    }

    /// The first depth in `a..b` where the value, signed by `sign`, is below zero (the far end
    /// of the piece, shorter than the accuracy, where it is first seen so). An open surface's
    /// search takes the sign of the value where it starts.
    fn root(&mut self, a: f64, b: f64, sign: &mut f64) -> Option<f64> {
        let mut ga = *sign * self.value(a);
        if self.iso.open && ga < 0.0 {
            *sign = -*sign;
            ga = -ga;
        }
        let gb = *sign * self.value(b);
        if let Some(e) = self.iso.evaluate
            && self.gradient > e.min
        {
            self.gradient *= e.decay;
        }
        let h = b - a;
        let span = self.gradient * self.scale * h;
        let per = 1.0 / (self.scale * h);
        self.halve(a, ga, b, gb, h, span, per, *sign)
    }

    /// One piece of the search: `a..b` of length `h`, with values `ga`, `gb`; `span` is how much
    /// the value can change across it, `per` the reciprocal of its object-space length.
    #[allow(clippy::too_many_arguments)]
    fn halve(
        &mut self,
        a: f64,
        ga: f64,
        b: f64,
        gb: f64,
        h: f64,
        mut span: f64,
        per: f64,
        sign: f64,
    ) -> Option<f64> {
        let slope = (gb - ga).abs() * per;
        self.seen = self.seen.max(slope);
        if let Some(e) = self.iso.evaluate
            && self.gradient < slope * e.grow
        {
            self.gradient = slope * e.grow * e.grow;
            span = self.gradient * self.scale * h;
        }
        if h < self.iso.accuracy {
            return (gb < 0.0).then_some(b);
        }
        if ga + gb - span >= 0.0 {
            return None;
        }
        let (h, span) = (h * 0.5, span * 0.5);
        let c = a + h;
        let gc = sign * self.value(c);
        self.halve(a, ga, c, gc, h, span, per * 2.0, sign)
            .or_else(|| self.halve(c, gc, b, gb, h, span, per * 2.0, sign))
    }
}

impl Isosurface {
    /// The container's stretch of the ray (origin and object-space step per world unit), in
    /// world units.
    fn stretch(&self, o: DVec3, v: DVec3) -> Option<Stretch> {
        match self.container {
            Container::Box(b) => box_stretch(&b, o, v),
            Container::Sphere { centre, radius } => {
                let len = v.length();
                let u = v / len;
                let oc = centre - o;
                let along = oc.dot(u);
                let d2 = oc.length_squared();
                let r2 = radius * radius;
                if d2 >= r2 && along < PARALLEL {
                    return None;
                }
                let h2 = r2 - d2 + along * along;
                if h2 <= PARALLEL {
                    return None;
                }
                let h = h2.sqrt();
                Some(Stretch {
                    near: (along - h) / len,
                    far: (along + h) / len,
                    entry: None,
                    exit: None,
                })
            }
        }
    }

    /// The gradient a ray's search starts with.
    fn gradient(&self) -> f64 {
        match self.evaluate {
            Some(_) => self.max_gradient.max(self.gradients.grown()),
            None => self.max_gradient,
        }
    }

    /// Every surface the ray meets, nearest first as found, up to `max_trace` roots and the
    /// container faces that show; `t` in world units.
    fn search(&self, ray: &Ray, found: &mut dyn FnMut(Found)) {
        let world = (self.to_world * ray.dir).length();
        let scale = 1.0 / world;
        let v = ray.dir * scale;
        let Some(s) = self.stretch(ray.origin, v) else {
            return;
        };
        let a = self.accuracy;
        let mut search = Search {
            iso: self,
            origin: ray.origin,
            dir: v,
            scale,
            gradient: self.gradient(),
            seen: 0.0,
        };
        let (mut near, mut far) = (s.near.max(0.0), s.far);
        let mut sign = 1.0;
        let mut roots = 0u32;
        // The container face the ray shows, found before the roots (at most one).
        let mut face: Option<Found> = None;
        if !self.open {
            if near > a {
                // From outside: the entry face shows where the material meets it.
                if search.value(near) < 0.0 {
                    face = Some(Found {
                        t: near,
                        face: Some(s.entry),
                    });
                    roots = 1;
                    sign = -1.0;
                }
            } else {
                let g = search.gradient * scale;
                if search.value(near) < 4.0 * g * a {
                    near = 5.0 * a;
                    if search.value(near) < 0.0 {
                        sign = -1.0;
                    }
                }
                // From inside: the exit face, which does not count among the roots.
                if search.value(far) < 0.0 {
                    face = Some(Found {
                        t: far,
                        face: Some(s.exit),
                    });
                }
            }
        }
        far = far.min(FAR);
        near = near.min(far);
        if far - near < a {
            self.gradients_after(&search);
            return;
        }
        if let Some(f) = face {
            found(f);
        }
        let g = search.gradient * scale;
        if near < a && sign > 0.0 && search.value(near).abs() < 4.0 * g * a {
            near = 5.0 * a;
            if search.value(near) < 0.0 {
                sign = -1.0;
            }
        }
        while roots < self.max_trace {
            let Some(t) = search.root(near, far, &mut sign) else {
                break;
            };
            found(Found { t, face: None });
            near = t + 5.0 * a;
            if far - near < a {
                break;
            }
            sign = -sign;
            roots += 1;
        }
        self.gradients_after(&search);
    }

    fn gradients_after(&self, s: &Search) {
        if s.seen > self.gradients.seen() {
            Gradients::raise(&self.gradients.seen, s.seen);
        }
        if self.evaluate.is_some() && s.gradient > self.gradients.grown() {
            Gradients::raise(&self.gradients.grown, s.gradient);
        }
    }

    /// The hit at world depth `f.t` of the object-space ray `ray` (unit direction).
    fn hit(&self, ray: &Ray, f: Found) -> LocalHit {
        let world = (self.to_world * ray.dir).length();
        let t = f.t / world;
        let p = ray.at(t);
        let n = match (f.face, self.container) {
            (Some(Some(side)), _) => {
                let mut n = DVec3::ZERO;
                n[side.axis] = if side.positive { 1.0 } else { -1.0 };
                n
            }
            (Some(None), Container::Sphere { centre, radius }) => (p - centre) / radius,
            _ => self.normal(p),
        };
        let n = n.try_normalize().unwrap_or(DVec3::X);
        LocalHit::new(t, p, n, DVec2::ZERO, 0)
    }

    /// The forward difference of the function at `p`, with the accuracy as its step (a world
    /// length, measured in the object's space).
    fn normal(&self, p: DVec3) -> DVec3 {
        let f = &self.function;
        let h = self.accuracy / self.to_world.determinant().abs().cbrt();
        let here = f.at(p);
        let n = DVec3::new(
            f.at(p + DVec3::X * h) - here,
            f.at(p + DVec3::Y * h) - here,
            f.at(p + DVec3::Z * h) - here,
        );
        if n == DVec3::ZERO { DVec3::X } else { n }
    }

    /// The same surface seen through `to_world` (its accuracy is measured there).
    pub fn seen_through(&self, to_world: &super::transform::Transform) -> Option<Isosurface> {
        let m = to_world.fwd.matrix3;
        (m != self.to_world).then(|| Isosurface {
            to_world: m,
            ..self.clone()
        })
    }
}

/// A box's stretch of a ray, as POV-Ray's slab test finds it (x, y, then z; depth from 0).
fn box_stretch(b: &Aabb, o: DVec3, v: DVec3) -> Option<Stretch> {
    let mut s = Stretch {
        near: 0.0,
        far: FAR,
        entry: None,
        exit: None,
    };
    // The direction component of the axis that holds each side, for ties.
    let (mut entry_len, mut exit_len) = (0.0f64, 0.0f64);
    for axis in 0..3 {
        let (lo, hi, p, d) = (b.min[axis], b.max[axis], o[axis], v[axis]);
        if d.abs() <= PARALLEL {
            if p < lo || p > hi {
                return None;
            }
            continue;
        }
        let (t_lo, t_hi) = ((lo - p) / d, (hi - p) / d);
        let (t_near, t_far, near_pos) = if d > 0.0 {
            (t_lo, t_hi, false)
        } else {
            (t_hi, t_lo, true)
        };
        let tol = if axis == 0 { 0.0 } else { BOX_EPS };
        // The far plane.
        if t_far < s.near {
            return None;
        }
        if t_far <= s.far - tol {
            s.far = t_far;
            s.exit = Some(Side {
                axis,
                positive: !near_pos,
            });
            exit_len = d.abs();
        } else if t_far <= s.far + tol && d.abs() > exit_len {
            s.exit = Some(Side {
                axis,
                positive: !near_pos,
            });
            exit_len = d.abs();
        }
        // The near plane.
        if t_near > s.far {
            return None;
        }
        if t_near >= s.near + tol {
            s.near = t_near;
            s.entry = Some(Side {
                axis,
                positive: near_pos,
            });
            entry_len = d.abs();
        } else if t_near >= s.near - tol && d.abs() > entry_len {
            s.entry = Some(Side {
                axis,
                positive: near_pos,
            });
            entry_len = d.abs();
        }
    }
    (s.far >= BOX_EPS).then_some(s)
}

impl Primitive for Isosurface {
    fn crossings(&self, ray: &Ray) -> Crossings {
        Crossings::gather(|f| self.all(ray, f))
    }

    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        let mut best: Option<LocalHit> = None;
        let world = (self.to_world * ray.dir).length();
        self.search(ray, &mut |f| {
            let t = f.t / world;
            if t > tmin && t < tmax && best.is_none_or(|b| t < b.t) {
                best = Some(self.hit(ray, f));
            }
        });
        best
    }

    fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        self.search(ray, &mut |found| f(self.hit(ray, found)));
    }

    /// Inside the container, its surface included, where `F - T ≤ 0`.
    fn inside(&self, p: DVec3) -> bool {
        let within = match self.container {
            Container::Box(b) => p.cmpge(b.min).all() && p.cmple(b.max).all(),
            Container::Sphere { centre, radius } => {
                (p - centre).length_squared() <= radius * radius
            }
        };
        within && self.function.at(p) - self.threshold <= 0.0
    }

    fn bounds(&self) -> Aabb {
        match self.container {
            Container::Box(b) => b,
            Container::Sphere { centre, radius } => {
                Aabb::new(centre - DVec3::splat(radius), centre + DVec3::splat(radius))
            }
        }
    }
}
