//! Text to syntax tree: pest over `grammar/scene.pest`, then a walk over pest's pairs that builds
//! `ast` nodes with their spans. Syntax errors become diagnostics that say what was expected in
//! words, not in grammar rule names.

use std::collections::HashSet;
use std::rc::Rc;
use std::sync::{Mutex, OnceLock};

use pest::Parser as _;
use pest::iterators::Pair;

use super::ast::*;
use super::diagnostic::Diagnostic;
use super::source::Span;

#[derive(pest_derive::Parser)]
#[grammar = "../grammar/scene.pest"]
struct SceneParser;

/// The most syntax errors reported from one file.
pub const MAX_SYNTAX_ERRORS: usize = 20;

/// Parses one file's text. `file` is its id in the source map, used in every span. On syntax
/// errors the parser resumes at the next statement and reports every error it found.
pub fn parse_file(text: &str, file: u32) -> Result<Body, Vec<Diagnostic>> {
    check_nesting(text, file).map_err(|d| vec![d])?;
    let mut out = Vec::new();
    let mut errors = Vec::new();
    let mut start = 0usize;
    while start <= text.len() && errors.len() < MAX_SYNTAX_ERRORS {
        let rest = &text[start..];
        match SceneParser::parse(Rule::next_element, rest) {
            Ok(mut pairs) => {
                let outer = pairs.next().expect("next_element yields one pair");
                let Some(p) = outer.into_inner().next() else {
                    break;
                };
                if p.as_rule() == Rule::EOI {
                    break;
                }
                let end = p.as_span().end();
                let builder = Builder {
                    file,
                    base: start,
                    source: text,
                };
                match builder.element(p) {
                    Ok(el) => out.push(el),
                    Err(d) => errors.push(d),
                }
                start += end.max(1);
            }
            Err(e) => {
                let d = syntax_error(e, text, start, file);
                let at = d.span.map_or(start, |s| s.start as usize);
                errors.push(d);
                match recovery_point(text, start, at) {
                    Some(next) if next > start => start = next,
                    _ => break,
                }
            }
        }
    }
    if errors.is_empty() {
        Ok(out.into())
    } else {
        Err(errors)
    }
}

/// Where to resume after a syntax error at `at` in the statement starting at `start`: just after
/// the `}` that closes the statement's outermost block, if it closes after the error; else the
/// next line that starts with a statement or a directive.
fn recovery_point(text: &str, start: usize, at: usize) -> Option<usize> {
    let bytes = text.as_bytes();
    let mut depth = 0usize;
    let mut i = start;
    let mut line_start = true;
    while i < bytes.len() {
        let c = bytes[i];
        if line_start && i > at && !c.is_ascii_whitespace() {
            let word: String = text[i..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_' || *c == '#')
                .collect();
            if starts_statement(&word) {
                return Some(i);
            }
        }
        if !c.is_ascii_whitespace() {
            line_start = false;
        }
        match c {
            b'\n' => line_start = true,
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            b'"' => {
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'{' => depth += 1,
            b'}' => {
                if depth == 1 && i >= at {
                    return Some(i + 1);
                }
                depth = depth.saturating_sub(1);
            }
            _ => {}
        }
        i += 1;
    }
    None
}

fn starts_statement(word: &str) -> bool {
    word.starts_with('#')
        || matches!(
            word,
            "camera"
                | "light_source"
                | "background"
                | "global_settings"
                | "sphere"
                | "plane"
                | "box"
                | "cylinder"
                | "cone"
                | "torus"
                | "disc"
                | "triangle"
                | "smooth_triangle"
                | "mesh"
                | "mesh2"
                | "object"
                | "union"
                | "merge"
                | "intersection"
                | "difference"
        )
}

/// Deepest nesting of brackets a file may have. Real scenes stay far below; the limit keeps the
/// recursive-descent parser (and everything that walks the tree) within its stack.
pub const MAX_NESTING: usize = 1000;

/// Rejects text nested deeper than `MAX_NESTING` before pest recurses into it.
fn check_nesting(text: &str, file: u32) -> Result<(), Diagnostic> {
    let bytes = text.as_bytes();
    let mut stack: Vec<(u8, usize)> = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                let mut depth = 0usize;
                while i < bytes.len() {
                    if bytes[i] == b'/' && bytes.get(i + 1) == Some(&b'*') {
                        depth += 1;
                        i += 2;
                    } else if bytes[i] == b'*' && bytes.get(i + 1) == Some(&b'/') {
                        depth -= 1;
                        i += 2;
                        if depth == 0 {
                            break;
                        }
                    } else {
                        i += 1;
                    }
                }
                continue;
            }
            b'"' => {
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                    if bytes[i] == b'\\' {
                        i += 1;
                    }
                    i += 1;
                }
            }
            c @ (b'(' | b'{' | b'[' | b'<') => {
                stack.push((c, i));
                if stack.len() > MAX_NESTING {
                    return Err(Diagnostic::error(
                        "prism::parse::too_deep",
                        format!("brackets nest more than {MAX_NESTING} levels deep"),
                    )
                    .at(Span::new(file, i, i + 1), "too deep here")
                    .help("no scene needs this much nesting; look for a runaway bracket or a generated file gone wrong"));
                }
            }
            b'>' if stack.last().is_some_and(|&(c, _)| c == b'<') => {
                stack.pop();
            }
            c @ (b')' | b'}' | b']') => {
                let open = match c {
                    b')' => b'(',
                    b'}' => b'{',
                    _ => b'[',
                };
                // Pops the comparisons (`<` never closed) inside the group too.
                while let Some((o, _)) = stack.pop() {
                    if o == open {
                        break;
                    }
                }
            }
            _ => {}
        }
        i += 1;
    }
    Ok(())
}

/// Most operators in one expression (a left-deep tree that deep is walked recursively).
const MAX_OPERATORS: usize = 100_000;

/// Interns a reserved word: the set is small and fixed, so leaking each once is bounded.
fn intern(word: &str) -> &'static str {
    static WORDS: OnceLock<Mutex<HashSet<&'static str>>> = OnceLock::new();
    let mut set = WORDS
        .get_or_init(Default::default)
        .lock()
        .unwrap_or_else(|e| e.into_inner());
    if let Some(w) = set.get(word) {
        return w;
    }
    let leaked: &'static str = Box::leak(word.to_owned().into_boxed_str());
    set.insert(leaked);
    leaked
}

struct Builder<'s> {
    file: u32,
    /// Where the text this builder's pairs come from starts in the file.
    base: usize,
    /// The whole file's text.
    source: &'s str,
}

