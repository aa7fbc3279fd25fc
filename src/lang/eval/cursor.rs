//! The token stream as POV-Ray's parser reads it: a stack of token sources (the scene file, the
//! files it includes, the bodies of the macros it calls), with each directive run where it stands
//! in the stream. Conditionals and loops are states over that stream, not trees: `#if` either reads
//! on or skips tokens to its `#else` or `#end`; `#while` goes back to its own token at `#end`. So
//! a branch not taken is never read, and a block may open in one branch and close after `#end`.
//!
//! Blocks are levels of the same stream: `in_block` reads a block's items up to its closing `}`,
//! wherever that token comes from (another branch, the caller of the macro that opened it).

use std::rc::Rc;

use super::value::Value;
use super::{EResult, Evaluator};
use crate::diag::Span;
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::Element;
use crate::lang::directives::opens;
use crate::lang::lexer::{Tok, Token};

/// Where tokens come from.
/// Where a skip started: in which tokens (their address), at which one, to which directives.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) struct SkipKey {
    tokens: usize,
    from: usize,
    stops: usize,
}

pub(crate) struct Source {
    pub tokens: Rc<[Token]>,
    pub pos: usize,
    pub end: usize,
    pub kind: SourceKind,
    /// Unique among the sources of a load: which one a block level opened in.
    pub id: u64,
}

#[derive(Clone, Debug)]
pub(crate) enum SourceKind {
    /// The scene file.
    File,
    Include {
        scope_depth: usize,
        directive: Span,
    },
    Macro {
        scope_depth: usize,
        name: Rc<str>,
        call: Span,
        /// The array elements passed to it, written back when it returns.
        write_back: Vec<ElementRef>,
    },
    /// Tokens lexed from a mesh list's text, read in place of it.
    Splice,
}

/// An array element passed to a macro: the array's slot, the element's place in it, and the
/// parameter's slot, whose value goes back into the element when the macro returns (an element
/// is passed by reference, as a name is).
#[derive(Clone, Debug)]
pub(crate) struct ElementRef {
    pub array: super::scope::Slot,
    pub flat: usize,
    pub param: super::scope::Slot,
}

/// An open conditional or loop, in the source it was opened in.
#[derive(Clone, Debug)]
pub(crate) struct OpenCond {
    pub cond: Cond,
    /// Its source's index in the source stack.
    pub source: usize,
    /// The directive that opened it.
    pub head: Span,
}

#[derive(Clone, Debug)]
pub(crate) enum Cond {
    /// Reading the branch of an `#if`, `#ifdef` or `#ifndef` that was taken.
    If,
    /// Reading a `#while` body; `start` is the position of its condition.
    While { start: usize },
    /// Reading a `#for` body, which starts at `body`.
    For {
        var: Rc<str>,
        end: f64,
        step: f64,
        body: usize,
    },
    /// Reading the cases of a `#switch` from the first that matched.
    Switch,
}

/// An open `{`, `[` or `(` the builders are reading the items of.
#[derive(Clone, Debug)]
pub(crate) struct Level {
    /// The token that closes it.
    pub close: &'static str,
    /// The span of the block as its element has it (`Block::span`), to match the two.
    pub key: Span,
    /// The opening token.
    pub open: Span,
    /// Whether a builder has started reading it (`in_block`); a level nobody reads is skipped.
    pub entered: bool,
    /// The source it opened in, and whether that source was left after an error: then its
    /// closing token is in that source, not in what follows, and nothing is skipped for it.
    pub source: u64,
    pub abandoned: bool,
}

/// The most blocks and brackets open at once. Real scenes nest a few dozen deep; each level
/// costs stack, and a loop whose body opens a block it never closes nests one deeper per pass.
const MAX_OPEN_LEVELS: usize = 1000;

