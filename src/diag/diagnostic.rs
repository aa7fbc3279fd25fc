//! Every problem Prism reports about a scene: a stable code, a message, the span underlined with
//! a label, a help line, and the trace of macro calls and includes that led there. A
//! `Diagnostic` is plain data; `Report` pairs it with the source map so miette can draw it.

use std::fmt;
use std::sync::Arc;

use miette::{LabeledSpan, MietteError, MietteSpanContents, SourceCode, SourceSpan, SpanContents};

use super::code::Code;
use super::source::{SourceFile, SourceMap, Span};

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
    source: Option<Excerpt>,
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
                    Some(Excerpt::around(file, span)),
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

/// Lines this many before and after a span are all a report may show of its file.
const EXCERPT_LINES: usize = 8;
/// Bytes of a line before or after a span past which the line is cut, and what is kept of it.
const LONG_LINE: usize = 1000;
const KEPT: usize = 120;

/// The line breaks in `bytes` as miette counts them: `\n`, `\r\n` as one, and a lone `\r`.
fn miette_lines(bytes: &[u8]) -> usize {
    let mut n = 0;
    for (i, &b) in bytes.iter().enumerate() {
        if b == b'\n' || (b == b'\r' && bytes.get(i + 1) != Some(&b'\n')) {
            n += 1;
        }
    }
    n
}

fn floor_char_boundary(s: &str, mut i: usize) -> usize {
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// The lines of a file around the span a report points at: what miette reads to draw it.
/// miette finds a span's line by counting lines from the start of the text it is given, so
/// given the whole file a report cost as much as the text before the span (a report at the end
/// of a 14 MB mesh include read all of it); given these lines it costs only them.
#[derive(Debug)]
struct Excerpt {
    name: String,
    text: Arc<str>,
    /// The excerpt's byte range in the file; `start` begins line `first_line` (0-based).
    start: usize,
    end: usize,
    first_line: usize,
    /// The bytes of the first line left out before `start` (miette counts columns in bytes).
    skipped: usize,
}

impl Excerpt {
    fn around(file: &SourceFile, span: Span) -> Excerpt {
        let bytes = file.text.as_bytes();
        if file.has_lone_cr() {
            // miette counts a lone `\r` as a line break and the source map does not: the
            // excerpt's first line would be numbered wrong, so the excerpt is the whole file,
            // unless the span is far along a long line (miette panics drawing a label past
            // column 65,535): then it is cut as below, its lines counted as miette counts them.
            let from = (span.start as usize).min(bytes.len());
            let to = (span.end as usize).clamp(from, bytes.len());
            let line_start = bytes[..from]
                .iter()
                .rposition(|&b| b == b'\n' || b == b'\r')
                .map_or(0, |i| i + 1);
            if from - line_start > LONG_LINE {
                let start = floor_char_boundary(&file.text, from - KEPT);
                let line_end = bytes[to..]
                    .iter()
                    .position(|&b| b == b'\n' || b == b'\r')
                    .map_or(bytes.len(), |i| to + i);
                let end = line_end.min(floor_char_boundary(
                    &file.text,
                    (to + KEPT).min(bytes.len()),
                ));
                return Excerpt {
                    name: file.name.clone(),
                    text: file.text.clone(),
                    start,
                    end: end.max(to),
                    first_line: miette_lines(&bytes[..line_start]),
                    skipped: start - line_start,
                };
            }
            return Excerpt {
                name: file.name.clone(),
                text: file.text.clone(),
                start: 0,
                end: bytes.len(),
                first_line: 0,
                skipped: 0,
            };
        }
        let from = (span.start as usize).min(bytes.len());
        let to = (span.end as usize).clamp(from, bytes.len());
        // Back to the start of the line EXCERPT_LINES before the span's, on to the end of the
        // line EXCERPT_LINES after its last, with its newline.
        let mut start = from;
        let mut newlines = 0;
        while start > 0 {
            if bytes[start - 1] == b'\n' {
                newlines += 1;
                if newlines > EXCERPT_LINES {
                    break;
                }
            }
            start -= 1;
        }
        // A span far along a long line (thousands of openings on one line, a mesh list) is
        // shown from a little before it: miette cannot draw a label starting past column
        // 65,535 (it panics), and the line could be megabytes long.
        let line_start = bytes[..from]
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |i| i + 1);
        let mut skipped = 0;
        if from - line_start > LONG_LINE {
            let cut = floor_char_boundary(&file.text, from - KEPT);
            skipped = cut - line_start;
            start = cut;
        }
        let mut end = to;
        let mut newlines = 0;
        while end < bytes.len() {
            end += 1;
            if bytes[end - 1] == b'\n' {
                newlines += 1;
                if newlines > EXCERPT_LINES {
                    break;
                }
            }
            if newlines == 0 && end - to > LONG_LINE {
                end = floor_char_boundary(&file.text, to + KEPT);
                break;
            }
        }
        Excerpt {
            name: file.name.clone(),
            text: file.text.clone(),
            start,
            end,
            first_line: file.line_col(start as u32).0 - 1,
            skipped,
        }
    }
}

