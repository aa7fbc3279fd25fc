//! The interpreter: reads the scene's tokens in order, as POV-Ray's parser does, and builds a
//! `scene::Scene`.
//!
//! Tokens come from a stack of sources (the scene file, include files, macro bodies: `cursor`),
//! and every directive runs where it stands in that stream (`directive`). Builders read elements
//! (`read`: a keyword, an expression, the opening of a block) one at a time and read a block's
//! items up to its closing `}`, wherever that comes from; so a block may open in one `#if` branch
//! and close after `#end`, and a macro may open a block its caller closes.
//!
//! - `value`: the values; `scope`: `#declare`/`#local`; `expr` and `builtin`: evaluating
//!   expressions and functions; `build`: blocks to scene types.

mod build;
mod builtin;
mod cfmt;
mod cursor;
mod directive;
mod expr;
mod files;
mod function;
mod mesh;
pub mod random;
mod read;
pub mod scope;
mod trace;
pub mod value;

use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::Arc;

use crate::diag::Code;
use crate::diag::{Diagnostic, TraceStep};
use crate::diag::{SourceMap, Span};
use crate::lang::ast::Element;
use crate::lang::lexer::Token;
use crate::scene::Scene;

pub use build::CameraSpec;
use scope::Scopes;

/// Bounds on what a scene may make Prism do. Scenes come from strangers.
#[derive(Clone, Debug)]
pub struct Limits {
    /// Total `#while`/`#for` iterations.
    pub max_iterations: u64,
    /// Nesting of macro calls and of include files (each counted separately).
    pub max_depth: usize,
    /// Primitive objects created.
    pub max_objects: usize,
    /// Tokens read, each pass of a loop and each macro call counted anew: what bounds the work
    /// of a scene whose loops stay under `max_iterations` but do much on each pass.
    pub max_tokens: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_iterations: 10_000_000,
            max_depth: 200,
            max_objects: 10_000_000,
            max_tokens: 10_000_000_000,
        }
    }
}

/// How to load a scene.
#[derive(Clone, Debug)]
pub struct LoadOptions {
    /// Searched after the including file's folder, in order, for `#include` and data files.
    pub include_paths: Vec<PathBuf>,
    /// Searched after `include_paths`: the include folders of an installed POV-Ray
    /// (`lang::library::installed::discover`), each with what named it. Readable like them.
    pub library_paths: Vec<crate::lang::library::installed::LibraryPath>,
    /// Folders a scene may read below, besides its own, the include paths and the library.
    pub allow_paths: Vec<PathBuf>,
    /// `clock`, for animation.
    pub clock: f64,
    /// `image_width`, `image_height`.
    pub image_size: (u32, u32),
    pub limits: Limits,
    /// Print `#debug` text to stderr as it happens (it is collected either way).
    pub echo_debug: bool,
    /// Stop after this many errors.
    pub max_errors: usize,
}

impl Default for LoadOptions {
    fn default() -> Self {
        LoadOptions {
            include_paths: Vec::new(),
            library_paths: Vec::new(),
            allow_paths: Vec::new(),
            clock: 0.0,
            image_size: (800, 600),
            limits: Limits::default(),
            echo_debug: false,
            max_errors: 20,
        }
    }
}

/// A scene that loaded, with the warnings found on the way.
#[derive(Debug)]
pub struct Loaded {
    pub scene: Scene,
    pub sources: SourceMap,
    pub warnings: Vec<Diagnostic>,
    /// Everything `#debug` wrote.
    pub debug_output: String,
}

/// A scene that did not load: every error found (up to the limit), and the warnings.
#[derive(Debug)]
pub struct LoadFailure {
    pub diagnostics: Vec<Diagnostic>,
    pub sources: SourceMap,
    /// Everything `#debug` wrote before the scene stopped (empty if it never ran).
    pub debug_output: String,
}

/// The scene's own file, or text given directly (tests, stdin).
pub enum Input<'a> {
    File(&'a Path),
    Text {
        name: &'a str,
        text: &'a str,
        dir: &'a Path,
    },
}

