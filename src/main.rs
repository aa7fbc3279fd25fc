//! The `prism` command: parses arguments, calls the library, prints reports. No rendering logic.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use clap::{Args, Parser, Subcommand};
use prism::diag::Code;
use prism::diag::Severity;
use prism::diag::SourceMap;
use prism::{Diagnostic, Input, Limits, LoadOptions, RenderOptions, Report};

#[derive(Parser)]
#[command(
    name = "prism",
    version,
    about = "A ray tracer for POV-Ray-style scene files"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Render a scene to an image (.png, .ppm, .tga or .exr, by OUT's extension).
    Render(RenderArgs),
    /// Parse and evaluate a scene, print every error and warning; exit 0 if it is valid.
    Check(SceneArgs),
    /// Measure ray throughput on a mesh: closest hit for each ray set, traversal alone.
    BenchRays(BenchArgs),
}

#[derive(Args)]
struct BenchArgs {
    /// The mesh (.obj).
    mesh: PathBuf,
    /// A ray file (the benchmark's format; repeatable). Without one, the 640x480 primary set
    /// and a 1M incoherent set are made here.
    #[arg(long = "rays", value_name = "FILE")]
    rays: Vec<PathBuf>,
    /// Worker threads (default: one per core).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1024))]
    threads: Option<u32>,
    /// The acceleration structure.
    #[arg(long, value_enum, default_value = "bvh")]
    accel: AccelArg,
    /// The camera of the generated primary set (default: teapot for a file named *teapot*,
    /// bunny otherwise).
    #[arg(long, value_enum)]
    camera: Option<CameraArg>,
    /// Repetitions; the best time counts.
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=100))]
    reps: u32,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum AccelArg {
    /// The BVH, four children a node.
    Bvh,
    /// The same BVH traversed as a binary tree.
    Bvh2,
    Octree,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum CameraArg {
    Bunny,
    Teapot,
}

#[derive(Args)]
struct SceneArgs {
    /// The scene file (.scn or .pov).
    scene: PathBuf,
    /// A folder to search for #include files, after the scene's own (repeatable).
    #[arg(long = "include-path", value_name = "DIR")]
    include_paths: Vec<PathBuf>,
    /// A folder the scene may read files from and write files in with #fopen, besides its own
    /// and the include paths, where it may only read (repeatable).
    #[arg(long = "allow-path", value_name = "DIR")]
    allow_paths: Vec<PathBuf>,
    /// The value of `clock`, for animation.
    #[arg(long, default_value_t = 0.0)]
    clock: f64,
    /// Most #while/#for iterations a scene may run.
    #[arg(long, default_value_t = 10_000_000)]
    max_iterations: u64,
    /// Deepest nesting of macro calls and of include files.
    #[arg(long, default_value_t = 200)]
    max_depth: usize,
    /// Most objects a scene may create.
    #[arg(long, default_value_t = 10_000_000)]
    max_objects: usize,
    /// Most tokens a scene may read, each loop pass and macro call counted anew.
    #[arg(long, default_value_t = 10_000_000_000)]
    max_tokens: u64,
}

#[derive(Args)]
struct RenderArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// The image to write (default: the scene's name with .png).
    #[arg(short, long, value_name = "OUT")]
    output: Option<PathBuf>,
    #[arg(long, default_value_t = 800, value_parser = clap::value_parser!(u32).range(1..))]
    width: u32,
    #[arg(long, default_value_t = 600, value_parser = clap::value_parser!(u32).range(1..))]
    height: u32,
    /// Antialiasing: N x N regular supersamples in every pixel besides its centre, averaged with it, as POV-Ray's +AM1 +A0.0 +RN -J (1: none).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=16), conflicts_with = "aa_method")]
    aa: Option<u32>,
    /// Adaptive antialiasing as POV-Ray's +AM1 (a grid where neighbours differ) or +AM2 (recursive corner subdivision).
    #[arg(long, value_name = "1|2", value_parser = clap::value_parser!(u32).range(1..=2))]
    aa_method: Option<u32>,
    /// Colour difference that triggers supersampling, as POV-Ray's +A (sum over channels, gamma 2.5).
    #[arg(long, value_name = "T", default_value_t = 0.3, requires = "aa_method", value_parser = non_negative)]
    aa_threshold: f64,
    /// As POV-Ray's +R: grid size for method 1, subdivision depth for method 2.
    #[arg(long, value_name = "R", default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=9), requires = "aa_method")]
    aa_depth: u32,
    /// Jitter the supersamples by this fraction of their spacing (POV-Ray's +J; 0: none); reproducible for a given --seed.
    #[arg(long, value_name = "AMOUNT", default_value_t = 0.0, value_parser = fraction)]
    jitter: f64,
    /// The seed of the jitter.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Worker threads (default: one per core). The image is the same for any number.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1024))]
    threads: Option<u32>,
    /// Print nothing but errors.
    #[arg(short, long)]
    quiet: bool,
    /// Print what was done: rays by kind, intersection tests, times.
    #[arg(long)]
    stats: bool,
    /// Print which effects the scene calls for, before rendering.
    #[arg(long)]
    explain: bool,
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    match cli.command {
        Command::Check(args) => check(&args),
        Command::Render(args) => render(&args),
        Command::BenchRays(args) => bench_rays(&args),
    }
}