type PResult<T> = Result<T, Diagnostic>;

impl Builder<'_> {
    /// A pair's span without the whitespace pest may leave at its end.
    fn span(&self, p: &Pair<Rule>) -> Span {
        let s = p.as_span();
        let trimmed = s.as_str().trim_end().len();
        Span::new(
            self.file,
            self.base + s.start(),
            self.base + s.start() + trimmed,
        )
    }

    fn elements<'a>(&self, pairs: impl Iterator<Item = Pair<'a, Rule>>) -> PResult<Body> {
        let mut out = Vec::new();
        for p in pairs {
            out.push(self.element(p)?);
        }
        Ok(out.into())
    }

    fn element(&self, p: Pair<Rule>) -> PResult<Element> {
        let span = self.span(&p);
        Ok(match p.as_rule() {
            Rule::block => Element::Block(Rc::new(self.block(p)?)),
            Rule::keyword => Element::Keyword(Keyword {
                name: intern(p.as_str()),
                span,
            }),
            Rule::expr => Element::Expr(Rc::new(self.expr(p)?)),
            Rule::comma => Element::Comma(span),
            Rule::semicolon => Element::Semicolon(span),
            Rule::bracket_group => Element::Bracket(Rc::new(Bracket {
                body: self.elements(p.into_inner())?,
                span,
            })),
            Rule::number_run => Element::Numbers(Rc::new(self.number_run(p.as_str(), span))),
            _ => Element::Directive(Rc::new(self.directive(p)?)),
        })
    }

    fn block(&self, p: Pair<Rule>) -> PResult<Block> {
        let span = self.span(&p);
        let mut inner = p.into_inner();
        if inner
            .peek()
            .is_some_and(|q| q.as_rule() == Rule::list_block)
        {
            return self.block(inner.next().expect("peeked"));
        }
        let kw = inner.next().expect("block starts with its keyword");
        let body = match inner.peek() {
            Some(q) if q.as_rule() == Rule::list_text => self.list_text(&q)?,
            _ => self.elements(inner)?,
        };
        Ok(Block {
            keyword: Keyword {
                name: intern(kw.as_str()),
                span: self.span(&kw),
            },
            body,
            span,
        })
    }

    /// The elements of a mesh2 list's text (a `list_text` token): read by hand when it is only
    /// numbers, vectors and commas, as the grammar would have read it; else parsed with
    /// `list_body`.
    fn list_text(&self, p: &Pair<Rule>) -> PResult<Body> {
        let text = p.as_str();
        let at = self.base + p.as_span().start();
        if let Some(body) = self.scan_list(text, at) {
            return Ok(body);
        }
        match SceneParser::parse(Rule::list_body, text) {
            Ok(mut pairs) => {
                let body = pairs.next().expect("list_body yields one pair");
                let sub = Builder {
                    file: self.file,
                    base: at,
                    source: self.source,
                };
                sub.elements(body.into_inner().filter(|q| q.as_rule() != Rule::EOI))
            }
            Err(e) => Err(syntax_error(e, self.source, at, self.file)),
        }
    }

    /// `scan_list`'s fast path: `None` unless `text` is a sequence of unsigned numbers, commas
    /// and literal vectors of one to five signed numbers, each vector followed by a comma or the
    /// end (so none is an operand of an expression).
    fn scan_list(&self, text: &str, at: usize) -> Option<Body> {
        let b = text.as_bytes();
        let ws = |i: &mut usize| {
            while *i < b.len() && matches!(b[*i], b' ' | b'\t'..=b'\r') {
                *i += 1;
            }
        };
        // The end of the number starting at `i`, by the grammar's `number` rule.
        let number = |mut i: usize| -> Option<usize> {
            let digits = |i: &mut usize| {
                let s = *i;
                while *i < b.len() && b[*i].is_ascii_digit() {
                    *i += 1;
                }
                *i > s
            };
            let int = digits(&mut i);
            if i < b.len() && b[i] == b'.' {
                i += 1;
                if !digits(&mut i) && !int {
                    return None;
                }
            } else if !int {
                return None;
            }
            if i < b.len() && matches!(b[i], b'e' | b'E') {
                i += 1;
                if i < b.len() && matches!(b[i], b'+' | b'-') {
                    i += 1;
                }
                if !digits(&mut i) {
                    return None;
                }
            }
            Some(i)
        };
        // The end of the vector starting at the `<` at `i`.
        let vector = |mut i: usize| -> Option<usize> {
            i += 1;
            for k in 0..5 {
                ws(&mut i);
                if i < b.len() && b[i] == b'-' {
                    i += 1;
                }
                i = number(i)?;
                ws(&mut i);
                match b.get(i) {
                    Some(b'>') => return Some(i + 1),
                    Some(b',') if k < 4 => i += 1,
                    _ => return None,
                }
            }
            None
        };
        // After a number or a vector: only a comma or the end may follow.
        let follows_ok = |mut i: usize| {
            ws(&mut i);
            i == b.len() || b[i] == b','
        };
        let mut out = Vec::new();
        let mut i = 0;
        loop {
            ws(&mut i);
            let Some(&c) = b.get(i) else { break };
            match c {
                b',' => {
                    out.push(Element::Comma(Span::new(self.file, at + i, at + i + 1)));
                    i += 1;
                }
                b'<' => {
                    let start = i;
                    let mut end = vector(i)?;
                    loop {
                        if !follows_ok(end) {
                            return None;
                        }
                        let mut j = end;
                        ws(&mut j);
                        if j == b.len() {
                            break;
                        }
                        j += 1;
                        ws(&mut j);
                        match b.get(j) {
                            Some(b'<') => end = vector(j)?,
                            _ => break,
                        }
                    }
                    let span = Span::new(self.file, at + start, at + end);
                    let run = self.number_run(&text[start..end], span);
                    out.push(Element::Numbers(Rc::new(run)));
                    i = end;
                }
                b'0'..=b'9' | b'.' => {
                    let end = number(i)?;
                    if !follows_ok(end) {
                        return None;
                    }
                    let span = Span::new(self.file, at + i, at + end);
                    let value = parse_number(&text[i..end]);
                    out.push(Element::Expr(Rc::new(Expr::Number(value, span))));
                    i = end;
                }
                _ => return None,
            }
        }
        Some(out.into())
    }

    /// The vectors of a `number_run` token: the grammar has checked its text is `<n, n, ...>`
    /// runs separated by commas, with whitespace and comments between; this reads the numbers.
    fn number_run(&self, text: &str, span: Span) -> NumberRun {
        let bytes = text.as_bytes();
        let mut vectors = Vec::new();
        let mut spans = Vec::new();
        let mut i = 0;
        let skip = |i: &mut usize| {
            while *i < bytes.len() {
                match bytes[*i] {
                    b' ' | b'\t'..=b'\r' | b',' => *i += 1,
                    b'/' if bytes.get(*i + 1) == Some(&b'/') => {
                        while *i < bytes.len() && bytes[*i] != b'\n' {
                            *i += 1;
                        }
                    }
                    b'/' if bytes.get(*i + 1) == Some(&b'*') => {
                        let mut depth = 0usize;
                        while *i < bytes.len() {
                            if bytes[*i] == b'/' && bytes.get(*i + 1) == Some(&b'*') {
                                depth += 1;
                                *i += 2;
                            } else if bytes[*i] == b'*' && bytes.get(*i + 1) == Some(&b'/') {
                                depth -= 1;
                                *i += 2;
                                if depth == 0 {
                                    break;
                                }
                            } else {
                                *i += 1;
                            }
                        }
                    }
                    _ if text.is_char_boundary(*i) && text[*i..].starts_with('\u{FEFF}') => *i += 3,
                    _ => break,
                }
            }
        };
        while i < bytes.len() {
            skip(&mut i);
            if i >= bytes.len() {
                break;
            }
            // At a `<`.
            let start = i;
            i += 1;
            let mut v = LiteralVector {
                len: 0,
                values: [0.0; 5],
            };
            loop {
                skip(&mut i);
                if i >= bytes.len() || bytes[i] == b'>' {
                    i += 1;
                    break;
                }
                let n0 = i;
                while i < bytes.len()
                    && matches!(bytes[i], b'0'..=b'9' | b'.' | b'-' | b'+' | b'e' | b'E')
                {
                    i += 1;
                }
                if (v.len as usize) < 5 {
                    v.values[v.len as usize] = parse_number(&text[n0..i]);
                    v.len += 1;
                }
            }
            vectors.push(v);
            spans.push(Span::new(
                self.file,
                span.start as usize + start,
                span.start as usize + i,
            ));
        }
        NumberRun {
            vectors,
            spans,
            span,
        }
    }

    fn name(&self, p: &Pair<Rule>) -> Name {
        Name {
            text: p.as_str().into(),
            span: self.span(p),
            reserved: p.as_rule() == Rule::reserved_name,
        }
    }

    fn lvalue(&self, p: Pair<Rule>) -> PResult<LValue> {
        let mut inner = p.into_inner();
        let name = self.name(&inner.next().expect("lvalue has a name"));
        let indices = inner.map(|i| self.full_expr(i)).collect::<PResult<_>>()?;
        Ok(LValue { name, indices })
    }

    fn body(&self, p: Pair<Rule>) -> PResult<Body> {
        debug_assert_eq!(p.as_rule(), Rule::body);
        self.elements(p.into_inner())
    }

    fn directive(&self, p: Pair<Rule>) -> PResult<Directive> {
        let span = self.span(&p);
        let rule = p.as_rule();
        let mut inner = p.into_inner().peekable();
        // `#` is a literal; the first inner pair is the directive's keyword.
        let head_kw = inner.next().expect("directive has its keyword");
        let head = Span::new(
            self.file,
            span.start as usize,
            self.base + head_kw.as_span().end(),
        );
        let kind = match rule {
            Rule::declare_dir | Rule::local_dir => {
                if inner
                    .peek()
                    .is_some_and(|p| p.as_rule() == Rule::deprecation)
                {
                    inner.next();
                }
                let target = self.lvalue(inner.next().expect("declare target"))?;
                let v = inner.next().expect("declare value");
                let v = v.into_inner().next().expect("declare value inner");
                let value = match v.as_rule() {
                    Rule::block => DeclValue::Block(Rc::new(self.block(v)?)),
                    Rule::array_decl => DeclValue::Array(self.array_decl(v)?),
                    Rule::function_decl => {
                        let fspan = self.span(&v);
                        let mut params = Vec::new();
                        let mut body = Vec::new();
                        for q in v.into_inner() {
                            match q.as_rule() {
                                Rule::kw_function => {}
                                Rule::fn_param => params.push(self.name(&q)),
                                _ => body.push(self.element(q)?),
                            }
                        }
                        DeclValue::Function(Rc::new(FunctionDef {
                            params,
                            body: body.into(),
                            span: fspan,
                        }))
                    }
                    _ => DeclValue::Expr(self.expr(v)?),
                };
                DirectiveKind::Declare {
                    local: rule == Rule::local_dir,
                    target,
                    value,
                }
            }
            Rule::undef_dir => DirectiveKind::Undef(self.name(&inner.next().expect("undef name"))),
            Rule::if_dir => {
                let cond = self.full_expr(inner.next().expect("if condition"))?;
                let body = self.body(inner.next().expect("if body"))?;
                let mut branches = vec![(cond, body)];
                let mut otherwise = None;
                for clause in inner {
                    match clause.as_rule() {
                        Rule::elseif_clause => {
                            let mut c = clause.into_inner();
                            c.next();
                            let cond = self.full_expr(c.next().expect("elseif condition"))?;
                            let body = self.body(c.next().expect("elseif body"))?;
                            branches.push((cond, body));
                        }
                        Rule::else_clause => otherwise = Some(self.else_body(clause)?),
                        _ => {}
                    }
                }
                DirectiveKind::If {
                    branches,
                    otherwise,
                }
            }
            Rule::ifdef_dir | Rule::ifndef_dir => {
                let name = self.lvalue(inner.next().expect("ifdef name"))?;
                let then = self.body(inner.next().expect("ifdef body"))?;
                let mut otherwise = None;
                for clause in inner {
                    if clause.as_rule() == Rule::else_clause {
                        otherwise = Some(self.else_body(clause)?);
                    }
                }
                DirectiveKind::IfDef {
                    negate: rule == Rule::ifndef_dir,
                    name,
                    then,
                    otherwise,
                }
            }
            Rule::while_dir => {
                let cond = self.full_expr(inner.next().expect("while condition"))?;
                let body = self.body(inner.next().expect("while body"))?;
                DirectiveKind::While { cond, body }
            }
            Rule::for_dir => {
                let var = self.name(&inner.next().expect("for variable"));
                let mut exprs = Vec::new();
                let mut body = None;
                for q in inner {
                    match q.as_rule() {
                        Rule::full_expr => exprs.push(self.full_expr(q)?),
                        Rule::body => body = Some(self.body(q)?),
                        _ => {}
                    }
                }
                let mut exprs = exprs.into_iter();
                let from = exprs.next().expect("for start");
                let to = exprs.next().expect("for end");
                DirectiveKind::For {
                    var,
                    from,
                    to,
                    step: exprs.next(),
                    body: body.expect("for body"),
                }
            }
            Rule::switch_dir => {
                let value = self.full_expr(inner.next().expect("switch value"))?;
                let mut clauses = Vec::new();
                let mut otherwise = None;
                for clause in inner {
                    let cspan = self.span(&clause);
                    match clause.as_rule() {
                        Rule::case_clause => {
                            let mut c = clause.into_inner();
                            c.next();
                            let e = self.full_expr(c.next().expect("case value"))?;
                            let body = self.body(c.next().expect("case body"))?;
                            clauses.push(SwitchClause {
                                test: SwitchTest::Case(e),
                                body,
                                span: cspan,
                            });
                        }
                        Rule::range_clause => {
                            let mut c = clause.into_inner();
                            c.next();
                            let lo = self.full_expr(c.next().expect("range low"))?;
                            let hi = self.full_expr(c.next().expect("range high"))?;
                            let body = self.body(c.next().expect("range body"))?;
                            clauses.push(SwitchClause {
                                test: SwitchTest::Range(lo, hi),
                                body,
                                span: cspan,
                            });
                        }
                        Rule::else_clause => otherwise = Some(self.else_body(clause)?),
                        _ => {}
                    }
                }
                DirectiveKind::Switch {
                    value,
                    clauses,
                    otherwise,
                }
            }
            Rule::macro_dir => {
                let name = self.name(&inner.next().expect("macro name"));
                let mut params = Vec::new();
                let mut body = None;
                for q in inner {
                    match q.as_rule() {
                        Rule::macro_param => {
                            let mut m = q.into_inner();
                            let first = m.next().expect("macro parameter");
                            let (optional, id) = if first.as_rule() == Rule::kw_optional {
                                (true, m.next().expect("parameter name"))
                            } else {
                                (false, first)
                            };
                            params.push(MacroParam {
                                name: self.name(&id),
                                optional,
                            });
                        }
                        Rule::body => body = Some(self.body(q)?),
                        _ => {}
                    }
                }
                DirectiveKind::Macro(Rc::new(MacroDef {
                    name,
                    params,
                    body: body.expect("macro body"),
                    span,
                }))
            }
            Rule::include_dir => {
                DirectiveKind::Include(self.expr(inner.next().expect("include file"))?)
            }
            Rule::version_dir => {
                DirectiveKind::Version(self.expr(inner.next().expect("version value"))?)
            }
            Rule::debug_dir | Rule::warning_dir | Rule::error_dir => DirectiveKind::Message {
                level: match rule {
                    Rule::debug_dir => MessageLevel::Debug,
                    Rule::warning_dir => MessageLevel::Warning,
                    _ => MessageLevel::Error,
                },
                text: self.expr(inner.next().expect("message"))?,
            },
            Rule::default_dir => DirectiveKind::Default(self.elements(inner)?),
            Rule::break_dir => DirectiveKind::Break,
            Rule::unknown_dir => DirectiveKind::Unknown(self.name(&head_kw)),
            Rule::file_dir => DirectiveKind::FileIo(self.name(&head_kw)),
            r => unreachable!("not a directive rule: {r:?}"),
        };
        Ok(Directive { kind, span, head })
    }

    fn else_body(&self, clause: Pair<Rule>) -> PResult<Body> {
        let mut c = clause.into_inner();
        c.next();
        self.body(c.next().expect("else body"))
    }

    fn array_decl(&self, p: Pair<Rule>) -> PResult<ArrayDecl> {
        let span = self.span(&p);
        let mut dims = Vec::new();
        let mut items = None;
        for q in p.into_inner() {
            match q.as_rule() {
                Rule::full_expr => dims.push(self.full_expr(q)?),
                Rule::array_items => items = Some(self.array_items(q)?),
                _ => {}
            }
        }
        Ok(ArrayDecl { dims, items, span })
    }

    fn array_items(&self, p: Pair<Rule>) -> PResult<Vec<ArrayItem>> {
        p.into_inner()
            .map(|q| {
                let span = self.span(&q);
                Ok(match q.as_rule() {
                    Rule::array_nested => ArrayItem::Nested(
                        match q.into_inner().next() {
                            Some(items) => self.array_items(items)?,
                            None => Vec::new(),
                        },
                        span,
                    ),
                    Rule::block => ArrayItem::Block(Rc::new(self.block(q)?)),
                    _ => ArrayItem::Expr(self.expr(q)?),
                })
            })
            .collect()
    }

    // ---------------------------------------------------------------------------------------
    // Expressions
    // ---------------------------------------------------------------------------------------

    /// `expr` (arithmetic only) or `logic_expr`: operands and operators, by precedence.
    fn expr(&self, p: Pair<Rule>) -> PResult<Expr> {
        debug_assert!(matches!(p.as_rule(), Rule::expr | Rule::logic_expr));
        let mut operands = Vec::new();
        let mut ops = Vec::new();
        for q in p.into_inner() {
            match q.as_rule() {
                Rule::operand => operands.push(self.operand(q)?),
                Rule::arith_op | Rule::any_op => ops.push(binary_op(q.as_str())),
                r => unreachable!("unexpected rule in expression: {r:?}"),
            }
        }
        if ops.len() > MAX_OPERATORS {
            let span = operands.first().map(Expr::span).unwrap_or_default();
            return Err(Diagnostic::error(
                "prism::parse::too_long",
                format!("an expression with more than {MAX_OPERATORS} operators"),
            )
            .at(span, "this expression")
            .help("split it with #declare"));
        }
        Ok(climb(operands, ops))
    }

    fn full_expr(&self, p: Pair<Rule>) -> PResult<Expr> {
        debug_assert_eq!(p.as_rule(), Rule::full_expr);
        let span = self.span(&p);
        let mut inner = p.into_inner();
        let cond = self.expr(inner.next().expect("condition"))?;
        match (inner.next(), inner.next()) {
            (Some(a), Some(b)) => Ok(Expr::Ternary(
                Box::new(cond),
                Box::new(self.full_expr(a)?),
                Box::new(self.full_expr(b)?),
                span,
            )),
            _ => Ok(cond),
        }
    }

    fn operand(&self, p: Pair<Rule>) -> PResult<Expr> {
        let mut prefixes = Vec::new();
        let mut value = None;
        for q in p.into_inner() {
            match q.as_rule() {
                Rule::prefix_op => {
                    if prefixes.len() >= MAX_NESTING {
                        return Err(Diagnostic::error(
                            "prism::parse::too_deep",
                            format!("more than {MAX_NESTING} signs in a row"),
                        )
                        .at(self.span(&q), "here"));
                    }
                    prefixes.push((q.as_str(), self.span(&q)))
                }
                Rule::member => {
                    let base = value.take().expect("member follows a primary");
                    let name_pair = q.clone().into_inner().next().expect("member name");
                    let span = expr_span(&base).to(self.span(&q));
                    value = Some(Expr::Member(Box::new(base), self.name(&name_pair), span));
                }
                _ => value = Some(self.primary(q)?),
            }
        }
        let mut e = value.expect("operand has a primary");
        for (op, span) in prefixes.into_iter().rev() {
            let op = match op {
                "-" => UnaryOp::Neg,
                "+" => UnaryOp::Plus,
                _ => UnaryOp::Not,
            };
            let s = span.to(e.span());
            e = Expr::Unary(op, Box::new(e), s);
        }
        Ok(e)
    }

    fn primary(&self, p: Pair<Rule>) -> PResult<Expr> {
        let span = self.span(&p);
        Ok(match p.as_rule() {
            Rule::number => Expr::Number(parse_number(p.as_str()), span),
            Rule::string => {
                let inner = p.into_inner().next().expect("string content");
                Expr::Str(unescape(inner.as_str()).into(), span)
            }
            Rule::literal_vector => {
                let mut values = [0.0; 5];
                let mut len = 0usize;
                for n in p.into_inner() {
                    // The grammar admits at most five; longer ones take the general path.
                    if let Some(slot) = values.get_mut(len) {
                        *slot = parse_number(n.as_str());
                        len += 1;
                    }
                }
                if len < 2 {
                    Expr::Number(values[0], span)
                } else {
                    Expr::Literal(
                        LiteralVector {
                            len: len as u8,
                            values,
                        },
                        span,
                    )
                }
            }
            Rule::vector => {
                let comps = p
                    .into_inner()
                    .map(|q| self.expr(q))
                    .collect::<PResult<Vec<_>>>()?;
                // A `matrix` is written as a vector of 12; the evaluator limits others to 5.
                if comps.len() > 64 {
                    return Err(Diagnostic::error(
                        "prism::parse::vector_too_long",
                        "a vector has at most 5 components",
                    )
                    .at(span, "this vector")
                    .help(
                        "POV-Ray reads `<1 -2 3>` as `<1-2, 3>`: write commas between components",
                    ));
                }
                if comps.len() == 1 {
                    // `<a>` is just `a`.
                    comps.into_iter().next().expect("one component")
                } else {
                    Expr::Vector(comps, span)
                }
            }
            Rule::colour_lit => Expr::Colour(self.colour_parts(p)?, span),
            Rule::fn_call => {
                let mut inner = p.into_inner();
                let name = intern(inner.next().expect("function name").as_str());
                Expr::Builtin(name, self.args(inner)?, span)
            }
            Rule::macro_call => {
                let mut inner = p.into_inner();
                let name = self.name(&inner.next().expect("macro name"));
                Expr::Call(name, self.args(inner)?, span)
            }
            Rule::constant => Expr::Const(constant(p.as_str()), span),
            Rule::ident_ref => {
                let mut inner = p.into_inner();
                let name = self.name(&inner.next().expect("identifier"));
                let indices = inner.map(|i| self.full_expr(i)).collect::<PResult<_>>()?;
                Expr::Ident(name, indices, span)
            }
            Rule::paren => self.full_expr(p.into_inner().next().expect("parenthesised"))?,
            Rule::misplaced_directive => {
                let d = p.into_inner().next().expect("directive");
                Expr::Misplaced(Rc::new(self.directive(d)?))
            }
            r => unreachable!("not a primary: {r:?}"),
        })
    }

    fn args<'a>(&self, pairs: impl Iterator<Item = Pair<'a, Rule>>) -> PResult<Vec<Arg>> {
        pairs
            .map(|a| {
                let q = a.into_inner().next().expect("argument");
                Ok(match q.as_rule() {
                    Rule::block => Arg::Block(Rc::new(self.block(q)?)),
                    _ => Arg::Expr(self.full_expr(q)?),
                })
            })
            .collect()
    }

    fn colour_parts(&self, p: Pair<Rule>) -> PResult<Vec<ColourPart>> {
        let mut parts = Vec::new();
        for q in p.into_inner() {
            match q.as_rule() {
                Rule::colour_kw => {}
                Rule::colour_spec => parts.push(self.colour_spec(q)?),
                Rule::colour_mod => {
                    let span = self.span(&q);
                    let mut inner = q.into_inner();
                    let first = inner.next().expect("colour modifier");
                    if first.as_rule() == Rule::colour_spec {
                        parts.push(self.colour_spec(first)?);
                    } else {
                        let comp = match first.as_str() {
                            "red" => Component::Red,
                            "green" => Component::Green,
                            "blue" => Component::Blue,
                            "filter" => Component::Filter,
                            _ => Component::Transmit,
                        };
                        let e = self.expr(inner.next().expect("component value"))?;
                        parts.push(ColourPart::Component(comp, e, span));
                    }
                }
                Rule::expr => parts.push(ColourPart::Base(self.expr(q)?)),
                r => unreachable!("unexpected rule in colour: {r:?}"),
            }
        }
        Ok(parts)
    }

    fn colour_spec(&self, q: Pair<Rule>) -> PResult<ColourPart> {
        let span = self.span(&q);
        let mut inner = q.into_inner();
        let kw = inner.next().expect("rgb keyword").as_str();
        let e = self.expr(inner.next().expect("rgb value"))?;
        let rest = kw.strip_prefix('s').unwrap_or(kw);
        let suffix = &rest[3..];
        Ok(ColourPart::Spec(
            RgbKind {
                srgb: kw.starts_with('s'),
                filter: suffix.contains('f'),
                transmit: suffix.contains('t'),
            },
            e,
            span,
        ))
    }
}

