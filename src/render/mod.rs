//! Rendering: `prepare` turns a scene into flat, render-ready data (primitives in world space with
//! their inverse transforms and bounds, a BVH over them, materials, the render plan); `render`
//! traces every pixel in parallel over tiles into a `Film`.

pub mod film;
pub mod intersect;
pub mod notes;
pub mod optics;
pub mod plan;
mod prepare;
pub mod sampling;
mod shading;
pub mod stats;
mod tracer;

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use glam::{DVec3, Vec3};
use rayon::prelude::*;

pub use film::Film;
pub use plan::Plan;
pub use prepare::{Prepared, prepare};
pub use sampling::{AaMethod, Antialias};
pub use stats::Stats;

/// What to render.
#[derive(Clone, Debug)]
pub struct RenderOptions {
    pub width: u32,
    pub height: u32,
    pub aa: Antialias,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            width: 800,
            height: 600,
            aa: Antialias::off(),
        }
    }
}

/// The first surface a ray from `origin` along `dir` meets, as the scene's `trace()` asks it:
/// the point and the surface's normal there (outward, or inward on an inverted object, not
/// turned toward the ray).
pub fn first_hit(p: &Prepared, origin: DVec3, dir: DVec3) -> Option<(DVec3, DVec3)> {
    let mut tracer = tracer::Tracer::new(p);
    let ray = crate::math::Ray::new(origin, dir.normalize());
    tracer
        .closest(&ray, f64::INFINITY, tracer::RayKind::Camera)
        .map(|h| (h.point, h.normal))
}

/// Rendering stopped because it was asked to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Cancelled;

const TILE: u32 = 32;

/// A finished tile: its position, its pixels row by row, and what tracing it counted.
type TileResult = (u32, u32, Vec<Vec3>, Stats);

/// Renders on the current rayon pool. `progress(done, total)` is called as tiles finish;
/// `cancel` is polled between tiles.
pub fn render(
    p: &Prepared,
    opts: &RenderOptions,
    progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    cancel: Option<&AtomicBool>,
) -> Result<(Film, Stats), Cancelled> {
    let (w, h) = (opts.width, opts.height);
    over_tiles(p, w, h, progress, cancel, |tracer, rect| {
        sampling::tile(tracer, rect, w, h, &opts.aa)
    })
}

/// Renders as `render` does but always with the general kernel, never the direct-only one the
/// plan picks for scenes without reflection, transmission, highlights or area lights: what
/// `examples/plan_cost.rs` compares the specialization with.
pub fn render_general(p: &Prepared, opts: &RenderOptions) -> (Film, Stats) {
    let (w, h) = (opts.width, opts.height);
    let result = over_tiles(p, w, h, None, None, |tracer, rect| {
        tracer.general = true;
        sampling::tile(tracer, rect, w, h, &opts.aa)
    });
    match result {
        Ok(r) => r,
        Err(Cancelled) => unreachable!("nothing cancels this render"),
    }
}

/// Renders one sample per pixel centre with `Tracer::camera_ray_baseline`: ambient, diffuse
/// and opaque shadows only, no plan consulted, over the same tiles as `render`. The yardstick
/// of `examples/plan_cost.rs`; its images are right only for scenes that ask for nothing more.
pub fn render_baseline(p: &Prepared, width: u32, height: u32) -> (Film, Stats) {
    let result = over_tiles(p, width, height, None, None, |tracer, (x0, y0, x1, y1)| {
        let mut out = Vec::with_capacity(((x1 - x0) * (y1 - y0)) as usize);
        for y in y0..y1 {
            for x in x0..x1 {
                let (sx, sy) =
                    crate::scene::Camera::screen(x as f64 + 0.5, y as f64 + 0.5, width, height);
                out.push(tracer.camera_ray_baseline(sx, sy));
            }
        }
        out
    });
    match result {
        Ok(r) => r,
        Err(Cancelled) => unreachable!("nothing cancels a baseline render"),
    }
}

/// Runs `shade_tile(tracer, (x0, y0, x1, y1))` over every tile in parallel, each tile with its
/// own tracer, and assembles the film and the summed stats.
fn over_tiles(
    p: &Prepared,
    w: u32,
    h: u32,
    progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    cancel: Option<&AtomicBool>,
    shade_tile: impl Fn(&mut tracer::Tracer<'_>, (u32, u32, u32, u32)) -> Vec<DVec3> + Sync,
) -> Result<(Film, Stats), Cancelled> {
    let tiles_x = w.div_ceil(TILE);
    let tiles_y = h.div_ceil(TILE);
    let total = (tiles_x * tiles_y) as usize;
    let done = AtomicUsize::new(0);
    let tiles: Vec<(u32, u32)> = (0..tiles_y)
        .flat_map(|ty| (0..tiles_x).map(move |tx| (tx, ty)))
        .collect();
    let results: Vec<Option<TileResult>> = tiles
        .par_iter()
        .map(|&(tx, ty)| {
            if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return None;
            }
            let mut tracer = tracer::Tracer::new(p);
            let x0 = tx * TILE;
            let y0 = ty * TILE;
            let x1 = (x0 + TILE).min(w);
            let y1 = (y0 + TILE).min(h);
            let out: Vec<Vec3> = shade_tile(&mut tracer, (x0, y0, x1, y1))
                .into_iter()
                .map(|c| c.as_vec3())
                .collect();
            let d = done.fetch_add(1, Ordering::Relaxed) + 1;
            if let Some(f) = progress {
                f(d, total);
            }
            Some((tx, ty, out, tracer.stats))
        })
        .collect();
    let mut film = Film::new(w, h);
    let mut stats = Stats::default();
    for r in results {
        let Some((tx, ty, out, s)) = r else {
            return Err(Cancelled);
        };
        stats += s;
        let x0 = tx * TILE;
        let y0 = ty * TILE;
        let x1 = (x0 + TILE).min(w);
        let mut i = 0;
        for y in y0..(y0 + TILE).min(h) {
            for x in x0..x1 {
                film.set(x, y, out[i]);
                i += 1;
            }
        }
    }
    Ok((film, stats))
}

/// The colour of one primary ray through screen point (`sx`, `sy`) in -0.5..0.5: for tests
/// and tools that probe a scene.
pub fn trace_screen_point(p: &Prepared, sx: f64, sy: f64) -> DVec3 {
    let mut t = tracer::Tracer::new(p);
    t.camera_ray(sx, sy)
}

/// The counters of tracing one primary ray, for tests of what the plan switches off.
pub fn trace_screen_point_stats(p: &Prepared, sx: f64, sy: f64) -> (DVec3, Stats) {
    let mut t = tracer::Tracer::new(p);
    let c = t.camera_ray(sx, sy);
    (c, t.stats)
}