fn load_options(a: &SceneArgs, size: (u32, u32)) -> LoadOptions {
    LoadOptions {
        include_paths: a.include_paths.clone(),
        library_paths: prism::lang::library::installed::discover(),
        allow_paths: a.allow_paths.clone(),
        clock: a.clock,
        image_size: size,
        limits: Limits {
            max_iterations: a.max_iterations,
            max_depth: a.max_depth,
            max_objects: a.max_objects,
            max_tokens: a.max_tokens,
        },
        echo_debug: true,
        ..LoadOptions::default()
    }
}

/// Where `#include` looks, in order, for `--explain`.
fn include_search(a: &SceneArgs) -> String {
    let mut s = String::from("includes are searched for in:\n  the including file's folder\n");
    for p in &a.include_paths {
        s += &format!("  {} (--include-path)\n", p.display());
    }
    for l in prism::lang::library::installed::discover() {
        s += &format!("  {} ({})\n", l.dir.display(), l.origin);
    }
    s += "  Prism's bundled library (colors.inc)\n";
    s
}

fn print_diagnostics(diags: &[Diagnostic], sources: &SourceMap) {
    for d in diags {
        let report = miette::Report::new(Report::new(d, sources));
        eprintln!("{report:?}");
    }
}

fn summary(diags: &[Diagnostic]) -> String {
    let errors = diags
        .iter()
        .filter(|d| d.severity == Severity::Error)
        .count();
    let warnings = diags.len() - errors;
    let plural = |n: usize, w: &str| format!("{n} {w}{}", if n == 1 { "" } else { "s" });
    let mut s = format!(
        "{}, {}",
        plural(errors, "error"),
        plural(warnings, "warning")
    );
    let features = prism::diag::unsupported_features(diags);
    if !features.is_empty() {
        let names: Vec<String> = features
            .iter()
            .map(|&(f, n)| match n {
                1 => f.to_string(),
                n => format!("{f} ({n} places)"),
            })
            .collect();
        s += &format!("\nunsupported features used: {}", names.join(", "));
    }
    s
}

fn check(a: &SceneArgs) -> ExitCode {
    match prism::load(Input::File(&a.scene), &load_options(a, (800, 600))) {
        Ok(loaded) => {
            print_diagnostics(&loaded.warnings, &loaded.sources);
            eprintln!(
                "{}: valid ({})",
                a.scene.display(),
                summary(&loaded.warnings)
            );
            ExitCode::SUCCESS
        }
        Err(fail) => {
            print_diagnostics(&fail.diagnostics, &fail.sources);
            eprintln!("{}: {}", a.scene.display(), summary(&fail.diagnostics));
            ExitCode::from(1)
        }
    }
}

fn fail(code: Code, message: String, help: &str) -> ExitCode {
    let d = Diagnostic::error(code, message).help(help);
    print_diagnostics(&[d], &SourceMap::new());
    ExitCode::from(1)
}

/// Bytes available for the image, from /proc/meminfo where there is one.
fn available_memory() -> u64 {
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("MemAvailable:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<u64>().ok())
        })
        .map_or(16 << 30, |kb| kb * 1024)
}

