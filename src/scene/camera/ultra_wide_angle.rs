//! The ultra wide angle camera: `angle` degrees across (90 by default, up to 360), the height
//! in proportion to `up` over `right`; the sines of the horizontal and vertical angles give the
//! ray's right and up parts.

use super::{Camera, Frame};
use crate::math::Ray;

pub(super) fn ray(c: &Camera, sx: f64, sy: f64) -> Option<Ray> {
    let f = Frame::unit(c);
    let aspect = c.up.length() / c.right.length();
    let h = (sx * c.angle).to_radians();
    let v = (sy * c.angle * aspect).to_radians();
    let dir = f.right * h.sin() + f.up * v.sin() + f.direction * (h.cos() * v.cos());
    Some(Ray::new(c.location, dir.normalize()))
}
