//! Reflection, refraction (Snell's law, total internal reflection) and Fresnel reflectance.

use glam::DVec3;

/// Mirror `d` about the unit normal `n`.
pub fn reflect(d: DVec3, n: DVec3) -> DVec3 {
    d - n * (2.0 * d.dot(n))
}

/// The mirror direction of `d` about the shading normal `n`, kept on the viewer's side of the
/// surface whose untilted normal is `raw` (both facing the viewer), as POV-Ray keeps it: a
/// direction that a tilted normal sends under the surface is, if it is also under the tilted
/// normal's plane, the mirror about `raw` instead, else mirrored back up about `raw`.
pub fn reflect_above(d: DVec3, n: DVec3, raw: DVec3) -> DVec3 {
    let r = reflect(d, n);
    let below = r.dot(raw);
    if below >= 0.0 {
        return r;
    }
    let fixed = if r.dot(n) < 0.0 {
        reflect(d, raw)
    } else {
        r - raw * (2.0 * below)
    };
    fixed.normalize_or(r)
}

/// Snell's law for unit `d` arriving at a surface with unit normal `n` facing it
/// (`d . n < 0`), with `eta` = n_from / n_to. `None` on total internal reflection.
/// (Heckbert's form, as POV-Ray uses.)
pub fn refract(d: DVec3, n: DVec3, eta: f64) -> Option<DVec3> {
    let c = -d.dot(n);
    let k = 1.0 + eta * eta * (c * c - 1.0);
    if k < 0.0 {
        return None;
    }
    Some((d * eta + n * (eta * c - k.sqrt())).normalize())
}

/// Unpolarised Fresnel reflectance for cosine of incidence `cos_i` and relative index
/// `n = n_to / n_from`; 1 beyond the critical angle.
pub fn fresnel(cos_i: f64, n: f64) -> f64 {
    let c = cos_i.abs();
    let g2 = n * n + c * c - 1.0;
    if g2 <= 0.0 {
        return 1.0;
    }
    let g = g2.sqrt();
    let a = (g - c) / (g + c);
    let b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
    (0.5 * a * a * (1.0 + b * b)).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reflection_keeps_the_angle() {
        let d = DVec3::new(1.0, -1.0, 0.0).normalize();
        let r = reflect(d, DVec3::Y);
        assert!((r - DVec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-15);
    }

    #[test]
    fn refraction_obeys_snell() {
        // 30 degrees in air into glass (1.5): sin t = sin 30 / 1.5.
        let d = DVec3::new(30f64.to_radians().sin(), -30f64.to_radians().cos(), 0.0);
        let t = refract(d, DVec3::Y, 1.0 / 1.5).unwrap();
        assert!((t.x - 0.5 / 1.5).abs() < 1e-12);
        assert!(t.y < 0.0);
        assert!((t.length() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn total_internal_reflection_at_a_glass_air_boundary() {
        // Critical angle of glass (1.5) to air: asin(1/1.5) = 41.8 degrees.
        let at = |deg: f64| {
            let a = deg.to_radians();
            DVec3::new(a.sin(), -a.cos(), 0.0)
        };
        assert!(refract(at(41.0), DVec3::Y, 1.5).is_some());
        assert!(refract(at(42.5), DVec3::Y, 1.5).is_none());
        // Beyond the critical angle Fresnel reflects everything.
        assert_eq!(fresnel(at(42.5).y, 1.0 / 1.5), 1.0);
    }

    #[test]
    fn fresnel_matches_textbook_values_for_glass() {
        // Normal incidence: ((n-1)/(n+1))^2 = 0.04 for n = 1.5.
        assert!((fresnel(1.0, 1.5) - 0.04).abs() < 1e-12);
        // 60 degrees: average of Rs 0.1766 and Rp 0.0018 = 0.0892.
        assert!((fresnel(0.5, 1.5) - 0.0892).abs() < 5e-4);
        // Grazing: everything reflects.
        assert!(fresnel(1e-9, 1.5) > 0.999);
    }

    #[test]
    fn a_tilted_reflection_stays_above_the_surface() {
        let raw = DVec3::Y;
        // Untilted, or tilted a little: the plain mirror direction.
        let d = DVec3::new(1.0, -1.0, 0.0).normalize();
        assert_eq!(reflect_above(d, raw, raw), reflect(d, raw));
        // Tilted so far that the mirror direction dives under the surface while staying above
        // the tilted plane: mirrored back up about the untilted normal.
        let d = DVec3::new(1.0, -0.2, 0.0).normalize();
        let n = DVec3::new(0.0, 0.05, 1.0).normalize();
        let r = reflect(d, n);
        assert!(r.dot(raw) < 0.0 && r.dot(n) >= 0.0);
        let up = reflect_above(d, n, raw);
        assert!(up.dot(raw) > 0.0 && (up.length() - 1.0).abs() < 1e-12);
        assert!((up - DVec3::new(r.x, -r.y, r.z).normalize()).length() < 1e-12);
        // Under the tilted plane too: the mirror about the untilted normal.
        let n = DVec3::new(0.3, 1.0, 0.0).normalize();
        assert!(reflect(d, n).dot(raw) < 0.0 && reflect(d, n).dot(n) < 0.0);
        assert!((reflect_above(d, n, raw) - reflect(d, raw)).length() < 1e-12);
    }
}
