//! Every problem Prism reports about a scene: a stable code, a message, the span underlined with
//! a label, a help line, and the trace of macro calls and includes that led there. A
//! `Diagnostic` is plain data; `Report` pairs it with the source map so miette can draw it.

use std::fmt;
use std::sync::Arc;

use miette::{LabeledSpan, NamedSource, SourceSpan};

use super::code::Code;
use super::source::{SourceMap, Span};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    Error,
    Warning,
}

/// One step of the path to an error: the call or include it happened in.
#[derive(Clone, Debug, PartialEq)]
pub enum TraceStep {
    /// Inside macro `name`, called at `call`, `times` times in a row (recursion).
    Macro {
        name: String,
        call: Span,
        times: usize,
    },
    /// Inside a file included at `directive`.
    Include { directive: Span },
    /// Steps left out of a long trace.
    Elided(usize),
}

/// A diagnostic: boxed, so the `Result`s that carry one stay small on the happy path.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic(Box<DiagnosticData>);

impl std::ops::Deref for Diagnostic {
    type Target = DiagnosticData;
    fn deref(&self) -> &DiagnosticData {
        &self.0
    }
}

impl std::ops::DerefMut for Diagnostic {
    fn deref_mut(&mut self) -> &mut DiagnosticData {
        &mut self.0
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct DiagnosticData {
    pub severity: Severity,
    /// Stable and documented: `prism::parse::syntax`, `prism::eval::expected_vector`, ...
    pub code: Code,
    pub message: String,
    pub span: Option<Span>,
    pub label: String,
    pub help: Option<String>,
    /// Innermost first.
    pub trace: Vec<TraceStep>,
    /// The POV-Ray feature this error is about, when it is one Prism does not support (`agate`,
    /// `#fopen`, `sky_sphere`): how `check` names each such feature once, and what the corpus
    /// counts as a blocker.
    pub feature: Option<String>,
    /// Further places the same unsupported feature was met, not reported again.
    pub more_places: usize,
}

impl Diagnostic {
    pub fn error(code: Code, message: impl Into<String>) -> Diagnostic {
        Diagnostic(Box::new(DiagnosticData {
            severity: Severity::Error,
            code,
            message: message.into(),
            span: None,
            label: String::new(),
            help: None,
            trace: Vec::new(),
            feature: None,
            more_places: 0,
        }))
    }

    pub fn warning(code: Code, message: impl Into<String>) -> Diagnostic {
        let mut d = Diagnostic::error(code, message);
        d.severity = Severity::Warning;
        d
    }

    pub fn at(mut self, span: Span, label: impl Into<String>) -> Diagnostic {
        self.span = Some(span);
        self.label = label.into();
        self
    }

    pub fn help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }

    /// Marks the diagnostic as being about the unsupported feature `name`.
    pub fn feature(mut self, name: impl Into<String>) -> Diagnostic {
        self.feature = Some(name.into());
        self
    }

    /// The label, with the count of further places an unsupported feature was met.
    pub fn full_label(&self) -> String {
        match self.more_places {
            0 => self.label.clone(),
            1 => format!("{} (and in 1 more place)", self.label),
            n => format!("{} (and in {n} more places)", self.label),
        }
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }

    /// The report as plain text, one line per part: what the snapshot tests compare and what
    /// `--quiet` tools can grep.
    pub fn plain(&self, sources: &SourceMap) -> String {
        let mut out = String::new();
        let kind = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        out.push_str(&format!("{kind}[{}]: {}\n", self.code, self.message));
        if let Some(span) = self.span {
            let text = sources.text(span).lines().next().unwrap_or("");
            if text.is_empty() {
                out.push_str(&format!(
                    "  --> {}: {}\n",
                    sources.location(span),
                    self.full_label()
                ));
            } else {
                out.push_str(&format!(
                    "  --> {}: {} `{text}`\n",
                    sources.location(span),
                    self.full_label()
                ));
            }
        }
        for step in &self.trace {
            out.push_str(&format!("  {}\n", step.describe(sources)));
        }
        if let Some(help) = &self.help {
            out.push_str(&format!("  help: {help}\n"));
        }
        out
    }
}

impl TraceStep {
    pub fn describe(&self, sources: &SourceMap) -> String {
        match self {
            TraceStep::Macro { name, call, times } if *times > 1 => format!(
                "in macro {name} called from {} ({times} times, recursively)",
                sources.location(*call)
            ),
            TraceStep::Macro { name, call, .. } => {
                format!("in macro {name} called from {}", sources.location(*call))
            }
            TraceStep::Include { directive } => {
                format!("included from {}", sources.location(*directive))
            }
            TraceStep::Elided(n) => format!("... and {n} more calls"),
        }
    }

