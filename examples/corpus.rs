//! The corpus run: every sample scene POV-Ray 3.7 ships, rendered unmodified by POV-Ray and by
//! Prism at 320×240 without antialiasing, compared with the parity tolerance, and written up in
//! docs/corpus.md (counts, a row per scene, and the features that block most scenes), with the
//! scenes that pass listed in tests/corpus/pass.txt for CI to guard.
//!
//! ```text
//! cargo run --release --example corpus [-- --only SUBSTRING] [--cache DIR] [--no-write]
//! ```
//!
//! Needs `povray` and Debian's `povray-examples` and `povray-includes` (or
//! `PRISM_POVRAY_EXAMPLES`). POV-Ray's images, logs and times are kept in a cache outside the
//! repository (`--cache`, default `~/.cache/prism/corpus`), so a second run renders only with
//! Prism. Each Prism render runs in a child process of this program, so a scene that panics or
//! hangs is recorded as such and the run goes on.

#[path = "../tests/common/corpus.rs"]
mod corpus;

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use std::time::Duration;

use corpus::Ended;

/// Longer than this, a Prism load and render counts as hung.
const PRISM_TIMEOUT: Duration = Duration::from_secs(120);

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("--worker") {
        return match &args[1..] {
            [scene, image, result] => worker(Path::new(scene), Path::new(image), Path::new(result)),
            _ => usage(),
        };
    }
    let mut opts = Options {
        only: None,
        cache: dirs_cache(),
        write: true,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--only" => opts.only = it.next().cloned(),
            "--cache" => opts.cache = it.next().map(PathBuf::from).unwrap_or(opts.cache),
            "--no-write" => opts.write = false,
            _ => return usage(),
        }
    }
    match run(&opts) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("corpus: {e}");
            ExitCode::FAILURE
        }
    }
}

fn usage() -> ExitCode {
    eprintln!("usage: corpus [--only SUBSTRING] [--cache DIR] [--no-write]");
    ExitCode::from(2)
}

struct Options {
    only: Option<String>,
    cache: PathBuf,
    /// Write docs/corpus.md and tests/corpus/pass.txt (not with --only).
    write: bool,
}

fn dirs_cache() -> PathBuf {
    let base = std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))
        .unwrap_or_else(std::env::temp_dir);
    base.join("prism/corpus")
}

// ---------------------------------------------------------------------------------------------
// The worker: one scene through Prism, in its own process.
// ---------------------------------------------------------------------------------------------

/// Loads and renders `scene`, writes the image to `image` and a line per finding to `result`:
/// `error CODE FILE FEATURE`, `warning CODE`, `image ok` or `image failed WHY`.
fn worker(scene: &Path, image: &Path, result: &Path) -> ExitCode {
    let r = corpus::prism_render(scene);
    let mut out = String::new();
    for d in &r.diagnostics {
        let file = d
            .span
            .map(|s| r.sources.file(s.file).name.clone())
            .unwrap_or_default();
        if d.is_error() {
            let feature = d.feature.clone().unwrap_or_default();
            let _ = writeln!(
                out,
                "error\t{}\t{}\t{}\t{}",
                d.code,
                clean(&file),
                clean(&feature),
                d.more_places + 1
            );
        } else {
            let _ = writeln!(out, "warning\t{}", d.code);
        }
    }
    match &r.image {
        Ok(img) => match img.save(image) {
            Ok(()) => out.push_str("image\tok\n"),
            Err(e) => {
                let _ = writeln!(out, "image\tfailed\t{}", clean(&e.to_string()));
            }
        },
        Err(why) => {
            let _ = writeln!(out, "image\tfailed\t{}", clean(why));
        }
    }
    match std::fs::write(result, out) {
        Ok(()) => ExitCode::SUCCESS,
        Err(_) => ExitCode::FAILURE,
    }
}

fn clean(s: &str) -> String {
    s.replace(['\t', '\n'], " ")
}

// ---------------------------------------------------------------------------------------------
// The run
// ---------------------------------------------------------------------------------------------

