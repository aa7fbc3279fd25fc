//! Ray throughput on one mesh, as the project's benchmark measures it: closest hit for every ray
//! of a set, timed over the traversal alone, best of a few repetitions. Ray sets are read from
//! the benchmark's files (little-endian: an i64 count, then count × (origin, direction) as six
//! f32) or made here the way `shared/tools/rays.py` makes them.

use std::io::Read;
use std::path::Path;
use std::time::Instant;

use glam::DVec3;
use rayon::prelude::*;

use crate::geometry::mesh::Mesh;
use crate::math::Ray;

pub struct RaySet {
    pub name: String,
    pub rays: Vec<Ray>,
}

/// Reads a benchmark ray file.
pub fn read_rays(path: &Path) -> Result<RaySet, String> {
    let mut f =
        std::fs::File::open(path).map_err(|e| format!("cannot open `{}`: {e}", path.display()))?;
    let mut head = [0u8; 8];
    f.read_exact(&mut head)
        .map_err(|e| format!("`{}` is too short for a ray file: {e}", path.display()))?;
    let n = i64::from_le_bytes(head);
    if !(0..=1 << 32).contains(&n) {
        return Err(format!("`{}` says it holds {n} rays", path.display()));
    }
    let mut bytes = Vec::new();
    f.read_to_end(&mut bytes)
        .map_err(|e| format!("cannot read `{}`: {e}", path.display()))?;
    if bytes.len() != n as usize * 24 {
        return Err(format!(
            "`{}` says it holds {n} rays but has {} bytes of them (expected {})",
            path.display(),
            bytes.len(),
            n * 24
        ));
    }
    let rays = bytes
        .chunks_exact(24)
        .map(|c| {
            let v = |i: usize| {
                f32::from_le_bytes([c[4 * i], c[4 * i + 1], c[4 * i + 2], c[4 * i + 3]]) as f64
            };
            Ray::new(DVec3::new(v(0), v(1), v(2)), DVec3::new(v(3), v(4), v(5)))
        })
        .collect();
    Ok(RaySet {
        name: path.file_name().map_or_else(
            || path.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        ),
        rays,
    })
}

/// The benchmark's pinhole cameras, in each OBJ's own coordinates (right-handed, as rays.py).
#[derive(Clone, Copy, Debug)]
pub struct PinholeCamera {
    pub eye: DVec3,
    pub look: DVec3,
    pub up: DVec3,
    pub hfov: f64,
}

pub const BUNNY_CAMERA: PinholeCamera = PinholeCamera {
    eye: DVec3::new(0.0, 9.0, -24.0),
    look: DVec3::new(0.0, 4.6, 0.0),
    up: DVec3::Y,
    hfov: 40.0,
};

pub const TEAPOT_CAMERA: PinholeCamera = PinholeCamera {
    eye: DVec3::new(3.0, 10.0, 6.0),
    look: DVec3::new(0.2, 0.0, 1.3),
    up: DVec3::Z,
    hfov: 45.0,
};

/// One ray per pixel centre of a `w` x `h` image, row by row from the top.
pub fn primary(cam: &PinholeCamera, w: u32, h: u32) -> RaySet {
    let fwd = (cam.look - cam.eye).normalize();
    let right = fwd.cross(cam.up).normalize();
    let up = right.cross(fwd);
    let tw = (cam.hfov.to_radians() / 2.0).tan();
    let th = tw * h as f64 / w as f64;
    let mut rays = Vec::with_capacity((w * h) as usize);
    for j in 0..h {
        let y = (1.0 - (j as f64 + 0.5) / h as f64 * 2.0) * th;
        for i in 0..w {
            let x = ((i as f64 + 0.5) / w as f64 * 2.0 - 1.0) * tw;
            rays.push(Ray::new(cam.eye, (fwd + right * x + up * y).normalize()));
        }
    }
    RaySet {
        name: format!("primary {w}x{h}"),
        rays,
    }
}

/// `n` rays from a sphere of twice the mesh's half-diagonal around its centre, each aimed at
/// a random point of its bounding box (a fixed seed: the same set every run).
pub fn incoherent(mesh: &Mesh, n: usize, seed: u64) -> RaySet {
    let b = mesh.bounds;
    let c = b.centre();
    let r = b.extent().length() / 2.0;
    let mut state = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = move || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    };
    let rays = (0..n)
        .map(|_| {
            // A uniform direction: a uniform z and angle.
            let z = 2.0 * next() - 1.0;
            let a = std::f64::consts::TAU * next();
            let s = (1.0 - z * z).max(0.0).sqrt();
            let o = c + DVec3::new(s * a.cos(), s * a.sin(), z) * (2.0 * r);
            let t = b.min + DVec3::new(next(), next(), next()) * b.extent();
            Ray::new(o, (t - o).normalize())
        })
        .collect();
    RaySet {
        name: format!("incoherent {n}"),
        rays,
    }
}

pub struct Measurement {
    pub rays: usize,
    pub seconds: f64,
    pub hits: usize,
}

impl Measurement {
    pub fn mrays_per_second(&self) -> f64 {
        self.rays as f64 / self.seconds / 1e6
    }

    pub fn hit_percent(&self) -> f64 {
        100.0 * self.hits as f64 / self.rays.max(1) as f64
    }
}

/// Closest hit for every ray, on the current rayon pool; the best time of `reps` runs.
pub fn measure(mesh: &Mesh, set: &RaySet, reps: usize) -> Measurement {
    let mut best = f64::INFINITY;
    let mut hits = 0;
    for _ in 0..reps.max(1) {
        let start = Instant::now();
        hits = set
            .rays
            .par_chunks(4096)
            .map(|chunk| {
                chunk
                    .iter()
                    .filter(|r| mesh.nearest(r, 0.0, f64::INFINITY).0.is_some())
                    .count()
            })
            .sum();
        best = best.min(start.elapsed().as_secs_f64());
    }
    Measurement {
        rays: set.rays.len(),
        seconds: best,
        hits,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primary_rays_look_through_pixel_centres() {
        let set = primary(&BUNNY_CAMERA, 4, 2);
        assert_eq!(set.rays.len(), 8);
        // Symmetric about the view axis.
        let a = set.rays[0].dir;
        let b = set.rays[3].dir;
        let fwd = (BUNNY_CAMERA.look - BUNNY_CAMERA.eye).normalize();
        assert!((a.dot(fwd) - b.dot(fwd)).abs() < 1e-12);
    }

    #[test]
    fn ray_files_round_trip() {
        let mut bytes = 2i64.to_le_bytes().to_vec();
        for v in [
            0.0f32, 1.0, 2.0, 0.0, 0.0, 1.0, 3.0, 4.0, 5.0, 1.0, 0.0, 0.0,
        ] {
            bytes.extend(v.to_le_bytes());
        }
        let f = tempfile::NamedTempFile::new().unwrap();
        std::fs::write(f.path(), &bytes).unwrap();
        let set = read_rays(f.path()).unwrap();
        assert_eq!(set.rays.len(), 2);
        assert_eq!(set.rays[1].origin, DVec3::new(3.0, 4.0, 5.0));
        std::fs::write(f.path(), &bytes[..30]).unwrap();
        assert!(read_rays(f.path()).is_err());
    }
}
