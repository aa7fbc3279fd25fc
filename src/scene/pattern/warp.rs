//! How a point gets from the world into a pattern's space: the pattern's transforms and
//! `warp { }`s, in POV-Ray's order, and the pattern's own ("classic") turbulence after them.
//!
//! POV-Ray keeps one list per pattern. A transform or warp written later acts on the world
//! point first (it is the outermost); consecutive transforms merge. The classic turbulence
//! (`turbulence` written in the pattern itself) always comes last, in pattern space, wherever it
//! was written; `marble` and `wood` use it in their value instead (`Pattern::value`).

use std::f64::consts::{PI, TAU};

use glam::DVec3;

use super::cells::rand;
use super::noise::Octaves;
use crate::geometry::transform::Transform;

/// Turbulence: a point moved by the vector fractal noise, per axis by `amount`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Turbulence {
    pub amount: DVec3,
    pub octaves: Octaves,
}

impl Default for Turbulence {
    fn default() -> Self {
        Turbulence {
            amount: DVec3::ZERO,
            octaves: Octaves::default(),
        }
    }
}

impl Turbulence {
    pub fn displace(&self, p: DVec3) -> DVec3 {
        p + self.octaves.vector(p) * self.amount
    }
}

/// `warp { repeat V offset O flip F }`: pattern space cut into copies along one axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Repeat {
    pub axis: usize,
    /// The signed width of a copy along the axis.
    pub width: f64,
    pub offset: DVec3,
    /// Which axes odd copies mirror (non-zero components).
    pub flip: DVec3,
}

impl Repeat {
    pub fn apply(&self, p: DVec3) -> DVec3 {
        let a = self.axis;
        let n = (p[a] / self.width).floor() as f32 as f64;
        let mut r = p;
        r[a] = p[a] - n * self.width;
        if (n as i64) % 2 != 0 {
            for k in 0..3 {
                if self.flip[k] != 0.0 {
                    r[k] = -r[k];
                }
            }
            if self.flip[a] != 0.0 {
                r[a] += self.width;
            }
        }
        r + n * self.offset
    }
}

/// `warp { black_hole C, R strength falloff inverse repeat turbulence }`: points within `radius`
/// of the centre pulled toward it (pushed with `inverse`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlackHole {
    pub centre: DVec3,
    pub radius: f64,
    pub strength: f64,
    pub falloff: f64,
    pub inverse: bool,
    /// Copies of the hole every `repeat` along each axis with a non-zero component.
    pub repeat: DVec3,
    /// Each copy's centre moved at random by up to this.
    pub turbulence: DVec3,
}

impl BlackHole {
    /// POV-Ray's adjustments when the hole repeats: the centre at least a radius in, the
    /// spacing at least a hole and its jitter wide.
    pub fn finish(mut self) -> BlackHole {
        for i in 0..3 {
            if self.repeat[i] > 0.0 {
                if self.centre[i] < self.radius {
                    self.centre[i] = self.radius;
                }
                let min = self.centre[i] + self.radius + self.turbulence[i];
                if self.repeat[i] < min {
                    self.repeat[i] = min;
                }
            }
            if self.repeat[i] < 1e-10 {
                self.repeat[i] = 0.0;
            }
        }
        self
    }

    fn apply(&self, p: DVec3) -> DVec3 {
        let mut c = self.centre;
        if self.repeat != DVec3::ZERO {
            let mut b = [0i32; 3];
            for i in 0..3 {
                if self.repeat[i] >= 1e-10 {
                    b[i] = (p[i] / self.repeat[i]).floor() as i32;
                }
            }
            if self.turbulence != DVec3::ZERO {
                let h = super::cells::hash3(b[0], b[1], b[2]);
                for i in 0..3 {
                    c[i] += rand(h + i) * self.turbulence[i];
                }
            }
            for i in 0..3 {
                c[i] += self.repeat[i] * b[i] as f64;
            }
        }
        let d = p - c;
        let len = d.length();
        if len >= self.radius {
            return p;
        }
        let q = (self.radius - len) / self.radius;
        let s = (q.powf(self.falloff) * self.strength).min(1.0);
        if self.inverse { p - s * d } else { p + s * d }
    }
}

/// The mapping warps' shared options: which axis the mapped space is laid along, and how far
/// the distance from the axis stretches the angles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mapping {
    pub orientation: DVec3,
    pub dist_exp: f64,
}

impl Default for Mapping {
    fn default() -> Self {
        Mapping {
            orientation: DVec3::Z,
            dist_exp: 0.0,
        }
    }
}

