//! Prism's mesh BVH against obvhs's CWBVH (an 8-wide compressed BVH with SIMD traversal) on
//! the same rays and the same triangle test, one thread: the measurement behind the choice in
//! docs/performance.md.
//!   cargo run --release --example obvhs_compare -- MESH.obj RAYS.bin

use std::time::{Duration, Instant};

use obvhs::{
    BvhBuildParams,
    cwbvh::builder::build_cwbvh_from_tris,
    ray::{Ray as ORay, RayHit},
    triangle::Triangle,
};
use prism::geometry::triangle::{Shear, intersect};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 3 {
        eprintln!("usage: obvhs_compare MESH.obj RAYS.bin");
        std::process::exit(2);
    }
    let mesh = prism::obj::load(std::path::Path::new(&args[1]), false).expect("mesh loads");
    let set = prism::bench::read_rays(std::path::Path::new(&args[2])).expect("rays load");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("pool");
    pool.install(|| {
        let m = prism::bench::measure(&mesh, &set, 3);
        println!(
            "prism bvh: {:.2} Mrays/s, hit {:.1}%",
            m.mrays_per_second(),
            m.hit_percent()
        );
        let corners = mesh.all_corners();
        let tris: Vec<Triangle> = corners
            .iter()
            .map(|t| Triangle {
                v0: t[0].as_vec3a(),
                v1: t[1].as_vec3a(),
                v2: t[2].as_vec3a(),
            })
            .collect();
        for (name, params) in [
            ("fast", BvhBuildParams::fast_build()),
            ("medium", BvhBuildParams::medium_build()),
        ] {
            let t = Instant::now();
            let bvh = build_cwbvh_from_tris(&tris, params, &mut Duration::default());
            let build = t.elapsed();
            let mut best_time = f64::INFINITY;
            let mut hits = 0;
            for _ in 0..3 {
                let t = Instant::now();
                hits = 0;
                for r in &set.rays {
                    let shear = Shear::new(r.dir);
                    let mut best = f64::INFINITY;
                    let ray = ORay::new_inf(r.origin.as_vec3a(), r.dir.as_vec3a());
                    let mut rh = RayHit::none();
                    bvh.ray_traverse(ray, &mut rh, |_ray, id| {
                        let [a, b, c] = corners[bvh.primitive_indices[id] as usize];
                        match intersect(r.origin, &shear, a, b, c, 0.0, best) {
                            Some((t, _)) => {
                                best = t;
                                (t as f32).next_up()
                            }
                            None => f32::INFINITY,
                        }
                    });
                    if best.is_finite() {
                        hits += 1;
                    }
                }
                best_time = best_time.min(t.elapsed().as_secs_f64());
            }
            println!(
                "obvhs cwbvh ({name} build, {:.1} ms): {:.2} Mrays/s, hit {:.1}%",
                build.as_secs_f64() * 1e3,
                set.rays.len() as f64 / best_time / 1e6,
                100.0 * hits as f64 / set.rays.len() as f64
            );
        }
    });
}
