//! POV-Ray's internal functions, `function { internal(N) }`, by the numbers `functions.inc`
//! declares them with (0 to 78; it names all but 77): each takes x, y, z and its own
//! parameters and returns one number. Most are implicit surfaces, a polynomial scaled by a "field strength" and clamped;
//! some are distance fields (sphere, torus, rounded box, helices); a few are noise and fractal
//! noise, computed with Prism's own POV-Ray noise (`pattern::noise`).
//!
//! The mathematics is POV-Ray 3.7's, as measured from its output: where POV-Ray does something
//! odd (a dropped term, an unused parameter, a NaN clamped to a bound) this file does the same,
//! and says so where it happens. This file owns only the values; declaring and calling the
//! functions is `lang::eval::function`'s and the stack machine's.

use std::f64::consts::PI;

use glam::DVec3;

use crate::scene::pattern::noise::{self, Generator};

/// One of POV-Ray's internal functions, with the noise generator of the scene where it was
/// declared (only `f_noise3d` reads it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Internal {
    index: u16,
    generator: Generator,
}

/// One call's arguments: the point, the parameters after it, and the scene's generator.
struct Args<'a> {
    x: f64,
    y: f64,
    z: f64,
    p: &'a [f64],
    scene_noise: Generator,
}

/// What an internal function is: its name in `functions.inc`, how many parameters it takes
/// after x, y, z, and how it computes its value from all of them.
struct Entry {
    number: u16,
    name: &'static str,
    extra: usize,
    eval: fn(&Args) -> f64,
}

const fn e(number: u16, name: &'static str, extra: usize, eval: fn(&Args) -> f64) -> Entry {
    Entry {
        number,
        name,
        extra,
        eval,
    }
}

/// Every internal function, in POV-Ray's numbering. 77 has no name in `functions.inc`; a
/// bare `internal(77)` has no pattern attached and is 0 (a `function { pattern { } }` is
/// compiled to a pattern call, not to this).
///
/// f_ridged_mf (59) differs from POV-Ray in one case: POV-Ray computes its table of octave
/// weights from the H and lacunarity of the first call of each declared function and keeps
/// it for every later call, even one with other parameters. Prism computes the weights from
/// each call's own parameters, which is what POV-Ray gives whenever a function is only ever
/// called with one parameter set (or the first call's H and lacunarity), because reproducing
/// the first-call table would need state kept per declaration, and an `Internal` is a
/// stateless copyable value.
const TABLE: &[Entry] = &[
    e(0, "f_algbr_cyl1", 5, algbr_cyl1),
    e(1, "f_algbr_cyl2", 5, algbr_cyl2),
    e(2, "f_algbr_cyl3", 5, algbr_cyl3),
    e(3, "f_algbr_cyl4", 5, algbr_cyl4),
    e(4, "f_bicorn", 2, bicorn),
    e(5, "f_bifolia", 2, bifolia),
    e(6, "f_blob", 5, blob),
    e(7, "f_blob2", 4, blob2),
    e(8, "f_boy_surface", 2, boy_surface),
    e(9, "f_comma", 1, comma),
    e(10, "f_cross_ellipsoids", 4, cross_ellipsoids),
    e(11, "f_crossed_trough", 1, crossed_trough),
    e(12, "f_cubic_saddle", 1, cubic_saddle),
    e(13, "f_cushion", 1, cushion),
    e(14, "f_devils_curve", 1, devils_curve),
    e(15, "f_devils_curve_2d", 6, devils_curve_2d),
    e(16, "f_dupin_cyclid", 6, dupin_cyclid),
    e(17, "f_ellipsoid", 3, ellipsoid),
    e(18, "f_enneper", 1, enneper),
    e(19, "f_flange_cover", 4, flange_cover),
    e(20, "f_folium_surface", 3, folium_surface),
    e(21, "f_folium_surface_2d", 6, folium_surface_2d),
    e(22, "f_glob", 1, glob),
    e(23, "f_heart", 1, heart),
    e(24, "f_helical_torus", 10, helical_torus),
    e(25, "f_helix1", 7, helix1),
    e(26, "f_helix2", 7, helix2),
    e(27, "f_hex_x", 1, hex_x),
    e(28, "f_hex_y", 1, hex_y),
    e(29, "f_hetero_mf", 6, hetero_mf),
    e(30, "f_hunt_surface", 1, hunt_surface),
    e(31, "f_hyperbolic_torus", 3, hyperbolic_torus),
    e(32, "f_isect_ellipsoids", 4, isect_ellipsoids),
    e(33, "f_kampyle_of_eudoxus", 3, kampyle_of_eudoxus),
    e(34, "f_kampyle_of_eudoxus_2d", 6, kampyle_of_eudoxus_2d),
    e(35, "f_klein_bottle", 1, klein_bottle),
    e(36, "f_kummer_surface_v1", 1, kummer_surface_v1),
    e(37, "f_kummer_surface_v2", 4, kummer_surface_v2),
    e(38, "f_lemniscate_of_gerono", 1, lemniscate_of_gerono),
    e(39, "f_lemniscate_of_gerono_2d", 6, lemniscate_of_gerono_2d),
    e(40, "f_mesh1", 5, mesh1),
    e(41, "f_mitre", 1, mitre),
    e(42, "f_nodal_cubic", 1, nodal_cubic),
    e(43, "f_odd", 1, odd),
    e(44, "f_ovals_of_cassini", 4, ovals_of_cassini),
    e(45, "f_paraboloid", 1, paraboloid),
    e(46, "f_parabolic_torus", 3, parabolic_torus),
    e(47, "f_ph", 0, ph),
    e(48, "f_pillow", 1, pillow),
    e(49, "f_piriform", 1, piriform),
    e(50, "f_piriform_2d", 7, piriform_2d),
    e(51, "f_poly4", 5, poly4),
    e(52, "f_polytubes", 6, polytubes),
    e(53, "f_quantum", 1, quantum),
    e(54, "f_quartic_paraboloid", 1, quartic_paraboloid),
    e(55, "f_quartic_saddle", 1, quartic_saddle),
    e(56, "f_quartic_cylinder", 3, quartic_cylinder),
    e(57, "f_r", 0, r),
    e(58, "f_ridge", 6, ridge),
    e(59, "f_ridged_mf", 6, ridged_mf),
    e(60, "f_rounded_box", 4, rounded_box),
    e(61, "f_sphere", 1, sphere),
    e(62, "f_spikes", 5, spikes),
    e(63, "f_spikes_2d", 4, spikes_2d),
    e(64, "f_spiral", 6, spiral),
    e(65, "f_steiners_roman", 1, steiners_roman),
    e(66, "f_strophoid", 4, strophoid),
    e(67, "f_strophoid_2d", 7, strophoid_2d),
    e(68, "f_superellipsoid", 2, superellipsoid),
    e(69, "f_th", 0, th),
    e(70, "f_torus", 2, torus),
    e(71, "f_torus2", 3, torus2),
    e(72, "f_torus_gumdrop", 1, torus_gumdrop),
    e(73, "f_umbrella", 1, umbrella),
    e(74, "f_witch_of_agnesi", 2, witch_of_agnesi),
    e(75, "f_witch_of_agnesi_2d", 6, witch_of_agnesi_2d),
    e(76, "f_noise3d", 0, noise3d),
    e(77, "f_pattern", 0, |_| 0.0),
    e(78, "f_noise_generator", 1, noise_generator),
];

