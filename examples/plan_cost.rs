//! Does the render plan pay? Two measurements, printed as a Markdown table:
//!
//! 1. A diffuse-only scene (spheres on a plane, two point lights with shadows) rendered by the
//!    planned tracer and by `render_baseline`, a separate hand-written tracer that knows only
//!    ambient, diffuse and opaque shadows. The plan should cost nothing: within 5%. For this
//!    scene the plan picks a kernel with every other effect compiled out; the general kernel,
//!    with the effects present and switched off by the plan at run time, is timed too.
//! 2. The same scene with one sphere made a mirror. The extra time should be that mirror's rays
//!    at the scene's own cost per ray, nothing more.
//!
//! `cargo run --release --example plan_cost [-- --width W --height H --runs N]`
//!
//! Runs alternate between the variants and each figure is the best of N, so that a noisy
//! shared machine slows all variants alike.

use std::path::Path;
use std::time::{Duration, Instant};

use prism::render::{render_baseline, render_general};
use prism::{Antialias, Input, LoadOptions, Prepared, RenderOptions, Stats};

fn scene(mirror: bool) -> String {
    let mut s = String::from(
        "camera { location <0, 6, -14> look_at <0, 0.5, 0> angle 55 }\n\
         light_source { <-8, 12, -6> color rgb 0.8 }\n\
         light_source { <9, 7, -9> color rgb <0.4, 0.4, 0.5> }\n\
         plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 } finish { ambient 0.1 diffuse 0.8 } }\n",
    );
    for i in 0..5 {
        for j in 0..4 {
            let x = i as f64 * 2.5 - 5.0;
            let z = j as f64 * 2.5 - 2.0;
            let finish = if mirror && i == 2 && j == 1 {
                "finish { ambient 0 diffuse 0.1 reflection 0.9 }"
            } else {
                "finish { ambient 0.1 diffuse 0.7 }"
            };
            s += &format!(
                "sphere {{ <{x}, 1, {z}>, 1 pigment {{ color rgb <{:.2}, {:.2}, 0.6> }} {finish} }}\n",
                0.3 + 0.15 * i as f64,
                0.3 + 0.2 * j as f64,
            );
        }
    }
    s
}

fn load(text: &str) -> Prepared {
    let loaded = prism::load(
        Input::Text {
            name: "plan_cost.scn",
            text,
            dir: Path::new("."),
        },
        &LoadOptions::default(),
    )
    .expect("the example's scene is valid");
    prism::prepare(&loaded.scene, &Antialias::off()).expect("the example's scene prepares")
}

fn arg(args: &[String], name: &str, default: u32) -> u32 {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .map(|v| v.parse().expect("a whole number"))
        .unwrap_or(default)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let width = arg(&args, "--width", 640);
    let height = arg(&args, "--height", 480);
    let runs = arg(&args, "--runs", 15);
    let opts = RenderOptions {
        width,
        height,
        aa: Antialias::off(),
    };

    let diffuse = load(&scene(false));
    let mirror = load(&scene(true));

    // The baseline must draw the same picture, or the comparison means nothing.
    let (planned_film, _) = prism::render(&diffuse, &opts, None, None).expect("not cancelled");
    let (base_film, _) = render_baseline(&diffuse, width, height);
    let differ = (0..height)
        .flat_map(|y| (0..width).map(move |x| (x, y)))
        .filter(|&(x, y)| planned_film.get(x, y) != base_film.get(x, y))
        .count();
    assert_eq!(differ, 0, "baseline and planned renders differ");
    let (general_film, _) = render_general(&diffuse, &opts);
    assert!(
        (0..height).all(|y| (0..width).all(|x| general_film.get(x, y) == base_film.get(x, y))),
        "the general kernel draws a different picture"
    );

    // `--only V` runs variant V alone (0 baseline, 1 planned, 2 mirror, 3 general), for profilers.
    if let Some(v) = args.iter().position(|a| a == "--only") {
        let v: usize = args[v + 1].parse().expect("0, 1 or 2");
        for _ in 0..runs {
            match v {
                0 => drop(render_baseline(&diffuse, width, height)),
                1 => drop(prism::render(&diffuse, &opts, None, None)),
                2 => drop(prism::render(&mirror, &opts, None, None)),
                _ => drop(render_general(&diffuse, &opts)),
            }
        }
        return;
    }
    let mut best = [Duration::MAX; 4];
    let mut stats = [Stats::default(); 4];
    for _ in 0..runs {
        let t = Instant::now();
        let (_, s) = render_baseline(&diffuse, width, height);
        best[0] = best[0].min(t.elapsed());
        stats[0] = s;
        let t = Instant::now();
        let (_, s) = prism::render(&diffuse, &opts, None, None).expect("not cancelled");
        best[1] = best[1].min(t.elapsed());
        stats[1] = s;
        let t = Instant::now();
        let (_, s) = prism::render(&mirror, &opts, None, None).expect("not cancelled");
        best[2] = best[2].min(t.elapsed());
        stats[2] = s;
        let t = Instant::now();
        let (_, s) = render_general(&diffuse, &opts);
        best[3] = best[3].min(t.elapsed());
        stats[3] = s;
    }
    let ms = |d: Duration| d.as_secs_f64() * 1e3;

    println!(
        "{width}×{height}, {} threads, best of {runs}\n",
        rayon::current_num_threads()
    );
    println!("| variant | time | camera rays | shadow rays | reflected rays | ratio |");
    println!("|---|---:|---:|---:|---:|---:|");
    let names = [
        "diffuse, hand-written direct-light tracer",
        "diffuse, planned (direct-only kernel)",
        "one mirror, planned (general kernel)",
        "diffuse, general kernel forced",
    ];
    for i in 0..4 {
        println!(
            "| {} | {:.1} ms | {} | {} | {} | {:.3} |",
            names[i],
            ms(best[i]),
            stats[i].camera_rays,
            stats[i].shadow_rays,
            stats[i].reflected_rays,
            best[i].as_secs_f64() / best[0].as_secs_f64()
        );
    }
    let overhead = best[1].as_secs_f64() / best[0].as_secs_f64() - 1.0;
    let general = best[3].as_secs_f64() / best[0].as_secs_f64() - 1.0;
    // The mirror scene runs the general kernel, so its yardstick is the general kernel on
    // the diffuse scene.
    let per_ray = best[3].as_secs_f64() / stats[3].total_rays() as f64;
    let extra_rays = stats[2].total_rays() - stats[3].total_rays();
    let predicted = best[3].as_secs_f64() + extra_rays as f64 * per_ray;
    println!(
        "\nplan overhead on the diffuse scene: {:+.1}% (the target: within ±5%)",
        overhead * 100.0
    );
    println!(
        "the general kernel on the same scene, every effect switched off by the plan at run \
         time: {:+.1}%",
        general * 100.0
    );
    println!(
        "the mirror adds {extra_rays} rays ({} reflected, {} shadow); at the diffuse scene's \
         {:.0} ns per ray they should take {:.1} ms in all: measured {:.1} ms ({:+.1}%)",
        stats[2].reflected_rays - stats[3].reflected_rays,
        stats[2].shadow_rays - stats[3].shadow_rays,
        per_ray * 1e9,
        predicted * 1e3,
        ms(best[2]),
        (best[2].as_secs_f64() / predicted - 1.0) * 100.0
    );
}
