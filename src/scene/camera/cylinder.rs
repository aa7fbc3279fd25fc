//! The cylinder cameras, `cylinder 1` to `4`: `angle` degrees (90 by default) around a
//! cylinder's axis one way and straight along it the other. 1: axis along `up`, rays from the
//! location; 2: axis along `right`, rays from the location; 3: axis along `up`, rays from points
//! along it (orthographic up and down); 4: axis along `right`, rays from points along it. The
//! straight extent is the length of `up` (1, 3) or `right` (2, 4).

use super::{Camera, Frame};
use crate::math::Ray;

pub(super) fn ray(c: &Camera, kind: u8, sx: f64, sy: f64) -> Option<Ray> {
    let f = Frame::unit(c);
    let ray = match kind {
        1 | 3 => {
            let a = (sx * c.angle).to_radians();
            let along = f.up * (sy * c.up.length());
            let dir = f.right * a.sin() + f.direction * a.cos();
            if kind == 1 {
                Ray::new(c.location, (dir + along).normalize())
            } else {
                Ray::new(c.location + along, dir.normalize())
            }
        }
        _ => {
            let a = (sy * c.angle).to_radians();
            let along = f.right * (sx * c.right.length());
            let dir = f.up * a.sin() + f.direction * a.cos();
            if kind == 2 {
                Ray::new(c.location, (dir + along).normalize())
            } else {
                Ray::new(c.location + along, dir.normalize())
            }
        }
    };
    Some(ray)
}
