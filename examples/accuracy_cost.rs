//! What accuracy costs in time: renders a scene over a ladder of settings, one knob at a time
//! from the scene's own settings without antialiasing (or with `--start-aa N`), and measures each render's time and its
//! error against a converged reference render. Prints a Markdown table and, with `--svg FILE`,
//! plots error against time with the Pareto front (the settings no other is both faster and
//! more accurate than) marked.
//!
//!   cargo run --release --example accuracy_cost -- SCENE [--width W] [--height H]
//!       [--svg FILE] [--include-path DIR] [--ref-aa N] [--start-aa N] [--runs N]
//!
//! The knobs: supersamples per pixel side (`--aa 1..8`), adaptive antialiasing (methods 1 and 2
//! at thresholds 0.3, 0.1, 0.03), area-light samples per side (when the scene has area lights),
//! `max_trace_level` and `adc_bailout` (when something reflects or refracts). The reference:
//! `--aa 12 --jitter 1` (or `--ref-aa N`), area lights at 17 samples a side or more,
//! max_trace_level 20 and adc_bailout 1e-5. The error is the root-mean-square difference of the
//! 8-bit output images, channels in 0..1, the measure the POV-Ray parity tests use. Each time is
//! the best over `--runs` rounds (default 3) through the whole ladder, renders on all cores from
//! the scene prepared afresh (so the BVH build is in). "Error removed per second" is how much
//! lower than the start's error a setting's is, per second it adds to the start's time: the
//! knob with the largest buys the most accuracy per second.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use image::RgbImage;
use plotters::prelude::*;
use prism::render::AaMethod;
use prism::{Antialias, Input, LoadOptions, RenderOptions, Scene, Stats};

/// One rung of the ladder: how the scene and the sampling differ from the start.
#[derive(Clone, Copy)]
struct Setting {
    aa: Antialias,
    /// Area-light samples per side, replacing the scene's (None: the scene's).
    area: Option<u32>,
    max_trace_level: Option<u32>,
    adc_bailout: Option<f64>,
}

struct Measured {
    knob: &'static str,
    label: String,
    time: Duration,
    error: f64,
    rays: u64,
}

fn apply(scene: &Scene, s: &Setting) -> Scene {
    let mut scene = scene.clone();
    if let Some(n) = s.area {
        for light in &mut scene.lights {
            if let Some(a) = &mut light.area {
                a.n1 = if a.n1 > 1 { n } else { 1 };
                a.n2 = if a.n2 > 1 { n } else { 1 };
            }
        }
    }
    if let Some(m) = s.max_trace_level {
        scene.settings.max_trace_level = m;
    }
    if let Some(b) = s.adc_bailout {
        scene.settings.adc_bailout = b;
    }
    scene
}

/// Renders once from the scene prepared afresh (the BVH build counts): the image, the time
/// and what was traced.
fn render(scene: &Scene, s: &Setting, width: u32, height: u32) -> (RgbImage, Duration, Stats) {
    let scene = apply(scene, s);
    let opts = RenderOptions {
        width,
        height,
        aa: s.aa,
    };
    let t = Instant::now();
    let p = prism::prepare(&scene, &s.aa).expect("the scene prepared once already");
    let (film, stats) = prism::render(&p, &opts, None, None).expect("not cancelled");
    let time = t.elapsed();
    (
        prism::output::to_rgb8(&film, scene.settings.output_gamma()),
        time,
        stats,
    )
}

fn rmse(a: &RgbImage, b: &RgbImage) -> f64 {
    let sum: f64 = a
        .as_raw()
        .iter()
        .zip(b.as_raw())
        .map(|(&x, &y)| {
            let d = (x as f64 - y as f64) / 255.0;
            d * d
        })
        .sum();
    (sum / a.as_raw().len() as f64).sqrt()
}

fn adaptive(method: AaMethod, threshold: f64) -> Antialias {
    Antialias {
        method,
        threshold,
        depth: 3,
        ..Antialias::off()
    }
}

/// Indices of the points no other point beats in both time and error.
fn pareto(points: &[Measured]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..points.len()).collect();
    idx.sort_by(|&a, &b| points[a].time.cmp(&points[b].time));
    let mut front = Vec::new();
    let mut best = f64::INFINITY;
    for i in idx {
        if points[i].error < best {
            best = points[i].error;
            front.push(i);
        }
    }
    front
}

const COLOURS: [RGBColor; 5] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
];