/// One scene's outcome.
struct Row {
    scene: PathBuf,
    povray: PovRay,
    prism: Prism,
}

enum PovRay {
    Rendered { seconds: f64 },
    Failed { why: String },
}

#[derive(Default)]
struct Prism {
    /// The load's errors: code, file, feature (empty when not about one), places.
    errors: Vec<(String, String, String, usize)>,
    warnings: Vec<String>,
    /// Why there is no image, when there is none.
    failed: Option<String>,
    seconds: f64,
    difference: Option<prism::parity::Difference>,
}

impl Row {
    fn povray_ok(&self) -> bool {
        matches!(self.povray, PovRay::Rendered { .. })
    }
    fn checks(&self) -> bool {
        self.prism.errors.is_empty() && !self.crashed()
    }
    fn crashed(&self) -> bool {
        matches!(self.prism.failed.as_deref(), Some(w) if w.starts_with("prism "))
    }
    fn rendered(&self) -> bool {
        self.checks() && self.prism.failed.is_none()
    }
    fn passes(&self) -> bool {
        self.povray_ok()
            && self.rendered()
            && self.prism.difference.is_some_and(|d| d.within_tolerance())
    }
    fn status(&self) -> String {
        if let PovRay::Failed { why } = &self.povray {
            return format!("POV-Ray failed ({why})");
        }
        if self.crashed() {
            return self.prism.failed.clone().unwrap_or_default();
        }
        if let Some((code, file, feature, _)) = self.prism.errors.first() {
            let what = if feature.is_empty() {
                format!("`{code}`")
            } else {
                format!("`{feature}`")
            };
            let scene_name = self.scene.file_name().map(|n| n.to_string_lossy());
            let file_name = Path::new(file).file_name().map(|n| n.to_string_lossy());
            return match file_name {
                Some(f) if Some(&f) != scene_name.as_ref() => format!("check fails: {what} in {f}"),
                _ => format!("check fails: {what}"),
            };
        }
        if let Some(why) = &self.prism.failed {
            return format!("render fails: {why}");
        }
        match self.prism.difference {
            None => "differs (image size)".into(),
            Some(d) if d.within_tolerance() => "passes".into(),
            Some(_) => "differs".into(),
        }
    }
}

fn run(opts: &Options) -> Result<(), String> {
    let examples = corpus::examples_dir().ok_or(
        "POV-Ray's sample scenes are not installed: apt-get install povray-examples (or set PRISM_POVRAY_EXAMPLES)",
    )?;
    if !corpus::povray_available() {
        return Err("povray is not installed: apt-get install povray povray-includes".into());
    }
    let me = std::env::current_exe().map_err(|e| e.to_string())?;
    let mut scenes = corpus::scenes(&examples);
    let filtered = opts.only.is_some();
    if let Some(only) = &opts.only {
        scenes.retain(|s| s.to_string_lossy().contains(only.as_str()));
    }
    let scratch = opts.cache.join("prism");
    let mut rows = Vec::new();
    for (i, rel) in scenes.iter().enumerate() {
        let scene = examples.join(rel);
        let povray = povray_cached(&scene, rel, &opts.cache.join("povray"))?;
        let prism = prism_run(
            &me,
            &scene,
            rel,
            &scratch,
            &opts.cache.join("povray"),
            &povray,
        );
        let row = Row {
            scene: rel.clone(),
            povray,
            prism,
        };
        eprintln!(
            "[{}/{}] {}: {}",
            i + 1,
            scenes.len(),
            rel.display(),
            row.status()
        );
        rows.push(row);
    }
    let passing: Vec<&Row> = rows.iter().filter(|r| r.passes()).collect();
    eprintln!("{} scenes, {} within tolerance", rows.len(), passing.len());
    if opts.write && !filtered {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        std::fs::write(root.join("docs/corpus.md"), report(&rows, &examples))
            .map_err(|e| e.to_string())?;
        let mut list = String::from(
            "# POV-Ray sample scenes (relative to povray-examples' folder) that Prism renders within\n\
             # the parity tolerance; written by `cargo run --release --example corpus`, guarded by\n\
             # tests/corpus.rs.\n",
        );
        for r in &passing {
            list += &format!("{}\n", r.scene.display());
        }
        std::fs::create_dir_all(root.join("tests/corpus")).map_err(|e| e.to_string())?;
        std::fs::write(root.join("tests/corpus/pass.txt"), list).map_err(|e| e.to_string())?;
        eprintln!("wrote docs/corpus.md and tests/corpus/pass.txt");
    }
    Ok(())
}

