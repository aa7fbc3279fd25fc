//! Elements and expressions read from the token stream, as POV-Ray's parser reads them: one at a
//! time, each where it stands, with the directives before and inside it run as they come and
//! macro calls expanded in place as tokens (so `3 * Twice(2)` with `#macro Twice(A) A + A #end`
//! is `3 * 2 + 2`). Expressions follow POV-Ray: arithmetic at the top level, comparisons, logic
//! and `? :` only inside parentheses (so `color rgb <1, 0, 0>` and `box { <0,0,0> <1,1,1> }`
//! never read `<` as an operator).

use std::rc::Rc;

use super::builtin::is_builtin;
use super::cursor::{SourceKind, describe_token};
use super::value::Value;
use super::{EResult, Evaluator};
use crate::diag::Span;
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::*;
use crate::lang::lexer::{Tok, Token};

/// Most operators in one expression.
const MAX_OPERATORS: usize = 100_000;
/// Deepest nesting of brackets and signs in one expression.
const MAX_NESTING: usize = 256;

fn constant(s: &str) -> Option<Constant> {
    Some(match s {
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
        "now" => Constant::Now,
        _ => return None,
    })
}

fn rgb_kind(w: &str) -> Option<RgbKind> {
    let rest = w.strip_prefix('s').unwrap_or(w);
    let suffix = rest.strip_prefix("rgb")?;
    if !matches!(suffix, "" | "f" | "t" | "ft") {
        return None;
    }
    Some(RgbKind {
        srgb: w.starts_with('s'),
        filter: suffix.contains('f'),
        transmit: suffix.contains('t'),
    })
}

fn component(w: &str) -> Option<Component> {
    Some(match w {
        "red" => Component::Red,
        "green" => Component::Green,
        "blue" => Component::Blue,
        "filter" => Component::Filter,
        "transmit" => Component::Transmit,
        _ => return None,
    })
}