fn expr_span(e: &Expr) -> Span {
    e.span()
}

fn parse_number(s: &str) -> f64 {
    // The grammar admits only decimal literals, which Rust's parser reads exactly.
    s.parse().unwrap_or(f64::NAN)
}

fn unescape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let mut chars = s.chars();
    while let Some(c) = chars.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        match chars.next() {
            Some('n') => out.push('\n'),
            Some('t') => out.push('\t'),
            Some('r') => out.push('\r'),
            Some('\\') => out.push('\\'),
            Some('"') => out.push('"'),
            Some('\'') => out.push('\''),
            Some(other) => {
                // POV-Ray keeps unknown escapes (Windows paths): so do we.
                out.push('\\');
                out.push(other);
            }
            None => out.push('\\'),
        }
    }
    out
}

fn constant(s: &str) -> Constant {
    match s {
        "pi" => Constant::Pi,
        "tau" => Constant::Tau,
        "true" | "yes" | "on" => Constant::True,
        "false" | "no" | "off" => Constant::False,
        "x" => Constant::X,
        "y" => Constant::Y,
        "z" => Constant::Z,
        "t" => Constant::T,
        "u" => Constant::U,
        "v" => Constant::V,
        "clock" => Constant::Clock,
        "clock_delta" => Constant::ClockDelta,
        "clock_on" => Constant::ClockOn,
        "frame_number" => Constant::FrameNumber,
        "initial_clock" => Constant::InitialClock,
        "final_clock" => Constant::FinalClock,
        "initial_frame" => Constant::InitialFrame,
        "final_frame" => Constant::FinalFrame,
        "image_width" => Constant::ImageWidth,
        "image_height" => Constant::ImageHeight,
        "version" => Constant::Version,
        other => unreachable!("grammar constant without a meaning: {other}"),
    }
}