fn entry(i: Internal) -> &'static Entry {
    &TABLE[i.index as usize]
}

impl Internal {
    /// The internal function POV-Ray numbers `n`, if there is one; `generator` is the scene's
    /// noise generator where it is declared.
    pub fn new(n: f64, generator: Generator) -> Option<Internal> {
        TABLE
            .iter()
            .position(|e| e.number as f64 == n)
            .map(|i| Internal {
                index: i as u16,
                generator,
            })
    }

    /// Its name in `functions.inc`.
    pub fn name(self) -> &'static str {
        entry(self).name
    }

    /// How many parameters it takes after x, y, z.
    pub fn extra_params(self) -> usize {
        entry(self).extra
    }

    /// Its value for x, y, z and its parameters, in that order.
    pub fn eval(self, args: &[f64]) -> f64 {
        let a = Args {
            x: args[0],
            y: args[1],
            z: args[2],
            p: &args[3..],
            scene_noise: self.generator,
        };
        (entry(self).eval)(&a)
    }
}

// ---- What several functions share ----

/// C++'s `std::max`: `b` if `a < b`, else `a`, so the first argument wins a tie or a NaN.
fn max(a: f64, b: f64) -> f64 {
    if a < b { b } else { a }
}

/// C++'s `std::min`: `b` if `b < a`, else `a`, so the first argument wins a tie or a NaN.
fn min(a: f64, b: f64) -> f64 {
    if b < a { b } else { a }
}

/// `v` kept within ±`l` as POV-Ray writes it, `min(l, max(v, -l))`: a NaN comes out as `l`,
/// which is POV-Ray's behaviour.
fn limit(v: f64, l: f64) -> f64 {
    min(l, max(v, -l))
}

/// A field strength times a raw polynomial, kept within ±10 (a NaN gives +10, as in POV-Ray).
fn field(strength: f64, r: f64) -> f64 {
    limit(strength * r, 10.0)
}

/// C's `(int)v` as POV-Ray's x86 build computes it: toward zero, and `INT_MIN` for a NaN or a
/// value out of `int`'s range.
fn c_int(v: f64) -> i32 {
    if v > -2_147_483_649.0 && v < 2_147_483_648.0 {
        v as i32
    } else {
        i32::MIN
    }
}

/// The generator a noise function's parameter names: `(int)G & 3`, where 2 and 3 are the
/// range-corrected and Perlin noise and everything else (0 included) is the original.
fn generator_code(g: f64) -> Generator {
    match c_int(g) & 3 {
        2 => Generator::RangeCorrected,
        3 => Generator::Perlin,
        _ => Generator::Original,
    }
}

/// The plane point a `_2d` curve (and an algebraic cylinder) is evaluated at. With the
/// switch on (> 0), the curve is swept around y as a surface of revolution: its X is the
/// distance from the y axis less `offset`, and (X, y) is turned by `angle` degrees. Otherwise
/// the curve is (x, y), extruded along z.
fn sor(a: &Args, switch: f64, offset: f64, angle: f64) -> (f64, f64) {
    if switch > 0.0 {
        let u = (a.x * a.x + a.z * a.z).sqrt() - offset;
        let t = angle * PI / 180.0;
        if t == 0.0 {
            return (u, a.y);
        }
        let (s, c) = t.sin_cos();
        (u * c - a.y * s, u * s + a.y * c)
    } else {
        (a.x, a.y)
    }
}

/// Three crossed Gaussians of inverse size `k`, each with the squares of two axes scaled by
/// the eccentricity `e`: x and y in the first, x and z in the second, y and z in the third.
fn gaussians(a: &Args, e: f64, k: f64) -> [f64; 3] {
    let (x2, y2, z2) = (a.x * a.x, a.y * a.y, a.z * a.z);
    [
        (-k * (e * x2 + e * y2 + z2)).exp(),
        (-k * (e * x2 + y2 + e * z2)).exp(),
        (-k * (x2 + e * y2 + e * z2)).exp(),
    ]
}

/// The size of (a, b) in the helices' cross-section norm: `t = 1` is the circle's, 0 the
/// square's, others `(|a|^(2/t) + |b|^(2/t))^(t/2)` (2 a diamond, below 1 rounded squares).
fn section(a: f64, b: f64, t: f64) -> f64 {
    if t == 1.0 {
        (a * a + b * b).sqrt()
    } else if t != 0.0 {
        (a.abs().powf(2.0 / t) + b.abs().powf(2.0 / t)).powf(t / 2.0)
    } else {
        max(a.abs(), b.abs())
    }
}

/// x, moved off the y axis where the angle about it is undefined, as POV-Ray moves it.
fn off_axis(x: f64, z: f64, to: f64) -> f64 {
    if x == 0.0 && z == 0.0 { to } else { x }
}

/// Signed noise, -1..1.
fn snoise(q: DVec3, g: Generator) -> f64 {
    2.0 * noise::noise(q, g) - 1.0
}

// ---- The functions, in POV-Ray's order ----