/// POV-Ray's image of a scene, rendered once and kept in `cache` with its log and a record of
/// how it was made; rendered again when the options or the scene's size change.
fn povray_cached(scene: &Path, rel: &Path, cache: &Path) -> Result<PovRay, String> {
    let base = cache.join(rel).with_extension("");
    let record_path = base.with_extension("txt");
    let png = base.with_extension("png");
    let size = std::fs::metadata(scene).map(|m| m.len()).unwrap_or(0);
    let args = corpus::POVRAY_ARGS.join(" ");
    if let Ok(text) = std::fs::read_to_string(&record_path) {
        let field = |k: &str| {
            text.lines()
                .find_map(|l| l.strip_prefix(k).map(|v| v.trim().to_string()))
        };
        if field("args ").as_deref() == Some(args.as_str())
            && field("size ") == Some(size.to_string())
        {
            let exit = field("exit ").unwrap_or_default();
            let seconds: f64 = field("seconds ")
                .and_then(|s| s.parse().ok())
                .unwrap_or(0.0);
            return Ok(if exit == "0" && png.is_file() {
                PovRay::Rendered { seconds }
            } else if exit == "124" || exit == "timeout" {
                PovRay::Failed {
                    why: "over 60 s".into(),
                }
            } else {
                PovRay::Failed {
                    why: format!("exit {exit}"),
                }
            });
        }
    }
    std::fs::create_dir_all(base.parent().unwrap_or(cache)).map_err(|e| e.to_string())?;
    let tmp = base.with_extension("tmp.png");
    let log = std::fs::File::create(base.with_extension("log")).map_err(|e| e.to_string())?;
    let ended = corpus::run_with_timeout(
        &mut corpus::povray_command(scene, &tmp, Stdio::from(log)),
        corpus::POVRAY_TIMEOUT,
    )
    .map_err(|e| format!("cannot run povray: {e}"))?;
    let (exit, seconds) = match ended {
        Ended::Exited { code, seconds } => (code.to_string(), seconds),
        Ended::TimedOut => ("timeout".to_string(), corpus::POVRAY_TIMEOUT.as_secs_f64()),
    };
    if exit == "0" && tmp.is_file() {
        std::fs::rename(&tmp, &png).map_err(|e| e.to_string())?;
    } else {
        let _ = std::fs::remove_file(&tmp);
        let _ = std::fs::remove_file(&png);
    }
    std::fs::write(
        &record_path,
        format!("args {args}\nsize {size}\nexit {exit}\nseconds {seconds}\n"),
    )
    .map_err(|e| e.to_string())?;
    povray_cached(scene, rel, cache)
}

