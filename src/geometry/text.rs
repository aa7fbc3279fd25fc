//! Text: glyph outlines (closed contours of straight and quadratic segments, as TrueType draws
//! them) extruded along z from 0 to a depth. The solid is what the outline encloses by the
//! even-odd rule (POV-Ray's), between the two planes; its surface is the two caps and the walls
//! the segments sweep. With a negative depth POV-Ray makes the caps only, and no inside. Where
//! the glyphs come from (a font, a string) is `scene::font`'s business: this is the shape only.

use glam::{DVec2, DVec3};

use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray};

/// One piece of a contour: a straight line, or a quadratic Bézier curve from `a` through the
/// control point `c` to `b`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Segment {
    Line(DVec2, DVec2),
    Quad(DVec2, DVec2, DVec2),
}

impl Segment {
    fn start(&self) -> DVec2 {
        match *self {
            Segment::Line(a, _) | Segment::Quad(a, _, _) => a,
        }
    }

    fn end(&self) -> DVec2 {
        match *self {
            Segment::Line(_, b) | Segment::Quad(_, _, b) => b,
        }
    }

    /// The curve as `A s² + B s + C`.
    fn coefficients(&self) -> (DVec2, DVec2, DVec2) {
        match *self {
            Segment::Line(a, b) => (DVec2::ZERO, b - a, a),
            Segment::Quad(a, c, b) => (a - 2.0 * c + b, 2.0 * (c - a), a),
        }
    }

    /// Twice the signed area the segment sweeps about the origin (positive counter-clockwise):
    /// summed over a closed contour, twice the area it encloses.
    fn twice_area(&self) -> f64 {
        match *self {
            Segment::Line(a, b) => a.perp_dot(b),
            // Exact for the quadratic: the chord's share plus the parabolic segment's, which is
            // 2/3 of the triangle the control point makes with the chord.
            Segment::Quad(a, c, b) => a.perp_dot(b) + (2.0 / 3.0) * (c - a).perp_dot(b - c),
        }
    }

    /// Splits a curve where its y turns, so that every piece runs one way in y (what the
    /// winding count needs).
    fn y_monotone(self, out: &mut Vec<Segment>) {
        match self {
            Segment::Line(..) => out.push(self),
            Segment::Quad(a, c, b) => {
                // y'(s) = 0 at s = (a - c) / (a - 2c + b).
                let den = a.y - 2.0 * c.y + b.y;
                let s = if den != 0.0 { (a.y - c.y) / den } else { -1.0 };
                if s > 0.0 && s < 1.0 {
                    let ac = a.lerp(c, s);
                    let cb = c.lerp(b, s);
                    let m = ac.lerp(cb, s);
                    // The turn is flat: pin it so both halves are monotone despite rounding.
                    let (ac, cb) = (DVec2::new(ac.x, m.y), DVec2::new(cb.x, m.y));
                    out.push(Segment::Quad(a, ac, m));
                    out.push(Segment::Quad(m, cb, b));
                } else {
                    out.push(self);
                }
            }
        }
    }

    /// Whether this piece crosses the ray from `q` towards +x. The piece must be y-monotone.
    /// Half-open in y, so that a ray through the point where two pieces meet counts it once.
    fn crosses(&self, q: DVec2) -> bool {
        let (a, b) = (self.start(), self.end());
        let up = a.y <= q.y && b.y > q.y;
        let down = b.y <= q.y && a.y > q.y;
        if !up && !down {
            return false;
        }
        let x = match *self {
            Segment::Line(a, b) => a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x),
            Segment::Quad(..) => {
                let (ca, cb, cc) = self.coefficients();
                let s = monotone_root(ca.y, cb.y, cc.y - q.y);
                (ca.x * s + cb.x) * s + cc.x
            }
        };
        x > q.x
    }
}