/// Algebraic cylinder 1: a figure-of-eight curve in the plane, swept around y or extruded
/// along z, kept within ±P1; negated after the limit, unlike the other three.
fn algbr_cyl1(a: &Args) -> f64 {
    let (x, y) = sor(a, a.p[2], a.p[3], a.p[4]);
    let (x2, y2) = (x * x, y * y);
    -limit(a.p[0] * -(x2 * x.abs() - x2 + y2), a.p[1])
}

/// Algebraic cylinder 2: a quartic curve in the plane, swept or extruded, within ±P1.
fn algbr_cyl2(a: &Args) -> f64 {
    let (x, y) = sor(a, a.p[2], a.p[3], a.p[4]);
    let (x2, y2) = (x * x, y * y);
    let r = -(2.0 * x2 * x2 - 3.0 * x2 * y + y2 - 2.0 * y2 * y + y2 * y2);
    limit(a.p[0] * r, a.p[1])
}

/// Algebraic cylinder 3: a quartic curve in the plane, swept or extruded, within ±P1.
fn algbr_cyl3(a: &Args) -> f64 {
    let (x, y) = sor(a, a.p[2], a.p[3], a.p[4]);
    let (x2, y2) = (x * x, y * y);
    let r = -(x2 * x2 + x2 * y2 - 2.0 * x2 * y - x * y2 + y2);
    limit(a.p[0] * r, a.p[1])
}

/// Algebraic cylinder 4: a quartic curve in the plane, swept or extruded, within ±P1.
fn algbr_cyl4(a: &Args) -> f64 {
    let (x, y) = sor(a, a.p[2], a.p[3], a.p[4]);
    let (x2, y2) = (x * x, y * y);
    let r = -(x2 * x2 + y2 * y2 + 2.0 * x2 * y2 + 3.0 * x2 * y - y2 * y);
    limit(a.p[0] * r, a.p[1])
}

/// The bicorn: a two-horned surface of revolution about y, scale P1.
fn bicorn(a: &Args) -> f64 {
    let s = a.p[1];
    let (xz2, y2) = (a.x * a.x + a.z * a.z, a.y * a.y);
    let q = xz2 + 2.0 * s * a.y - s * s;
    field(a.p[0], y2 * (s * s - xz2) - q * q)
}

/// The bifolia: two leaves of revolution about y.
fn bifolia(a: &Args) -> f64 {
    let xz2 = a.x * a.x + a.z * a.z;
    let s = xz2 + a.y * a.y;
    field(a.p[0], -(s * s - a.p[1] * xz2 * a.y))
}

/// Two blob components on the x axis, P0 apart, each with a strength and an inverse radius.
fn blob(a: &Args) -> f64 {
    let h = a.p[0] / 2.0;
    let yz2 = a.y * a.y + a.z * a.z;
    // Each component's reach, capped at 1 (as `if v > 1`, so a NaN stays).
    let cap = |v: f64| if v > 1.0 { 1.0 } else { v };
    let c1 = cap(((a.x + h) * (a.x + h) + yz2) * a.p[2] * a.p[2]);
    let c2 = cap(((a.x - h) * (a.x - h) + yz2) * a.p[4] * a.p[4]);
    -(a.p[1] * (1.0 - c1) * (1.0 - c1) + a.p[3] * (1.0 - c2) * (1.0 - c2))
}

/// Two Gaussian blobs, at the origin and at (P0, 0, 0), against a threshold P3.
fn blob2(a: &Args) -> f64 {
    let k = a.p[1];
    let yz2 = a.y * a.y + a.z * a.z;
    let dx = a.x - a.p[0];
    let e = (-k * (a.x * a.x + yz2)).exp() + (-k * (dx * dx + yz2)).exp();
    a.p[3] - a.p[2] * e
}

/// Boy's surface, an immersion of the projective plane.
fn boy_surface(a: &Args) -> f64 {
    let (x, y, z) = (a.x, a.y, a.z);
    let (x2, y2, z2) = (x * x, y * y, z * z);
    let w = 1.0 - z;
    let rho = x2 + y2;
    let r2 = 2f64.sqrt();
    let r = 64.0 * w * w * w * z * z2 - 48.0 * w * w * z2 * (3.0 * x2 + 3.0 * y2 + 2.0 * z2)
        + 12.0
            * w
            * z
            * (27.0 * rho * rho - 24.0 * z2 * rho
                + 36.0 * r2 * y * z * (y2 - 3.0 * x2)
                + 4.0 * z2 * z2)
        + (9.0 * x2 + 9.0 * y2 - 2.0 * z2)
            * (-81.0 * rho * rho - 72.0 * z2 * rho
                + 108.0 * r2 * x * z * (x2 - 3.0 * y2)
                + 4.0 * z2 * z2);
    field(a.p[0], a.p[1] * r)
}

/// A comma: a curled tail joined to a ball, scale P0.
fn comma(a: &Args) -> f64 {
    let s = a.p[0];
    let (y, z) = (a.y, a.z);
    let x = off_axis(a.x, z, 0.0001);
    let theta = z.atan2(x);
    let rho = ((x + s / 4.0) * (x + s / 4.0) + z * z).sqrt();
    let tail = (theta / 2.0).cos() * s / 2.0
        - ((rho - 3.0 * s / 4.0) * (rho - 3.0 * s / 4.0) + y * y).sqrt();
    let tail = min(z, tail);
    let ball = s / 2.0 - ((x - s / 2.0) * (x - s / 2.0) + z * z + y * y).sqrt();
    -max(tail, ball)
}

/// Three crossed Gaussian ellipsoids, merged (the largest wins).
fn cross_ellipsoids(a: &Args) -> f64 {
    let [g1, g2, g3] = gaussians(a, a.p[0], a.p[1]);
    a.p[3] - a.p[2] * max(max(g1, g2), g3)
}

/// Two troughs crossed at right angles.
fn crossed_trough(a: &Args) -> f64 {
    field(a.p[0], a.x * a.x * a.z * a.z - a.y)
}

/// A cubic saddle.
fn cubic_saddle(a: &Args) -> f64 {
    let (x, y) = (a.x, a.y);
    field(a.p[0], -(x * x * x - y * y * y - a.z))
}