impl Mapping {
    /// `(a, b, c)` laid along the orientation: as is for +z, mixed for the other axes as
    /// POV-Ray mixes them.
    fn lay(&self, a: f64, b: f64, c: f64) -> DVec3 {
        let o = self.orientation;
        if o == DVec3::Z {
            return DVec3::new(a, b, c);
        }
        DVec3::new(
            o.x * c + o.y * a + o.z * a,
            o.x * b - o.y * c + o.z * b,
            -o.x * a + o.y * b + o.z * c,
        )
    }

    fn stretch(&self, v: f64, d: f64) -> f64 {
        if self.dist_exp == 1.0 {
            v * d
        } else if self.dist_exp != 0.0 {
            v * d.powf(self.dist_exp)
        } else {
            v
        }
    }
}

/// The angle of `(x, z)` around y, in 0..2π, as POV-Ray's mapping warps measure it.
fn angle(x: f64, z: f64, len: f64) -> f64 {
    let t = if z == 0.0 {
        if x > 0.0 { 0.0 } else { PI }
    } else {
        (x / len).clamp(-1.0, 1.0).acos()
    };
    if z < 0.0 { TAU - t } else { t }
}

/// One step of a pattern's way in from the world.
#[derive(Clone, Debug, PartialEq)]
pub enum Warp {
    Transform(Transform),
    Turbulence(Turbulence),
    Repeat(Repeat),
    BlackHole(BlackHole),
    Cylindrical(Mapping),
    Spherical(Mapping),
    Toroidal { mapping: Mapping, major_radius: f64 },
    Planar { orientation: DVec3, offset: f64 },
    Cubic,
}

impl Warp {
    fn apply(&self, p: DVec3) -> DVec3 {
        match self {
            Warp::Transform(t) => t.inv_point(p),
            Warp::Turbulence(t) => t.displace(p),
            Warp::Repeat(r) => r.apply(p),
            Warp::BlackHole(b) => b.apply(p),
            Warp::Cylindrical(m) => {
                let len = (p.x * p.x + p.z * p.z).sqrt();
                if len == 0.0 {
                    return p;
                }
                let t = m.stretch(angle(p.x, p.z, len) / TAU, len);
                m.lay(t, p.y, len)
            }
            Warp::Spherical(m) => {
                let d = p.length();
                if d == 0.0 {
                    return p;
                }
                let u = p / d;
                let phi = m.stretch(0.5 + u.y.clamp(-1.0, 1.0).asin() / PI, d);
                let len = (u.x * u.x + u.z * u.z).sqrt();
                let theta = if len == 0.0 {
                    0.0
                } else {
                    angle(u.x, u.z, len) / TAU
                };
                m.lay(m.stretch(theta, d), phi, d)
            }
            Warp::Toroidal {
                mapping: m,
                major_radius,
            } => {
                let len = (p.x * p.x + p.z * p.z).sqrt();
                if len == 0.0 {
                    return p;
                }
                let theta = -angle(p.x, p.z, len);
                let x = len - major_radius;
                let len2 = (x * x + p.y * p.y).sqrt();
                let mut phi = if len2 == 0.0 {
                    0.0
                } else {
                    (-x / len2).clamp(-1.0, 1.0).acos()
                };
                if p.y > 0.0 {
                    phi = TAU - phi;
                }
                let theta = m.stretch(theta / -TAU, len2);
                let phi = m.stretch(phi / TAU, len2);
                m.lay(theta, phi, len2)
            }
            Warp::Planar {
                orientation,
                offset,
            } => Mapping {
                orientation: *orientation,
                dist_exp: 0.0,
            }
            .lay(p.x, p.y, *offset),
            Warp::Cubic => cubic(p),
        }
    }
}