/// Loads and interprets a scene. Runs on a thread with a large stack, so deep but legal
/// recursion (nested blocks, macro calls up to the depth limit) cannot overflow it.
pub fn load(input: Input<'_>, options: &LoadOptions) -> Result<Loaded, LoadFailure> {
    let (name, text, dir) = match input {
        Input::File(path) => {
            let name = path.display().to_string();
            match read_text(path) {
                Ok(t) => (
                    name,
                    t,
                    match path.parent() {
                        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
                        _ => PathBuf::from("."),
                    },
                ),
                Err(e) => {
                    return Err(LoadFailure {
                        diagnostics: vec![
                            Diagnostic::error(
                                Code::IoReadScene,
                                format!("cannot read scene file `{name}`: {e}"),
                            )
                            .help("check the path and that the file is readable text"),
                        ],
                        sources: SourceMap::new(),
                        debug_output: String::new(),
                    });
                }
            }
        }
        Input::Text { name, text, dir } => (name.to_string(), text.to_string(), dir.to_path_buf()),
    };
    let options = options.clone();
    let work = move || run(name, text, dir, options);
    match std::thread::Builder::new()
        .name("prism-parse".into())
        .stack_size(1 << 30)
        .spawn(work)
    {
        Ok(handle) => handle.join().unwrap_or_else(|_| {
            Err(LoadFailure {
                diagnostics: vec![Diagnostic::error(
                    Code::Internal,
                    "the interpreter stopped unexpectedly",
                )],
                sources: SourceMap::new(),
                debug_output: String::new(),
            })
        }),
        Err(e) => Err(LoadFailure {
            diagnostics: vec![Diagnostic::error(
                Code::Internal,
                format!("cannot start the interpreter: {e}"),
            )],
            sources: SourceMap::new(),
            debug_output: String::new(),
        }),
    }
}

fn run(
    name: String,
    text: String,
    dir: PathBuf,
    options: LoadOptions,
) -> Result<Loaded, LoadFailure> {
    let mut sources = SourceMap::new();
    let path = dir.join(Path::new(&name).file_name().unwrap_or_default());
    let file = sources.add(&path, name, text.into());
    let tokens: Rc<[Token]> =
        crate::lang::lexer::lex(&sources.file(file).text.clone(), file).into();
    let mut ev = Evaluator::new(&mut sources, options, dir);
    ev.run_file(tokens);
    ev.close_all_files();
    let Evaluator {
        diagnostics,
        scene,
        debug_output,
        ..
    } = ev;
    let (errors, warnings): (Vec<_>, Vec<_>) = diagnostics.into_iter().partition(|d| d.is_error());
    if errors.is_empty() {
        Ok(Loaded {
            scene,
            sources,
            warnings,
            debug_output,
        })
    } else {
        let mut all = errors;
        all.extend(warnings);
        Err(LoadFailure {
            diagnostics: all,
            sources,
            debug_output,
        })
    }
}

pub(crate) type EResult<T> = Result<T, Diagnostic>;

/// The `#default { ... }` texture parts.
#[derive(Clone, Debug, Default)]
pub(crate) struct Defaults {
    pub finish: crate::scene::Finish,
    pub pigment: Option<crate::scene::Pigment>,
    /// What every `normal { }` starts from.
    pub normal: build::NormalStart,
    /// The three as one texture, made once for each `#default`: what a scene-level object
    /// without a texture wears (POV-Ray gives it the default in force when the object is
    /// finished, untransformed), shared so that its objects share one material.
    pub texture: Option<Arc<crate::scene::Texture>>,
}

impl Defaults {
    /// A texture of the default pigment, normal and finish: where a texture not written starts.
    pub fn plain_texture(&self) -> crate::scene::Texture {
        crate::scene::Texture {
            pigment: self.pigment.clone().unwrap_or_default(),
            normal: self.normal.normal.clone().map(Arc::new),
            finish: self.finish,
            ..Default::default()
        }
    }
}