/// The cushion polynomial.
fn cushion_poly(a: &Args) -> f64 {
    let (y, z) = (a.y, a.z);
    let (x2, y2, z2) = (a.x * a.x, y * y, z * z);
    z2 * x2 - z2 * z2 - 2.0 * z * x2 + 2.0 * z2 * z + x2
        - z2
        - (x2 - z) * (x2 - z)
        - y2 * y2
        - 2.0 * x2 * y2
        - y2 * z2
        + 2.0 * y2 * z
        + y2
}

/// A cushion.
fn cushion(a: &Args) -> f64 {
    field(a.p[0], cushion_poly(a))
}

/// The devil's curve surface.
fn devils_curve(a: &Args) -> f64 {
    let (x2, y2, z2) = (a.x * a.x, a.y * a.y, a.z * a.z);
    let r = -(x2 * x2 + 2.0 * x2 * z2 - 0.36 * x2 - y2 * y2 + 0.25 * y2 + z2 * z2);
    field(a.p[0], r)
}

/// The devil's curve in the plane, swept or extruded.
fn devils_curve_2d(a: &Args) -> f64 {
    let (x, y) = sor(a, a.p[3], a.p[4], a.p[5]);
    let (x2, y2) = (x * x, y * y);
    let (sa, sb) = (a.p[1], a.p[2]);
    field(a.p[0], -(x2 * (x2 - sa * sa) - y2 * (y2 - sb * sb)))
}

/// Dupin's cyclide: a torus inverted in a sphere of radius P5.
fn dupin_cyclid(a: &Args) -> f64 {
    let (x, y, z) = (a.x, a.y, a.z);
    let (ma, mb, c, d, rr) = (a.p[1], a.p[2], a.p[3], a.p[4], a.p[5]);
    let q = rr * rr;
    let (aa, bb, cc, dd) = (ma * ma, mb * mb, c * c, d * d);
    let p1 = bb - dd - (c + ma) * (c + ma);
    let p2 = bb - dd - (c - ma) * (c - ma);
    let (x2, y2, z2) = (x * x, y * y, z * z);
    let s = x2 + y2 + z2;
    let l = c * x + d * y;
    let r = -(p1 * p2 * (x2 * x2 + y2 * y2 + z2 * z2)
        + 2.0 * p1 * p2 * (x2 * y2 + x2 * z2 + y2 * z2)
        + 2.0 * q * ((aa + bb - dd - cc) * (2.0 * c * x + 2.0 * d * y - q) - 4.0 * d * bb * y) * s
        + 4.0 * q * q * l * (l - q)
        + 4.0 * q * q * aa * y2
        + q * q * q * q);
    field(a.p[0], r)
}

/// An ellipsoid's scaled radius, 1 on its surface; P0..P2 are inverse half-axes.
fn ellipsoid(a: &Args) -> f64 {
    let (sx, sy, sz) = (a.x * a.p[0], a.y * a.p[1], a.z * a.p[2]);
    (sx * sx + sy * sy + sz * sz).sqrt()
}

/// Enneper's minimal surface, in POV-Ray's rendering of its polynomial.
fn enneper(a: &Args) -> f64 {
    let (x2, y2, z2) = (a.x * a.x, a.y * a.y, a.z * a.z);
    // POV-Ray's behaviour: z is pushed to +0.2 near the plane, but z² keeps the true z.
    let z = if a.z.abs() < 0.2 { 0.2 } else { a.z };
    // POV-Ray's behaviour: the terms its source writes as C integer divisions (2/3, 1/4, 2/9)
    // are zero, and so are left out.
    let r1 = (y2 - x2) / (2.0 * z) + 2.0 * z2 / 9.0;
    let r2 = (y2 - x2) / (4.0 * z);
    field(a.p[0], -(r1 * r1 * r1 - 6.0 * r2 * r2))
}

/// A flange cover: three crossed Gaussian ellipsoids, summed.
fn flange_cover(a: &Args) -> f64 {
    let [g1, g2, g3] = gaussians(a, a.p[0], a.p[1]);
    a.p[3] - a.p[2] * (g1 + g2 + g3)
}

/// The folium surface, of revolution about x.
fn folium_surface(a: &Args) -> f64 {
    let (n, v) = (a.p[1], a.p[2]);
    let r = (a.y * a.y + a.z * a.z) * (1.0 + (v - 4.0 * n) * a.x) + a.x * a.x * (1.0 + v);
    field(a.p[0], r)
}

/// The folium curve in the plane, swept or extruded (negated against the surface).
fn folium_surface_2d(a: &Args) -> f64 {
    let (x, y) = sor(a, a.p[3], a.p[4], a.p[5]);
    let (n, v) = (a.p[1], a.p[2]);
    field(
        a.p[0],
        -(y * y * (1.0 + (v - 4.0 * n) * x) + x * x * (1.0 + v)),
    )
}

/// A glob: a drop with a tail along x.
fn glob(a: &Args) -> f64 {
    let x2 = a.x * a.x;
    let x4 = x2 * x2;
    field(a.p[0], x4 * a.x / 2.0 + x4 / 2.0 - (a.y * a.y + a.z * a.z))
}

/// A heart.
fn heart(a: &Args) -> f64 {
    let (x2, y2, z2) = (a.x * a.x, a.y * a.y, a.z * a.z);
    let u = 2.0 * x2 + y2 + z2 - 1.0;
    let z3 = z2 * a.z;
    field(a.p[0], -(u * u * u - 0.1 * x2 * z3 - y2 * z3))
}

/// A torus wound with a helical thread, with grooves along the thread.
fn helical_torus(a: &Args) -> f64 {
    let p = a.p;
    let (major, loops, twist, amp, thresh, minor, fat, period, groove, phase) =
        (p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8], p[9]);
    let (y, z) = (a.y, a.z);
    let rho = (a.x * a.x + z * z).sqrt();
    let x = off_axis(a.x, z, 1e-6);
    let phi = x.atan2(z);
    let tau = (rho - major).atan2(y);
    let d = ((rho - major) * (rho - major) + y * y).sqrt();
    let mut theta = (loops * phi + twist * tau) % (2.0 * PI);
    if theta < 0.0 {
        theta += 2.0 * PI;
    }
    let g = ((theta - PI) * groove).atan2(d - minor);
    let w = amp * (period * g + phase * phi).cos() + thresh;
    let u = thresh + minor - major - rho;
    let w = w - min(
        ((d - minor) * (d - minor) + (theta - PI) * (theta - PI) * fat).sqrt(),
        d + minor,
    );
    -max(u, w)
}

