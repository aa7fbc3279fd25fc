//! The polygon: `polygon { n, <p1>, <p2>, ... }`, flat sub-polygons in one plane, each closed
//! where its first point comes again (the last closed if it is not); where they overlap, the
//! even-odd rule makes holes. Flat: it has no inside.

use glam::{DVec2, DVec3};

use super::curve::{self, Piece, Spline};
use super::{Crossings, LocalHit, Primitive};
use crate::math::{Aabb, Ray, any_perpendicular};

#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    /// The plane: `normal . p = distance`, and two axes in it.
    normal: DVec3,
    distance: f64,
    u: DVec3,
    v: DVec3,
    /// The outline in the plane's (u, v).
    pieces: Vec<Piece>,
    aabb: Aabb,
}

/// Why points make no polygon.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PolygonError {
    /// All the points on one line (or one point).
    NoArea,
    /// Not all in one plane.
    NotFlat,
}

impl Polygon {
    pub fn new(points: &[DVec3]) -> Result<Polygon, PolygonError> {
        // Newell's normal: the sum over the edges, robust to a few collinear points.
        let mut n = DVec3::ZERO;
        for i in 0..points.len() {
            let (a, b) = (points[i], points[(i + 1) % points.len()]);
            n += DVec3::new(
                (a.y - b.y) * (a.z + b.z),
                (a.z - b.z) * (a.x + b.x),
                (a.x - b.x) * (a.y + b.y),
            );
        }
        // Sub-polygons may wind either way: take the larger of the normals any three points
        // span if Newell's cancels.
        if n.length_squared() == 0.0 {
            for w in points.windows(3) {
                let c = (w[1] - w[0]).cross(w[2] - w[0]);
                if c.length_squared() > n.length_squared() {
                    n = c;
                }
            }
        }
        let normal = n.try_normalize().ok_or(PolygonError::NoArea)?;
        let centre = points.iter().copied().sum::<DVec3>() / points.len() as f64;
        let distance = normal.dot(centre);
        let size = points
            .iter()
            .map(|p| (*p - centre).length())
            .fold(0.0, f64::max);
        if points
            .iter()
            .any(|p| (normal.dot(*p) - distance).abs() > 1e-6 * size.max(f64::MIN_POSITIVE))
        {
            return Err(PolygonError::NotFlat);
        }
        let u = any_perpendicular(normal).normalize();
        let v = normal.cross(u);
        let flat: Vec<DVec2> = points
            .iter()
            .map(|p| DVec2::new(p.dot(u), p.dot(v)))
            .collect();
        let pieces = curve::closed_pieces(Spline::Linear, &flat);
        if pieces.is_empty() {
            return Err(PolygonError::NoArea);
        }
        let aabb = Aabb::from_points(points.iter().copied());
        Ok(Polygon {
            normal,
            distance,
            u,
            v,
            pieces,
            aabb,
        })
    }
}

impl Polygon {
    /// The plane it lies in: `normal . p = distance`.
    pub fn plane(&self) -> (DVec3, f64) {
        (self.normal, self.distance)
    }
}

impl Primitive for Polygon {
    fn crossings(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::default();
        let dn = self.normal.dot(ray.dir);
        if dn == 0.0 {
            return out;
        }
        let t = (self.distance - self.normal.dot(ray.origin)) / dn;
        let p = ray.at(t);
        if curve::encloses(&self.pieces, DVec2::new(p.dot(self.u), p.dot(self.v))) {
            // Projected onto the plane, so the point is on it to its last bits.
            let p = p - self.normal * (self.normal.dot(p) - self.distance);
            out.push(LocalHit::new(t, p, self.normal, DVec2::ZERO, 0));
        }
        out
    }

    fn inside(&self, _: DVec3) -> bool {
        false
    }

    fn inside_as(&self, _: DVec3, _: bool) -> bool {
        false
    }

    fn bounds(&self) -> Aabb {
        self.aabb
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The manual's letter P: an outline with a rectangular hole.
    fn letter_p() -> Polygon {
        let p = [
            (0.0, 0.0),
            (0.0, 6.0),
            (4.0, 6.0),
            (4.0, 3.0),
            (1.0, 3.0),
            (1.0, 0.0),
            (0.0, 0.0),
            (1.0, 4.0),
            (1.0, 5.0),
            (3.0, 5.0),
            (3.0, 4.0),
            (1.0, 4.0),
        ]
        .map(|(x, y)| DVec3::new(x, y, 0.0));
        Polygon::new(&p).unwrap()
    }

    #[test]
    fn the_letter_p_has_its_hole() {
        let p = letter_p();
        let at =
            |x: f64, y: f64| p.intersect(&Ray::new(DVec3::new(x, y, -5.0), DVec3::Z), 0.0, 1e9);
        assert_eq!(at(0.5, 1.0).map(|h| h.t), Some(5.0));
        assert!(at(2.0, 4.5).is_none(), "the hole");
        assert!(at(3.0, 1.0).is_none(), "outside, under the bowl");
        assert!(at(3.5, 4.5).is_some());
        assert_eq!(at(0.5, 1.0).unwrap().normal.abs(), DVec3::Z);
    }

    #[test]
    fn points_off_the_plane_or_on_a_line_make_no_polygon() {
        let line = [DVec3::ZERO, DVec3::X, DVec3::X * 2.0];
        assert_eq!(Polygon::new(&line), Err(PolygonError::NoArea));
        let bent = [
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::new(0.0, 1.0, 0.5),
        ];
        assert_eq!(Polygon::new(&bent), Err(PolygonError::NotFlat));
    }
}
