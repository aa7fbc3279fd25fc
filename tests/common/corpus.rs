//! POV-Ray's own sample scenes as a measure: where they are, how POV-Ray renders one for the
//! corpus, and how Prism does. Shared by `examples/corpus.rs` (the whole corpus, written up in
//! docs/corpus.md) and `tests/corpus.rs` (CI's guard over the scenes that pass).

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The size every corpus scene is rendered at, by both programs.
pub const WIDTH: u32 = 320;
pub const HEIGHT: u32 = 240;
/// POV-Ray's options besides the scene, its output and its library path: no antialiasing, no
/// display, 8-bit PNG, two threads.
pub const POVRAY_ARGS: &[&str] = &["+W320", "+H240", "-A", "-D", "+FN8", "+WT2"];
/// Longer than this, a POV-Ray render counts as failed (the measure: POV-Ray renders
/// 374 of the 396 scenes in under 40 s each).
pub const POVRAY_TIMEOUT: Duration = Duration::from_secs(60);

/// The folder of POV-Ray's sample scenes: `PRISM_POVRAY_EXAMPLES`, or where Debian's
/// `povray-examples` puts them.
pub fn examples_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("PRISM_POVRAY_EXAMPLES")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("/usr/share/doc/povray/examples"));
    dir.is_dir().then_some(dir)
}

/// Whether `povray` runs here.
pub fn povray_available() -> bool {
    Command::new("povray")
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok()
}

/// Every `.pov` below `root`, as paths relative to it, sorted.
pub fn scenes(root: &Path) -> Vec<PathBuf> {
    fn walk(dir: &Path, root: &Path, out: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, root, out);
            } else if p.extension().is_some_and(|x| x == "pov")
                && let Ok(rel) = p.strip_prefix(root)
            {
                out.push(rel.to_path_buf());
            }
        }
    }
    let mut out = Vec::new();
    walk(root, root, &mut out);
    out.sort();
    out
}

/// How a child process ended.
pub enum Ended {
    Exited { code: i32, seconds: f64 },
    TimedOut,
}

/// Runs `cmd` to its end or until `timeout`, then kills it. Its output goes where `cmd` says.
pub fn run_with_timeout(cmd: &mut Command, timeout: Duration) -> std::io::Result<Ended> {
    let start = Instant::now();
    let mut child = cmd.spawn()?;
    loop {
        if let Some(status) = child.try_wait()? {
            return Ok(Ended::Exited {
                code: status.code().unwrap_or(-1),
                seconds: start.elapsed().as_secs_f64(),
            });
        }
        if start.elapsed() > timeout {
            let _ = child.kill();
            let _ = child.wait();
            return Ok(Ended::TimedOut);
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// The command that has POV-Ray render `scene` to `out` (a PNG) for the corpus: run in the
/// scene's folder with that folder on the library path, as a user would run it there; POV-Ray's
/// own povray.ini adds its include folder.
pub fn povray_command(scene: &Path, out: &Path, log: Stdio) -> Command {
    let dir = scene.parent().unwrap_or(Path::new("."));
    let mut cmd = Command::new("povray");
    cmd.current_dir(dir)
        .arg(format!("+I{}", scene.display()))
        .arg(format!("+O{}", out.display()))
        .args(POVRAY_ARGS)
        .arg(format!("+L{}", dir.display()))
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(log);
    cmd
}

/// Reads an image as 8-bit RGB (POV-Ray's PNGs may carry alpha).
pub fn read_rgb(path: &Path) -> Result<image::RgbImage, String> {
    image::open(path)
        .map(|i| i.to_rgb8())
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// What Prism made of a scene.
pub struct PrismResult {
    /// Errors and warnings, as plain text.
    pub diagnostics: Vec<prism::Diagnostic>,
    pub sources: prism::diag::SourceMap,
    /// The image, or why there is none.
    pub image: Result<image::RgbImage, String>,
}

/// Loads and renders a scene as `prism render SCENE --width 320 --height 240 --allow-path DIR`
/// does (DIR the scene's folder, where POV-Ray's default I/O restriction lets a scene write):
/// the include folders of an installed POV-Ray found as the CLI finds them, one ray a pixel.
pub fn prism_render(scene: &Path) -> PrismResult {
    let opts = prism::LoadOptions {
        image_size: (WIDTH, HEIGHT),
        library_paths: prism::lang::library::installed::discover(),
        allow_paths: scene.parent().map(Path::to_path_buf).into_iter().collect(),
        ..prism::LoadOptions::default()
    };
    let loaded = match prism::load(prism::Input::File(scene), &opts) {
        Ok(l) => l,
        Err(f) => {
            return PrismResult {
                diagnostics: f.diagnostics,
                sources: f.sources,
                image: Err("the scene did not load".into()),
            };
        }
    };
    let aa = prism::Antialias::grid(1);
    let image = prism::prepare(&loaded.scene, &aa)
        .map_err(|e| e.message)
        .and_then(|prepared| {
            // Deep ray paths need room, as the CLI gives its workers.
            let pool = rayon::ThreadPoolBuilder::new()
                .stack_size(64 << 20)
                .build()
                .map_err(|e| e.to_string())?;
            let (film, _) = pool
                .install(|| {
                    prism::render(
                        &prepared,
                        &prism::RenderOptions {
                            width: WIDTH,
                            height: HEIGHT,
                            aa,
                        },
                        None,
                        None,
                    )
                })
                .map_err(|_| "the render was cancelled".to_string())?;
            Ok(prism::output::to_rgb8(
                &film,
                loaded.scene.settings.output_gamma(),
            ))
        });
    PrismResult {
        diagnostics: loaded.warnings,
        sources: loaded.sources,
        image,
    }
}
