//! `pigment_pattern { PIGMENT }`: a pigment read as a pattern, its colour's grey value (POV-Ray's
//! luminance weights; filter and transmit play no part).

use glam::DVec3;

use crate::scene::colour::grey;
use crate::scene::texture::Pigment;

/// The value at the inner point `q`: the pigment is read there, through its own transforms.
pub fn pigment_pattern(pigment: &Pigment, q: DVec3) -> f64 {
    grey(pigment.eval(q).rgb)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::colour::Rgbft;

    #[test]
    fn a_solid_pigment_reads_as_its_grey() {
        let p = Pigment::solid(Rgbft::rgb(DVec3::new(1.0, 0.0, 0.0)));
        assert!((pigment_pattern(&p, DVec3::ZERO) - 0.297).abs() < 1e-12);
        let white = Pigment::solid(Rgbft {
            rgb: DVec3::ONE,
            filter: 1.0,
            transmit: 0.0,
        });
        assert!((pigment_pattern(&white, DVec3::ZERO) - 1.0).abs() < 1e-12);
    }
}