fn binary_op(s: &str) -> BinaryOp {
    match s {
        "+" => BinaryOp::Add,
        "-" => BinaryOp::Sub,
        "*" => BinaryOp::Mul,
        "/" => BinaryOp::Div,
        "<" => BinaryOp::Lt,
        "<=" => BinaryOp::Le,
        ">" => BinaryOp::Gt,
        ">=" => BinaryOp::Ge,
        "=" => BinaryOp::Eq,
        "!=" => BinaryOp::Ne,
        "&" => BinaryOp::And,
        "|" => BinaryOp::Or,
        "^" => BinaryOp::Pow,
        other => unreachable!("grammar operator without a meaning: {other}"),
    }
}

/// POV-Ray's precedence, loosest first: `&` and `|` together, comparisons, `+ -`, `* /`.
fn precedence(op: BinaryOp) -> u8 {
    match op {
        BinaryOp::Or | BinaryOp::And => 2,
        BinaryOp::Lt | BinaryOp::Le | BinaryOp::Gt | BinaryOp::Ge | BinaryOp::Eq | BinaryOp::Ne => {
            3
        }
        BinaryOp::Add | BinaryOp::Sub => 4,
        BinaryOp::Mul | BinaryOp::Div => 5,
        BinaryOp::Pow => 6,
    }
}