/// A file's size and modification time when it was read, and its tokens.
type IncludeStamp = ((u64, Option<std::time::SystemTime>), Rc<[Token]>);

pub(crate) struct Evaluator<'s> {
    sources: &'s mut SourceMap,
    options: LoadOptions,
    /// Folders reads may come from (canonical).
    allowed: Vec<PathBuf>,
    /// Folders `#fopen ... write` may write below: the `--allow-path` ones (canonical).
    writable: Vec<PathBuf>,
    /// The files `#fopen` opened that are not closed yet.
    open_files: Vec<Rc<files::DataFile>>,
    scopes: Scopes,
    /// Where tokens come from, innermost last.
    streams: Vec<cursor::Source>,
    /// The conditionals and loops being read, innermost last.
    conds: Vec<cursor::OpenCond>,
    /// The blocks being read, innermost last.
    blocks: Vec<cursor::Level>,
    /// One element read ahead (`peek`).
    peeked: Option<Element>,
    /// Elements of a mesh list read ahead by hand.
    pending: std::collections::VecDeque<Element>,
    /// Whether a name read in an expression takes its value there (not in function bodies).
    resolve_names: bool,
    /// The last token read, for errors about what is missing after it.
    last_span: Span,
    /// How many sources were open where the current statement's first token stood.
    statement_depth: Option<usize>,
    /// The warnings given so far, by code and place.
    warned: std::collections::HashSet<(Code, Option<Span>)>,
    diagnostics: Vec<Diagnostic>,
    error_count: usize,
    scene: Scene,
    defaults: Defaults,
    iterations: u64,
    /// Tokens consumed so far (see `Limits::max_tokens`).
    tokens_read: u64,
    macro_depth: usize,
    /// Directives being run inside the reading of another (`<1, #if (A) 2 #end>`).
    directive_depth: usize,
    include_depth: usize,
    objects_created: usize,
    debug_output: String,
    camera_seen: bool,
    /// The parameters of the function whose body is being read: names not to resolve.
    function_params: Vec<Rc<str>>,
    /// The objects `trace()` has prepared.
    traced: trace::Traced,
    /// Images read so far, by file and decoding: each is read once however many maps use it.
    images: std::collections::HashMap<(PathBuf, String), Arc<crate::scene::image::Image>>,
    /// Fonts read so far, by their canonical path.
    fonts: std::collections::HashMap<PathBuf, Arc<crate::scene::font::Font>>,
    /// `global_settings { noise_generator }`, once the scene sets it.
    noise_generator: Option<crate::scene::pattern::Generator>,
    /// How many uses of unsupported features were reported (repeats too): a block whose parts
    /// were all unsupported is not reported again as empty.
    unsupported_uses: usize,
    /// The last id given to a token source.
    source_ids: u64,
    /// The files included so far, by path: their size and time when read, and their tokens.
    included: std::collections::HashMap<PathBuf, IncludeStamp>,
    /// Stretches skipped so far (`skip_to`): where each ended, with the tokens it is in.
    skips: std::collections::HashMap<cursor::SkipKey, (Rc<[Token]>, usize)>,
}