fn binary_op(op: &str, full: bool) -> Option<BinaryOp> {
    Some(match op {
        "+" => BinaryOp::Add,
        "-" => BinaryOp::Sub,
        "*" => BinaryOp::Mul,
        "/" => BinaryOp::Div,
        "^" => BinaryOp::Pow,
        "<" if full => BinaryOp::Lt,
        "<=" if full => BinaryOp::Le,
        ">" if full => BinaryOp::Gt,
        ">=" if full => BinaryOp::Ge,
        "=" if full => BinaryOp::Eq,
        "!=" if full => BinaryOp::Ne,
        "&" if full => BinaryOp::And,
        "|" if full => BinaryOp::Or,
        _ => return None,
    })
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

/// A macro argument: a name passed by reference, or a value.
pub(super) enum MacroArg {
    Name(Name),
    /// An array element, `A[i]`: passed by reference too (its value is written back into the
    /// array when the macro returns).
    Element {
        name: Name,
        indices: Vec<i64>,
        value: Value,
    },
    Value(Value),
}

impl Evaluator<'_> {
    // -----------------------------------------------------------------------------------------
    // Elements
    // -----------------------------------------------------------------------------------------

    /// The next element at this level, running directives and expanding macro calls on the way;
    /// `None` at the end of the current block (or of the file).
    pub(super) fn peek(&mut self) -> EResult<Option<Element>> {
        if self.peeked.is_none() {
            self.peeked = self.read_element()?;
        }
        Ok(self.peeked.clone())
    }

    pub(super) fn next(&mut self) -> EResult<Option<Element>> {
        match self.peeked.take() {
            Some(el) => Ok(Some(el)),
            None => self.read_element(),
        }
    }

    /// Consumes the element `peek` returned.
    pub(super) fn advance(&mut self) {
        self.peeked = None;
    }

    /// Runs `f` over the contents of a block, which it must read to the end.
    pub(super) fn in_block<T>(
        &mut self,
        b: &Block,
        f: impl FnOnce(&mut Self) -> EResult<T>,
    ) -> EResult<T> {
        self.in_level(b.span, f)
    }

    /// Runs `f` over the items of a `[ ... ]`.
    pub(super) fn in_bracket<T>(
        &mut self,
        b: &Bracket,
        f: impl FnOnce(&mut Self) -> EResult<T>,
    ) -> EResult<T> {
        self.in_level(b.span, f)
    }

    /// Reads one optional comma.
    pub(super) fn skip_comma(&mut self) -> EResult<()> {
        if let Some(Element::Comma(_)) = self.peek()? {
            self.advance();
        }
        Ok(())
    }

    /// Where to point when something is missing at the end of a block: the token that ends it.
    pub(super) fn end_span(&mut self) -> Span {
        let s = self.last_span;
        Span {
            file: s.file,
            start: s.end,
            end: s.end,
        }
    }

    pub(super) fn read_element(&mut self) -> EResult<Option<Element>> {
        if let Some(el) = self.pending.pop_front() {
            return Ok(Some(el));
        }
        self.skip_unentered();
        loop {
            let Some(t) = self.token_peek()? else {
                return Ok(None);
            };
            if self.blocks.is_empty() && self.statement_depth.is_none() {
                self.statement_depth = Some(self.streams.len());
            }
            let span = t.span;
            match &t.tok {
                Tok::Op(c @ ("}" | "]" | ")")) => {
                    if self.blocks.last().is_some_and(|l| l.close == *c) {
                        return Ok(None);
                    }
                    self.raw_advance();
                    return Err(stray_closer(c, span));
                }
                Tok::Op(",") => {
                    self.raw_advance();
                    return Ok(Some(Element::Comma(span)));
                }
                Tok::Op(";") => {
                    self.raw_advance();
                    return Ok(Some(Element::Semicolon(span)));
                }
                Tok::Op("[") => {
                    self.raw_advance();
                    self.open_level("]", span, span);
                    return Ok(Some(Element::Bracket(Rc::new(Bracket { span }))));
                }
                Tok::ListText => {
                    self.raw_advance();
                    self.read_list(span)?;
                    if let Some(el) = self.pending.pop_front() {
                        return Ok(Some(el));
                    }
                }
                Tok::Reserved(w) => {
                    let w = *w;
                    if self.raw_peek2().is_some_and(|n| n.is_op("{")) {
                        let open = self.raw_peek2().map_or(span, |n| n.span);
                        self.raw_advance();
                        self.raw_advance();
                        let span = span.to(self.block_end().unwrap_or(open));
                        self.open_level("}", span, open);
                        return Ok(Some(Element::Block(Rc::new(Block {
                            keyword: Keyword {
                                name: w,
                                span: t.span,
                            },
                            span,
                        }))));
                    }
                    if self.starts_value(w) {
                        let e = self.parse_expr()?;
                        return Ok(Some(Element::Expr(Rc::new(e))));
                    }
                    self.raw_advance();
                    return Ok(Some(Element::Keyword(Keyword { name: w, span })));
                }
                Tok::Ident(name) if self.is_macro_call(name) => {
                    self.raw_advance();
                    self.call_macro(name.clone(), span)?;
                }
                Tok::Ident(name) if self.raw_peek2().is_some_and(|n| n.is_op("{")) => {
                    // `sphear { ... }`: a name where a block's keyword should be.
                    let open = self.raw_peek2().map_or(span, |n| n.span);
                    self.raw_advance();
                    self.raw_advance();
                    self.open_level("}", span.to(open), open);
                    let mut d = Diagnostic::error(
                        Code::ParseUnknownBlock,
                        format!("`{name}` is not a keyword that opens a block"),
                    )
                    .at(span, "unknown block keyword");
                    d = match crate::diag::suggest(
                        name,
                        crate::lang::keywords::RESERVED.iter().copied(),
                    ) {
                        Some(s) => d.help(format!("did you mean `{s}`?")),
                        None => d.help(
                            "a block starts with a keyword such as sphere, box, pigment or texture",
                        ),
                    };
                    return Err(d);
                }
                Tok::Number(_)
                | Tok::Str(_)
                | Tok::Ident(_)
                | Tok::Op("<" | "(" | "-" | "+" | "!") => {
                    let e = self.parse_expr()?;
                    return Ok(Some(Element::Expr(Rc::new(e))));
                }
                Tok::UnterminatedString => {
                    self.raw_advance();
                    return Err(
                        Diagnostic::error(Code::ParseSyntax, "a string that never closes")
                            .at(span, "this string has no closing `\"`")
                            .help("close the string on the same line"),
                    );
                }
                Tok::UnterminatedComment => {
                    self.raw_advance();
                    return Err(Diagnostic::error(
                        Code::ParseSyntax,
                        "a comment that never closes",
                    )
                    .at(
                        Span {
                            end: span.start + 2,
                            ..span
                        },
                        "this `/*` is never closed",
                    )
                    .help("close the comment with `*/` (POV-Ray's block comments nest)"));
                }
                _ => {
                    self.raw_advance();
                    return Err(unexpected_token(&t));
                }
            }
        }
    }

    /// A mesh list's text: read by hand when it is plain numbers and vectors, else as tokens.
    fn read_list(&mut self, span: Span) -> EResult<()> {
        let file = self.sources.file(span.file).text.clone();
        let text = &file[span.start as usize..span.end as usize];
        if let Some(items) = crate::lang::lists::scan_list(text, span.file, span.start as usize) {
            self.pending.extend(items);
            return Ok(());
        }
        let tokens = crate::lang::lexer::lex_at(text, span.file, span.start as usize);
        let n = tokens.len();
        self.push_source(tokens.into(), 0, n, SourceKind::Splice);
        Ok(())
    }

    /// Whether a reserved word begins a value here: a colour, a constant, a built-in call.
    fn starts_value(&mut self, w: &str) -> bool {
        if starts_colour(w) || constant(w).is_some() {
            return true;
        }
        is_builtin(w) && self.raw_peek2().is_some_and(|n| n.is_op("("))
    }

    fn is_macro_call(&mut self, name: &str) -> bool {
        matches!(self.scopes.get(name), Some(Value::Macro(_)))
            && self.raw_peek2().is_some_and(|n| n.is_op("("))
    }

    // -----------------------------------------------------------------------------------------
    // Macros
    // -----------------------------------------------------------------------------------------

    /// `Name(args)` with the name just read: binds the arguments and reads on in the body.
    pub(super) fn call_macro(&mut self, name: Rc<str>, span: Span) -> EResult<()> {
        let Some(Value::Macro(def)) = self.scopes.get(&name) else {
            return Err(
                Diagnostic::error(Code::Internal, format!("`{name}` is not a macro"))
                    .at(span, "here"),
            );
        };
        let mut close = self.expect_op("(", "after the macro's name")?;
        let mut args = Vec::new();
        if !self.next_token_is(")")? {
            loop {
                args.push(self.macro_arg()?);
                match self.token_peek()? {
                    Some(t) if t.is_op(",") => self.raw_advance(),
                    Some(t) if t.is_op(")") => {
                        self.raw_advance();
                        close = t.span;
                        break;
                    }
                    // POV-Ray reads arguments with no comma between them too: `M(1 2)`,
                    // `Align_Object(Center_Object(..) -y, 0)`.
                    Some(_) if args.len() < def.params.len() => {}
                    Some(t) => {
                        self.raw_advance();
                        return Err(Diagnostic::error(
                            Code::ParseSyntax,
                            format!(
                                "expected `,` or `)` in the call of `{name}`, found {}",
                                describe_token(&t)
                            ),
                        )
                        .at(t.span, "here")
                        .help("separate the arguments with commas and close the call with `)`"));
                    }
                    None => {
                        return Err(Diagnostic::error(
                            Code::ParseSyntax,
                            format!("the call of `{name}` is never closed"),
                        )
                        .at(span, "this call")
                        .help("close the call with `)`"));
                    }
                }
            }
        } else {
            close = self.raw_next().map_or(close, |t| t.span);
        }
        let call = span.to(close);
        let (scope_depth, write_back) = self.bind_macro(&def, args, call)?;
        let body = def.body.clone();
        self.push_source(
            body.tokens,
            body.start,
            body.end,
            SourceKind::Macro {
                scope_depth,
                name: def.name.text.clone(),
                call,
                write_back,
            },
        );
        Ok(())
    }

    /// One macro argument: a bare name (passed by reference), a block, or an expression.
    fn macro_arg(&mut self) -> EResult<MacroArg> {
        let t = loop {
            let Some(t) = self.token_peek()? else {
                return Err(self.expected_value_at_end());
            };
            // A macro call first stands for its tokens: `Center_Object(Bevelled_Text(..), x)`
            // passes the object the inner macro makes.
            match &t.tok {
                Tok::Ident(name) if self.is_macro_call(name) => {
                    self.raw_advance();
                    self.call_macro(name.clone(), t.span)?;
                }
                _ => break t,
            }
        };
        if let Tok::Ident(name) = &t.tok
            && !self.is_macro_call(name)
            && self
                .raw_peek2()
                .is_some_and(|n| n.is_op(",") || n.is_op(")"))
        {
            self.raw_advance();
            return Ok(MacroArg::Name(Name {
                text: name.clone(),
                span: t.span,
                reserved: false,
            }));
        }
        // `Graph(function (x) { sgn(x) }, ...)`: a function made for the call.
        if t.is_reserved("function") {
            self.raw_advance();
            return Ok(MacroArg::Value(self.function_value(t.span)?));
        }
        if let Tok::Reserved(_) = &t.tok
            && self.raw_peek2().is_some_and(|n| n.is_op("{"))
        {
            let Some(Element::Block(b)) = self.read_element()? else {
                unreachable!("a keyword and `{{` are a block");
            };
            let v = self.block_value(&b)?;
            return Ok(MacroArg::Value(v));
        }
        let e = self.parse_full_expr(0)?;
        let v = self.eval(&e)?;
        if let Expr::Value(name, _, indices, _) = &e
            && !indices.is_empty()
            && self
                .peek_through()
                .is_some_and(|n| n.is_op(",") || n.is_op(")"))
        {
            let indices = indices
                .iter()
                .map(|i| self.index(i))
                .collect::<EResult<Vec<_>>>()?;
            return Ok(MacroArg::Element {
                name: name.clone(),
                indices,
                value: v,
            });
        }
        Ok(MacroArg::Value(v))
    }

    pub(super) fn next_token_is(&mut self, op: &str) -> EResult<bool> {
        Ok(self.token_peek()?.is_some_and(|t| t.is_op(op)))
    }

    // -----------------------------------------------------------------------------------------
    // Expressions
    // -----------------------------------------------------------------------------------------

    /// An arithmetic expression (POV-Ray's top level: no comparisons).
    pub(super) fn parse_expr(&mut self) -> EResult<Expr> {
        let e = self.parse_binary(false, 0)?;
        // `Orange*0.8 filter 0.6`: a colour worked out, and the components it changes.
        if matches!(e, Expr::Binary(..) | Expr::Unary(..))
            && mentions_colour(&e)
            && self
                .peek_through()
                .is_some_and(|t| matches!(&t.tok, Tok::Reserved(w) if component(w).is_some()))
        {
            let span = e.span();
            let mut parts = vec![ColourPart::Base(e)];
            let end = self.colour_components(&mut parts, true, span, 0)?;
            return Ok(Expr::Colour(parts, span.to(end)));
        }
        Ok(e)
    }

    /// An expression where everything is allowed: inside parentheses, a call's argument.
    pub(super) fn parse_full_expr(&mut self, depth: usize) -> EResult<Expr> {
        let cond = self.parse_binary(true, depth)?;
        if self.next_is_op("?") {
            self.raw_advance();
            let a = self.parse_full_expr(depth + 1)?;
            self.expect_op(":", "between the two values of `? :`")?;
            let b = self.parse_full_expr(depth + 1)?;
            let span = cond.span().to(b.span());
            return Ok(Expr::Ternary(
                Box::new(cond),
                Box::new(a),
                Box::new(b),
                span,
            ));
        }
        Ok(cond)
    }

    fn parse_binary(&mut self, full: bool, depth: usize) -> EResult<Expr> {
        let first = self.parse_operand(depth)?;
        let Some(op) = self.operator_next(full)? else {
            return Ok(first);
        };
        // `a op b`, the usual case (a loop's `I < N`, `I + 1`), needs no precedence climbing.
        self.raw_advance();
        let second = self.parse_operand(depth)?;
        let Some(next_op) = self.operator_next(full)? else {
            let span = first.span().to(second.span());
            return Ok(Expr::Binary(op, Box::new(first), Box::new(second), span));
        };
        let mut operands = vec![first, second];
        let mut ops = vec![op];
        let mut next = Some(next_op);
        while let Some(op) = next {
            self.raw_advance();
            ops.push(op);
            if ops.len() > MAX_OPERATORS {
                return Err(Diagnostic::error(
                    Code::ParseTooLong,
                    format!("an expression with more than {MAX_OPERATORS} operators"),
                )
                .at(operands[0].span(), "this expression")
                .help("split it with #declare"));
            }
            operands.push(self.parse_operand(depth)?);
            next = self.operator_next(full)?;
        }
        Ok(climb(operands, ops))
    }

    /// Expands the macro calls at the next token, running the directives on the way: what they
    /// stand for is read in their place.
    pub(super) fn expand_macros(&mut self) -> EResult<()> {
        loop {
            match self.token_peek()? {
                Some(Token {
                    tok: Tok::Ident(name),
                    span,
                }) if self.is_macro_call(&name) => {
                    self.raw_advance();
                    self.call_macro(name, span)?;
                }
                _ => return Ok(()),
            }
        }
    }

    /// The binary operator after an operand, if one follows. Inside parentheses the directives
    /// and macro calls there run first, as POV-Ray reads them (`(10 #if (B) + 1 #end)`,
    /// `(5 Plus() 3)`); at the top level a directive after a value ends it.
    fn operator_next(&mut self, full: bool) -> EResult<Option<BinaryOp>> {
        if full {
            self.expand_macros()?;
        } else {
            // A value that ends its branch of a conditional goes on after it, as POV-Ray reads
            // it: arrays.inc's `#if (...) Array[i] #else #error ... #end` in a macro called as
            // `Rand_Array_Item(A, S) * 0.5`.
            while let Some(Token {
                tok: Tok::Directive(d),
                ..
            }) = self.peek_through()
                && matches!(&**d, "else" | "elseif" | "end")
                && self.conds.last().is_some_and(|c| {
                    matches!(
                        c.cond,
                        super::cursor::Cond::If | super::cursor::Cond::Switch
                    )
                })
            {
                let t = self.raw_next().expect("peeked");
                self.directive(t)?;
            }
        }
        Ok(self.peek_through().and_then(|t| match &t.tok {
            Tok::Op(o) => binary_op(o, full),
            _ => None,
        }))
    }

    fn parse_operand(&mut self, depth: usize) -> EResult<Expr> {
        if depth > MAX_NESTING {
            let span = self.end_span();
            return Err(Diagnostic::error(
                Code::ParseTooDeep,
                format!("brackets or signs nested more than {MAX_NESTING} deep"),
            )
            .at(span, "here")
            .help("split the expression with #declare"));
        }
        self.expand_macros()?;
        let Some(t) = self.token_peek()? else {
            return Err(self.expected_value_at_end());
        };
        let unary = match &t.tok {
            Tok::Op("-") => Some(UnaryOp::Neg),
            Tok::Op("+") => Some(UnaryOp::Plus),
            Tok::Op("!") => Some(UnaryOp::Not),
            _ => None,
        };
        if let Some(op) = unary {
            self.raw_advance();
            let e = self.parse_operand(depth + 1)?;
            let span = t.span.to(e.span());
            return Ok(Expr::Unary(op, Box::new(e), span));
        }
        let mut e = self.parse_primary(depth)?;
        // `.x`, `.red`, ...
        while self.next_is_op(".") {
            self.raw_advance();
            let next = self.raw_next();
            let word = match next.as_ref().map(|t| &t.tok) {
                Some(Tok::Ident(w)) => Some((w.clone(), false)),
                Some(Tok::Reserved(w)) => Some(((*w).into(), true)),
                _ => None,
            };
            match (word, next) {
                (Some((text, reserved)), Some(t)) => {
                    let s = e.span().to(t.span);
                    let name = Name {
                        text,
                        span: t.span,
                        reserved,
                    };
                    e = Expr::Member(Box::new(e), name, s);
                }
                (_, other) => {
                    let span = other.map_or(e.span(), |t| t.span);
                    return Err(Diagnostic::error(
                        Code::ParseSyntax,
                        "expected a component name after `.`",
                    )
                    .at(span, "a name like x, y, z, red or filter is expected here")
                    .help("write `.x`, `.y`, `.z`, `.red`, `.green`, `.blue`, `.filter`, `.transmit`, ..."));
                }
            }
        }
        Ok(e)
    }

    fn parse_primary(&mut self, depth: usize) -> EResult<Expr> {
        loop {
            let Some(t) = self.token_peek()? else {
                return Err(self.expected_value_at_end());
            };
            let span = t.span;
            match t.tok {
                Tok::Number(n) => {
                    self.raw_advance();
                    return Ok(Expr::Number(n, span));
                }
                Tok::Str(s) => {
                    self.raw_advance();
                    return Ok(Expr::Str(s, span));
                }
                Tok::Op("(") => {
                    self.raw_advance();
                    let e = self.parse_full_expr(depth + 1)?;
                    self.expect_op(")", "to close the `(`")?;
                    return Ok(e);
                }
                Tok::Op("<") => {
                    self.raw_advance();
                    return self.parse_vector(span, depth);
                }
                Tok::Ident(name) => {
                    if self.is_macro_call(&name) {
                        self.raw_advance();
                        self.call_macro(name, span)?;
                        continue;
                    }
                    self.raw_advance();
                    // Its value now, before a look at the next token can end the macro whose
                    // local it may be (see `Expr::Value`).
                    // A function's parameter is not resolved (a global of its name is not it).
                    let value = if self.resolve_names
                        && !self.function_params.iter().any(|p| **p == *name)
                    {
                        self.scopes.get(&name)
                    } else {
                        None
                    };
                    let name = Name {
                        text: name,
                        span,
                        reserved: false,
                    };
                    if self.next_is_op("(") {
                        self.raw_advance();
                        let args = self.parse_args(depth)?;
                        let end = self.expect_op(")", "to close the call")?;
                        return Ok(Expr::Call(name, value.map(Rc::new), args, span.to(end)));
                    }
                    let mut indices = Vec::new();
                    let mut end = span;
                    while self.next_is_op("[") {
                        self.raw_advance();
                        indices.push(self.parse_full_expr(depth + 1)?);
                        end = self.expect_op("]", "to close the index")?;
                    }
                    let span = span.to(end);
                    // Read as POV-Ray reads a name: its value now (see `Expr::Value`).
                    if let Some(v) = value {
                        let is_colour = matches!(v, Value::Colour(_));
                        let e = Expr::Value(name, Rc::new(v), indices, span);
                        if is_colour
                            && self.peek_through().is_some_and(|t| {
                                matches!(&t.tok, Tok::Reserved(w)
                                    if component(w).is_some() || rgb_kind(w).is_some())
                            })
                        {
                            // `White filter 0.25`: a colour name and the components it changes.
                            let mut parts = vec![ColourPart::Base(e)];
                            let end = self.colour_components(&mut parts, true, span, depth)?;
                            return Ok(Expr::Colour(parts, span.to(end)));
                        }
                        return Ok(e);
                    }
                    return Ok(Expr::Ident(name, indices, span));
                }
                Tok::Reserved(w) => {
                    if starts_colour(w) {
                        return self.parse_colour(depth);
                    }
                    if let Some(c) = constant(w) {
                        self.raw_advance();
                        return Ok(Expr::Const(c, span));
                    }
                    if is_builtin(w) && self.raw_peek2().is_some_and(|n| n.is_op("(")) {
                        self.raw_advance();
                        self.raw_advance();
                        // The arguments of these are names (the counter of `sum`, what
                        // `defined` asks about) and expressions of them: read, not resolved.
                        let names = matches!(w, "sum" | "prod" | "defined");
                        let resolve = self.resolve_names;
                        self.resolve_names = resolve && !names;
                        let args = self.parse_args(depth);
                        self.resolve_names = resolve;
                        let args = args?;
                        let end = self.expect_op(")", "to close the call")?;
                        return Ok(Expr::Builtin(w, args, span.to(end)));
                    }
                    return Err(self.expected_value(&t));
                }
                _ => return Err(self.expected_value(&t)),
            }
        }
    }

    fn parse_args(&mut self, depth: usize) -> EResult<Vec<Arg>> {
        let mut args = Vec::new();
        if self.next_token_is(")")? {
            return Ok(args);
        }
        loop {
            // An object written in place (`min_extent(sphere { ... })`) is read as its value.
            if let Some(Token {
                tok: Tok::Reserved(w),
                span,
            }) = self.token_peek()?
                && self.raw_peek2().is_some_and(|n| n.is_op("{"))
            {
                let Some(Element::Block(b)) = self.read_element()? else {
                    unreachable!("a keyword and `{{` are a block");
                };
                let v = self.block_value(&b)?;
                let name = Name {
                    text: w.into(),
                    span,
                    reserved: true,
                };
                args.push(Arg::Expr(Expr::Value(name, Rc::new(v), Vec::new(), b.span)));
            } else {
                args.push(Arg::Expr(self.parse_full_expr(depth + 1)?));
            }
            if self.next_token_is(",")? {
                self.raw_advance();
            } else {
                return Ok(args);
            }
        }
    }

    /// `<a, b, c>` after its `<`: commas between components may be left out.
    fn parse_vector(&mut self, open: Span, depth: usize) -> EResult<Expr> {
        let mut comps = Vec::new();
        loop {
            comps.push(self.parse_binary(false, depth + 1)?);
            self.expand_macros()?;
            let Some(mut t) = self.token_peek()? else {
                return Err(
                    Diagnostic::error(Code::ParseSyntax, "unexpected end of file")
                        .at(open, "this `<` is never closed")
                        .help("close the vector with `>`"),
                );
            };
            if t.is_op(",") {
                self.raw_advance();
                // POV-Ray allows a comma before the `>`: `<1, 2, 3,>`.
                match self.token_peek()? {
                    Some(n) if n.is_op(">") => t = n,
                    _ => continue,
                }
            }
            if t.is_op(">") {
                self.raw_advance();
                let span = open.to(t.span);
                // A `matrix` is written as a vector of 12 and a `poly`'s coefficients as one of
                // up to 816 (order 15); the evaluator limits others to 5.
                let most = crate::geometry::Poly::coefficient_count(
                    crate::geometry::polynomial::MAX_ORDER,
                );
                if comps.len() > most {
                    return Err(Diagnostic::error(
                        Code::ParseVectorTooLong,
                        format!(
                            "a vector has at most 5 components ({most} for a poly's coefficients)"
                        ),
                    )
                    .at(span, "this vector")
                    .help(
                        "POV-Ray reads `<1 -2 3>` as `<1-2, 3>`: write commas between components",
                    ));
                }
                if comps.len() == 1 {
                    return Ok(comps.pop().expect("one component"));
                }
                return Ok(literal(comps, span));
            }
        }
    }

    /// `color rgb <..> filter 0.5`, `rgbt <..>`, `color Red transmit 0.3`, `color <..>`.
    fn parse_colour(&mut self, depth: usize) -> EResult<Expr> {
        let first = self.token_peek()?.expect("at a colour keyword");
        let start = first.span;
        let mut parts = Vec::new();
        let mut end = start;
        let with_kw = matches!(first.tok, Tok::Reserved("color" | "colour"));
        if with_kw {
            self.raw_advance();
            // `color` then a spec, components, or a value.
            let starts_part = match self.token_peek()? {
                Some(Token {
                    tok: Tok::Reserved(w),
                    ..
                }) => rgb_kind(w).is_some() || component(w).is_some(),
                _ => false,
            };
            if !starts_part {
                let e = self.parse_binary(false, depth + 1)?;
                end = e.span();
                parts.push(ColourPart::Base(e));
            }
        }
        end = self.colour_components(&mut parts, with_kw, end, depth)?;
        if parts.is_empty() {
            let span = self.end_span();
            return Err(
                Diagnostic::error(Code::ParseSyntax, "expected a colour after `color`")
                    .at(span, "a colour is expected here")
                    .help("write `color rgb <1, 0, 0>`, `color Red` or `color red 1 green 0.5`"),
            );
        }
        Ok(Expr::Colour(parts, start.to(end)))
    }

    /// The specs (`rgb <..>`) and components (`red 1`, `filter 0.5`) of a colour, after what
    /// `parts` holds; returns where the last one ends (`end` if there is none).
    fn colour_components(
        &mut self,
        parts: &mut Vec<ColourPart>,
        with_kw: bool,
        mut end: Span,
        depth: usize,
    ) -> EResult<Span> {
        while let Some(Token {
            tok: Tok::Reserved(w),
            span,
        }) = self.peek_through().cloned()
        {
            if let Some(kind) = rgb_kind(w) {
                // A second spec starts the next colour (`checker rgb 1 rgb 0` is two), as
                // POV-Ray 3.7 reads it; only components add to a colour.
                if !parts.is_empty() {
                    break;
                }
                self.raw_advance();
                let e = self.parse_binary(false, depth + 1)?;
                end = e.span();
                parts.push(ColourPart::Spec(kind, e, span.to(end)));
            } else if let Some(c) = component(w) {
                // A component after a colour; `filter` or `transmit` with no colour before
                // is a keyword of the block, not part of a value.
                if parts.is_empty()
                    && !with_kw
                    && matches!(c, Component::Filter | Component::Transmit)
                {
                    break;
                }
                self.raw_advance();
                let e = self.parse_binary(false, depth + 1)?;
                end = e.span();
                parts.push(ColourPart::Component(c, e, span.to(end)));
            } else {
                break;
            }
        }
        Ok(end)
    }

    fn expected_value(&self, t: &Token) -> Diagnostic {
        Diagnostic::error(
            Code::ParseSyntax,
            format!("expected a value, found {}", describe_token(t)),
        )
        .at(t.span, "a value is expected here")
        .help("a value is a number, a vector like <1, 2, 3>, a colour like `rgb <1, 0, 0>` or a declared name")
    }

    fn expected_value_at_end(&self) -> Diagnostic {
        Diagnostic::error(
            Code::ParseSyntax,
            "expected a value, found the end of the file",
        )
        .at(self.end_of_input(), "a value is expected here")
        .help("a value is a number, a vector like <1, 2, 3>, a colour like `rgb <1, 0, 0>` or a declared name")
    }
}