fn render(a: &RenderArgs) -> ExitCode {
    let start = Instant::now();
    let out = a
        .output
        .clone()
        .unwrap_or_else(|| a.scene.scene.with_extension("png"));
    if let Err(e) = prism::output::format_for(&out) {
        eprintln!("error: {}\n  help: {}", e.message, e.help);
        return ExitCode::from(2);
    }
    // The film, the 8-bit copy and the encoder's buffers: about 32 bytes a pixel.
    let need = a.width as u64 * a.height as u64 * 32;
    let have = available_memory();
    if need > have / 10 * 8 {
        return fail(
            Code::RenderTooLarge,
            format!(
                "a {}×{} image needs about {} MiB, more than this machine has free ({} MiB)",
                a.width,
                a.height,
                need >> 20,
                have >> 20
            ),
            "render a smaller image",
        );
    }
    let loaded = match prism::load(
        Input::File(&a.scene.scene),
        &load_options(&a.scene, (a.width, a.height)),
    ) {
        Ok(l) => l,
        Err(fail) => {
            print_diagnostics(&fail.diagnostics, &fail.sources);
            eprintln!(
                "{}: {}",
                a.scene.scene.display(),
                summary(&fail.diagnostics)
            );
            return ExitCode::from(1);
        }
    };
    if !a.quiet {
        print_diagnostics(&loaded.warnings, &loaded.sources);
    }
    let parsed = Instant::now();
    let aa = antialias(a);
    let prepared = match prism::prepare(&loaded.scene, &aa) {
        Ok(p) => p,
        Err(e) => {
            let d = Diagnostic::error(Code::RenderUnsupported, e.message).at(e.source.0, "here");
            print_diagnostics(&[d], &loaded.sources);
            return ExitCode::from(1);
        }
    };
    let built = Instant::now();
    if a.explain {
        eprint!("{}", prepared.plan.explain());
        eprint!("{}", include_search(&a.scene));
    }
    let cancel = Arc::new(AtomicBool::new(false));
    {
        let c = cancel.clone();
        let _ = ctrlc::set_handler(move || c.store(true, Ordering::Relaxed));
    }
    let opts = RenderOptions {
        width: a.width,
        height: a.height,
        aa,
    };
    let bar = (!a.quiet && std::io::IsTerminal::is_terminal(&std::io::stderr())).then(|| {
        let b = indicatif::ProgressBar::new(1);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {percent:>3}% {elapsed} (eta {eta})")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    });
    let progress = |done: usize, total: usize| {
        if let Some(b) = &bar {
            b.set_length(total as u64);
            b.set_position(done as u64);
        }
    };
    // A ray path can nest up to 256 trace levels and 512 straight passes: give the workers
    // room for it (address space only; the pages are touched only by such paths).
    let pool = match rayon::ThreadPoolBuilder::new()
        .num_threads(a.threads.unwrap_or(0) as usize)
        .stack_size(64 << 20)
        .build()
    {
        Ok(p) => p,
        Err(e) => {
            return fail(
                Code::RenderThreads,
                format!("cannot start worker threads: {e}"),
                "try fewer --threads",
            );
        }
    };
    let result = pool.install(|| prism::render(&prepared, &opts, Some(&progress), Some(&cancel)));
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let (film, stats) = match result {
        Ok(r) => r,
        Err(_) => {
            eprintln!("interrupted: nothing was written");
            return ExitCode::from(130);
        }
    };
    let rendered = Instant::now();
    if let Err(e) = prism::write_image(&film, loaded.scene.settings.output_gamma(), &out) {
        return fail(Code::IoWrite, e.message, &e.help);
    }
    if !a.quiet {
        print_diagnostics(
            &prism::render::notes::after_render(&loaded.scene),
            &loaded.sources,
        );
    }
    if !a.quiet {
        let secs = |a: Instant, b: Instant| (b - a).as_secs_f64();
        eprintln!(
            "{}: {}×{} in {:.2} s, {} rays",
            out.display(),
            a.width,
            a.height,
            secs(start, Instant::now()),
            group(stats.total_rays())
        );
        if a.stats {
            eprintln!("  parse   {:>9.3} s", secs(start, parsed));
            eprintln!("  prepare {:>9.3} s", secs(parsed, built));
            eprintln!("  render  {:>9.3} s", secs(built, rendered));
            eprintln!(
                "  rays: camera {}, shadow {}, reflected {}, refracted {}, transmitted {}",
                group(stats.camera_rays),
                group(stats.shadow_rays),
                group(stats.reflected_rays),
                group(stats.refracted_rays),
                group(stats.transmitted_rays)
            );
            eprintln!("  supersamples {}", group(stats.supersamples));
            let tests: Vec<String> = prism::render::stats::SHAPE_NAMES
                .iter()
                .zip(stats.tests)
                .filter(|&(_, n)| n > 0)
                .map(|(name, n)| format!("{name} {}", group(n)))
                .collect();
            eprintln!(
                "  intersection tests: {}",
                if tests.is_empty() {
                    "none".to_string()
                } else {
                    tests.join(", ")
                }
            );
            eprintln!(
                "  cut off by max_trace_level or adc_bailout: {}",
                group(stats.depth_cutoffs)
            );
        }
    }
    let _ = Path::new("");
    ExitCode::SUCCESS
}

fn non_negative(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err("expected a number, 0 or more".to_string()),
    }
}

fn fraction(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if (0.0..=1.0).contains(&v) => Ok(v),
        _ => Err("expected a number from 0 to 1".to_string()),
    }
}

