//! The omnimax camera: a fisheye of 180 degrees whose circle sits low in a wide image, as an
//! OMNIMAX dome film is shot, with the dome's radial distortion (the polynomial POV-Ray uses,
//! angle = 1.411269 r - 0.09439 r^3 + 0.25674 r^5 radians at radius r). Nothing below 45 degrees
//! under the axis is seen; those pixels and those outside the circle are black, as in POV-Ray.
//! `angle` has no effect.

use super::{Camera, Frame};
use crate::math::Ray;

/// The aspect ratio beyond which the circle stops growing with the image's width.
const WIDEST: f64 = 1.283458;

pub(super) fn ray(c: &Camera, sx: f64, sy: f64) -> Option<Ray> {
    let f = Frame::unit(c);
    let aspect = c.right.length() / c.up.length();
    let (mut x, mut y) = (2.0 * sx, 2.0 * sy);
    // In a wide image the circle is as wide as the image (up to WIDEST) and touches its top
    // edge, its lower part below the image; in a tall one it is as high as the image.
    if aspect > 1.0 {
        if aspect > WIDEST {
            x *= aspect / WIDEST;
            y = (y - 1.0) / WIDEST + 1.0;
        } else {
            y = (y - 1.0) / aspect + 1.0;
        }
    } else {
        y /= aspect;
    }
    let r = x.hypot(y);
    if r > 1.0 {
        return None;
    }
    let phi = y.atan2(x);
    let theta = r * (1.411269 - r * r * (0.09439 - 0.25674 * r * r));
    // 45 degrees below the axis: sin(phi) sin(theta) < tan(135°) cos(theta) = -cos(theta).
    if phi.sin() * theta.sin() < -theta.cos() {
        return None;
    }
    Some(Ray::new(c.location, f.polar(phi, theta)))
}