fn plot(
    title: &str,
    points: &[Measured],
    front: &[usize],
    file: &Path,
) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(file, (760, 500)).into_drawing_area();
    root.fill(&WHITE)?;
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    let (tmin, tmax) = points.iter().fold((f64::MAX, 0f64), |(lo, hi), p| {
        (lo.min(ms(p.time)), hi.max(ms(p.time)))
    });
    // A render equal to the reference has error 0; plot it at the floor of the axis.
    let floor = points
        .iter()
        .map(|p| p.error)
        .filter(|&e| e > 0.0)
        .fold(f64::MAX, f64::min)
        .min(1.0)
        * 0.5;
    let emax = points.iter().map(|p| p.error).fold(floor, f64::max);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(
            (tmin * 0.8..tmax * 1.25).log_scale(),
            (floor..emax * 1.5).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("render time (ms)")
        .y_desc("RMSE against the reference")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.1e}"))
        .draw()?;
    let mut knobs: Vec<&str> = points.iter().map(|p| p.knob).collect();
    knobs.dedup();
    for (k, knob) in knobs.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let series: Vec<(f64, f64)> = points
            .iter()
            .filter(|p| p.knob == *knob)
            .map(|p| (ms(p.time), p.error.max(floor)))
            .collect();
        chart
            .draw_series(series.iter().map(|&p| Circle::new(p, 4, colour.filled())))?
            .label(*knob)
            .legend(move |(x, y)| Circle::new((x + 8, y), 4, colour.filled()));
    }
    let line: Vec<(f64, f64)> = front
        .iter()
        .map(|&i| (ms(points[i].time), points[i].error.max(floor)))
        .collect();
    chart
        .draw_series(LineSeries::new(line.clone(), BLACK.stroke_width(1)))?
        .label("Pareto front")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLACK));
    chart.draw_series(
        line.iter()
            .map(|&p| Circle::new(p, 7, BLACK.stroke_width(1))),
    )?;
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(scene_path) = args.first().filter(|a| !a.starts_with("--")) else {
        eprintln!(
            "usage: accuracy_cost SCENE [--width W] [--height H] [--svg FILE] [--include-path DIR] [--ref-aa N] [--start-aa N] [--runs N]"
        );
        std::process::exit(2);
    };
    let value = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let number = |name: &str, default: u32| {
        value(name).map_or(default, |v| {
            v.parse().unwrap_or_else(|_| {
                eprintln!("{name} takes a whole number, not {v}");
                std::process::exit(2)
            })
        })
    };
    let width = number("--width", 320);
    let height = number("--height", 240);
    let runs = number("--runs", 3);
    let ref_aa = number("--ref-aa", 12);
    let start_aa = number("--start-aa", 1);
    let options = LoadOptions {
        include_paths: value("--include-path")
            .map(PathBuf::from)
            .into_iter()
            .collect(),
        image_size: (width, height),
        ..LoadOptions::default()
    };
    let loaded = match prism::load(Input::File(Path::new(scene_path)), &options) {
        Ok(l) => l,
        Err(failure) => {
            eprintln!("{scene_path}: the scene does not load ({failure:?})");
            std::process::exit(1);
        }
    };
    let scene = loaded.scene;
    let plan = prism::prepare(&scene, &Antialias::off())
        .expect("the scene prepares")
        .plan
        .clone();
    let area_sides = scene
        .lights
        .iter()
        .filter_map(|l| l.area.map(|a| a.n1.max(a.n2)))
        .max();
    let recursive = plan.reflection || plan.transmission;

    let start = Setting {
        aa: Antialias::grid(start_aa),
        area: None,
        max_trace_level: None,
        adc_bailout: None,
    };
    // Stratified: a jittered grid converges on the pixel's mean where a regular one aliases
    // against the regular grids of the ladder.
    let reference = Setting {
        aa: Antialias {
            jitter: 1.0,
            seed: 1,
            ..Antialias::grid(ref_aa)
        },
        area: area_sides.map(|n| n.max(17)),
        max_trace_level: Some(20),
        adc_bailout: Some(1e-5),
    };
    eprintln!("rendering the reference ({width}×{height}, --aa {ref_aa}) …");
    let (ref_image, ref_time, ref_stats) = render(&scene, &reference, width, height);

    let mut ladder: Vec<(&'static str, String, Setting)> = Vec::new();
    for n in 1..=8 {
        let label = if n == start_aa.max(1) {
            format!("--aa {n} (the start)")
        } else {
            format!("--aa {n}")
        };
        ladder.push((
            "supersamples",
            label,
            Setting {
                aa: Antialias::grid(n),
                ..start
            },
        ));
    }
    for (method, m) in [(AaMethod::NonAdaptive, 1), (AaMethod::Adaptive, 2)] {
        for t in [0.3, 0.1, 0.03] {
            ladder.push((
                if m == 1 {
                    "adaptive, method 1"
                } else {
                    "adaptive, method 2"
                },
                format!("--aa-method {m} --aa-threshold {t} --aa-depth 3"),
                Setting {
                    aa: adaptive(method, t),
                    ..start
                },
            ));
        }
    }
    if let Some(n) = area_sides {
        for k in [2, 3, 5, 9, 17] {
            ladder.push((
                "area-light samples",
                format!("area_light {k}×{k} (scene: {n})"),
                Setting {
                    area: Some(k),
                    ..start
                },
            ));
        }
    }
    if recursive {
        for m in [1, 2, 3, 5, 8, 12] {
            ladder.push((
                "max_trace_level",
                format!("max_trace_level {m}"),
                Setting {
                    max_trace_level: Some(m),
                    ..start
                },
            ));
        }
        for b in [0.1, 0.03, 1.0 / 255.0, 1e-3, 1e-4] {
            ladder.push((
                "adc_bailout",
                format!("adc_bailout {b:.4}"),
                Setting {
                    adc_bailout: Some(b),
                    ..start
                },
            ));
        }
    }

    // A warm-up, so the first rung does not pay for the thread pool and the page cache.
    render(&scene, &start, width, height);
    let mut measured = Vec::new();
    for (knob, label, setting) in &ladder {
        eprintln!("  {label}");
        let (img, time, stats) = render(&scene, setting, width, height);
        measured.push(Measured {
            knob,
            label: label.clone(),
            time,
            error: rmse(&img, &ref_image),
            rays: stats.total_rays(),
        });
    }
    // Timing rounds over the whole ladder, each rung's best kept: a slow spell of a shared
    // machine then costs every rung alike instead of the few that ran during it. Short rungs
    // repeat within a round until they have run for 0.2 s.
    for round in 1..runs.max(1) {
        eprintln!("  timing round {} of {}", round + 1, runs.max(1));
        for (m, (_, _, setting)) in measured.iter_mut().zip(&ladder) {
            let begun = Instant::now();
            while begun.elapsed() < Duration::from_millis(200) {
                let (_, time, _) = render(&scene, setting, width, height);
                m.time = m.time.min(time);
            }
        }
    }
    let front = pareto(&measured);

    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    println!(
        "`{scene_path}` at {width}×{height}, {} threads, best of {runs}; reference: --aa {ref_aa}{}{} ({:.0} ms, {} rays)\n",
        rayon::current_num_threads(),
        reference
            .area
            .map_or(String::new(), |n| format!(", area lights {n}×{n}")),
        if recursive {
            ", max_trace_level 20, adc_bailout 1e-5"
        } else {
            ""
        },
        ms(ref_time),
        ref_stats.total_rays()
    );
    // The start is the supersampling rung with the start's grid.
    let s0 = (start_aa.clamp(1, 8) - 1) as usize;
    let (t0, e0) = (measured[s0].time.as_secs_f64(), measured[s0].error);
    println!("| knob | setting | time | rays | RMSE | error removed per second | Pareto |");
    println!("|---|---|---:|---:|---:|---:|:---:|");
    for (i, m) in measured.iter().enumerate() {
        let extra = m.time.as_secs_f64() - t0;
        // Below 5% of the start's time the difference is within the timing noise.
        let gain = if extra > 0.05 * t0 && i != s0 {
            format!("{:.4}", (e0 - m.error) / extra)
        } else {
            "—".to_string()
        };
        println!(
            "| {} | {} | {:.1} ms | {} | {:.5} | {gain} | {} |",
            m.knob,
            m.label,
            ms(m.time),
            m.rays,
            m.error,
            if front.contains(&i) { "●" } else { "" }
        );
    }
    if let Some(file) = value("--svg") {
        let title = format!(
            "{}: error against time",
            Path::new(scene_path)
                .file_name()
                .map_or(scene_path.clone(), |n| n.to_string_lossy().into_owned())
        );
        if let Err(e) = plot(&title, &measured, &front, Path::new(&file)) {
            eprintln!("{file}: {e}");
            std::process::exit(1);
        }
        eprintln!("wrote {file}");
    }
}