/// One or more helices about y: P0 of them, period P1, on a circle of radius P3, with a
/// cross-section of radius P2, shape P5 and rotation P6.
fn helix1(a: &Args) -> f64 {
    let p = a.p;
    let (count, period, minor, major, shape, t, rot) = (p[0], p[1], p[2], p[3], p[4], p[5], p[6]);
    let rho = (a.x * a.x + a.z * a.z).sqrt();
    let x = off_axis(a.x, a.z, 1e-6);
    let mut theta = (count * a.z.atan2(x) + a.y * period * count) % (2.0 * PI);
    if theta < 0.0 {
        theta += 2.0 * PI;
    }
    let mut zz = (theta - PI) / shape / (period * count);
    let mut xx = rho - major;
    if t != 1.0 && rot != 0.0 {
        let (s, c) = (rot * PI / 180.0).sin_cos();
        (xx, zz) = (xx * c - zz * s, xx * s + zz * c);
    }
    -minor + min(major + rho, section(xx, zz, t))
}

/// A single helix about y: period P1, cross-section radius P2 and shape P5, on a circle of
/// radius P3.
fn helix2(a: &Args) -> f64 {
    let (period, minor, major, t) = (a.p[1], a.p[2], a.p[3], a.p[5]);
    // POV-Ray's behaviour: P6, the documented cross-section rotation, is never read.
    let (s, c) = (period * a.y).sin_cos();
    let (x0, z0) = (a.x - major * c, a.z - major * s);
    section(x0 * c + z0 * s, -x0 * s + z0 * c, t) - minor
}

/// The point's place in a hexagonal cell of the xy plane: (a, b) from the cell's nearest
/// centre, and the angle of that offset.
fn hex_cell(a: &Args) -> (f64, f64, f64) {
    let h = 3f64.sqrt() / 2.0;
    let mut u = ((a.x.abs() % 3f64.sqrt()) - h).abs();
    let mut v = ((a.y.abs() % 3.0) - 1.5).abs();
    let (u2, v2) = (h - u, 1.5 - v);
    if u * u + v * v > u2 * u2 + v2 * v2 {
        (u, v) = (u2, v2);
    }
    (u, v, v.atan2(u))
}

/// Hexagonal cells in the xy plane, measured across x.
fn hex_x(a: &Args) -> f64 {
    let (u, v, theta) = hex_cell(a);
    if theta < PI / 6.0 {
        u
    } else {
        (PI / 3.0).cos() * u + (PI / 3.0).sin() * v
    }
}

/// Hexagonal cells in the xy plane, measured across y.
fn hex_y(a: &Args) -> f64 {
    let (u, v, theta) = hex_cell(a);
    if theta < PI / 6.0 {
        v
    } else {
        (-(PI / 3.0).sin() * u + (PI / 3.0).cos() * v).abs()
    }
}

/// A heterogeneous multifractal of noise: each octave's contribution scaled by the sum so
/// far, `trunc(P4)` times.
fn hetero_mf(a: &Args) -> f64 {
    let (h, lac, octaves, offset, t) = (a.p[0], a.p[1], a.p[2], a.p[3], a.p[4]);
    let g = generator_code(a.p[5]);
    let powers = c_int(t);
    let mut q = DVec3::new(a.x, a.y, a.z);
    let mut sum = snoise(q, g) + offset;
    q *= lac;
    let w = lac.powf(-h);
    let mut weight = w;
    let mut i = 1;
    while (i as f64) < octaves {
        let mut inc = (snoise(q, g) + offset) * weight;
        for _ in 0..powers {
            inc *= sum;
        }
        sum += inc;
        q *= lac;
        weight *= w;
        i += 1;
    }
    let rest = octaves - c_int(octaves) as f64;
    if rest != 0.0 {
        let inc = (snoise(q, g) + offset) * weight;
        sum += rest * inc * sum;
    }
    sum
}

/// Hunt's surface.
fn hunt_surface(a: &Args) -> f64 {
    let (x2, y2, z2) = (a.x * a.x, a.y * a.y, a.z * a.z);
    let s = x2 + y2 + z2 - 13.0;
    let t = 3.0 * x2 + y2 - 4.0 * z2 - 12.0;
    field(a.p[0], -(4.0 * s * s * s + 27.0 * t * t))
}

/// A hyperbolic torus.
fn hyperbolic_torus(a: &Args) -> f64 {
    let (ma, mb) = (a.p[1] * a.p[1], a.p[2] * a.p[2]);
    let (x2, y2, z2) = (a.x * a.x, a.y * a.y, a.z * a.z);
    let r = -(x2 * x2 + 2.0 * x2 * y2 - 2.0 * x2 * z2 - 2.0 * (ma + mb) * x2 + y2 * y2
        - 2.0 * y2 * z2
        + 2.0 * (ma - mb) * y2
        + z2 * z2
        + 2.0 * (ma + mb) * z2
        + (ma - mb) * (ma - mb));
    field(a.p[0], r)
}

/// Three crossed Gaussian ellipsoids, intersected (the smallest wins).
fn isect_ellipsoids(a: &Args) -> f64 {
    let [g1, g2, g3] = gaussians(a, a.p[0], a.p[1]);
    a.p[3] - a.p[2] * min(min(g1, g2), g3)
}

/// The kampyle of Eudoxus, of revolution about x.
fn kampyle_of_eudoxus(a: &Args) -> f64 {
    let (d, c) = (a.p[1], a.p[2]);
    let x2 = a.x * a.x;
    let r = -((a.y * a.y + a.z * a.z) - c * c * x2 * x2 + c * c * d * d * x2);
    field(a.p[0], r)
}

/// The kampyle of Eudoxus in the plane, swept or extruded.
fn kampyle_of_eudoxus_2d(a: &Args) -> f64 {
    let (x, y) = sor(a, a.p[3], a.p[4], a.p[5]);
    let (d, c) = (a.p[1], a.p[2]);
    let x2 = x * x;
    // POV-Ray's behaviour: the last term is c³·a·X², not the 3-D version's c²·a²·X².
    let r = -(y * y - c * c * x2 * x2 + c * c * d * c * x2);
    field(a.p[0], r)
}