/// Prism's load and render of a scene, in a child process, compared with POV-Ray's image.
fn prism_run(
    me: &Path,
    scene: &Path,
    rel: &Path,
    scratch: &Path,
    povray_cache: &Path,
    povray: &PovRay,
) -> Prism {
    let base = scratch.join(rel).with_extension("");
    let _ = std::fs::create_dir_all(base.parent().unwrap_or(scratch));
    let image = base.with_extension("png");
    let result = base.with_extension("result");
    let _ = std::fs::remove_file(&image);
    let _ = std::fs::remove_file(&result);
    let mut cmd = Command::new(me);
    cmd.arg("--worker")
        .arg(scene)
        .arg(&image)
        .arg(&result)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null());
    let mut p = Prism::default();
    match corpus::run_with_timeout(&mut cmd, PRISM_TIMEOUT) {
        Err(e) => p.failed = Some(format!("prism could not start: {e}")),
        Ok(Ended::TimedOut) => p.failed = Some("prism timed out (over 120 s)".into()),
        Ok(Ended::Exited { code, seconds }) => {
            p.seconds = seconds;
            match std::fs::read_to_string(&result) {
                Err(_) => p.failed = Some(format!("prism crashed (exit {code})")),
                Ok(text) => {
                    for line in text.lines() {
                        let f: Vec<&str> = line.split('\t').collect();
                        match f.as_slice() {
                            ["error", code, file, feature, n] => p.errors.push((
                                code.to_string(),
                                file.to_string(),
                                feature.to_string(),
                                n.parse().unwrap_or(1),
                            )),
                            ["warning", code] => p.warnings.push(code.to_string()),
                            ["image", "failed", why] => p.failed = Some(why.to_string()),
                            _ => {}
                        }
                    }
                }
            }
        }
    }
    if p.failed.is_none() && p.errors.is_empty() && matches!(povray, PovRay::Rendered { .. }) {
        let reference = povray_cache.join(rel).with_extension("png");
        match (corpus::read_rgb(&image), corpus::read_rgb(&reference)) {
            (Ok(a), Ok(b)) => p.difference = prism::parity::compare(&a, &b),
            (Err(e), _) | (_, Err(e)) => p.failed = Some(e),
        }
    }
    p
}

// ---------------------------------------------------------------------------------------------
// The report
// ---------------------------------------------------------------------------------------------

fn report(rows: &[Row], examples: &Path) -> String {
    let povray_ok: Vec<&Row> = rows.iter().filter(|r| r.povray_ok()).collect();
    let count = |f: &dyn Fn(&Row) -> bool| povray_ok.iter().filter(|r| f(r)).count();
    let mut s = String::new();
    s += "# POV-Ray's sample scenes through Prism\n\n";
    s += "Every `.pov` file that POV-Ray 3.7 ships as a sample scene (Debian's `povray-examples`), \
          rendered **unmodified** by POV-Ray and by Prism at 320×240 without antialiasing, and \
          compared with the parity tolerance of `tests/povray/` (RMSE ≤ 0.02, ≤ 1% of pixels off \
          by more than 8/255). Written by\n\n";
    s += "```sh\napt-get install -y povray povray-includes povray-examples\n\
          cargo run --release --example corpus\n```\n\n";
    let _ = writeln!(
        s,
        "from `{}`, on {} ({}, {} cores), with {}. POV-Ray: `povray +I<scene> {} +L<scene's \
         folder>`, run in the scene's folder (its `povray.ini` adds the include folder). Prism: \
         the library's load and render, as `prism render <scene> --width 320 --height 240 --allow-path <scene's folder>` (POV-Ray's \
         default I/O restriction lets a scene write in its folder), which finds POV-Ray's \
         include folder through the same `povray.ini`. The scenes that \
         pass are listed in [tests/corpus/pass.txt](../tests/corpus/pass.txt); CI renders them \
         with both programs again (`tests/corpus.rs`).\n",
        examples.display(),
        today(),
        cpu_model(),
        std::thread::available_parallelism().map_or(1, |n| n.get()),
        povray_version(),
        corpus::POVRAY_ARGS.join(" "),
    );
    s += "## Counts\n\n";
    s += "| scenes | POV-Ray renders | Prism checks | Prism renders | within tolerance |\n";
    s += "|---:|---:|---:|---:|---:|\n";
    let _ = writeln!(
        s,
        "| {} | {} | {} | {} | **{}** |\n",
        rows.len(),
        povray_ok.len(),
        count(&|r| r.checks()),
        count(&|r| r.rendered()),
        count(&|r| r.passes()),
    );
    s += "*Prism checks*: `prism check` finds no error; *renders*: it also makes an image; the \
          last three columns count only scenes POV-Ray renders.\n\n";
    s += &blockers(&povray_ok);
    s += "## Every scene\n\n";
    s += "| scene | status | RMSE | pixels > 8/255 | POV-Ray s | Prism s |\n";
    s += "|---|---|---:|---:|---:|---:|\n";
    for r in rows {
        let (rmse, bad) = match r.prism.difference {
            Some(d) => (format!("{:.4}", d.rmse), format!("{:.1}%", d.bad * 100.0)),
            None => (String::new(), String::new()),
        };
        let pov = match r.povray {
            PovRay::Rendered { seconds } => format!("{seconds:.2}"),
            PovRay::Failed { .. } => String::new(),
        };
        let prism = if r.prism.seconds > 0.0 {
            format!("{:.2}", r.prism.seconds)
        } else {
            String::new()
        };
        let _ = writeln!(
            s,
            "| {} | {} | {rmse} | {bad} | {pov} | {prism} |",
            r.scene.display(),
            r.status()
        );
    }
    s
}