    pub fn span(&self) -> Option<Span> {
        match self {
            TraceStep::Macro { call, .. } => Some(*call),
            TraceStep::Include { directive } => Some(*directive),
            TraceStep::Elided(_) => None,
        }
    }

    /// Folds repeated calls from the same place into one step and keeps a long trace to its
    /// innermost and outermost steps.
    pub fn compress(steps: Vec<TraceStep>) -> Vec<TraceStep> {
        let mut out: Vec<TraceStep> = Vec::new();
        for s in steps {
            if let (
                Some(TraceStep::Macro {
                    call: last_call,
                    times,
                    ..
                }),
                TraceStep::Macro { call, .. },
            ) = (out.last_mut(), &s)
                && last_call == call
            {
                *times += 1;
                continue;
            }
            out.push(s);
        }
        const KEEP: usize = 8;
        if out.len() > 2 * KEEP {
            let hidden = out.len() - 2 * KEEP;
            let tail = out.split_off(out.len() - KEEP);
            out.truncate(KEEP);
            out.push(TraceStep::Elided(hidden));
            out.extend(tail);
        }
        out
    }
}

/// The unsupported features among `diags`, each once, in the order first met, with how many
/// places use it.
pub fn unsupported_features(diags: &[Diagnostic]) -> Vec<(&str, usize)> {
    diags
        .iter()
        .filter_map(|d| d.feature.as_deref().map(|f| (f, d.more_places + 1)))
        .collect()
}

/// A diagnostic made ready for miette: its own copy of the file text it points into.
#[derive(Debug)]
pub struct Report {
    severity: Severity,
    code: &'static str,
    message: String,
    help: Option<String>,
    source: Option<NamedSource<Arc<str>>>,
    labels: Vec<LabeledSpan>,
    related: Vec<Report>,
}

impl Report {
    pub fn new(diag: &Diagnostic, sources: &SourceMap) -> Report {
        let (source, labels) = match diag.span {
            Some(span) if (span.file as usize) < sources.files().len() => {
                let file = sources.file(span.file);
                // miette's header names file:line:col; the label says what is wrong there.
                let label = if diag.label.is_empty() {
                    "here".to_string()
                } else {
                    diag.full_label()
                };
                (
                    Some(NamedSource::new(file.name.clone(), file.text.clone())),
                    vec![LabeledSpan::new_with_span(
                        Some(label),
                        SourceSpan::new((span.start as usize).into(), span.len()),
                    )],
                )
            }
            _ => (None, Vec::new()),
        };
        let related = diag
            .trace
            .iter()
            .map(|step| {
                let mut note = Diagnostic::warning(Code::Trace, step.describe(sources));
                if let Some(span) = step.span() {
                    note = note.at(
                        span,
                        match step {
                            TraceStep::Include { .. } => "included here",
                            _ => "called here",
                        },
                    );
                }
                let mut r = Report::new(&note, sources);
                r.code = "";
                r
            })
            .collect();
        Report {
            severity: diag.severity,
            code: diag.code.as_str(),
            message: diag.message.clone(),
            help: diag.help.clone(),
            source,
            labels,
            related,
        }
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Report {}

impl miette::Diagnostic for Report {
    fn code<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        if self.code.is_empty() {
            None
        } else {
            Some(Box::new(self.code))
        }
    }

    fn severity(&self) -> Option<miette::Severity> {
        Some(match self.severity {
            Severity::Error => miette::Severity::Error,
            Severity::Warning if self.code.is_empty() => miette::Severity::Advice,
            Severity::Warning => miette::Severity::Warning,
        })
    }

    fn help<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        self.help
            .as_ref()
            .map(|h| Box::new(h) as Box<dyn fmt::Display>)
    }

    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        self.source.as_ref().map(|s| s as &dyn miette::SourceCode)
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = LabeledSpan> + '_>> {
        if self.labels.is_empty() {
            None
        } else {
            Some(Box::new(self.labels.iter().cloned()))
        }
    }

    fn related<'a>(&'a self) -> Option<Box<dyn Iterator<Item = &'a dyn miette::Diagnostic> + 'a>> {
        if self.related.is_empty() {
            None
        } else {
            Some(Box::new(
                self.related.iter().map(|r| r as &dyn miette::Diagnostic),
            ))
        }
    }
}
