//! The parity tolerance: how close Prism's image of a scene must be to POV-Ray's for the two to
//! count as the same picture. Used by the parity tests, the corpus run and its CI guard.

use image::RgbImage;

/// Root-mean-square difference over all channels, with channels in 0..1.
pub const RMSE_TOLERANCE: f64 = 0.02;
/// The fraction of pixels that may have a channel more than 8/255 off.
pub const BAD_PIXEL_TOLERANCE: f64 = 0.01;

/// How far apart two images are.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Difference {
    /// Root-mean-square difference over all channels (0..1).
    pub rmse: f64,
    /// The fraction of pixels with any channel more than 8/255 off.
    pub bad: f64,
}

impl Difference {
    pub fn within_tolerance(self) -> bool {
        self.rmse <= RMSE_TOLERANCE && self.bad <= BAD_PIXEL_TOLERANCE
    }
}

/// Compares two images of the same size; `None` when their sizes differ.
pub fn compare(a: &RgbImage, b: &RgbImage) -> Option<Difference> {
    if a.dimensions() != b.dimensions() {
        return None;
    }
    let mut sq = 0.0;
    let mut bad = 0usize;
    for (pa, pb) in a.pixels().zip(b.pixels()) {
        let mut worst = 0i32;
        for c in 0..3 {
            let d = pa.0[c] as i32 - pb.0[c] as i32;
            sq += (d as f64 / 255.0).powi(2);
            worst = worst.max(d.abs());
        }
        if worst > 8 {
            bad += 1;
        }
    }
    let n = (a.width() as f64 * a.height() as f64).max(1.0);
    Some(Difference {
        rmse: (sq / (3.0 * n)).sqrt(),
        bad: bad as f64 / n,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn measures_what_it_says() {
        let a = RgbImage::from_pixel(10, 10, image::Rgb([0, 0, 0]));
        let mut b = a.clone();
        assert_eq!(compare(&a, &b).map(|d| d.rmse), Some(0.0));
        // One pixel in a hundred off by 9/255 in one channel: exactly at the pixel limit.
        b.put_pixel(3, 4, image::Rgb([9, 0, 0]));
        let d = compare(&a, &b).unwrap();
        assert_eq!(d.bad, 0.01);
        let expected = ((9.0f64 / 255.0).powi(2) / 300.0).sqrt();
        assert!(
            (d.rmse - expected).abs() < 1e-12,
            "{} vs {expected}",
            d.rmse
        );
        assert!(d.within_tolerance());
        b.put_pixel(5, 5, image::Rgb([0, 9, 0]));
        assert!(!compare(&a, &b).unwrap().within_tolerance());
        assert!(compare(&a, &RgbImage::new(10, 11)).is_none());
    }
}