impl<'s> Evaluator<'s> {
    fn new(sources: &'s mut SourceMap, options: LoadOptions, scene_dir: PathBuf) -> Self {
        let mut allowed = vec![scene_dir];
        allowed.extend(options.include_paths.iter().cloned());
        allowed.extend(options.library_paths.iter().map(|l| l.dir.clone()));
        allowed.extend(options.allow_paths.iter().cloned());
        let allowed = allowed
            .into_iter()
            .filter_map(|p| std::fs::canonicalize(p).ok())
            .collect();
        let writable = options
            .allow_paths
            .iter()
            .filter_map(|p| std::fs::canonicalize(p).ok())
            .collect();
        Evaluator {
            sources,
            options,
            allowed,
            writable,
            open_files: Vec::new(),
            scopes: Scopes::default(),
            streams: Vec::new(),
            conds: Vec::new(),
            blocks: Vec::new(),
            peeked: None,
            pending: Default::default(),
            resolve_names: true,
            last_span: Span::default(),
            statement_depth: None,
            warned: Default::default(),
            diagnostics: Vec::new(),
            error_count: 0,
            scene: Scene::default(),
            defaults: Defaults::default(),
            iterations: 0,
            tokens_read: 0,
            macro_depth: 0,
            directive_depth: 0,
            include_depth: 0,
            objects_created: 0,
            debug_output: String::new(),
            camera_seen: false,
            function_params: Vec::new(),
            traced: trace::Traced::default(),
            images: Default::default(),
            fonts: Default::default(),
            noise_generator: None,
            unsupported_uses: 0,
            source_ids: 0,
            skips: std::collections::HashMap::new(),
            included: std::collections::HashMap::new(),
        }
    }

    fn run_file(&mut self, tokens: Rc<[Token]>) {
        let n = tokens.len();
        self.push_source(tokens, 0, n, cursor::SourceKind::File);
        loop {
            // Past the token limit every read fails: its one report is enough.
            if self.error_count >= self.options.max_errors
                || self.tokens_read > self.options.limits.max_tokens
            {
                break;
            }
            let scope_depth = self.scopes.depth();
            self.statement_depth = None;
            let result = self.next();
            // The sources the statement began in (a directive's error stays in its file).
            let sources = self.statement_depth.unwrap_or(self.streams.len());
            match result {
                Ok(None) => {
                    if self.raw_peek().is_none() {
                        break;
                    }
                    // A closer with nothing open: `read_element` reports it.
                }
                Ok(Some(el)) => {
                    if let Err(d) = self.statement(el) {
                        let fatal = d.code == Code::ParseTooDeep;
                        self.report(d);
                        if fatal {
                            break;
                        }
                        self.recover(sources, scope_depth);
                    }
                }
                Err(d) => {
                    // What follows these would only repeat them (or, for `#error`, is not
                    // to be read).
                    let fatal = d.code == Code::LimitIterations
                        || d.code == Code::LimitTokens
                        || d.code == Code::LimitDepth
                        || d.code == Code::ParseTooDeep
                        || d.code == Code::DirectiveErrorDirective;
                    self.report(d);
                    if fatal {
                        break;
                    }
                    self.recover(sources, scope_depth);
                }
            }
        }
        // What the scene file leaves open (unless reading stopped before its end).
        if self.raw_peek().is_none() {
            while let Some(c) = self.conds.pop() {
                let d = cursor::unclosed(c.head);
                self.report(d);
            }
        }
        self.scene.settings.language_version = self.language_version();
    }

    fn language_version(&self) -> Option<f64> {
        self.scene.settings.language_version
    }

    /// Records a diagnostic, with the macro and include trace of where the cursor is now.
    ///
    /// An unsupported feature is reported once, where it is first met; later uses only count.
    /// Those reports do not count towards `max_errors` (there are only so many features), so a
    /// scene's every unsupported feature is named.
    /// Other errors past `max_errors` are not recorded.
    fn report(&mut self, mut d: Diagnostic) {
        if d.code == expr::FAILED_DECLARATION {
            // Follows from the declaration's own error, reported already; it still counts, so
            // a loop that uses the name over and over stops at the error limit.
            self.error_count += 1;
            return;
        }
        if d.feature.is_some() && d.is_error() {
            self.unsupported_uses += 1;
        }
        if let Some(f) = &d.feature {
            if let Some(first) = self
                .diagnostics
                .iter_mut()
                .find(|e| e.feature.as_ref() == Some(f) && e.is_error())
            {
                first.more_places += 1;
                return;
            }
        } else if d.is_error() {
            // Past the limit an error is dropped: a file that ends with thousands of `#if`s open
            // would otherwise report each, and every report draws the line they stand on.
            if self.error_count >= self.options.max_errors {
                return;
            }
            self.error_count += 1;
        } else if !self.warned.insert((d.code, d.span)) {
            // The same warning at the same place (a loop, a macro called again) once.
            return;
        }
        if d.trace.is_empty() {
            d.trace = self.trace();
        }
        self.diagnostics.push(d);
    }