/// The root in [0, 1] of `a s² + b s + c` for a monotone piece whose value changes sign over
/// [0, 1] (clamped there against rounding).
fn monotone_root(a: f64, b: f64, c: f64) -> f64 {
    let s = if a.abs() <= 1e-12 * b.abs() {
        -c / b
    } else {
        let disc = (b * b - 4.0 * a * c).max(0.0);
        let q = -0.5 * (b + b.signum() * disc.sqrt());
        let (r0, r1) = (q / a, if q != 0.0 { c / q } else { 0.0 });
        // The one of the two in [0, 1] (nearest to it when rounding pushed both out).
        let dist = |r: f64| (r.clamp(0.0, 1.0) - r).abs();
        if dist(r0) <= dist(r1) { r0 } else { r1 }
    };
    if s.is_finite() {
        s.clamp(0.0, 1.0)
    } else {
        0.0
    }
}

/// One glyph's outline, placed where the string puts it.
#[derive(Clone, Debug, PartialEq)]
pub struct Glyph {
    /// y-monotone pieces of its closed contours.
    segments: Vec<Segment>,
    min: DVec2,
    max: DVec2,
    /// +1 where the outer contours run counter-clockwise (the outward normal is to the right of
    /// the direction of travel), -1 where clockwise, as TrueType draws them.
    turn: f64,
}

impl Glyph {
    /// A glyph from its closed contours (each segment's end the next one's start, the last
    /// ending where the first began). `None` for a glyph with no area (a space).
    pub fn new(contours: &[Vec<Segment>]) -> Option<Glyph> {
        let mut segments = Vec::new();
        let mut area = 0.0;
        for c in contours {
            for s in c {
                area += s.twice_area();
                s.y_monotone(&mut segments);
            }
        }
        if segments.is_empty() || area == 0.0 || !area.is_finite() {
            return None;
        }
        let mut min = DVec2::splat(f64::INFINITY);
        let mut max = DVec2::splat(f64::NEG_INFINITY);
        for s in &segments {
            // A quadratic lies within the hull of its three points.
            let points: &[DVec2] = match s {
                Segment::Line(a, b) => &[*a, *b],
                Segment::Quad(a, c, b) => &[*a, *c, *b],
            };
            for p in points {
                min = min.min(*p);
                max = max.max(*p);
            }
        }
        Some(Glyph {
            segments,
            min,
            max,
            turn: area.signum(),
        })
    }

    /// Whether `q` is inside the outline (an odd number of crossings to its right).
    fn contains(&self, q: DVec2) -> bool {
        if q.cmplt(self.min).any() || q.cmpgt(self.max).any() {
            return false;
        }
        self.segments.iter().filter(|s| s.crosses(q)).count() % 2 == 1
    }
}

/// A string of extruded glyphs.
#[derive(Clone, Debug, PartialEq)]
pub struct Text {
    glyphs: Vec<Glyph>,
    /// The caps' planes, `z0 <= z1`.
    z0: f64,
    z1: f64,
    /// False for a negative depth: caps only.
    solid: bool,
    bounds: Aabb,
}

/// Which surface a crossing is on: `Segment` parts count up from here.
const CAP_NEAR: u32 = 0;
const CAP_FAR: u32 = 1;

impl Text {
    /// Glyphs extruded from z = 0 to `depth`, within the bounds `(min, max)` in x and y (or
    /// their glyphs' where those reach further).
    pub fn new(glyphs: Vec<Glyph>, depth: f64, (min, max): (DVec2, DVec2)) -> Text {
        let (z0, z1) = (depth.min(0.0), depth.max(0.0));
        let bounds = glyphs
            .iter()
            .fold(Aabb::new(min.extend(z0), max.extend(z1)), |b, g| {
                b.union(Aabb::new(g.min.extend(z0), g.max.extend(z1)))
            });
        Text {
            glyphs,
            z0,
            z1,
            solid: depth >= 0.0,
            bounds,
        }
    }

    pub fn glyph_count(&self) -> usize {
        self.glyphs.len()
    }