impl Evaluator<'_> {
    // -----------------------------------------------------------------------------------------
    // Raw tokens: no directive runs
    // -----------------------------------------------------------------------------------------

    /// The next token of the stream without running it, popping sources that have ended (their
    /// scopes end with them). `None` at the end of the scene file.
    pub(super) fn raw_peek(&mut self) -> Option<&Token> {
        loop {
            let top = self.streams.last()?;
            if top.pos < top.end {
                let s = self.streams.last()?;
                return s.tokens.get(s.pos);
            }
            if matches!(top.kind, SourceKind::File) {
                return None;
            }
            self.pop_source();
        }
    }

    /// The next token without ending any source: what follows a value, looked at to see
    /// whether the value goes on (an operator after a macro's last token belongs to the
    /// expression the macro stands in). Ending a source there would end an include file before
    /// the `#include` at its end has run.
    pub(super) fn peek_through(&self) -> Option<&Token> {
        self.streams
            .iter()
            .rev()
            .find(|s| s.pos < s.end)
            .and_then(|s| s.tokens.get(s.pos))
    }

    /// Consumes the next token (ending the sources before it that have ended).
    pub(super) fn raw_advance(&mut self) {
        if self.streams.last().is_some_and(|s| s.pos >= s.end) {
            self.raw_peek();
        }
        if let Some(s) = self.streams.last_mut() {
            if let Some(t) = s.tokens.get(s.pos) {
                self.last_span = t.span;
            }
            s.pos += 1;
            self.tokens_read += 1;
        }
    }

    pub(super) fn raw_next(&mut self) -> Option<Token> {
        let t = self.raw_peek().cloned();
        if t.is_some() {
            self.raw_advance();
        }
        t
    }

    /// The token after the next one, looking only in the current source (where a keyword and
    /// its `{`, or a name and its `(`, stand together).
    pub(super) fn raw_peek2(&mut self) -> Option<&Token> {
        self.raw_peek()?;
        let s = self.streams.last()?;
        if s.pos + 1 < s.end {
            s.tokens.get(s.pos + 1)
        } else {
            None
        }
    }

    pub(super) fn push_source(
        &mut self,
        tokens: Rc<[Token]>,
        start: usize,
        end: usize,
        kind: SourceKind,
    ) {
        self.source_ids += 1;
        self.streams.push(Source {
            tokens,
            pos: start,
            end,
            kind,
            id: self.source_ids,
        });
    }

    /// Ends the innermost source: its scope ends, and what it left open is reported.
    pub(super) fn pop_source(&mut self) {
        let index = self.streams.len().saturating_sub(1);
        let Some(s) = self.streams.pop() else {
            return;
        };
        // A conditional or loop that its source does not close.
        while self.conds.last().is_some_and(|c| c.source >= index) {
            let c = self.conds.pop().expect("checked");
            let d = Diagnostic::error(
                Code::ParseSyntax,
                "this directive has no `#end` before its file or macro ends",
            )
            .at(c.head, "never closed")
            .help("add the `#end` that closes it");
            let d = self.traced(d);
            self.report(d);
        }
        match s.kind {
            SourceKind::Macro {
                scope_depth,
                write_back,
                ..
            } => {
                self.scopes.truncate(scope_depth);
                self.macro_depth -= 1;
                for e in write_back {
                    let v = e.param.borrow().clone();
                    if let Value::Array(arr) = &mut *e.array.borrow_mut()
                        && let Some(item) = Rc::make_mut(arr).items.get_mut(e.flat)
                    {
                        *item = Some(v);
                    }
                }
            }
            SourceKind::Include { scope_depth, .. } => {
                self.scopes.truncate(scope_depth);
                self.include_depth -= 1;
            }
            SourceKind::File | SourceKind::Splice => {}
        }
    }

    /// The position of the next token in the current source.
    pub(super) fn source_pos(&self) -> usize {
        self.streams.last().map_or(0, |s| s.pos)
    }

    pub(super) fn set_source_pos(&mut self, pos: usize) {
        if let Some(s) = self.streams.last_mut() {
            s.pos = pos;
        }
    }

    /// Where to point at the end of the input.
    pub(super) fn end_of_input(&self) -> Span {
        self.streams
            .first()
            .and_then(|s| s.tokens.last().map(|t| t.span))
            .map(|s| Span {
                file: s.file,
                start: s.end,
                end: s.end,
            })
            .unwrap_or_default()
    }

    // -----------------------------------------------------------------------------------------
    // Tokens with directives run
    // -----------------------------------------------------------------------------------------

    /// The next token that is not a directive, running the directives before it.
    pub(super) fn token_peek(&mut self) -> EResult<Option<Token>> {
        if self.tokens_read > self.options.limits.max_tokens {
            return Err(self.token_limit());
        }
        loop {
            match self.raw_peek() {
                Some(t) if matches!(t.tok, Tok::Directive(_)) => {
                    let t = self.raw_next().expect("peeked");
                    // A directive inside a directive's value runs inside its reading: a loop
                    // whose body opens `#declare X = f(` and never closes it nests one deeper
                    // each pass, on the stack.
                    if self.directive_depth >= self.options.limits.max_depth {
                        return Err(Diagnostic::error(
                            Code::LimitDepth,
                            format!(
                                "directives nest more than {} deep inside other directives' values",
                                self.options.limits.max_depth
                            ),
                        )
                        .at(t.span, "this directive is one too many")
                        .help("a value is probably never closed (a missing `)`, `>` or `}`)"));
                    }
                    self.directive_depth += 1;
                    let r = self.directive(t);
                    self.directive_depth -= 1;
                    r?;
                }
                Some(t) => return Ok(Some(t.clone())),
                None => return Ok(None),
            }
        }
    }

    /// The report that the scene read more tokens than `Limits::max_tokens` allows.
    #[cold]
    fn token_limit(&self) -> Diagnostic {
        let at = self.peek_through().map_or(self.last_span, |t| t.span);
        let d = Diagnostic::error(
            Code::LimitTokens,
            format!(
                "the scene read more than {} tokens (each pass of a loop and each macro call counts anew)",
                self.options.limits.max_tokens
            ),
        )
        .at(at, "reading stopped here")
        .help("a loop or macro does more work on each pass than intended; raise the limit with --max-tokens if the scene really needs more");
        self.traced(d)
    }

    /// Whether the next raw token is the operator `op` (a directive there ends what is being
    /// read: POV-Ray runs it only once the value before it is complete).
    pub(super) fn next_is_op(&mut self, op: &str) -> bool {
        self.peek_through().is_some_and(|t| t.is_op(op))
    }

    /// Reads the operator `op` or fails with `what` expected.
    pub(super) fn expect_op(&mut self, op: &'static str, what: &str) -> EResult<Span> {
        match self.token_peek()? {
            Some(t) if t.is_op(op) => {
                self.raw_advance();
                Ok(t.span)
            }
            Some(t) => Err(Diagnostic::error(
                Code::ParseSyntax,
                format!("expected `{op}` {what}, found {}", describe_token(&t)),
            )
            .at(t.span, format!("`{op}` expected here"))
            .help(format!("write `{op}` {what}"))),
            None => Err(Diagnostic::error(
                Code::ParseSyntax,
                format!("expected `{op}` {what}, found the end of the file"),
            )
            .at(self.end_of_input(), "the file ends here")
            .help(format!("write `{op}` {what}"))),
        }
    }

    // -----------------------------------------------------------------------------------------
    // Skipping: untaken branches, macro bodies, error recovery
    // -----------------------------------------------------------------------------------------

    /// Skips raw tokens of the current source to the next directive among `stops` at this
    /// level of nesting (directives in between nest by their `#end`s), and returns it, consumed.
    /// `None` (with nothing consumed past the source's end) if the source ends first.
    pub(super) fn skip_to(&mut self, stops: &'static [&'static str]) -> Option<Token> {
        // A stretch skipped once is skipped again in one step: a loop or a macro that defines
        // a macro or holds an untaken branch skips the same tokens on every pass.
        let s = self.streams.last()?;
        let key = SkipKey {
            tokens: Rc::as_ptr(&s.tokens) as *const Token as usize,
            from: s.pos,
            stops: stops.as_ptr() as usize,
        };
        if let Some((_, at)) = self.skips.get(&key).filter(|(_, at)| *at < s.end) {
            let at = *at;
            let s = self.streams.last_mut()?;
            s.pos = at + 1;
            return Some(s.tokens[at].clone());
        }
        let mut depth = 0usize;
        loop {
            let s = self.streams.last_mut()?;
            if s.pos >= s.end {
                return None;
            }
            let at = s.pos;
            let t = &s.tokens[at];
            s.pos += 1;
            if let Tok::Directive(w) = &t.tok {
                if depth == 0 && stops.contains(&&**w) {
                    let t = t.clone();
                    // The tokens are kept with the entry, so their address names them.
                    let tokens = s.tokens.clone();
                    self.skips.insert(key, (tokens, at));
                    return Some(t);
                }
                if opens(w) {
                    depth += 1;
                } else if &**w == "end" {
                    depth = depth.saturating_sub(1);
                }
            }
        }
    }

    /// Skips an untaken stretch to its `#end`, or fails naming `head` as never closed.
    pub(super) fn skip_to_end(&mut self, head: Span) -> EResult<()> {
        match self.skip_to(&["end"]) {
            Some(_) => Ok(()),
            None => Err(unclosed(head)),
        }
    }

    /// After an error in a statement: drops what the statement had open (sources above
    /// `sources`, blocks, lookahead), skipping the rest of its blocks' tokens.
    /// Leaves the sources above the first `keep` (the macros and includes an error stopped in,
    /// never to be read to their end): their open conditionals go with them unreported, since
    /// they were not left open by the scene.
    pub(super) fn abandon_sources(&mut self, keep: usize) {
        let keep = keep.max(1);
        while self.conds.last().is_some_and(|c| c.source >= keep) {
            self.conds.pop();
        }
        let left: Vec<u64> = self.streams.iter().skip(keep).map(|s| s.id).collect();
        for l in &mut self.blocks {
            if left.contains(&l.source) {
                l.abandoned = true;
            }
        }
        while self.streams.len() > keep {
            self.pop_source();
        }
    }

    pub(super) fn recover(&mut self, sources: usize, scope_depth: usize) {
        self.peeked = None;
        self.pending.clear();
        self.abandon_sources(sources);
        // The levels whose closing tokens are still to come in the sources kept.
        let mut depth = self.blocks.iter().filter(|l| !l.abandoned).count();
        self.blocks.clear();
        // Directives opened and closed inside the skipped tokens nest; an `#end` beyond them
        // closes a conditional the statement had opened.
        let mut nested = 0usize;
        while depth > 0 {
            let Some(t) = self.raw_next() else { break };
            match &t.tok {
                Tok::Op("{" | "[" | "(") => depth += 1,
                Tok::Op("}" | "]" | ")") => depth -= 1,
                Tok::Directive(w) if opens(w) => nested += 1,
                Tok::Directive(w) if &**w == "end" => {
                    if nested > 0 {
                        nested -= 1;
                    } else if self
                        .conds
                        .last()
                        .is_some_and(|c| c.source + 1 == self.streams.len())
                    {
                        self.conds.pop();
                    }
                }
                _ => {}
            }
        }
        // The rest of the statement's line, up to what can start a statement on a later one.
        let line_of_error = self.last_span;
        while let Some(t) = self.raw_peek().cloned() {
            let starts = match &t.tok {
                Tok::Directive(_) | Tok::Ident(_) | Tok::Reserved(_) => {
                    self.starts_line(t.span) || t.span.file != line_of_error.file
                }
                _ => false,
            };
            if starts {
                break;
            }
            let t = self.raw_next().expect("peeked");
            if let Tok::Directive(w) = &t.tok
                && &**w == "end"
                && self
                    .conds
                    .last()
                    .is_some_and(|c| c.source + 1 == self.streams.len())
            {
                self.conds.pop();
            }
        }
        let n = self.streams.len();
        self.conds.retain(|c| c.source < n);
        // Reading goes on in the sources kept, so their tables stay: an error in a macro's
        // directive resumes inside that macro, with its parameters.
        let owned =
            self.streams
                .iter()
                .rev()
                .find_map(|s| match s.kind {
                    SourceKind::Macro { scope_depth, .. }
                    | SourceKind::Include { scope_depth, .. } => Some(scope_depth + 1),
                    _ => None,
                })
                .unwrap_or(1);
        let keep = scope_depth.max(owned);
        if self.scopes.depth() > keep {
            self.scopes.truncate(keep);
        }
    }

    /// Whether only whitespace stands between the start of its line and `span`.
    fn starts_line(&self, span: Span) -> bool {
        let text = &self.sources.file(span.file).text;
        let before = &text[..(span.start as usize).min(text.len())];
        before
            .chars()
            .rev()
            .take_while(|c| *c != '\n')
            .all(char::is_whitespace)
    }

    // -----------------------------------------------------------------------------------------
    // Blocks
    // -----------------------------------------------------------------------------------------

    /// Opens a level the next items belong to until `close`; `key` is its element's span.
    pub(super) fn open_level(&mut self, close: &'static str, key: Span, open: Span) {
        let source = self.streams.last().map_or(0, |s| s.id);
        self.blocks.push(Level {
            source,
            abandoned: false,
            close,
            key,
            open,
            entered: false,
        });
    }

    /// Where the block just opened closes, if its `}` is in the same source and no directive
    /// stands between (a block closed from another branch has no end known in advance).
    pub(super) fn block_end(&self) -> Option<Span> {
        let s = self.streams.last()?;
        let mut depth = 1usize;
        for t in &s.tokens[s.pos..s.end] {
            match &t.tok {
                Tok::Op("{") => depth += 1,
                Tok::Op("}") => {
                    depth -= 1;
                    if depth == 0 {
                        return Some(t.span);
                    }
                }
                Tok::Directive(_) => return None,
                _ => {}
            }
        }
        None
    }

    /// Runs `f` over the items of the block or bracket just read (its level is the innermost),
    /// then reads its closing token.
    pub(super) fn in_level<T>(
        &mut self,
        open: Span,
        f: impl FnOnce(&mut Self) -> EResult<T>,
    ) -> EResult<T> {
        let depth = self.blocks.len();
        if depth > MAX_OPEN_LEVELS {
            // At its opening token: the block may run on for pages.
            let at = self.blocks.last().map_or(open, |l| l.open);
            return Err(Diagnostic::error(
                Code::ParseTooDeep,
                format!("blocks and brackets nested more than {MAX_OPEN_LEVELS} deep"),
            )
            .at(at, "one too many")
            .help("a loop or macro probably opens a block on each pass that it never closes"));
        }
        match self.blocks.last_mut() {
            Some(l) if l.key == open && !l.entered => l.entered = true,
            _ => {
                return Err(
                    Diagnostic::error(Code::Internal, "a block was read out of order")
                        .at(open, "this block"),
                );
            }
        }
        let v = f(self).map_err(|d| self.traced(d))?;
        self.close_level(depth)?;
        Ok(v)
    }

    /// Reads the closing token of level `depth` (the innermost), after its items.
    fn close_level(&mut self, depth: usize) -> EResult<()> {
        if let Some(el) = self.peeked.take() {
            return Err(self.left_over(&el));
        }
        if let Some(el) = self.pending.pop_front() {
            return Err(self.left_over(&el));
        }
        let Some(level) = self.blocks.get(depth - 1).cloned() else {
            return Ok(());
        };
        match self.token_peek()? {
            Some(t) if t.is_op(level.close) => {
                self.raw_advance();
                self.blocks.truncate(depth - 1);
                Ok(())
            }
            Some(t) => Err(Diagnostic::error(
                Code::ParseSyntax,
                format!("expected `{}`, found {}", level.close, describe_token(&t)),
            )
            .at(t.span, "more than the block takes")
            .help(format!(
                "close the block with `{}` before this",
                level.close
            ))),
            None => Err(
                Diagnostic::error(Code::ParseSyntax, "unexpected end of file")
                    .at(
                        level.open,
                        format!("this `{}` is never closed", opener(level.close)),
                    )
                    .help(format!("add the missing `{}`", level.close)),
            ),
        }
    }

    fn left_over(&self, el: &Element) -> Diagnostic {
        Diagnostic::error(
            Code::EvalUnexpected,
            format!(
                "{} is left over at the end of the block",
                super::build::describe(el)
            ),
        )
        .at(el.span(), "not used")
        .help("remove it, or check what the block takes")
    }

    /// Skips the rest of the blocks opened above `depth`, with their closing tokens (after an
    /// error inside them that is not the statement's).
    pub(super) fn skip_levels_to(&mut self, depth: usize) {
        self.peeked = None;
        self.pending.clear();
        let open = self
            .blocks
            .iter()
            .skip(depth)
            .filter(|l| !l.abandoned)
            .count();
        self.blocks.truncate(depth);
        self.skip_raw_closing(open);
    }

    /// Skips the items of a level nobody read, with its closing token; directives in it do not
    /// run (POV-Ray would not have read them either: the block was not wanted).
    pub(super) fn skip_unentered(&mut self) {
        while self.blocks.last().is_some_and(|l| !l.entered) && self.peeked.is_none() {
            self.blocks.pop();
            self.skip_raw_closing(1);
        }
    }

    /// Skips raw tokens until `open` brackets are closed (nested ones count), directives unrun.
    pub(super) fn skip_raw_closing(&mut self, mut open: usize) {
        while open > 0 {
            let Some(t) = self.raw_next() else { return };
            match &t.tok {
                Tok::Op("{" | "[") => open += 1,
                Tok::Op("}" | "]") => open -= 1,
                _ => {}
            }
        }
    }
}

fn opener(close: &str) -> &'static str {
    match close {
        "}" => "{",
        "]" => "[",
        _ => "(",
    }
}

pub(super) fn unclosed(head: Span) -> Diagnostic {
    Diagnostic::error(
        Code::ParseSyntax,
        "this directive has no `#end` before its file or macro ends",
    )
    .at(head, "never closed")
    .help("add the `#end` that closes it")
}

/// A token as an error message names it.
pub(crate) fn describe_token(t: &Token) -> String {
    match &t.tok {
        Tok::Number(n) => format!("the number {n}"),
        Tok::Str(s) => format!("the string \"{s}\""),
        Tok::Reserved(w) => format!("`{w}`"),
        Tok::Ident(w) => format!("`{w}`"),
        Tok::Directive(w) => format!("`#{w}`"),
        Tok::Op(o) => format!("`{o}`"),
        Tok::ListText => "a list".into(),
        Tok::UnterminatedString => "a string that never closes".into(),
        Tok::UnterminatedComment => "a comment that never closes".into(),
        Tok::Stray(c) => format!("`{c}`"),
    }
}