/// Operator-precedence climbing over `a op b op c ...`, all operators left-associative.
fn climb(operands: Vec<Expr>, ops: Vec<BinaryOp>) -> Expr {
    let mut values: Vec<Expr> = Vec::with_capacity(operands.len());
    let mut stack: Vec<BinaryOp> = Vec::with_capacity(ops.len());
    let mut operands = operands.into_iter();
    values.push(operands.next().expect("at least one operand"));
    fn reduce(values: &mut Vec<Expr>, op: BinaryOp) {
        let b = values.pop().expect("right operand");
        let a = values.pop().expect("left operand");
        let span = a.span().to(b.span());
        values.push(Expr::Binary(op, Box::new(a), Box::new(b), span));
    }
    for (op, rhs) in ops.into_iter().zip(operands) {
        while let Some(&top) = stack.last() {
            if precedence(top) >= precedence(op) {
                stack.pop();
                reduce(&mut values, top);
            } else {
                break;
            }
        }
        stack.push(op);
        values.push(rhs);
    }
    while let Some(op) = stack.pop() {
        reduce(&mut values, op);
    }
    values.pop().expect("one value remains")
}

// ---------------------------------------------------------------------------------------------
// Syntax errors in words
// ---------------------------------------------------------------------------------------------

fn syntax_error(e: pest::error::Error<Rule>, text: &str, base: usize, file: u32) -> Diagnostic {
    let pos = base
        + match e.location {
            pest::error::InputLocation::Pos(p) => p,
            pest::error::InputLocation::Span((s, _)) => s,
        };
    let positives: Vec<Rule> = match &e.variant {
        pest::error::ErrorVariant::ParsingError { positives, .. } => positives.clone(),
        _ => Vec::new(),
    };
    describe_syntax_error(text, pos, &positives, file)
}