/// What stops the scenes that do not load: each unsupported feature, and each other error code
/// (with the include file it stands in, when it is not the scene), by the number of scenes.
fn blockers(rows: &[&Row]) -> String {
    // blocker -> (scenes using it, scenes where it is the only blocker)
    let mut table: BTreeMap<String, (usize, usize)> = BTreeMap::new();
    for r in rows.iter().filter(|r| !r.prism.errors.is_empty()) {
        let scene_name = r.scene.file_name().map(|n| n.to_string_lossy().to_string());
        let mut keys: Vec<String> = Vec::new();
        for (code, file, feature, _) in &r.prism.errors {
            let key = if !feature.is_empty() {
                format!("`{feature}` (unsupported)")
            } else {
                let f = Path::new(file)
                    .file_name()
                    .map(|n| n.to_string_lossy().to_string());
                match f {
                    Some(f) if Some(&f) != scene_name.as_ref() && !f.is_empty() => {
                        format!("`{code}` in {f}")
                    }
                    _ => format!("`{code}`"),
                }
            };
            if !keys.contains(&key) {
                keys.push(key);
            }
        }
        // Every unsupported feature, and the first other error: later ones mostly follow from
        // it (a name whose declaration failed).
        let is_feature = |k: &String| k.ends_with("(unsupported)");
        let mut counted: Vec<String> = keys.iter().filter(|k| is_feature(k)).cloned().collect();
        counted.extend(keys.iter().find(|k| !is_feature(k)).cloned());
        for k in &counted {
            let e = table.entry(k.clone()).or_default();
            e.0 += 1;
            if counted.len() == 1 {
                e.1 += 1;
            }
        }
    }
    let mut sorted: Vec<(String, (usize, usize))> = table.into_iter().collect();
    sorted.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    let mut s = String::from("## Blockers\n\n");
    s += "What stops the scenes that POV-Ray renders and Prism does not load. A scene counts under \
          every unsupported feature it uses (`prism check` names each once) and under its first \
          other error, if it has one (an error in one of POV-Ray's include files is named with \
          the file; the errors after the first mostly follow from it). *Only blocker*: the \
          scenes in which this is the only one, which building it would unblock as far as \
          `check` goes.\n\n";
    s += "| blocker | scenes | only blocker |\n|---|---:|---:|\n";
    for (k, (n, only)) in sorted {
        let _ = writeln!(s, "| {k} | {n} | {only} |");
    }
    s += "\n";
    s
}

fn today() -> String {
    Command::new("date")
        .arg("+%Y-%m-%d")
        .output()
        .ok()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_default()
}

fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines().find_map(|l| {
                l.strip_prefix("model name")
                    .map(|v| v.trim_start_matches([' ', '\t', ':']).to_string())
            })
        })
        .unwrap_or_else(|| "unknown CPU".into())
}

fn povray_version() -> String {
    Command::new("povray")
        .arg("--version")
        .output()
        .ok()
        .and_then(|o| {
            let text = String::from_utf8_lossy(&o.stdout).to_string()
                + &String::from_utf8_lossy(&o.stderr);
            text.lines()
                .find(|l| l.starts_with("POV-Ray "))
                .map(str::to_string)
        })
        .unwrap_or_else(|| "POV-Ray".into())
}
