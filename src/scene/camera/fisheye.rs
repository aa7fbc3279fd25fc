//! The fisheye camera: an equidistant projection. The image's inscribed circle (as wide as the
//! image is high at the default 4:3 `right` and `up`) covers `angle` degrees (90 by default);
//! the distance from its centre is proportional to the angle from `direction`. Pixels outside the
//! circle trace no ray and are black, as in POV-Ray.

use super::{Camera, Frame};
use crate::math::Ray;

pub(super) fn ray(c: &Camera, sx: f64, sy: f64) -> Option<Ray> {
    let f = Frame::unit(c);
    // The screen from -1 to 1 across, scaled by the lengths of right and up.
    let x = 2.0 * sx * c.right.length();
    let y = 2.0 * sy * c.up.length();
    let r = x.hypot(y);
    if r > 1.0 {
        return None;
    }
    let theta = r * (c.angle / 2.0).to_radians();
    Some(Ray::new(c.location, f.polar(y.atan2(x), theta)))
}