/// A Klein bottle.
fn klein_bottle(a: &Args) -> f64 {
    let (x, y, z) = (a.x, a.y, a.z);
    let s = x * x + y * y + z * z;
    let m = s - 2.0 * y - 1.0;
    field(
        a.p[0],
        -((s + 2.0 * y - 1.0) * (m * m - 8.0 * z * z) + 16.0 * x * z * m),
    )
}

/// Kummer's surface, first version.
fn kummer_surface_v1(a: &Args) -> f64 {
    let (x2, y2, z2) = (a.x * a.x, a.y * a.y, a.z * a.z);
    let r = -(x2 * x2 + y2 * y2 + z2 * z2 - x2 - y2 - z2 - x2 * y2 - x2 * z2 - y2 * z2 + 1.0);
    field(a.p[0], r)
}

/// Kummer's surface, second version, with rod width, divergence and an xyz term.
fn kummer_surface_v2(a: &Args) -> f64 {
    let (x2, y2, z2) = (a.x * a.x, a.y * a.y, a.z * a.z);
    let r = -(x2 * x2
        + y2 * y2
        + z2 * z2
        + a.p[1] * (x2 + y2 + z2)
        + a.p[2] * (x2 * y2 + x2 * z2 + y2 * z2)
        + a.p[3] * a.x * a.y * a.z
        - 1.0);
    field(a.p[0], r)
}

/// The lemniscate of Gerono, of revolution about x.
fn lemniscate_of_gerono(a: &Args) -> f64 {
    let x2 = a.x * a.x;
    field(a.p[0], -(x2 * x2 - x2 + a.y * a.y + a.z * a.z))
}

/// The lemniscate of Gerono in the plane, swept or extruded.
fn lemniscate_of_gerono_2d(a: &Args) -> f64 {
    let (x, y) = sor(a, a.p[3], a.p[4], a.p[5]);
    let (s, w) = (a.p[1], a.p[2]);
    let x2 = x * x;
    field(a.p[0], -(y * y - w * w * s * s * x2 + w * w * x2 * x2))
}

/// A woven mesh of threads along x and z in the xz plane, bobbing up and down.
fn mesh1(a: &Args) -> f64 {
    let (sx, sz, t, amp, u) = (a.p[0], a.p[1], a.p[2], a.p[3], a.p[4]);
    let (x, y, z) = (a.x, a.y, a.z);
    // v wrapped into [0, 2m).
    let wrap = |v: f64, m: f64| {
        let w = v % (2.0 * m);
        if w < 0.0 { w + 2.0 * m } else { w }
    };
    let (cz, cx) = ((PI / sz * z).cos(), (PI / sx * x).cos());
    let thread = |d: f64, e: f64| -(e * e + d * d).sqrt();
    let t1 = thread((wrap(x, sx) - sx).abs() * t, (y - amp * cz) * u);
    let t2 = thread((wrap(x - sx, sx) - sx).abs() * t, (y + amp * cz) * u);
    let t3 = thread((wrap(z, sz) - sz).abs() * t, (y + amp * cx) * u);
    let t4 = thread((wrap(z - sz, sz) - sz).abs() * t, (y - amp * cx) * u);
    -max(t4, max(t3, max(t2, t1)))
}

/// A mitre.
fn mitre(a: &Args) -> f64 {
    let (x2, y2, z2) = (a.x * a.x, a.y * a.y, a.z * a.z);
    field(a.p[0], -(4.0 * x2 * (x2 + y2 + z2) - y2 * (1.0 - y2 - z2)))
}

/// A nodal cubic.
fn nodal_cubic(a: &Args) -> f64 {
    let (y, z) = (a.y, a.z);
    field(a.p[0], -(y * y * y + z * z * z - 6.0 * y * z))
}

/// "Odd", documented as its own surface.
fn odd(a: &Args) -> f64 {
    // POV-Ray's behaviour: f_odd is the cushion, term for term.
    field(a.p[0], cushion_poly(a))
}

/// The ovals of Cassini, of revolution about y.
fn ovals_of_cassini(a: &Args) -> f64 {
    let (ma, b, k) = (a.p[1], a.p[2], a.p[3]);
    let xz2 = a.x * a.x + a.z * a.z;
    let s = xz2 + a.y * a.y + ma * ma;
    field(a.p[0], -(s * s - k * ma * ma * xz2 - b * b))
}

/// A paraboloid opening up y.
fn paraboloid(a: &Args) -> f64 {
    field(a.p[0], -(a.x * a.x - a.y + a.z * a.z))
}

/// A parabolic torus.
fn parabolic_torus(a: &Args) -> f64 {
    let (ma, mb) = (a.p[1] * a.p[1], a.p[2] * a.p[2]);
    let z = a.z;
    let (x2, y2) = (a.x * a.x, a.y * a.y);
    let r = -(x2 * x2 + 2.0 * x2 * y2 - 2.0 * x2 * z - (ma + mb) * x2 + y2 * y2 - 2.0 * y2 * z
        + (ma - mb) * y2
        + z * z
        + (ma + mb) * z
        + (ma - mb) * (ma - mb));
    field(a.p[0], r)
}

/// The polar angle from +y, 0..π.
fn ph(a: &Args) -> f64 {
    (a.x * a.x + a.z * a.z).sqrt().atan2(a.y)
}

/// A pillow.
fn pillow(a: &Args) -> f64 {
    let (x2, y2, z2) = (a.x * a.x, a.y * a.y, a.z * a.z);
    field(a.p[0], x2 * x2 + y2 * y2 + z2 * z2 - (x2 + y2 + z2))
}

/// The piriform, a pear of revolution about x; the only clamped field negated after the clamp.
fn piriform(a: &Args) -> f64 {
    let x2 = a.x * a.x;
    -field(a.p[0], -(x2 * x2 - x2 * a.x + a.y * a.y + a.z * a.z))
}

/// The piriform in the plane, swept or extruded.
fn piriform_2d(a: &Args) -> f64 {
    let (x, y) = sor(a, a.p[4], a.p[5], a.p[6]);
    let (s1, s2, f) = (a.p[1], a.p[2], a.p[3]);
    let x2 = x * x;
    field(
        a.p[0],
        -(y * y - s1 * f * f * x2 * x - s2 * f * f * x2 * x2),
    )
}

