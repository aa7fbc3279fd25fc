//! Patterns that are functions of position alone: `gradient`, `radial`, `onion`, `boxed`,
//! `spherical`, `cylindrical`, `planar`, `leopard`, `quilted`.

use std::f64::consts::{PI, TAU};

use glam::DVec3;

/// 1 at 0, falling to 0 at 1 and beyond (POV-Ray's clipped density).
fn falloff(v: f64) -> f64 {
    if v < 0.0 {
        1.0
    } else if v > 1.0 {
        0.0
    } else {
        1.0 - v
    }
}

/// `gradient V` (V unit): the distance along V, wrapped above 1 (so 1 stays 1).
pub fn gradient(p: DVec3, axis: DVec3) -> f64 {
    let v = p.dot(axis);
    if v > 1.0 { v % 1.0 } else { v }
}

/// Around the y axis, from +z; 0.25 on the axis.
pub fn radial(p: DVec3) -> f64 {
    if p.x.abs() < 0.001 && p.z.abs() < 0.001 {
        0.25
    } else {
        0.25 + (p.x.atan2(p.z) + PI) / TAU
    }
}

pub fn onion(p: DVec3) -> f64 {
    p.length() % 1.0
}

pub fn boxed(p: DVec3) -> f64 {
    falloff(p.abs().max_element())
}

pub fn spherical(p: DVec3) -> f64 {
    falloff(p.length())
}

pub fn cylindrical(p: DVec3) -> f64 {
    falloff((p.x * p.x + p.z * p.z).sqrt())
}

pub fn planar(p: DVec3) -> f64 {
    falloff(p.y.abs())
}

pub fn leopard(p: DVec3) -> f64 {
    let t = (p.x.sin() + p.y.sin() + p.z.sin()) / 3.0;
    t * t
}

/// The offset of `p` from the centre of its unit cube (POV-Ray's floor, which takes a negative
/// integer to the cube below).
pub fn cube_offset(p: DVec3) -> DVec3 {
    let f = |v: f64| {
        let fl = if v >= 0.0 {
            v.floor()
        } else {
            -(-v).floor() - 1.0
        };
        v - fl - 0.5
    };
    DVec3::new(f(p.x), f(p.y), f(p.z))
}

/// The cubic by which `quilted` rounds a cube's offset: `control0` and `control1` shape it.
pub fn quilt_cubic(t: f64, c0: f64, c1: f64) -> f64 {
    let it = 1.0 - t;
    (t * t * t + 3.0 * t * it * it * c0 + 3.0 * t * t * it * c1) * 1.154700538
}

pub fn quilted(p: DVec3, c0: f64, c1: f64) -> f64 {
    let v = cube_offset(p);
    let q = quilt_cubic(v.length(), c0, c1);
    let v = v * q;
    (v.x.abs() + v.y.abs() + v.z.abs()) / 3.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radial_grows_from_minus_z_around_y() {
        // From 0.25 just past -z (1.25 at -z itself, which the wrap makes 0.25).
        assert!((radial(DVec3::new(0.0, 3.0, -1.0)) - 1.25).abs() < 1e-12);
        assert!((radial(DVec3::new(-1.0, 3.0, 0.0)) - 0.5).abs() < 1e-12);
        assert!((radial(DVec3::new(1.0, 3.0, 0.0)) - 1.0).abs() < 1e-12);
        assert!((radial(DVec3::new(0.0, 3.0, 1.0)) - 0.75).abs() < 1e-12);
    }

    #[test]
    fn the_falloff_shapes_are_one_at_the_centre() {
        let o = DVec3::ZERO;
        assert_eq!(boxed(o), 1.0);
        assert_eq!(spherical(o), 1.0);
        assert_eq!(cylindrical(DVec3::new(0.0, 9.0, 0.0)), 1.0);
        assert_eq!(planar(DVec3::new(9.0, 0.0, 9.0)), 1.0);
        assert_eq!(spherical(DVec3::new(0.0, 2.0, 0.0)), 0.0);
        assert!((onion(DVec3::new(0.0, 2.25, 0.0)) - 0.25).abs() < 1e-12);
    }
}