/// `warp { cubic }`: the six faces of a cube unfolded onto the xy plane.
fn cubic(p: DVec3) -> DVec3 {
    let (x, y, z) = (p.x, p.y, p.z);
    let (ax, ay, az) = (x.abs(), y.abs(), z.abs());
    if x >= 0.0 && x >= ay && x >= az {
        DVec3::new(
            0.75 - 0.25 * (z / x + 1.0) / 2.0,
            1.0 / 3.0 + (1.0 / 3.0) * (y / x + 1.0) / 2.0,
            x,
        )
    } else if y >= 0.0 && y >= ax && y >= az {
        DVec3::new(
            0.25 + 0.25 * (x / y + 1.0) / 2.0,
            1.0 - (1.0 / 3.0) * (z / y + 1.0) / 2.0,
            y,
        )
    } else if z >= 0.0 && z >= ax && z >= ay {
        DVec3::new(
            0.25 + 0.25 * (x / z + 1.0) / 2.0,
            1.0 / 3.0 + (1.0 / 3.0) * (y / z + 1.0) / 2.0,
            z,
        )
    } else if x < 0.0 && x <= -ay && x <= -az {
        let x = -x;
        DVec3::new(
            0.25 * (z / x + 1.0) / 2.0,
            1.0 / 3.0 + (1.0 / 3.0) * (y / x + 1.0) / 2.0,
            x,
        )
    } else if y < 0.0 && y <= -ax && y <= -az {
        let y = -y;
        DVec3::new(
            0.25 + 0.25 * (x / y + 1.0) / 2.0,
            (1.0 / 3.0) * (z / y + 1.0) / 2.0,
            y,
        )
    } else {
        let z = -z;
        DVec3::new(
            1.0 - 0.25 * (x / z + 1.0) / 2.0,
            1.0 / 3.0 + (1.0 / 3.0) * (y / z + 1.0) / 2.0,
            z,
        )
    }
}

/// A pattern's transforms and warps, in written order.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Warps(pub Vec<Warp>);

impl Warps {
    /// A transform written after the steps so far (consecutive transforms merge).
    pub fn transform(&mut self, t: &Transform) {
        match self.0.last_mut() {
            Some(Warp::Transform(old)) => *old = old.then(t),
            _ => self.0.push(Warp::Transform(*t)),
        }
    }

    pub fn push(&mut self, w: Warp) {
        self.0.push(w);
    }

    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// A world point in the space inside the steps: the last written acts first.
    pub fn apply(&self, p: DVec3) -> DVec3 {
        let q = self.0.iter().rev().fold(p, |q, w| w.apply(q));
        q.clamp(DVec3::splat(-1e17), DVec3::splat(1e17))
    }

    /// A world normal in the space inside the steps (transforms only; not normalised).
    pub fn normal_in(&self, n: DVec3) -> DVec3 {
        self.0.iter().rev().fold(n, |n, w| match w {
            Warp::Transform(t) => t.fwd.matrix3.transpose() * n,
            _ => n,
        })
    }

    /// A normal from the space inside the steps back to the world (not normalised).
    pub fn normal_out(&self, n: DVec3) -> DVec3 {
        self.0.iter().fold(n, |n, w| match w {
            Warp::Transform(t) => t.normal(n),
            _ => n,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repeat_warps_copy_pattern_space() {
        let r = Repeat {
            axis: 0,
            width: 2.0,
            offset: DVec3::new(0.0, 1.0, 0.0),
            flip: DVec3::ZERO,
        };
        assert_eq!(
            r.apply(DVec3::new(5.0, 0.0, 0.0)),
            DVec3::new(1.0, 2.0, 0.0)
        );
        assert_eq!(
            r.apply(DVec3::new(-0.5, 0.0, 0.0)),
            DVec3::new(1.5, -1.0, 0.0)
        );
        let f = Repeat {
            flip: DVec3::new(1.0, 0.0, 1.0),
            offset: DVec3::ZERO,
            ..r
        };
        // Odd copies mirror: along the axis within the copy, and z negated.
        assert_eq!(
            f.apply(DVec3::new(2.5, 1.0, 3.0)),
            DVec3::new(1.5, 1.0, -3.0)
        );
        assert_eq!(
            f.apply(DVec3::new(4.5, 1.0, 3.0)),
            DVec3::new(0.5, 1.0, 3.0)
        );
    }

    #[test]
    fn the_last_written_step_acts_first() {
        let mut w = Warps::default();
        w.transform(&Transform::scale(DVec3::splat(2.0)));
        w.push(Warp::Repeat(Repeat {
            axis: 0,
            width: 1.0,
            offset: DVec3::ZERO,
            flip: DVec3::ZERO,
        }));
        // Repeat (in world units) first, then the unscale.
        assert_eq!(
            w.apply(DVec3::new(3.5, 0.0, 0.0)),
            DVec3::new(0.25, 0.0, 0.0)
        );
    }

    #[test]
    fn normals_go_in_and_out_through_the_inverse_transposes() {
        let mut w = Warps::default();
        w.transform(&Transform::scale(DVec3::new(2.0, 1.0, 1.0)));
        let n = DVec3::new(1.0, 1.0, 0.0);
        let back = w.normal_out(w.normal_in(n));
        assert!((back - n).length() < 1e-12);
    }
}