impl SourceCode for Excerpt {
    fn read_span<'a>(
        &'a self,
        span: &SourceSpan,
        context_lines_before: usize,
        context_lines_after: usize,
    ) -> Result<Box<dyn SpanContents<'a> + 'a>, MietteError> {
        let inside = span.offset() >= self.start && span.offset() + span.len() <= self.end;
        let (bytes, base, first_line, skipped) = if inside {
            let b = &self.text.as_bytes()[self.start..self.end];
            (b, self.start, self.first_line, self.skipped)
        } else {
            (self.text.as_bytes(), 0, 0, 0)
        };
        let local = SourceSpan::new((span.offset() - base).into(), span.len());
        let c = bytes.read_span(&local, context_lines_before, context_lines_after)?;
        Ok(Box::new(MietteSpanContents::new_named(
            self.name.clone(),
            c.data(),
            SourceSpan::new((c.span().offset() + base).into(), c.span().len()),
            c.line() + first_line,
            // miette gives a column only without lines before; on the excerpt's first line it
            // counts from the cut.
            if c.line() == 0 && context_lines_before == 0 {
                c.column() + skipped
            } else {
                c.column()
            },
            // miette's count of the lines from the start of the text to the excerpt's end.
            c.line_count() + first_line,
        )))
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
        self.source.as_ref().map(|s| s as &dyn SourceCode)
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn a_span_far_along_a_long_line_is_shown_from_near_it_at_its_true_column() {
        let text = format!(
            "a\n{}sphere {{ 0, }}{}\n",
            "é(".repeat(30_000),
            "x".repeat(5000)
        );
        let mut sources = SourceMap::new();
        let id = sources.add(
            Path::new("long.pov"),
            "long.pov".into(),
            text.clone().into(),
        );
        let at = text.find("sphere").unwrap();
        let span = Span::new(id, at, at + 6);
        let excerpt = Excerpt::around(sources.file(id), span);
        let s = SourceSpan::new(at.into(), 6);
        let whole = text.as_bytes().read_span(&s, 0, 0).unwrap();
        let part = excerpt.read_span(&s, 0, 0).unwrap();
        assert_eq!((part.line(), part.column()), (whole.line(), whole.column()));
        assert_eq!(part.column(), 90_000);
        let drawn = excerpt.read_span(&s, 1, 1).unwrap();
        assert!(
            drawn.data().len() < 2 * (KEPT + 6) + 4,
            "{}",
            drawn.data().len()
        );
    }

    #[test]
    fn a_span_far_along_a_long_line_in_a_file_with_lone_returns_is_drawn() {
        // A lone `\r` before and on the long line (the fuzzer's find): miette draws the report
        // instead of panicking on a label past column 65,535, at the line it counts.
        let text = format!(
            "a\rb\n{} #include \"x.inc\"\rc\n",
            "#while (0) ".repeat(8000)
        );
        let mut sources = SourceMap::new();
        let id = sources.add(Path::new("cr.pov"), "cr.pov".into(), text.clone().into());
        let at = text.find("#include").unwrap();
        let d = Diagnostic::error(Code::ParseSyntax, "x").at(Span::new(id, at, at + 8), "here");
        let report = Report::new(&d, &sources);
        let mut drawn = String::new();
        miette::GraphicalReportHandler::new_themed(miette::GraphicalTheme::unicode_nocolor())
            .render_report(&mut drawn, &report)
            .unwrap();
        assert!(drawn.contains("cr.pov:3:"), "{drawn}");
        assert!(drawn.len() < 2000, "{}", drawn.len());
    }

    #[test]
    fn an_excerpt_reads_a_span_as_the_whole_file_would() {
        // Lines ending in `\n`, some in `\r\n`; then some in a lone `\r` too.
        for lone in ["\n", "\r"] {
            let text: String = (1..=200)
                .map(|i| {
                    let end = match i % 7 {
                        0 => "\r\n",
                        3 => lone,
                        _ => "\n",
                    };
                    format!("line {i} {{ x }}{end}")
                })
                .collect();
            let mut sources = SourceMap::new();
            let id = sources.add(Path::new("big.pov"), "big.pov".into(), text.into());
            let file = sources.file(id);
            let whole = file.text.as_bytes();
            let len = whole.len() as u32;
            for (start, end) in [(0, 4), (5, 5), (1000, 1200), (2500, 2510), (len - 3, len)] {
                let span = Span::new(id, start as usize, end as usize);
                let excerpt = Excerpt::around(file, span);
                let s = SourceSpan::new((start as usize).into(), (end - start) as usize);
                for context in [0, 1, 3, EXCERPT_LINES] {
                    let a = excerpt.read_span(&s, context, context).unwrap();
                    let b = whole.read_span(&s, context, context).unwrap();
                    assert_eq!(a.data(), b.data(), "{start}..{end}, {context} lines");
                    assert_eq!(a.span(), b.span());
                    assert_eq!((a.line(), a.column()), (b.line(), b.column()));
                    assert_eq!(a.line_count(), b.line_count());
                    assert_eq!(a.name(), Some("big.pov"));
                }
            }
        }
    }
}