/// Whether an expression has a colour among its operands.
fn mentions_colour(e: &Expr) -> bool {
    match e {
        Expr::Colour(..) => true,
        Expr::Value(_, v, _, _) => matches!(**v, Value::Colour(_)),
        Expr::Binary(_, a, b, _) => mentions_colour(a) || mentions_colour(b),
        Expr::Unary(_, a, _) => mentions_colour(a),
        _ => false,
    }
}

/// Whether a reserved word begins a colour: `color`, `rgb` and its kin, or `red`, `green`,
/// `blue` (POV-Ray's colour keyword group, `pigment { red 1 green 0.5 }`). `filter` and
/// `transmit` do not: with no colour before them they are keywords of their block
/// (`image_map { filter all 0.5 }`).
fn starts_colour(w: &str) -> bool {
    matches!(w, "color" | "colour" | "red" | "green" | "blue") || rgb_kind(w).is_some()
}

/// A vector, as a literal when its components are plain numbers.
fn literal(comps: Vec<Expr>, span: Span) -> Expr {
    if comps.len() <= 5 {
        let mut values = [0.0; 5];
        let mut plain = true;
        for (slot, c) in values.iter_mut().zip(&comps) {
            match c {
                Expr::Number(n, _) => *slot = *n,
                Expr::Unary(UnaryOp::Neg, inner, _) if matches!(**inner, Expr::Number(..)) => {
                    let Expr::Number(n, _) = **inner else {
                        unreachable!()
                    };
                    *slot = -n;
                }
                _ => plain = false,
            }
        }
        if plain {
            return Expr::Literal(
                LiteralVector {
                    len: comps.len() as u8,
                    values,
                },
                span,
            );
        }
    }
    Expr::Vector(comps, span)
}

fn stray_closer(c: &str, span: Span) -> Diagnostic {
    Diagnostic::error(Code::ParseSyntax, format!("unexpected `{c}`"))
        .at(span, "this closes nothing")
        .help(format!(
            "remove it, or look for a missing `{}` before it",
            match c {
                "}" => "{",
                "]" => "[",
                _ => "(",
            }
        ))
}

fn unexpected_token(t: &Token) -> Diagnostic {
    match &t.tok {
        Tok::Op("{") => Diagnostic::error(Code::ParseSyntax, "unexpected `{`")
            .at(t.span, "a block needs a keyword before its `{`")
            .help("write the block's keyword first: `sphere { ... }`, `pigment { ... }`"),
        _ => Diagnostic::error(
            Code::ParseSyntax,
            format!("unexpected {}", describe_token(t)),
        )
        .at(t.span, "not expected here")
        .help("check the line for a typo or a missing value"),
    }
}