    pub(super) fn warn(&mut self, d: Diagnostic) {
        let mut d = d;
        d.severity = crate::diag::Severity::Warning;
        self.report(d);
    }

    /// The macro calls and includes the cursor is inside, innermost first.
    fn trace(&self) -> Vec<TraceStep> {
        let steps = self
            .streams
            .iter()
            .rev()
            .filter_map(|s| match &s.kind {
                cursor::SourceKind::Macro { name, call, .. } => Some(TraceStep::Macro {
                    name: name.to_string(),
                    call: *call,
                    times: 1,
                }),
                cursor::SourceKind::Include { directive, .. } => Some(TraceStep::Include {
                    directive: *directive,
                }),
                _ => None,
            })
            .collect();
        TraceStep::compress(steps)
    }

    /// Adds the current trace to an error that has none (before the frames it names unwind).
    fn traced(&self, mut d: Diagnostic) -> Diagnostic {
        if d.trace.is_empty() {
            d.trace = self.trace();
        }
        d
    }

    fn count_object(&mut self, span: Span) -> EResult<()> {
        self.count_objects(1, span)
    }

    fn count_objects(&mut self, n: usize, span: Span) -> EResult<()> {
        self.objects_created = self.objects_created.saturating_add(n);
        if self.objects_created > self.options.limits.max_objects {
            return Err(Diagnostic::error(
                Code::LimitObjects,
                format!(
                    "the scene creates more than {} objects",
                    self.options.limits.max_objects
                ),
            )
            .at(span, "the object over the limit")
            .help("raise the limit with --max-objects if the scene really needs more"));
        }
        Ok(())
    }

    // -----------------------------------------------------------------------------------------
    // Files
    // -----------------------------------------------------------------------------------------

    /// " (found as PATH)" for a file `name` that `resolve_file` found somewhere other than
    /// beside the file naming it, for messages about reading it; empty if it was beside.
    pub(crate) fn found_as(&self, name: &str, span: Span, path: &Path) -> String {
        let beside = self
            .sources
            .file(span.file)
            .path
            .parent()
            .map(|d| d.join(name));
        if beside.as_deref() == Some(path) {
            String::new()
        } else {
            format!(" (found as {})", path.display())
        }
    }

    /// Finds a file named in the scene: beside the including file, then in the include paths.
    /// Returns the path and whether it is the bundled library's.
    pub(crate) fn resolve_file(&self, name: &str, span: Span) -> EResult<Resolved> {
        let here = self
            .sources
            .file(span.file)
            .path
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_else(|| PathBuf::from("."));
        // The including file may itself be in an installed include folder (a macro of
        // shapes.inc naming a font): that folder's links are trusted there too.
        let here_installed = std::fs::canonicalize(&here).is_ok_and(|h| {
            self.options
                .library_paths
                .iter()
                .any(|l| std::fs::canonicalize(&l.dir).is_ok_and(|d| d == h))
        });
        let candidates = std::iter::once((here, here_installed))
            .chain(
                self.options
                    .include_paths
                    .iter()
                    .map(|d| (d.clone(), false)),
            )
            .chain(
                self.options
                    .library_paths
                    .iter()
                    .map(|l| (l.dir.clone(), true)),
            );
        for (dir, installed) in candidates {
            let p = dir.join(name);
            if p.is_file() {
                // An installed include folder's own links are the installer's (Debian links
                // POV-Ray's fonts there from /usr/share/fonts): trusted, so long as the name
                // itself stays in the folder.
                let link_in_library = installed
                    && p.parent()
                        .and_then(|d| std::fs::canonicalize(d).ok())
                        .zip(std::fs::canonicalize(&dir).ok())
                        .is_some_and(|(parent, dir)| parent == dir);
                if !link_in_library {
                    self.check_allowed(&p, span)?;
                }
                return Ok(Resolved::File(p));
            }
        }
        let mut tried = vec![format!("beside {}", self.sources.file(span.file).name)];
        tried.extend(
            self.options
                .include_paths
                .iter()
                .map(|p| p.display().to_string()),
        );
        tried.extend(
            self.options
                .library_paths
                .iter()
                .map(|l| format!("{} ({})", l.dir.display(), l.origin)),
        );
        if let Some(text) = crate::lang::library::file(name) {
            return Ok(Resolved::Library(text));
        }
        Err(
            Diagnostic::error(Code::IoNotFound, format!("cannot find `{name}`"))
                .at(span, "this file")
                .help(format!(
                    "searched {} and Prism's bundled library; add a folder with --include-path or {}",
                    tried.join(", "),
                    crate::lang::library::installed::ENV_VAR
                )),
        )
    }

