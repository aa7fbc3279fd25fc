//! The local lighting terms of POV-Ray 3.7: ambient, Lambert diffuse with brilliance, Phong and
//! Blinn ("specular") highlights, metallic tinting, and the opacity that scales ambient and
//! diffuse on transparent surfaces. Pure functions of vectors and colours.

use glam::DVec3;

use crate::scene::material::Irid;
use crate::scene::pattern::noise::Octaves;
use crate::scene::{Finish, Rgbft, Settings};

/// How much of the surface's own colour shows: POV-Ray 3.7 uses `1 - filter - transmit`;
/// legacy scenes `1 - (filter * max(colour) + transmit)`.
pub fn opacity(c: &Rgbft, legacy: bool) -> f64 {
    if legacy {
        1.0 - (c.filter * c.rgb.max_element() + c.transmit)
    } else {
        1.0 - c.filter - c.transmit
    }
}

/// `colour * ambient * ambient_light * opacity`, plus emission (not scaled by ambient_light).
pub fn ambient(c: &Rgbft, f: &Finish, ambient_light: DVec3, att: f64) -> DVec3 {
    c.rgb * (f.ambient * ambient_light + f.emission) * att
}

/// Lambert diffuse: `diffuse * cos^brilliance * opacity * colour * light`.
pub fn diffuse(c: &Rgbft, f: &Finish, cos_l: f64, att: f64, light: DVec3) -> DVec3 {
    let k = if f.brilliance == 1.0 {
        cos_l
    } else {
        cos_l.powf(f.brilliance)
    };
    c.rgb * light * (f.diffuse * k * att)
}

/// POV-Ray's metallic tint for a highlight: the highlight takes on the surface colour, less so
/// at grazing angles.
pub fn metallic_tint(metallic: f64, colour: DVec3, cos: f64) -> DVec3 {
    if metallic == 0.0 {
        return DVec3::ONE;
    }
    let x = cos.clamp(-1.0, 1.0).acos() / std::f64::consts::FRAC_PI_2;
    let f = (0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903).clamp(0.0, 1.0);
    DVec3::ONE + (colour - DVec3::ONE) * (metallic * (1.0 - f))
}

/// Phong: `phong * (R . L)^phong_size` with `R` the mirror of the view direction `d`.
pub fn phong(f: &Finish, d: DVec3, n: DVec3, l: DVec3) -> f64 {
    if f.phong == 0.0 {
        return 0.0;
    }
    let r = d - n * (2.0 * d.dot(n));
    let c = r.dot(l);
    if c <= 0.0 || (f.phong_size >= 60.0 && c <= 0.0008) {
        return 0.0;
    }
    f.phong * c.powf(f.phong_size)
}

/// Blinn: `specular * (H . N)^(1/roughness)` with `H` halfway between the light and the eye.
pub fn specular(f: &Finish, d: DVec3, n: DVec3, l: DVec3) -> f64 {
    if f.specular == 0.0 {
        return 0.0;
    }
    let h = l - d;
    let len = h.length();
    if len == 0.0 {
        return 0.0;
    }
    let c = h.dot(n) / len;
    if c <= 0.0 {
        return 0.0;
    }
    f.specular * c.powf(1.0 / f.roughness)
}