/// The token at `pos`, as a short piece of text, and its span.
fn token_at(text: &str, pos: usize, file: u32) -> (String, Span) {
    let rest = &text[pos.min(text.len())..];
    let len = match rest.chars().next() {
        None => 0,
        Some(c) if c.is_ascii_alphanumeric() || c == '_' || c == '#' => rest
            .char_indices()
            .skip(1)
            .find(|&(_, c)| !(c.is_ascii_alphanumeric() || c == '_' || c == '.'))
            .map_or(rest.len(), |(i, _)| i),
        Some(c) => c.len_utf8(),
    };
    (rest[..len].to_string(), Span::new(file, pos, pos + len))
}

fn describe_syntax_error(text: &str, pos: usize, positives: &[Rule], file: u32) -> Diagnostic {
    // pest may stop just after the `#` of a directive: report the whole `#word`.
    let before = text[..pos.min(text.len())].trim_end();
    let pos = if before.ends_with('#') {
        before.len() - 1
    } else {
        pos
    };
    let (tok, span) = token_at(text, pos, file);
    let code = "prism::parse::syntax";
    if tok.is_empty() {
        let open = unclosed_brace(text, pos);
        let mut d = Diagnostic::error(code, "unexpected end of file");
        if let Some(open) = open {
            d = d
                .at(Span::new(file, open, open + 1), "this `{` is never closed")
                .help("add the missing `}`");
        } else {
            let at = text.trim_end().len();
            d = d
                .at(Span::new(file, at, at), "the file ends here")
                .help("a directive (`#if`, `#while`, `#macro`, ...) is missing its `#end`, or a value is incomplete");
        }
        return d;
    }
    let wants = |r: Rule| positives.contains(&r);
    if let Some(word) = tok.strip_prefix('#') {
        let word = word.trim();
        if matches!(word, "end" | "else" | "elseif" | "case" | "range") {
            if let Some(open) = unclosed_brace(text, pos) {
                let (line, _) = line_of(text, open);
                return Diagnostic::error(
                    code,
                    format!("`#{word}` inside a block that is still open"),
                )
                .at(span, format!("the `{{` on line {line} is not closed before this"))
                .help("POV-Ray lets a directive's branch open a block that closes after `#end` (`#if (A) merge { #else union { #end`); Prism needs every block to open and close within one branch: repeat the block's contents in each branch, or close the block before the directive");
            }
            return Diagnostic::error(code, format!("`#{word}` without an open directive"))
                .at(span, "nothing to end or continue here")
                .help("`#else`, `#elseif` and `#end` close an `#if`, `#ifdef`, `#while`, `#for`, `#switch` or `#macro`");
        }
    }
    if tok == "{" {
        // `sphear {`: a name where a block's keyword should be.
        let before = text[..pos].trim_end();
        let word: String = before
            .chars()
            .rev()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect::<Vec<_>>()
            .into_iter()
            .rev()
            .collect();
        if !word.is_empty() && !word.starts_with(|c: char| c.is_ascii_digit()) {
            let start = before.len() - word.len();
            let wspan = Span::new(file, start, before.len());
            let mut d = Diagnostic::error(
                "prism::parse::unknown_block",
                format!("`{word}` is not a keyword that opens a block"),
            )
            .at(wspan, "unknown block keyword");
            if let Some(s) = crate::lang::eval::suggest(&word, BLOCK_KEYWORDS.iter().copied()) {
                d = d.help(format!("did you mean `{s}`?"));
            } else {
                d = d.help(
                    "a block starts with a keyword such as sphere, pigment, finish or texture",
                );
            }
            return d;
        }
    }
    if tok == "}" && unclosed_brace(text, pos).is_none() {
        return Diagnostic::error(code, "unexpected `}`")
            .at(span, "this closes nothing")
            .help("remove it, or look for a missing `{` before it");
    }
    // `#decalre A = 1;`: an unknown directive on this line explains what follows it.
    let line_start = text[..pos].rfind('\n').map_or(0, |i| i + 1);
    if let Some(hash) = text[line_start..pos].rfind('#') {
        let at = line_start + hash;
        let word: String = text[at + 1..]
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        if !word.is_empty() && !KNOWN_DIRECTIVES.contains(&word.as_str()) {
            let mut d = Diagnostic::error(
                "prism::parse::unknown_directive",
                format!("unknown directive `#{word}`"),
            )
            .at(
                Span::new(file, at, at + 1 + word.len()),
                "no such directive",
            );
            d = match crate::lang::eval::suggest(&word, KNOWN_DIRECTIVES.iter().copied()) {
                Some(s) => d.help(format!("did you mean `#{s}`?")),
                None => d.help(
                    "directives are #declare, #local, #if, #while, #for, #macro, #include, ...",
                ),
            };
            return d;
        }
    }
    if wants(Rule::expr)
        || wants(Rule::full_expr)
        || wants(Rule::operand)
        || wants(Rule::logic_expr)
    {
        let after_declare = wants(Rule::decl_value);
        return Diagnostic::error(code, format!("expected a value, found `{tok}`"))
            .at(span, "a value is expected here")
            .help(if after_declare {
                "`#declare Name = ` takes a value: a number, a vector like <1, 2, 3>, a colour or a block such as `pigment { .. }`"
            } else {
                "a value is a number, a vector like <1, 2, 3>, a colour like `rgb <1, 0, 0>` or a declared name"
            });
    }
    if wants(Rule::identifier) || wants(Rule::lvalue) {
        let reserved = positives.contains(&Rule::reserved_name);
        let _ = reserved;
        return Diagnostic::error(code, format!("expected a name, found `{tok}`"))
            .at(span, "a name is expected here")
            .help("names start with a letter or `_` and are not reserved words");
    }
    let expected: Vec<String> = positives.iter().map(|r| rule_words(*r)).collect();
    let list = if expected.is_empty() {
        "something else".to_string()
    } else {
        let mut uniq = expected.clone();
        uniq.dedup();
        uniq.join(" or ")
    };
    Diagnostic::error(code, format!("unexpected `{tok}`"))
        .at(span, format!("expected {list}"))
        .help(
            "check the syntax just before this point: a missing `,`, `}` or `)` is the usual cause",
        )
}