    fn check_allowed(&self, path: &Path, span: Span) -> EResult<()> {
        let canon = std::fs::canonicalize(path).map_err(|e| {
            Diagnostic::error(
                Code::IoRead,
                format!("cannot read `{}`: {e}", path.display()),
            )
            .at(span, "this file")
        })?;
        if self.allowed.iter().any(|dir| canon.starts_with(dir)) {
            Ok(())
        } else {
            Err(Diagnostic::error(
                Code::IoRefusedPath,
                format!("`{}` is outside the folders this scene may read", canon.display()),
            )
            .at(span, "refused")
            .help("a scene reads only below its own folder, the --include-path folders and the bundled library; widen that with --allow-path DIR"))
        }
    }

    /// Reads and lexes a file found by `resolve_file`.
    pub(crate) fn load_file(
        &mut self,
        resolved: Resolved,
        name: &str,
        span: Span,
    ) -> EResult<Rc<[Token]>> {
        // A file included again unchanged (an include inside a loop) is the same source and
        // the same tokens, not another copy of each.
        let stamp = match &resolved {
            Resolved::File(p) => std::fs::metadata(p)
                .ok()
                .map(|m| (m.len(), m.modified().ok())),
            Resolved::Library(_) => None,
        };
        if let (Resolved::File(p), Some(stamp)) = (&resolved, stamp)
            && let Some((seen, tokens)) = self.included.get(p)
            && *seen == stamp
        {
            return Ok(tokens.clone());
        }
        let (path, text): (PathBuf, Arc<str>) = match resolved {
            Resolved::File(p) => {
                let text = read_text(&p).map_err(|e| {
                    Diagnostic::error(Code::IoRead, format!("cannot read `{}`: {e}", p.display()))
                        .at(span, "this file")
                        .help("the file must be readable UTF-8 text")
                })?;
                (p, text.into())
            }
            Resolved::Library(text) => (
                PathBuf::from(format!("<prism library>/{name}")),
                text.into(),
            ),
        };
        let id = self.sources.add(&path, name.to_string(), text.clone());
        let tokens: Rc<[Token]> = crate::lang::token_cache::lex_file(&path, &text, id).into();
        if let Some(stamp) = stamp {
            self.included.insert(path, (stamp, tokens.clone()));
        }
        Ok(tokens)
    }

    pub(crate) fn source_text(&self, span: Span) -> &str {
        self.sources.text(span)
    }
}

/// A text file; bytes that are not UTF-8 (old POV-Ray files in Latin-1) become U+FFFD.
pub(crate) fn read_text(p: &Path) -> std::io::Result<String> {
    let bytes = std::fs::read(p)?;
    Ok(match String::from_utf8(bytes) {
        Ok(s) => s,
        Err(e) => String::from_utf8_lossy(e.as_bytes()).into_owned(),
    })
}

pub(crate) enum Resolved {
    File(PathBuf),
    Library(&'static str),
}