/// The polynomial of degree four in y that the polynomial tubes share: P0..P4 in `c`.
fn quartic_in_y(c: &[f64], y: f64) -> f64 {
    c[0] + c[1] * y + c[2] * y * y + c[3] * y * y * y + c[4] * y * y * y * y
}

/// A surface of revolution about y whose radius is a quartic in y (not below -5).
fn poly4(a: &Args) -> f64 {
    let t = quartic_in_y(a.p, a.y);
    let t = if t < -5.0 { -5.0 } else { t };
    (a.x * a.x + a.z * a.z).sqrt() - t
}

/// P0 tubes around y, spaced 2π/P0 apart, at a distance from the axis that is a quartic in y
/// (P1..P5); the distance to the nearest.
fn polytubes(a: &Args) -> f64 {
    let n = a.p[0];
    let rho = quartic_in_y(&a.p[1..], a.y);
    let mut m = -10000.0;
    for i in 0..c_int(n) {
        let (s, c) = (2.0 * PI / n * i as f64).sin_cos();
        let (dx, dz) = (a.x - rho * s, a.z - rho * c);
        m = max(m, -(dx * dx + dz * dz).sqrt());
    }
    -m
}

/// An orbital of the hydrogen atom (P0 unused).
fn quantum(a: &Args) -> f64 {
    let (y, z) = (a.y, a.z);
    let x = off_axis(a.x, z, 1e-6);
    let rho = (x * x + z * z).sqrt();
    let c = rho.atan2(y).cos();
    let r = 2.0 * (rho * rho + y * y).sqrt();
    let t = r * r * (-r * 0.33333333).exp() * (3.0 * c * c - 1.0);
    -0.1 * (t * t - 12.0)
}

/// A quartic paraboloid opening up y.
fn quartic_paraboloid(a: &Args) -> f64 {
    let (x2, z2) = (a.x * a.x, a.z * a.z);
    field(a.p[0], -(x2 * x2 + z2 * z2 - a.y))
}

/// A quartic saddle.
fn quartic_saddle(a: &Args) -> f64 {
    let (x2, z2) = (a.x * a.x, a.z * a.z);
    field(a.p[0], -(x2 * x2 - z2 * z2 - a.y))
}

/// A quartic cylinder along y, bulging into an egg (diameter P1, width P2).
fn quartic_cylinder(a: &Args) -> f64 {
    let (d, w) = (a.p[1], a.p[2]);
    let q = a.x * a.x + a.z * a.z;
    field(a.p[0], -(q * a.y * a.y + w * w * q - w * w * d * d))
}

/// The distance from the origin.
fn r(a: &Args) -> f64 {
    (a.x * a.x + a.y * a.y + a.z * a.z).sqrt()
}

/// Ridged fractal noise: octaves of `|noise - P4|`, each at frequency λⁱ (P0) and amplitude
/// ωⁱ (P1), averaged.
fn ridge(a: &Args) -> f64 {
    let (lambda, octaves, omega, offset, ridge) = (a.p[0], a.p[1], a.p[2], a.p[3], a.p[4]);
    let g = generator_code(a.p[5]);
    let p = DVec3::new(a.x, a.y, a.z);
    let n = c_int(octaves);
    let rs = 1.0 / max(ridge, 1.0 - ridge);
    let s = 1.0 / max(offset, 1.0 - offset);
    let v = |q: DVec3| (noise::noise(q, g) - ridge).abs() * rs - offset;
    let mut value = v(p);
    let mut total = 1.0;
    let (mut l, mut o) = (lambda, omega);
    for _ in 2..=n {
        value += o * v(p * l);
        total += o;
        l *= lambda;
        o *= omega;
    }
    let rest = octaves - n as f64;
    if rest != 0.0 {
        value += o * v(p * l) * rest;
        total += o * rest;
    }
    value * s / total
}

/// Musgrave's ridged multifractal: each octave's ridge weighted by the one before.
///
/// The octave weights are `(Lⁱ)^-H` from this call's H (P0) and lacunarity (P1). POV-Ray takes
/// them from the first call of each declared function instead, whatever later calls pass; see
/// the note at `TABLE`.
fn ridged_mf(a: &Args) -> f64 {
    let (h, lac, octaves, offset, gain) = (a.p[0], a.p[1], a.p[2], a.p[3], a.p[4]);
    let g = generator_code(a.p[5]);
    let ridge = |q: DVec3| offset - snoise(q, g).abs();
    let mut q = DVec3::new(a.x, a.y, a.z);
    let mut s = ridge(q);
    s *= s;
    let mut result = s;
    let mut frequency = 1.0;
    let mut i = 1;
    while (i as f64) < octaves {
        q *= lac;
        frequency *= lac;
        let w = (s * gain).clamp(0.0, 1.0);
        s = ridge(q);
        s = s * s * w;
        result += s * frequency.powf(-h);
        i += 1;
    }
    result
}

/// A box of half-sizes P1..P3 with its edges rounded by radius P0: a distance, 0 on it.
fn rounded_box(a: &Args) -> f64 {
    let r = a.p[0];
    let axis = |v: f64, s: f64| {
        let up = if v < s - r { 0.0 } else { v - (s - r) };
        let dn = if v > r - s { 0.0 } else { (r - s) - v };
        max(dn, up)
    };
    let (dx, dy, dz) = (axis(a.x, a.p[1]), axis(a.y, a.p[2]), axis(a.z, a.p[3]));
    // POV-Ray's behaviour: the distance is 1e-6 short.
    -r + (dx * dx + dy * dy + dz * dz).sqrt() - 1e-6
}

/// A sphere of radius P0: a distance.
fn sphere(a: &Args) -> f64 {
    -a.p[0] + r(a)
}

/// Spikes: a ball less three crossed Gaussian ellipsoids.
fn spikes(a: &Args) -> f64 {
    let (size, round, fat) = (a.p[2], a.p[3], a.p[4]);
    let [g1, g2, g3] = gaussians(a, a.p[0], a.p[1]);
    let ball = fat * (-round * (a.x * a.x + a.y * a.y + a.z * a.z)).exp();
    -size * (ball - g1 - g2 - g3)
}

