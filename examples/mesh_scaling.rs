//! Time against triangle count for the mesh BVH and the report's octree: builds each mesh's
//! structure on one thread, traces the benchmark's two ray sets (640×480 primary, 1M incoherent)
//! through each, and prints a Markdown table; with `--svg FILE`, also a plot of nanoseconds per
//! ray against triangle count.
//!
//!   cargo run --release --example mesh_scaling -- ../shared/assets [--rays DIR] [--svg FILE]
//!
//! `--rays DIR` reads `<mesh>_primary.bin` and `<mesh>_incoherent.bin` from DIR (the sets
//! ../shared/tools/make_rays.py writes, which Embree was measured on); without it the sets are
//! generated here the same way.

use std::path::{Path, PathBuf};
use std::time::Instant;

use plotters::prelude::*;
use prism::bench::{self, RaySet};
use prism::geometry::mesh::Mesh;

const MESHES: &[&str] = &["teapot", "bunny", "bunny_x4", "bunny_x16", "bunny_x64"];

struct Row {
    name: &'static str,
    triangles: usize,
    /// (build ms, primary Mrays/s, incoherent Mrays/s) for the BVH, then the octree.
    bvh: (f64, f64, f64),
    octree: (f64, f64, f64),
}

fn sets(name: &str, mesh: &Mesh, rays: Option<&Path>) -> (RaySet, RaySet) {
    if let Some(dir) = rays {
        let read = |kind: &str| {
            let p = dir.join(format!("{name}_{kind}.bin"));
            bench::read_rays(&p).unwrap_or_else(|e| panic!("{e}"))
        };
        return (read("primary"), read("incoherent"));
    }
    let cam = if name == "teapot" {
        bench::TEAPOT_CAMERA
    } else {
        bench::BUNNY_CAMERA
    };
    (
        bench::primary(&cam, 640, 480),
        bench::incoherent(mesh, 1_000_000, 1),
    )
}

fn measure(name: &'static str, path: &Path, rays: Option<&Path>) -> Row {
    let mesh = prism::obj::load(path, false).unwrap_or_else(|e| panic!("{name}: {}", e.message));
    let (primary, incoherent) = sets(name, &mesh, rays);
    let t = Instant::now();
    let _rebuilt = prism::accel::tri_bvh::TriBvh::build(&mesh.all_corners());
    let bvh_build = t.elapsed().as_secs_f64() * 1e3;
    let run = |m: &Mesh| {
        (
            bench::measure(m, &primary, 3).mrays_per_second(),
            bench::measure(m, &incoherent, 3).mrays_per_second(),
        )
    };
    let (bp, bi) = run(&mesh);
    let triangles = mesh.len();
    let t = Instant::now();
    let octree = mesh.with_octree();
    let oct_build = t.elapsed().as_secs_f64() * 1e3;
    let (op, oi) = run(&octree);
    Row {
        name,
        triangles,
        bvh: (bvh_build, bp, bi),
        octree: (oct_build, op, oi),
    }
}

fn plot(rows: &[Row], file: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(file, (720, 480)).into_drawing_area();
    root.fill(&WHITE)?;
    let ns = |mrays: f64| 1e3 / mrays;
    let max = rows
        .iter()
        .map(|r| ns(r.octree.2).max(ns(r.octree.1)))
        .fold(1.0, f64::max);
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Time per ray against triangle count (one thread)",
            ("sans-serif", 20),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(
            (1000f64..400_000f64).log_scale(),
            (10f64..max * 1.5).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("triangles")
        .y_desc("ns per ray (closest hit)")
        .draw()?;
    type Series = (&'static str, RGBColor, fn(&Row) -> f64);
    let series: [Series; 4] = [
        ("BVH, primary", RGBColor(31, 119, 180), |r| r.bvh.1),
        ("BVH, incoherent", RGBColor(44, 160, 44), |r| r.bvh.2),
        ("octree, primary", RGBColor(255, 127, 14), |r| r.octree.1),
        ("octree, incoherent", RGBColor(214, 39, 40), |r| r.octree.2),
    ];
    for (label, colour, value) in series {
        let points: Vec<(f64, f64)> = rows
            .iter()
            .map(|r| (r.triangles as f64, ns(value(r))))
            .collect();
        chart
            .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour));
        chart.draw_series(points.iter().map(|&p| Circle::new(p, 3, colour.filled())))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let assets = PathBuf::from(args.first().map_or("../shared/assets", String::as_str));
    let flag = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
            .map(PathBuf::from)
    };
    let rays = flag("--rays");
    let svg = flag("--svg");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("one thread");
    let rows: Vec<Row> = pool.install(|| {
        MESHES
            .iter()
            .map(|name| measure(name, &assets.join(format!("{name}.obj")), rays.as_deref()))
            .collect()
    });
    println!(
        "| mesh | triangles | BVH build | BVH primary | BVH incoherent | octree build | octree primary | octree incoherent |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|");
    for r in &rows {
        println!(
            "| {} | {} | {:.1} ms | {:.2} | {:.2} | {:.1} ms | {:.2} | {:.2} |",
            r.name, r.triangles, r.bvh.0, r.bvh.1, r.bvh.2, r.octree.0, r.octree.1, r.octree.2
        );
    }
    println!("(throughput in million rays per second, one thread, best of 3)");
    if let Some(file) = svg {
        plot(&rows, &file).unwrap_or_else(|e| panic!("cannot write {}: {e}", file.display()));
        println!("plot: {}", file.display());
    }
}