fn rule_words(r: Rule) -> String {
    match r {
        Rule::comma => "`,`".into(),
        Rule::semicolon => "`;`".into(),
        Rule::end_dir => "`#end`".into(),
        Rule::block => "a block".into(),
        Rule::keyword => "a keyword".into(),
        Rule::body => "a statement".into(),
        Rule::EOI => "the end of the file".into(),
        Rule::element => "a statement or a value".into(),
        Rule::call_arg => "an argument".into(),
        Rule::arith_op | Rule::any_op => "an operator".into(),
        Rule::member => "`.x`".into(),
        other => format!("{other:?}").replace('_', " "),
    }
}

/// Every directive POV-Ray has, for "did you mean" on a misspelt one.
const KNOWN_DIRECTIVES: &[&str] = &[
    "declare",
    "local",
    "undef",
    "if",
    "ifdef",
    "ifndef",
    "elseif",
    "else",
    "end",
    "while",
    "for",
    "switch",
    "case",
    "range",
    "break",
    "macro",
    "include",
    "version",
    "debug",
    "warning",
    "error",
    "default",
    "fopen",
    "fclose",
    "read",
    "write",
    "statistics",
    "render",
];

/// Keywords that open a block, for "did you mean" on a misspelt one.
const BLOCK_KEYWORDS: &[&str] = &[
    "camera",
    "light_source",
    "background",
    "global_settings",
    "sphere",
    "plane",
    "box",
    "cylinder",
    "cone",
    "torus",
    "disc",
    "triangle",
    "smooth_triangle",
    "mesh",
    "mesh2",
    "object",
    "union",
    "merge",
    "intersection",
    "difference",
    "pigment",
    "finish",
    "texture",
    "interior",
    "material",
    "normal",
    "color_map",
    "colour_map",
    "image_map",
    "reflection",
    "transform",
    "vertex_vectors",
    "normal_vectors",
    "uv_vectors",
    "face_indices",
    "normal_indices",
    "uv_indices",
    "bounded_by",
    "clipped_by",
    "warp",
    "sky_sphere",
    "fog",
    "media",
    "radiosity",
    "photons",
    "isosurface",
];