/// A height field in y of damped cosine spikes.
fn spikes_2d(a: &Args) -> f64 {
    let (h, fx, fz, decay) = (a.p[0], a.p[1], a.p[2], a.p[3]);
    let (x, z) = (a.x, a.z);
    -(h * (fx * x).cos() * (fz * z).cos() * (-decay * (x * x + z * z)).exp() - a.y)
}

/// A flat spiral in the xz plane: windings P0 apart, thickness P1, out to radius P2, with
/// cross-section shape P5.
fn spiral(a: &Args) -> f64 {
    let (gap, thick, outer, t) = (a.p[0], a.p[1], a.p[2], a.p[5]);
    let (y, z) = (a.y, a.z);
    let rho = (a.x * a.x + z * z).sqrt();
    let x = off_axis(a.x, z, 1e-6);
    let rho = rho + gap * z.atan2(x) / (2.0 * PI);
    let mut c = rho % gap - gap / 2.0;
    if t == 1.0 {
        c = (c * c + y * y).sqrt();
    } else if t != 0.0 {
        let e = 2.0 / t;
        c = (c.abs().powf(e) + y.abs().powf(e)).powf(1.0 / e);
    } else {
        c = max(c.abs(), y.abs());
    }
    let r = (x * x + y * y + z * z).sqrt();
    -min(outer - r, thick - min(c, r))
}

/// Steiner's Roman surface.
fn steiners_roman(a: &Args) -> f64 {
    let (x2, y2, z2) = (a.x * a.x, a.y * a.y, a.z * a.z);
    field(a.p[0], -(x2 * y2 + x2 * z2 + y2 * z2 + a.x * a.y * a.z))
}

/// The strophoid, of revolution about x.
fn strophoid(a: &Args) -> f64 {
    let (s, b, f) = (a.p[1], a.p[2], a.p[3]);
    let (x, k) = (a.x, f * f);
    let r = -((b - x) * (a.y * a.y + a.z * a.z) - k * s * x * x - k * x * x * x);
    field(a.p[0], r)
}

/// The strophoid in the plane, swept or extruded.
fn strophoid_2d(a: &Args) -> f64 {
    let (x, y) = sor(a, a.p[4], a.p[5], a.p[6]);
    let (s, b, f) = (a.p[1], a.p[2], a.p[3]);
    let k = f * f;
    field(a.p[0], -((b - x) * y * y - k * s * x * x - k * x * x * x))
}

/// A superellipsoid with east-west exponent P0 and north-south exponent P1, positive inside.
fn superellipsoid(a: &Args) -> f64 {
    let (ew, ns) = (a.p[0], a.p[1]);
    let xy = a.x.abs().powf(2.0 / ew) + a.y.abs().powf(2.0 / ew);
    1.0 - (xy.powf(ew / ns) + a.z.abs().powf(2.0 / ns)).powf(ns / 2.0)
}

/// The longitude about y: 0 towards +z, π/2 towards +x.
fn th(a: &Args) -> f64 {
    a.x.atan2(a.z)
}

/// A torus about y, radii P0 and P1: a distance.
fn torus(a: &Args) -> f64 {
    let d = (a.x * a.x + a.z * a.z).sqrt() - a.p[0];
    (d * d + a.y * a.y).sqrt() - a.p[1]
}

/// A torus about y as a quartic.
fn torus2(a: &Args) -> f64 {
    let (ma, mb) = (a.p[1] * a.p[1], a.p[2] * a.p[2]);
    let (x2, y2, z2) = (a.x * a.x, a.y * a.y, a.z * a.z);
    let r = -(x2 * x2 + y2 * y2 + z2 * z2 + 2.0 * x2 * y2 + 2.0 * x2 * z2 + 2.0 * y2 * z2
        - 2.0 * (ma + mb) * x2
        + 2.0 * (ma - mb) * y2
        - 2.0 * (ma + mb) * z2
        + (ma - mb) * (ma - mb));
    field(a.p[0], r)
}

/// A torus gumdrop.
fn torus_gumdrop(a: &Args) -> f64 {
    let (x2, yz2) = (a.x * a.x, a.y * a.y + a.z * a.z);
    let r = -(4.0 * (x2 * x2 + yz2 * yz2) + 17.0 * x2 * yz2 - 20.0 * (x2 + yz2) + 17.0);
    field(a.p[0], r)
}

/// Whitney's umbrella.
fn umbrella(a: &Args) -> f64 {
    field(a.p[0], -(a.x * a.x - a.y * a.z * a.z))
}

/// The witch of Agnesi, of revolution about y.
fn witch_of_agnesi(a: &Args) -> f64 {
    let w = a.p[1];
    field(a.p[0], -(w * (a.y - 1.0) + (a.x * a.x + a.z * a.z) * a.y))
}

/// The witch of Agnesi in the plane, swept or extruded.
fn witch_of_agnesi_2d(a: &Args) -> f64 {
    let (x, y) = sor(a, a.p[3], a.p[4], a.p[5]);
    let (s, h) = (a.p[1], a.p[2]);
    field(a.p[0], -(s * s * y + x * x * y - h))
}

/// Solid noise, 0..1, with the generator of the scene where the function was declared.
fn noise3d(a: &Args) -> f64 {
    noise::noise(DVec3::new(a.x, a.y, a.z), a.scene_noise)
}

/// Solid noise, 0..1, with the generator its parameter names (`(int)P0 & 3`).
fn noise_generator(a: &Args) -> f64 {
    noise::noise(DVec3::new(a.x, a.y, a.z), generator_code(a.p[0]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_holds_every_number_from_0_to_78_in_order() {
        assert_eq!(TABLE.len(), 79);
        for (i, e) in TABLE.iter().enumerate() {
            assert_eq!(e.number as usize, i, "{}", e.name);
        }
        assert!(Internal::new(79.0, Generator::default()).is_none());
    }

    #[test]
    fn a_generator_code_keeps_its_two_low_bits() {
        use Generator::*;
        for (code, g) in [
            (0.0, Original),
            (1.0, Original),
            (2.0, RangeCorrected),
            (3.0, Perlin),
            (4.0, Original),
            (7.0, Perlin),
            (-1.0, Perlin),
            (-2.9, RangeCorrected),
            (f64::NAN, Original),
        ] {
            assert_eq!(generator_code(code), g, "{code}");
        }
    }
}