    /// The caps' planes, nearer first in z.
    pub fn caps(&self) -> (f64, f64) {
        (self.z0, self.z1)
    }

    /// Every segment of every glyph (curves split where they turn in y).
    pub fn segments(&self) -> impl Iterator<Item = &Segment> {
        self.glyphs.iter().flat_map(|g| g.segments.iter())
    }

    /// Calls `f` on every crossing with `tmin < t < tmax` (in no order; `f` may be called with
    /// others outside that range too).
    pub fn each_crossing(&self, ray: &Ray, tmin: f64, tmax: f64, f: &mut impl FnMut(LocalHit)) {
        let (o, d) = (ray.origin, ray.dir);
        // The slab of the caps, then each glyph's box.
        let (mut zt0, mut zt1) = if d.z != 0.0 {
            let (a, b) = ((self.z0 - o.z) / d.z, (self.z1 - o.z) / d.z);
            (a.min(b), a.max(b))
        } else if o.z >= self.z0 && o.z <= self.z1 {
            (f64::NEG_INFINITY, f64::INFINITY)
        } else {
            return;
        };
        zt0 = zt0.max(tmin);
        zt1 = zt1.min(tmax);
        if zt0 > zt1 {
            return;
        }
        let o2 = o.truncate();
        let d2 = d.truncate();
        let dd = d2.length_squared();
        for g in &self.glyphs {
            let (mut t0, mut t1) = (zt0, zt1);
            for a in 0..2 {
                if d2[a] != 0.0 {
                    let (u, v) = ((g.min[a] - o2[a]) / d2[a], (g.max[a] - o2[a]) / d2[a]);
                    t0 = t0.max(u.min(v));
                    t1 = t1.min(u.max(v));
                } else if o2[a] < g.min[a] || o2[a] > g.max[a] {
                    t1 = f64::NEG_INFINITY;
                }
            }
            if t0 > t1 {
                continue;
            }
            // The caps, where the ray meets their planes inside the outline.
            if d.z != 0.0 {
                // POV-Ray's normals: -z on the plane z = 0, +z on z = depth, whichever is nearer.
                let caps = if self.solid {
                    [(self.z0, CAP_NEAR, -1.0), (self.z1, CAP_FAR, 1.0)]
                } else {
                    [(self.z1, CAP_NEAR, -1.0), (self.z0, CAP_FAR, 1.0)]
                };
                for (z, part, nz) in caps {
                    let t = (z - o.z) / d.z;
                    let q = o2 + d2 * t;
                    if g.contains(q) {
                        let point = q.extend(z);
                        f(LocalHit::new(t, point, DVec3::new(0.0, 0.0, nz), q, part));
                    }
                }
            }
            // The walls, where the ray's path seen along z meets a segment between the caps.
            if dd == 0.0 || !self.solid {
                continue;
            }
            for (i, s) in g.segments.iter().enumerate() {
                let (ca, cb, cc) = s.coefficients();
                // cross(c(s) - o, d) = 0.
                let qa = ca.perp_dot(d2);
                let qb = cb.perp_dot(d2);
                let qc = (cc - o2).perp_dot(d2);
                for sp in roots01(qa, qb, qc) {
                    let c = (ca * sp + cb) * sp + cc;
                    let t = (c - o2).dot(d2) / dd;
                    let z = o.z + d.z * t;
                    if !(t >= t0 && t <= t1) || z < self.z0 || z > self.z1 {
                        continue;
                    }
                    let tangent = 2.0 * ca * sp + cb;
                    // Outward: to the left of travel for clockwise outer contours.
                    let n = DVec2::new(-tangent.y, tangent.x) * -g.turn;
                    let Some(n) = n.try_normalize() else { continue };
                    let point = c.extend(z);
                    f(LocalHit::new(t, point, n.extend(0.0), c, 2 + i as u32));
                }
            }
        }
    }
}