/// The 1-based line of a byte offset.
fn line_of(text: &str, pos: usize) -> (usize, usize) {
    let before = &text[..pos.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rfind('\n').map_or(pos, |i| pos - i - 1) + 1;
    (line, col)
}

/// The offset of the last `{` before `pos` that has no matching `}` (comments and strings
/// skipped), for "this `{` is never closed".
fn unclosed_brace(text: &str, pos: usize) -> Option<usize> {
    let bytes = text.as_bytes();
    let mut stack = Vec::new();
    let mut i = 0;
    let end = pos.min(bytes.len());
    while i < end {
        match bytes[i] {
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                while i < end && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                let mut depth = 0;
                while i < end {
                    if bytes[i] == b'/' && bytes.get(i + 1) == Some(&b'*') {
                        depth += 1;
                        i += 2;
                    } else if bytes[i] == b'*' && bytes.get(i + 1) == Some(&b'/') {
                        depth -= 1;
                        i += 2;
                        if depth == 0 {
                            break;
                        }
                    } else {
                        i += 1;
                    }
                }
                continue;
            }
            b'"' => {
                i += 1;
                while i < end && bytes[i] != b'"' && bytes[i] != b'\n' {
                    if bytes[i] == b'\\' {
                        i += 1;
                    }
                    i += 1;
                }
            }
            b'{' => stack.push(i),
            b'}' => {
                stack.pop();
            }
            _ => {}
        }
        i += 1;
    }
    stack.pop()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Body {
        parse_file(s, 0).unwrap_or_else(|d| panic!("{s}: {}", d[0].message))
    }

    fn only_expr(s: &str) -> Rc<Expr> {
        let body = parse(&format!("#declare A = {s};"));
        match &body[0] {
            Element::Directive(d) => match &d.kind {
                DirectiveKind::Declare {
                    value: DeclValue::Expr(e),
                    ..
                } => Rc::new(clone_expr(e)),
                other => panic!("{other:?}"),
            },
            other => panic!("{other:?}"),
        }
    }

    fn clone_expr(e: &Expr) -> Expr {
        // Tests only look at shapes of small trees; format-and-compare is enough.
        match e {
            Expr::Number(n, s) => Expr::Number(*n, *s),
            _ => Expr::Str(format!("{e:?}").into(), e.span()),
        }
    }

    #[test]
    fn keywords_are_not_identifiers() {
        let body = parse("sphere { <0,0,0>, 1 phong 0.5 phong_size 40 }");
        let Element::Block(b) = &body[0] else {
            panic!()
        };
        assert_eq!(b.keyword.name, "sphere");
        let kinds: Vec<&str> = b
            .body
            .iter()
            .map(|e| match e {
                Element::Keyword(k) => k.name,
                Element::Expr(_) => "expr",
                Element::Comma(_) => ",",
                _ => "?",
            })
            .collect();
        assert_eq!(
            kinds,
            ["expr", ",", "expr", "phong", "expr", "phong_size", "expr"]
        );
    }

    #[test]
    fn prefix_words_are_not_shadowed() {
        // "no" is a reserved word and a prefix of "noise_generator" and "no_shadow".
        let body = parse("sphere { 0, 1 no_shadow noise_generator 2 }");
        let Element::Block(b) = &body[0] else {
            panic!()
        };
        let names: Vec<&str> = b
            .body
            .iter()
            .filter_map(|e| match e {
                Element::Keyword(k) => Some(k.name),
                _ => None,
            })
            .collect();
        assert_eq!(names, ["no_shadow", "noise_generator"]);
    }

    #[test]
    fn less_than_is_only_an_operator_inside_parentheses() {
        // `box { <0,0,0> <1,1,1> }` is two vectors, not a comparison.
        let body = parse("box { <0,0,0> <1,1,1> }");
        let Element::Block(b) = &body[0] else {
            panic!()
        };
        assert_eq!(b.body.len(), 2);
        // Inside parentheses it compares.
        let e = only_expr("(1 < 2)");
        assert!(format!("{e:?}").contains("Lt"));
    }

    #[test]
    fn multiplication_binds_tighter_than_addition() {
        let e = only_expr("1 + 2 * 3 - 4");
        let s = format!("{e:?}");
        // ((1 + (2 * 3)) - 4)
        assert!(
            s.starts_with("Str(\"Binary(Sub, Binary(Add, Number(1.0"),
            "{s}"
        );
    }

    #[test]
    fn colour_keyword_takes_a_whole_expression() {
        let e = only_expr("rgb <1, 0, 0> * 0.5 filter 0.2");
        let s = format!("{e:?}");
        assert!(s.contains("Spec(RgbKind"), "{s}");
        assert!(s.contains("Component(Filter"), "{s}");
        assert!(s.contains("Binary(Mul"), "{s}");
    }

    #[test]
    fn missing_commas_between_vector_components_are_accepted() {
        let e = only_expr("<1 2 3>");
        assert!(format!("{e:?}").contains("Vector(["));
    }

    #[test]
    fn directives_nest_inside_blocks() {
        let body = parse(
            "union { #declare I = 0; #while (I < 3) sphere { x*I, 0.1 } #declare I = I + 1; #end }",
        );
        let Element::Block(b) = &body[0] else {
            panic!()
        };
        assert!(matches!(b.body[0], Element::Directive(_)));
        assert!(matches!(b.body[1], Element::Directive(_)));
    }

    #[test]
    fn nested_block_comments_are_skipped() {
        let body = parse("/* a /* b */ c */ sphere { 0, 1 } // tail");
        assert_eq!(body.len(), 1);
    }

    #[test]
    fn unclosed_brace_is_reported_where_it_opens() {
        let d = &parse_file("sphere { 0, 1\n", 0).unwrap_err()[0];
        assert_eq!(d.span.map(|s| s.start), Some(7));
        assert!(d.label.contains("never closed"));
    }

    #[test]
    fn runaway_nesting_is_an_error_not_a_stack_overflow() {
        let deep = "(".repeat(100_000);
        let d = &parse_file(&format!("#declare A = {deep}1;"), 0).unwrap_err()[0];
        assert_eq!(d.code, "prism::parse::too_deep");
        // Comparisons inside parentheses do not count as open vectors.
        let many = "#if (1 < 2) #end\n".repeat(5000);
        assert!(parse_file(&many, 0).is_ok());
    }

    #[test]
    fn after_a_syntax_error_parsing_resumes_at_the_next_statement() {
        let text = "sphere { 0, 1 pigment { rgb < } }\nsphere { 0, 1 }\nsphere { <1, 2 3, 1 }\nplane { y, 0 }\n";
        let errors = parse_file(text, 0).unwrap_err();
        assert_eq!(errors.len(), 2, "{errors:?}");
        assert_eq!(errors[0].span.map(|s| s.start), Some(30));
        // The second error is on line 3.
        assert!(errors[1].span.unwrap().start > 46);
    }

    #[test]
    fn stray_end_is_named() {
        let d = &parse_file("sphere { 0, 1 }\n#end\n", 0).unwrap_err()[0];
        assert!(d.message.contains("`#end` without"), "{}", d.message);
    }
}
