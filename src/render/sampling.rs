//! Where a pixel's rays go: one through its centre; with supersampling, also `n` x `n` more on a
//! regular grid of sub-cell centres, all averaged. That is POV-Ray's `+AM1 +A0.0 +Rn -J`: the
//! centre sample is kept and counted with the grid (so for odd `n` the centre weighs twice).

use glam::DVec3;

use super::tracer::Tracer;
use crate::scene::Camera;

pub fn pixel(t: &mut Tracer<'_>, x: u32, y: u32, w: u32, h: u32, n: u32) -> DVec3 {
    let (sx, sy) = Camera::screen(x as f64 + 0.5, y as f64 + 0.5, w, h);
    let centre = t.camera_ray(sx, sy);
    if n <= 1 {
        return centre;
    }
    let mut sum = centre;
    let step = 1.0 / n as f64;
    for j in 0..n {
        for i in 0..n {
            let px = x as f64 + (i as f64 + 0.5) * step;
            let py = y as f64 + (j as f64 + 0.5) * step;
            let (sx, sy) = Camera::screen(px, py, w, h);
            sum += t.camera_ray(sx, sy);
        }
    }
    t.stats.supersamples += (n * n) as u64;
    sum / (n * n + 1) as f64
}
