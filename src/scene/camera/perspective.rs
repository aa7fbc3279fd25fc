//! The perspective (pinhole) camera, POV-Ray's default: rays from the location through the
//! screen spanned by `right` and `up` at the end of `direction`.

use super::Camera;
use crate::math::Ray;

pub(super) fn ray(c: &Camera, sx: f64, sy: f64) -> Option<Ray> {
    Some(Ray::new(
        c.location,
        (c.direction + c.right * sx + c.up * sy).normalize(),
    ))
}