/// The antialiasing the options ask for.
fn antialias(a: &RenderArgs) -> prism::Antialias {
    let mut aa = match (a.aa, a.aa_method) {
        (_, Some(m)) => prism::Antialias {
            method: if m == 1 {
                prism::AaMethod::NonAdaptive
            } else {
                prism::AaMethod::Adaptive
            },
            threshold: a.aa_threshold,
            depth: a.aa_depth,
            ..prism::Antialias::off()
        },
        (Some(n), None) => prism::Antialias::grid(n),
        (None, None) => prism::Antialias::off(),
    };
    aa.jitter = a.jitter;
    aa.seed = a.seed;
    aa
}

fn bench_rays(a: &BenchArgs) -> ExitCode {
    // A ray path can nest up to 256 trace levels and 512 straight passes: give the workers
    // room for it (address space only; the pages are touched only by such paths).
    let pool = match rayon::ThreadPoolBuilder::new()
        .num_threads(a.threads.unwrap_or(0) as usize)
        .stack_size(64 << 20)
        .build()
    {
        Ok(p) => p,
        Err(e) => {
            return fail(
                Code::RenderThreads,
                format!("cannot start worker threads: {e}"),
                "try fewer --threads",
            );
        }
    };
    pool.install(|| {
        let start = Instant::now();
        let mesh = match prism::obj::load(&a.mesh, false) {
            Ok(m) => m,
            Err(e) => {
                let at = e.line.map_or(String::new(), |l| format!(" (line {l})"));
                return fail(
                    Code::IoObj,
                    format!("`{}`{at}: {}", a.mesh.display(), e.message),
                    "the file must be a Wavefront OBJ with v and f lines",
                );
            }
        };
        let loaded = start.elapsed();
        // Time the build alone: the load above built a BVH already; build again, timed.
        let build_start = Instant::now();
        let mesh = match a.accel {
            // One build makes both trees (the wide one is collapsed from the binary one), so
            // bvh and bvh2 report the same figure: the binary build plus the collapse.
            AccelArg::Bvh | AccelArg::Bvh2 => {
                let corners = mesh.all_corners();
                let rebuilt = prism::accel::tri_bvh::TriBvh::build(&corners);
                drop(rebuilt);
                let mut m = mesh;
                if matches!(a.accel, AccelArg::Bvh2) {
                    m.accel = prism::geometry::mesh::AccelKind::Bvh2;
                }
                m
            }
            AccelArg::Octree => mesh.with_octree(),
        };
        let build = build_start.elapsed();
        println!("build: {:.1} ms", build.as_secs_f64() * 1e3);
        eprintln!(
            "{}: {} triangles, loaded in {:.1} ms, {} threads",
            a.mesh.display(),
            mesh.len(),
            loaded.as_secs_f64() * 1e3,
            rayon::current_num_threads()
        );
        let sets = if a.rays.is_empty() {
            let teapot = match a.camera {
                Some(CameraArg::Teapot) => true,
                Some(CameraArg::Bunny) => false,
                None => a.mesh.to_string_lossy().contains("teapot"),
            };
            let cam = if teapot {
                prism::bench::TEAPOT_CAMERA
            } else {
                prism::bench::BUNNY_CAMERA
            };
            vec![
                prism::bench::primary(&cam, 640, 480),
                prism::bench::incoherent(&mesh, 1_000_000, 1),
            ]
        } else {
            let mut sets = Vec::new();
            for p in &a.rays {
                match prism::bench::read_rays(p) {
                    Ok(s) => sets.push(s),
                    Err(e) => {
                        return fail(
                            Code::IoRays,
                            e,
                            "ray files hold an i64 count, then six f32 per ray",
                        );
                    }
                }
            }
            sets
        };
        for set in &sets {
            let m = prism::bench::measure(&mesh, set, a.reps as usize);
            println!(
                "{}: {} rays, {:.2} Mrays/s, hit {:.1}%",
                set.name,
                m.rays,
                m.mrays_per_second(),
                m.hit_percent()
            );
        }
        ExitCode::SUCCESS
    })
}

/// 1234567 as "1,234,567".
fn group(n: u64) -> String {
    let s = n.to_string();
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i > 0 && (s.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}