impl Primitive for Text {
    fn all(&self, ray: &Ray, f: &mut dyn FnMut(LocalHit)) {
        self.each_crossing(ray, f64::NEG_INFINITY, f64::INFINITY, &mut |h| f(h));
    }

    /// The nearest crossing with `tmin < t < tmax`.
    fn intersect(&self, ray: &Ray, tmin: f64, tmax: f64) -> Option<LocalHit> {
        let mut best: Option<LocalHit> = None;
        let mut tmax = tmax;
        self.each_crossing(ray, tmin, tmax, &mut |h| {
            if h.t > tmin && h.t < tmax {
                tmax = h.t;
                best = Some(h);
            }
        });
        best
    }

    /// Every crossing along the ray's line, nearest four.
    fn crossings(&self, ray: &Ray) -> Crossings {
        Crossings::gather(|f| self.all(ray, f))
    }

    /// Inside the outline and between the caps (the caps count inside).
    fn inside(&self, p: DVec3) -> bool {
        self.solid
            && p.z >= self.z0
            && p.z <= self.z1
            && self.glyphs.iter().any(|g| g.contains(p.truncate()))
    }

    fn bounds(&self) -> Aabb {
        self.bounds
    }
}

/// The roots in [0, 1] of `a s² + b s + c` (at most two; a line's one where `a` is 0), with a
/// little slack at the ends so that a ray through the point where two segments meet is not lost
/// to rounding.
fn roots01(a: f64, b: f64, c: f64) -> impl Iterator<Item = f64> {
    const SLACK: f64 = 1e-9;
    let mut out = [f64::NAN; 2];
    let scale = a.abs().max(b.abs()).max(c.abs());
    if scale == 0.0 {
        // The ray runs along the segment: it meets the wall edge-on, which is no crossing.
    } else if a.abs() <= 1e-12 * scale {
        if b != 0.0 {
            out[0] = -c / b;
        }
    } else {
        let disc = b * b - 4.0 * a * c;
        if disc >= 0.0 {
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            out[0] = q / a;
            out[1] = if q != 0.0 { c / q } else { f64::NAN };
        }
    }
    out.into_iter()
        .filter(|s| s.is_finite() && *s >= -SLACK && *s <= 1.0 + SLACK)
        .map(|s| s.clamp(0.0, 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// No bounds beyond the glyphs'.
    const NO_BOX: (DVec2, DVec2) = (DVec2::splat(0.1), DVec2::splat(0.1));

    fn v(x: f64, y: f64) -> DVec2 {
        DVec2::new(x, y)
    }

    /// A closed polygon of straight segments through the points.
    fn polygon(points: &[DVec2]) -> Vec<Segment> {
        (0..points.len())
            .map(|i| Segment::Line(points[i], points[(i + 1) % points.len()]))
            .collect()
    }

    /// A square ring drawn TrueType's way: the outer contour clockwise, the inner one
    /// counter-clockwise.
    fn ring() -> Glyph {
        let outer = polygon(&[v(0.0, 0.0), v(0.0, 1.0), v(1.0, 1.0), v(1.0, 0.0)]);
        let inner = polygon(&[v(0.25, 0.25), v(0.75, 0.25), v(0.75, 0.75), v(0.25, 0.75)]);
        Glyph::new(&[outer, inner]).unwrap()
    }

    #[test]
    fn the_even_odd_rule_leaves_the_hole_out() {
        let g = ring();
        assert!(g.contains(v(0.1, 0.5)));
        assert!(g.contains(v(0.9, 0.1)));
        assert!(!g.contains(v(0.5, 0.5)));
        assert!(!g.contains(v(1.5, 0.5)));
        // On the level of a vertex: crossed once, not twice.
        assert!(g.contains(v(0.1, 0.25)));
        assert!(!g.contains(v(0.5, 0.25 + 1e-9)));
    }

    #[test]
    fn a_curved_contour_holds_what_its_curve_bounds() {
        // A half-disc-like shape: from (0,0) up a curve bulging to x = 1 and back down the axis.
        let outer = vec![
            Segment::Quad(v(0.0, 0.0), v(2.0, 0.5), v(0.0, 1.0)),
            Segment::Line(v(0.0, 1.0), v(0.0, 0.0)),
        ];
        let g = Glyph::new(&[outer]).unwrap();
        // The curve's x at y = 0.5 is 1.
        assert!(g.contains(v(0.99, 0.5)));
        assert!(!g.contains(v(1.01, 0.5)));
        assert!(g.contains(v(0.5, 0.3)));
        assert!(!g.contains(v(0.9, 0.1)));
    }

    #[test]
    fn a_ray_through_the_ring_crosses_walls_and_caps_with_outward_normals() {
        let text = Text::new(vec![ring()], 0.5, NO_BOX);
        // Along x at mid depth: in at x=0, out at 0.25, in at 0.75, out at 1.
        let ray = Ray::new(DVec3::new(-1.0, 0.5, 0.25), DVec3::X);
        let mut hits = Vec::new();
        text.each_crossing(&ray, f64::NEG_INFINITY, f64::INFINITY, &mut |h| {
            hits.push(h)
        });
        hits.sort_by(|a, b| a.t.total_cmp(&b.t));
        let ts: Vec<f64> = hits.iter().map(|h| h.t).collect();
        assert_eq!(ts, vec![1.0, 1.25, 1.75, 2.0]);
        let nx: Vec<f64> = hits.iter().map(|h| h.normal.x).collect();
        assert_eq!(nx, vec![-1.0, 1.0, -1.0, 1.0]);
        // Down z through the solid part: the near cap faces -z, the far one +z.
        let ray = Ray::new(DVec3::new(0.1, 0.5, -1.0), DVec3::Z);
        let near = text.intersect(&ray, 0.0, f64::INFINITY).unwrap();
        assert_eq!((near.t, near.normal), (1.0, DVec3::new(0.0, 0.0, -1.0)));
        let c = text.crossings(&ray);
        assert_eq!(c.len(), 2);
        assert_eq!(c.get(1).normal, DVec3::Z);
        // Through the hole: nothing.
        let ray = Ray::new(DVec3::new(0.5, 0.5, -1.0), DVec3::Z);
        assert!(text.intersect(&ray, 0.0, f64::INFINITY).is_none());
    }

    #[test]
    fn a_counter_clockwise_font_gets_outward_normals_too() {
        let outer = polygon(&[v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0)]);
        let text = Text::new(vec![Glyph::new(&[outer]).unwrap()], 1.0, NO_BOX);
        let ray = Ray::new(DVec3::new(-1.0, 0.5, 0.5), DVec3::X);
        let h = text.intersect(&ray, 0.0, f64::INFINITY).unwrap();
        assert_eq!((h.t, h.normal), (1.0, DVec3::new(-1.0, 0.0, 0.0)));
    }

    #[test]
    fn a_curved_wall_is_hit_where_the_curve_is() {
        let outer = vec![
            Segment::Quad(v(0.0, 0.0), v(2.0, 0.5), v(0.0, 1.0)),
            Segment::Line(v(0.0, 1.0), v(0.0, 0.0)),
        ];
        let text = Text::new(vec![Glyph::new(&[outer]).unwrap()], 1.0, NO_BOX);
        let ray = Ray::new(DVec3::new(3.0, 0.5, 0.5), -DVec3::X);
        let h = text.intersect(&ray, 0.0, f64::INFINITY).unwrap();
        assert!((h.t - 2.0).abs() < 1e-12, "{}", h.t);
        assert!((h.normal - DVec3::X).length() < 1e-12, "{:?}", h.normal);
        assert!(text.inside(DVec3::new(0.5, 0.5, 0.5)));
        assert!(!text.inside(DVec3::new(0.5, 0.5, 1.5)));
    }
}