/// The thin film's factor on one light's diffuse and highlights, per channel: the film's
/// thickness (varied by POV-Ray's turbulence of 5 octaves at the world point `p`) over the
/// light's and the viewer's paths through it, against each channel's wavelength.
pub fn iridescence(irid: &Irid, n: DVec3, l: DVec3, d: DVec3, p: DVec3, s: &Settings) -> DVec3 {
    let mut thickness = irid.thickness;
    if irid.turbulence != 0.0 {
        let t = Octaves::new(5.0, 0.5, 2.0).scalar(p, s.noise_generator);
        thickness *= 1.0 + (2.0 * t - 1.0) * irid.turbulence;
    }
    let phase = std::f64::consts::TAU * thickness * (n.dot(l).abs() + n.dot(d).abs());
    let w = s.irid_wavelength;
    DVec3::new(
        1.0 + irid.amount * (phase / w.x).cos(),
        1.0 + irid.amount * (phase / w.y).cos(),
        1.0 + irid.amount * (phase / w.z).cos(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rgb(r: f64, g: f64, b: f64) -> Rgbft {
        Rgbft::rgb(DVec3::new(r, g, b))
    }

    #[test]
    fn ambient_scales_by_finish_global_light_and_opacity() {
        // POV-Ray measured: ambient_light <.5,1,2>, ambient .3, colour <1,.5,.25> -> .15 each.
        let f = Finish {
            ambient: DVec3::splat(0.3),
            ..Finish::default()
        };
        let a = ambient(&rgb(1.0, 0.5, 0.25), &f, DVec3::new(0.5, 1.0, 2.0), 1.0);
        assert!((a - DVec3::splat(0.15)).length() < 1e-12);
    }

    #[test]
    fn opacity_of_filter_and_transmit() {
        let c = Rgbft {
            rgb: DVec3::new(1.0, 0.5, 0.25),
            filter: 0.2,
            transmit: 0.3,
        };
        assert!((opacity(&c, false) - 0.5).abs() < 1e-12);
        // Legacy: 1 - (0.2 * 1 + 0.3).
        assert!((opacity(&c, true) - 0.5).abs() < 1e-12);
        let c = Rgbft {
            rgb: DVec3::new(0.5, 0.5, 0.5),
            filter: 0.5,
            transmit: 0.25,
        };
        // 3.7: 0.25; legacy: 1 - (0.25 + 0.25) = 0.5 (POV-Ray measured 0.25 vs 0.375 for its case).
        assert!((opacity(&c, false) - 0.25).abs() < 1e-12);
        assert!((opacity(&c, true) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn lambert_diffuse_with_brilliance() {
        let f = Finish::default(); // diffuse 0.6
        let d = diffuse(&rgb(1.0, 1.0, 1.0), &f, 0.5, 1.0, DVec3::ONE);
        assert!((d.x - 0.3).abs() < 1e-12);
        let f2 = Finish {
            brilliance: 2.0,
            ..Finish::default()
        };
        let d = diffuse(&rgb(1.0, 1.0, 1.0), &f2, 0.5, 1.0, DVec3::ONE);
        assert!((d.x - 0.15).abs() < 1e-12);
    }

    #[test]
    fn phong_at_forty_five_degrees() {
        // POV-Ray measured: phong 1, phong_size 2, light at 45 degrees from the mirror direction
        // gives 0.5.
        let f = Finish {
            phong: 1.0,
            phong_size: 2.0,
            ..Finish::default()
        };
        let n = DVec3::Y;
        let d = -DVec3::Y; // looking straight down: the mirror direction is up
        let l = DVec3::new(1.0, 1.0, 0.0).normalize();
        assert!((phong(&f, d, n, l) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn specular_uses_the_half_vector() {
        // roughness 0.5 (exponent 2), light 45 degrees off the view axis: cos(22.5)^2.
        let f = Finish {
            specular: 1.0,
            roughness: 0.5,
            ..Finish::default()
        };
        let n = DVec3::Y;
        let d = -DVec3::Y;
        let l = DVec3::new(1.0, 1.0, 0.0).normalize();
        let want = 22.5f64.to_radians().cos().powi(2);
        assert!((specular(&f, d, n, l) - want).abs() < 1e-12);
    }

    #[test]
    fn highlights_vanish_behind_the_surface() {
        let f = Finish {
            phong: 1.0,
            specular: 1.0,
            ..Finish::default()
        };
        let n = DVec3::Y;
        let d = DVec3::new(1.0, -1.0, 0.0).normalize();
        let l = -DVec3::Y;
        assert_eq!(phong(&f, d, n, l), 0.0);
        assert_eq!(specular(&f, d, n, l), 0.0);
    }

    #[test]
    fn metallic_zero_leaves_highlights_white() {
        assert_eq!(
            metallic_tint(0.0, DVec3::new(1.0, 0.0, 0.0), 0.5),
            DVec3::ONE
        );
        let t = metallic_tint(1.0, DVec3::new(1.0, 0.0, 0.0), 1.0);
        assert!(t.y < 0.1 && (t.x - 1.0).abs() < 1e-12);
    }
}
