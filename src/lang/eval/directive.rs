//! Directives, run where they stand in the token stream: `#declare`, `#local`, `#undef`,
//! `#if`/`#elseif`/`#else`/`#end`, `#ifdef`, `#ifndef`, `#while`, `#for`, `#switch`/`#case`/
//! `#range`/`#break` (falling through from case to case, as POV-Ray does), `#macro`,
//! `#include`, `#version`, `#debug`/`#warning`/`#error`, `#default`. A conditional reads on into
//! the branch taken and skips the others' tokens unread; a loop goes back to its own tokens at
//! `#end`; a macro is a stretch of tokens, read again where it is called.

use std::rc::Rc;
use std::sync::Arc;

use super::build::NormalStart;
use super::cursor::{Cond, OpenCond, SourceKind, describe_token, unclosed};
use super::read::MacroArg;
use super::value::{Array, Value, truthy};
use super::{EResult, Evaluator};
use crate::diag::Span;
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::*;
use crate::lang::directives::{self, Directive as D};
use crate::lang::lexer::{Tok, Token};

/// The most elements an array may hold (each takes 48 bytes).
const MAX_ARRAY: usize = 4_000_000;

impl Evaluator<'_> {
    /// Runs the directive whose `#word` token was just read.
    pub(super) fn directive(&mut self, t: Token) -> EResult<()> {
        let Tok::Directive(word) = &t.tok else {
            unreachable!("a directive token");
        };
        let head = t.span;
        if !self.source_text(head).starts_with('#') {
            self.warn(
                Diagnostic::warning(
                    Code::CompatDirectiveWithoutHash,
                    format!("`{word}` without `#` is POV-Ray 2's syntax"),
                )
                .at(head, format!("read as `#{word}`"))
                .help(format!(
                    "write `#{word}`, as POV-Ray 3.7 asks (it reads this too, with a warning)"
                )),
            );
        }
        let r = self.run_directive(word, head);
        if r.is_err() && directives::opens(word) {
            // A directive whose head is wrong: its body is not read either.
            let _ = self.skip_to(&["end"]);
        }
        r
    }

    fn run_directive(&mut self, word: &Rc<str>, head: Span) -> EResult<()> {
        let Some(directive) = directives::lookup(word).and_then(|e| e.runs) else {
            if directives::lookup(word).is_none() && self.scopes.is_defined(word) {
                // POV-Ray reads a `#` before a word that is no directive as nothing: `#S` is
                // the name `S` (the lexer drops it before a keyword).
                let t = Token {
                    tok: Tok::Ident(word.clone()),
                    span: head,
                };
                self.push_source(Rc::from([t]), 0, 1, super::cursor::SourceKind::Splice);
                return Ok(());
            }
            // POV-Ray's message streams take a string (`#render "text"`): read with it.
            if matches!(self.raw_peek().map(|t| &t.tok), Some(Tok::Str(_))) {
                self.raw_advance();
            }
            return Err(unknown_directive(word, head));
        };
        match directive {
            D::Declare => self.declare(false, head),
            D::Local => self.declare(true, head),
            D::Undef => {
                let name = self.directive_name("#undef")?;
                self.scopes.undef(&name.text);
                Ok(())
            }
            D::If => {
                let c = self.paren_condition("#if")?;
                self.branch(c, head)
            }
            D::Ifdef | D::Ifndef => {
                let target = self.paren_lvalue(word)?;
                let defined = self.is_defined(&target)?;
                self.branch(defined == (directive == D::Ifdef), head)
            }
            D::Elseif | D::Else => self.else_branch(word, head),
            D::End => self.end(head),
            D::While => self.while_loop(head),
            D::For => self.for_loop(head),
            D::Switch => self.switch(head),
            D::Case | D::Range => self.case_fall_through(word, head),
            D::Break => self.break_out(head),
            D::Macro => self.define_macro(head),
            D::Include => self.include(head),
            D::Version => {
                let e = self.parse_expr()?;
                let v = self.float(&e, "the version")?;
                self.optional_semicolon();
                self.scene.settings.language_version = Some(v);
                Ok(())
            }
            D::Debug | D::Warning | D::Error => {
                let e = self.parse_expr()?;
                let s = self.string(&e, "the message")?;
                match directive {
                    D::Debug => {
                        if self.options.echo_debug {
                            eprint!("{s}");
                        }
                        self.debug_output.push_str(&s);
                        Ok(())
                    }
                    D::Warning => {
                        self.warn(
                            Diagnostic::warning(Code::DirectiveWarning, s.trim_end().to_string())
                                .at(head, "#warning"),
                        );
                        Ok(())
                    }
                    _ => Err(Diagnostic::error(
                        Code::DirectiveErrorDirective,
                        s.trim_end().to_string(),
                    )
                    .at(head, "the scene stopped here with #error")),
                }
            }
            D::Default => self.default_directive(head),
            D::Fopen => self.fopen(head),
            D::Fclose => self.fclose(head),
            D::Read => self.read_directive(head),
            D::Write => self.write_directive(head),
        }
    }

    fn optional_semicolon(&mut self) {
        if self.next_is_op(";") {
            self.raw_advance();
        }
    }

    /// A name after a directive: `#undef Name`, `#declare Name`.
    pub(super) fn directive_name(&mut self, what: &str) -> EResult<Name> {
        match self.raw_next() {
            Some(Token {
                tok: Tok::Ident(w),
                span,
            }) => Ok(Name {
                text: w,
                span,
                reserved: false,
            }),
            Some(Token {
                tok: Tok::Reserved(w),
                span,
            }) => Ok(Name {
                text: w.into(),
                span,
                reserved: true,
            }),
            Some(t) => Err(Diagnostic::error(
                Code::ParseSyntax,
                format!(
                    "expected a name after `{what}`, found {}",
                    describe_token(&t)
                ),
            )
            .at(t.span, "a name is expected here")
            .help(format!("write `{what} Name`"))),
            None => Err(Diagnostic::error(
                Code::ParseSyntax,
                format!("expected a name after `{what}`, found the end of the file"),
            )
            .at(self.end_of_input(), "the file ends here")),
        }
    }

    /// `Name` or `Name[i][j]`.
    fn lvalue(&mut self, what: &str) -> EResult<LValue> {
        let name = self.directive_name(what)?;
        let mut indices = Vec::new();
        while self.next_is_op("[") {
            self.raw_advance();
            indices.push(self.parse_full_expr(1)?);
            self.expect_op("]", "to close the index")?;
        }
        Ok(LValue { name, indices })
    }

    /// `(condition)` after `#if`, `#elseif` or `#while`.
    fn paren_condition(&mut self, _what: &str) -> EResult<bool> {
        self.expect_op("(", "before the directive's condition")?;
        let e = self.parse_full_expr(1)?;
        self.expect_op(")", "to close the directive's condition")?;
        self.condition(&e)
    }

    fn paren_lvalue(&mut self, word: &str) -> EResult<LValue> {
        self.expect_op("(", &format!("after `#{word}`"))?;
        let target = self.lvalue(&format!("#{word} ("))?;
        self.expect_op(")", &format!("to close `#{word}`"))?;
        Ok(target)
    }

    fn open_cond(&mut self, cond: Cond, head: Span) {
        let source = self.streams.len() - 1;
        self.conds.push(OpenCond { cond, source, head });
    }

    /// The innermost open conditional, if it was opened in the current source.
    fn top_cond(&self) -> Option<&OpenCond> {
        self.conds
            .last()
            .filter(|c| c.source + 1 == self.streams.len())
    }

    // -----------------------------------------------------------------------------------------
    // Conditionals
    // -----------------------------------------------------------------------------------------

    /// After an `#if`'s condition: reads on into the branch taken, skipping the others.
    fn branch(&mut self, taken: bool, head: Span) -> EResult<()> {
        if taken {
            self.open_cond(Cond::If, head);
            return Ok(());
        }
        loop {
            let Some(t) = self.skip_to(&["elseif", "else", "end"]) else {
                return Err(unclosed(head));
            };
            match &t.tok {
                Tok::Directive(w) if &**w == "elseif" => {
                    if self.paren_condition("#elseif")? {
                        self.open_cond(Cond::If, head);
                        return Ok(());
                    }
                }
                Tok::Directive(w) if &**w == "else" => {
                    self.open_cond(Cond::If, head);
                    return Ok(());
                }
                _ => return Ok(()),
            }
        }
    }

    /// `#else` or `#elseif` met while reading a branch: the branch ends, and the rest of the
    /// `#if` is skipped. In a `#switch` case, `#else` falls through.
    fn else_branch(&mut self, word: &str, head: Span) -> EResult<()> {
        match self.top_cond().map(|c| (c.cond.clone(), c.head)) {
            Some((Cond::If, open)) => {
                self.conds.pop();
                self.skip_to_end(open)
            }
            Some((Cond::Switch, _)) if word == "else" => Ok(()),
            _ => Err(stray(word, head)),
        }
    }

    fn end(&mut self, head: Span) -> EResult<()> {
        let Some(c) = self.top_cond().cloned() else {
            return Err(stray("end", head));
        };
        self.conds.pop();
        match c.cond {
            Cond::If | Cond::Switch => Ok(()),
            Cond::While { start } => {
                // Back to the `#while`'s condition, read again. A condition that fails now
                // (a name the body made unusable) ends the loop: its body is not read again.
                self.set_source_pos(start);
                let r = self.while_test(c.head);
                if r.is_err() {
                    self.abandon_sources(c.source + 1);
                    let _ = self.skip_to(&["end"]);
                }
                r
            }
            Cond::For {
                var,
                end,
                step,
                body,
            } => {
                let current = match self.scopes.get(&var) {
                    Some(Value::Float(f)) => f,
                    Some(other) => {
                        return Err(Diagnostic::error(
                            Code::EvalType,
                            format!("the `#for` variable `{var}` became {}", other.kind()),
                        )
                        .at(c.head, "this loop")
                        .help("do not redeclare a loop's variable as another kind of value"));
                    }
                    None => {
                        return Err(Diagnostic::error(
                            Code::EvalUndeclared,
                            format!("the `#for` variable `{var}` was undefined inside its loop"),
                        )
                        .at(c.head, "this loop"));
                    }
                };
                if self.for_pass(var, current + step, end, step, body, c.head)? {
                    self.set_source_pos(body);
                }
                Ok(())
            }
        }
    }

    // -----------------------------------------------------------------------------------------
    // Loops
    // -----------------------------------------------------------------------------------------

    fn while_loop(&mut self, head: Span) -> EResult<()> {
        self.while_test(head)
    }

    /// A `#while`'s condition, at the position `#end` comes back to: reads on into the body or
    /// skips it.
    fn while_test(&mut self, head: Span) -> EResult<()> {
        let start = self.source_pos();
        if self.paren_condition("#while")? {
            self.count_iteration(head)?;
            self.open_cond(Cond::While { start }, head);
            Ok(())
        } else {
            self.skip_to_end(head)
        }
    }

    fn for_loop(&mut self, head: Span) -> EResult<()> {
        self.expect_op("(", "after `#for`")?;
        let var = self.directive_name("#for (")?;
        self.expect_op(",", "after the loop's variable")?;
        let from = self.parse_full_expr(1)?;
        let start = self.float(&from, "the loop's start")?;
        self.expect_op(",", "after the loop's start")?;
        let to = self.parse_full_expr(1)?;
        let end = self.float(&to, "the loop's end")?;
        let step = if self.next_token_is_comma()? {
            self.raw_advance();
            let s = self.parse_full_expr(1)?;
            let v = self.float(&s, "the loop's step")?;
            if v == 0.0 {
                return Err(Diagnostic::error(
                    Code::DirectiveZeroStep,
                    "a `#for` loop's step cannot be 0",
                )
                .at(s.span(), "this step")
                .help("use a positive step to count up, a negative one to count down"));
            }
            v
        } else {
            1.0
        };
        self.expect_op(")", "to close `#for`")?;
        let var = var.text;
        let body = self.source_pos();
        if self.for_pass(var, start, end, step, body, head)? {
            Ok(())
        } else {
            self.skip_to_end(head)
        }
    }

    /// Sets a `#for` variable to `value` and, if the loop goes on, opens its next pass (whose
    /// body starts at `body`); returns whether it does.
    fn for_pass(
        &mut self,
        var: Rc<str>,
        value: f64,
        end: f64,
        step: f64,
        body: usize,
        head: Span,
    ) -> EResult<bool> {
        self.set_loop_var(&var, value);
        if !for_continues(value, end, step) {
            return Ok(false);
        }
        self.count_iteration(head)?;
        self.open_cond(
            Cond::For {
                var,
                end,
                step,
                body,
            },
            head,
        );
        Ok(true)
    }

    fn next_token_is_comma(&mut self) -> EResult<bool> {
        Ok(self.token_peek()?.is_some_and(|t| t.is_op(",")))
    }

    // -----------------------------------------------------------------------------------------
    // #switch
    // -----------------------------------------------------------------------------------------

    /// Reads on from the first `#case` or `#range` that matches (or `#else`), and from there
    /// through the next cases to a `#break` or the `#end`, as POV-Ray does.
    fn switch(&mut self, head: Span) -> EResult<()> {
        self.expect_op("(", "after `#switch`")?;
        let e = self.parse_full_expr(1)?;
        let v = self.float(&e, "the #switch value")?;
        self.expect_op(")", "to close `#switch`'s value")?;
        loop {
            let Some(t) = self.skip_to(&["case", "range", "else", "end"]) else {
                return Err(unclosed(head));
            };
            let Tok::Directive(w) = &t.tok else {
                unreachable!("skip_to stops at directives");
            };
            let matched = match &**w {
                "case" => {
                    self.expect_op("(", "after `#case`")?;
                    let c = self.parse_full_expr(1)?;
                    let c = self.float(&c, "a #case value")?;
                    self.expect_op(")", "to close `#case`")?;
                    (c - v).abs() < 1e-10
                }
                "range" => {
                    self.expect_op("(", "after `#range`")?;
                    let lo = self.parse_full_expr(1)?;
                    let lo = self.float(&lo, "a #range bound")?;
                    self.expect_op(",", "between `#range`'s bounds")?;
                    let hi = self.parse_full_expr(1)?;
                    let hi = self.float(&hi, "a #range bound")?;
                    self.expect_op(")", "to close `#range`")?;
                    lo <= v && v <= hi
                }
                "else" => true,
                _ => return Ok(()),
            };
            if matched {
                self.open_cond(Cond::Switch, head);
                return Ok(());
            }
        }
    }

    /// A `#case` or `#range` met while reading a matched case: falls through (its test is read
    /// and not used).
    fn case_fall_through(&mut self, word: &str, head: Span) -> EResult<()> {
        if !matches!(self.top_cond().map(|c| &c.cond), Some(Cond::Switch)) {
            return Err(stray(word, head));
        }
        self.expect_op("(", &format!("after `#{word}`"))?;
        self.parse_full_expr(1)?;
        if word == "range" {
            self.expect_op(",", "between `#range`'s bounds")?;
            self.parse_full_expr(1)?;
        }
        self.expect_op(")", &format!("to close `#{word}`"))?;
        Ok(())
    }

    /// `#break`: leaves the innermost `#switch` case or loop of this source, skipping to its
    /// `#end`; outside any, in a macro, it returns from the macro.
    fn break_out(&mut self, head: Span) -> EResult<()> {
        let n = self.streams.len();
        let target = self.conds.iter().rposition(|c| {
            c.source + 1 == n
                && matches!(c.cond, Cond::Switch | Cond::While { .. } | Cond::For { .. })
        });
        if let Some(i) = target {
            // Skip to the `#end` of each conditional inside the target, then the target's.
            while self.conds.len() > i {
                let c = self.conds.pop().expect("counted");
                self.skip_to_end(c.head)?;
            }
            return Ok(());
        }
        if matches!(
            self.streams.last().map(|s| &s.kind),
            Some(SourceKind::Macro { .. })
        ) {
            // Drop the conditionals of the macro and the rest of its tokens.
            while self.top_cond().is_some() {
                self.conds.pop();
            }
            if let Some(s) = self.streams.last_mut() {
                s.pos = s.end;
            }
            return Ok(());
        }
        Err(Diagnostic::error(
            Code::DirectiveBreakOutside,
            "`#break` outside a `#switch`, `#while` or `#for`",
        )
        .at(head, "nothing to break out of")
        .help("`#break` ends a #case, a #range or a loop"))
    }

    // -----------------------------------------------------------------------------------------
    // #declare, arrays, functions
    // -----------------------------------------------------------------------------------------

    fn declare(&mut self, local: bool, head: Span) -> EResult<()> {
        // POV-Ray 3.7: `#declare deprecated [once] "message" Name = ...`
        if self.raw_peek().is_some_and(|t| t.is_reserved("deprecated")) {
            self.raw_advance();
            if self.raw_peek().is_some_and(|t| t.is_reserved("once")) {
                self.raw_advance();
            }
            let msg = self.parse_expr()?;
            self.string(&msg, "the deprecation message")?;
        }
        let what = if local { "#local" } else { "#declare" };
        let depth = self.scopes.depth();
        let target = self.lvalue(what)?;
        if !self.next_is_op("=") {
            let end = self.end_of_input();
            let span = self.raw_peek().map_or(end, |t| t.span);
            return Err(Diagnostic::error(
                Code::ParseSyntax,
                format!("expected `=` after `{what} {}`", target.name.text),
            )
            .at(span, "`=` expected here")
            .help(format!("write `{what} {} = value;`", target.name.text)));
        }
        self.raw_advance();
        // An unsupported feature in the value is a warning until the name is used: the errors
        // the value reported are taken back, and the name stands for what it could not be.
        let before = self.diagnostics.len();
        let errors_before = self.error_count;
        let levels = self.blocks.len();
        let sources = self.streams.len();
        let conds = self.conds.len();
        let v = self.decl_value(head);
        if v.is_err() {
            // The macros the value was expanding stop where it failed.
            self.abandon_sources(sources);
        }
        let mut features: Vec<String> = self.diagnostics[before..]
            .iter()
            .filter(|d| d.is_error())
            .filter_map(|d| d.feature.clone())
            .collect();
        if let Err(d) = &v
            && let Some(f) = &d.feature
        {
            features.push(f.clone());
        }
        if features.is_empty() {
            let v = match v {
                Ok(v) => v,
                Err(d) => {
                    // The name stands for a declaration that failed, so that its uses do not
                    // each report it again as undeclared.
                    let failed = super::value::UnsupportedDecl::failed(target.name.span);
                    let _ = self.assign_at(depth, local, &target, failed);
                    return Err(d);
                }
            };
            self.optional_semicolon();
            return self.assign_at(depth, local, &target, v);
        }
        features.dedup();
        let kept: Vec<Diagnostic> = self
            .diagnostics
            .drain(before..)
            .filter(|d| !d.is_error())
            .collect();
        self.diagnostics.extend(kept);
        self.error_count = errors_before;
        if v.is_err() {
            // The rest of the value's blocks, with the `#end`s of the loops and conditionals
            // opened in them.
            self.skip_levels_to(levels);
            self.conds.truncate(conds);
        }
        self.optional_semicolon();
        let list = features
            .iter()
            .map(|f| format!("`{f}`"))
            .collect::<Vec<_>>()
            .join(", ");
        self.warn(
            Diagnostic::warning(
                Code::CompatUnsupportedDeclaration,
                format!(
                    "`{}` uses {list}, which Prism does not support: it is an error only where it is used",
                    target.name.text
                ),
            )
            .at(target.name.span, "declared here"),
        );
        let at = target.name.span;
        self.assign_at(
            depth,
            local,
            &target,
            Value::Unsupported(Rc::new(super::value::UnsupportedDecl { features, at })),
        )
    }

    /// Whether `texture {` comes next, in the current source.
    fn next_is_texture_block(&mut self) -> bool {
        self.raw_peek().is_some_and(|t| t.is_reserved("texture"))
            && self.raw_peek2().is_some_and(|t| t.is_op("{"))
    }

    fn decl_value(&mut self, head: Span) -> EResult<Value> {
        // `#declare F = Make_Function(G)`: what the macro writes may be an array or a function.
        self.expand_macros()?;
        let Some(t) = self.token_peek()? else {
            return Err(Diagnostic::error(
                Code::ParseSyntax,
                "expected a value after `=`, found the end of the file",
            )
            .at(head, "this declaration"));
        };
        if t.is_reserved("array") {
            self.raw_advance();
            return self.array_value(t.span);
        }
        if t.is_reserved("function") {
            self.raw_advance();
            return self.function_value(t.span);
        }
        let levels = self.blocks.len();
        match self.next()? {
            Some(Element::Block(b)) => {
                let mut v = self.block_value(&b);
                if b.keyword.name != "texture" {
                    return v;
                }
                // `#declare T = texture { A } texture { B }`: a layered texture.
                loop {
                    if v.is_err() {
                        // The rest of the layer that failed, and the layers after it, unread.
                        self.skip_levels_to(levels);
                    }
                    if !self.next_is_texture_block() {
                        break;
                    }
                    if v.is_err() {
                        self.raw_advance();
                        self.raw_advance();
                        self.skip_raw_closing(1);
                        continue;
                    }
                    let Some(Element::Block(layer)) = self.read_element()? else {
                        unreachable!("a keyword and `{{` are a block");
                    };
                    let under = v;
                    v = self.block_value(&layer).map(|top| match (top, under) {
                        (Value::Texture(top), Ok(Value::Texture(under))) => {
                            Value::Texture(Rc::new((*top).clone().over((*under).clone())))
                        }
                        (top, _) => top,
                    });
                }
                v
            }
            Some(Element::Expr(e)) => self.eval(&e),
            Some(el) => Err(Diagnostic::error(
                Code::ParseSyntax,
                format!(
                    "expected a value after `=`, found {}",
                    super::build::describe(&el)
                ),
            )
            .at(el.span(), "a value is expected here")
            .help("a declaration takes a value, an object, a texture, ... : `#declare R = 1.5;`")),
            None => {
                let span = self.end_span();
                Err(Diagnostic::error(
                    Code::ParseSyntax,
                    "expected a value after `=`",
                )
                .at(span, "a value is expected here")
                .help("a declaration takes a value, an object, a texture, ... : `#declare R = 1.5;`"))
            }
        }
    }

    /// `array[n][m] [{ items }]` after `array`.
    fn array_value(&mut self, span: Span) -> EResult<Value> {
        let mut dims = Vec::new();
        // POV-Ray 3.8's `mixed`: arrays here hold any values anyway.
        if self
            .raw_peek()
            .is_some_and(|t| matches!(&t.tok, Tok::Ident(w) if &**w == "mixed"))
        {
            self.raw_advance();
        }
        while self.next_is_op("[") {
            self.raw_advance();
            let d = self.parse_full_expr(1)?;
            let n = self.float(&d, "the array's size")?;
            self.expect_op("]", "to close the array's size")?;
            if !(1.0..=MAX_ARRAY as f64).contains(&n) {
                return Err(Diagnostic::error(
                    Code::EvalArraySize,
                    format!("an array size must be at least 1, found {n}"),
                )
                .at(d.span(), "this size"));
            }
            dims.push(n as usize);
        }
        if dims.is_empty() {
            let at = self.end_span();
            return Err(Diagnostic::error(
                Code::ParseSyntax,
                "expected the array's size in brackets",
            )
            .at(at, "`[size]` expected here")
            .help("write `array[4]` or `array[2][3]`"));
        }
        let total = dims
            .iter()
            .try_fold(1usize, |acc, &d| acc.checked_mul(d))
            .filter(|&t| t <= MAX_ARRAY);
        let Some(total) = total else {
            return Err(
                Diagnostic::error(Code::EvalArraySize, "this array is too large")
                    .at(span, "this array")
                    .help(format!("arrays hold at most {MAX_ARRAY} elements")),
            );
        };
        let mut items = vec![None; total];
        if self.next_is_op("{") {
            let mut flat = Vec::new();
            self.array_items(&dims, 0, &mut flat)?;
            for (slot, v) in items.iter_mut().zip(flat) {
                *slot = Some(v);
            }
        }
        Ok(Value::Array(Rc::new(Array { dims, items })))
    }

    /// `{ item, item, ... }` of one level of an array, each evaluated as it is read. After an
    /// error the rest of the level is skipped, so the statement ends at its `}`.
    fn array_items(&mut self, dims: &[usize], level: usize, out: &mut Vec<Value>) -> EResult<()> {
        let open = self.expect_op("{", "to start the array's elements")?;
        let levels = self.blocks.len();
        let mut closed = false;
        let r = self.array_level(dims, level, out, open, &mut closed);
        if r.is_err() && !closed {
            self.skip_levels_to(levels);
            self.skip_raw_closing(1);
        }
        r
    }

    fn array_level(
        &mut self,
        dims: &[usize],
        level: usize,
        out: &mut Vec<Value>,
        open: Span,
        closed: &mut bool,
    ) -> EResult<()> {
        let mut count = 0usize;
        loop {
            if self.next_token_is("}")? {
                let t = self.raw_next().expect("peeked");
                *closed = true;
                if count != dims[level] {
                    return Err(Diagnostic::error(
                        Code::EvalArrayInit,
                        format!(
                            "this array level has {count} elements, but its size is {}",
                            dims[level]
                        ),
                    )
                    .at(open.to(t.span), "initialiser")
                    .help("give exactly as many elements as the array's size"));
                }
                return Ok(());
            }
            if self.next_token_is(",")? {
                self.raw_advance();
                if self.next_token_is("}")? {
                    continue;
                }
            }
            if level + 1 < dims.len() {
                if !self.next_token_is("{")? {
                    let span = self.end_span();
                    return Err(Diagnostic::error(
                        Code::EvalArrayInit,
                        "this array needs a nested `{ ... }` here",
                    )
                    .at(span, "a value where a row is expected"));
                }
                self.array_items(dims, level + 1, out)?;
            } else {
                if self.next_token_is("{")? {
                    let t = self.token_peek()?.expect("peeked");
                    return Err(Diagnostic::error(
                        Code::EvalArrayInit,
                        "too many levels of braces for this array",
                    )
                    .at(t.span, "here"));
                }
                let v = match self.next()? {
                    Some(Element::Block(b)) => self.block_value(&b)?,
                    Some(Element::Expr(e)) => self.eval(&e)?,
                    Some(el) => {
                        return Err(Diagnostic::error(
                            Code::ParseSyntax,
                            format!(
                                "expected an array element, found {}",
                                super::build::describe(&el)
                            ),
                        )
                        .at(el.span(), "a value is expected here"));
                    }
                    None => {
                        let span = self.end_span();
                        return Err(Diagnostic::error(
                            Code::ParseSyntax,
                            "expected an array element",
                        )
                        .at(span, "a value is expected here"));
                    }
                };
                if out.len() >= MAX_ARRAY {
                    return Err(
                        Diagnostic::error(Code::EvalArraySize, "this array is too large")
                            .at(open, "this array"),
                    );
                }
                out.push(v);
            }
            count += 1;
            if count > dims[level] {
                return Err(Diagnostic::error(
                    Code::EvalArrayInit,
                    format!(
                        "this array level has more than its {} elements",
                        dims[level]
                    ),
                )
                .at(open, "initialiser")
                .help("give exactly as many elements as the array's size"));
            }
        }
    }

    // -----------------------------------------------------------------------------------------
    // #macro, #include, #default
    // -----------------------------------------------------------------------------------------

    /// `#macro Name(params)` and its body up to the matching `#end`, kept as tokens.
    fn define_macro(&mut self, head: Span) -> EResult<()> {
        let name = self.directive_name("#macro")?;
        self.expect_op("(", "after the macro's name")?;
        let mut params = Vec::new();
        if !self.next_token_is(")")? {
            loop {
                let optional = self.raw_peek().is_some_and(|t| t.is_reserved("optional"));
                if optional {
                    self.raw_advance();
                }
                params.push(MacroParam {
                    name: self.directive_name("#macro Name (")?,
                    optional,
                });
                // POV-Ray reads the commas between parameters as optional, and one after the
                // last (shapes3.inc has both).
                if self.next_token_is(",")? {
                    self.raw_advance();
                }
                if self.next_token_is(")")? {
                    break;
                }
            }
        }
        self.expect_op(")", "to close the macro's parameters")?;
        let start = self.source_pos();
        if self.skip_to(&["end"]).is_none() {
            return Err(unclosed(head));
        }
        let end = self.source_pos() - 1;
        let tokens = self.streams.last().expect("a source").tokens.clone();
        let def = MacroDef {
            name: name.clone(),
            params,
            body: TokenRange { tokens, start, end },
            span: head.to(name.span),
        };
        self.scopes.declare(&name.text, Value::Macro(Rc::new(def)));
        Ok(())
    }

    fn include(&mut self, head: Span) -> EResult<()> {
        let e = self.parse_expr()?;
        let name = self.string(&e, "the include file's name")?;
        if self.include_depth >= self.options.limits.max_depth {
            return Err(Diagnostic::error(
                Code::LimitDepth,
                format!(
                    "include files nest more than {} deep",
                    self.options.limits.max_depth
                ),
            )
            .at(head, "this include is one too many")
            .help(
                "an include file probably includes itself; raise the limit with --max-depth if not",
            ));
        }
        let resolved = self.resolve_file(&name, e.span())?;
        let tokens = self.load_file(resolved, &name, e.span())?;
        let scope_depth = self.scopes.depth();
        self.scopes.push();
        self.include_depth += 1;
        let n = tokens.len();
        self.push_source(
            tokens,
            0,
            n,
            SourceKind::Include {
                scope_depth,
                directive: head.to(e.span()),
            },
        );
        Ok(())
    }

    fn default_directive(&mut self, head: Span) -> EResult<()> {
        let open = self.expect_op("{", "after `#default`")?;
        let key = head.to(open);
        self.open_level("}", key, open);
        self.in_level(key, |ev| {
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Block(b) if b.keyword.name == "finish" => {
                        let base = ev.defaults.finish;
                        ev.defaults.finish = ev.finish_block(b, base)?;
                    }
                    Element::Block(b) if b.keyword.name == "pigment" => {
                        let p = ev.pigment_block(b)?;
                        ev.defaults.pigment = Some(p);
                    }
                    Element::Block(b) if b.keyword.name == "normal" => {
                        let start = ev.defaults.normal.clone();
                        ev.defaults.normal = ev.normal_block_over(b, start)?;
                    }
                    Element::Block(b) if b.keyword.name == "texture" => {
                        let t = ev.texture_block(b, None)?;
                        ev.defaults.finish = t.finish;
                        ev.defaults.pigment = Some(t.pigment.clone());
                        ev.defaults.normal = NormalStart::of(t.normal.as_deref().cloned());
                    }
                    Element::Block(b) if super::build::UNSUPPORTED.contains(&b.keyword.name) => {
                        ev.report(super::build::unsupported(&b.keyword));
                    }
                    other => {
                        return Err(Diagnostic::error(
                            Code::EvalUnexpected,
                            "`#default` takes `texture`, `pigment`, `normal` or `finish` blocks",
                        )
                        .at(other.span(), "not one of those"));
                    }
                }
            }
            ev.defaults.texture = Some(Arc::new(ev.defaults.plain_texture()));
            Ok(())
        })
    }

    pub(super) fn assign(&mut self, local: bool, target: &LValue, v: Value) -> EResult<()> {
        let depth = self.scopes.depth();
        self.assign_at(depth, local, target, v)
    }

    /// `assign` for a directive that started with `depth` tables of names.
    fn assign_at(&mut self, depth: usize, local: bool, target: &LValue, v: Value) -> EResult<()> {
        let name = &target.name;
        if name.reserved {
            return Err(Diagnostic::error(
                Code::EvalReservedName,
                format!("`{}` is a reserved word and cannot be declared", name.text),
            )
            .at(name.span, "reserved word")
            .help("choose another name; POV-Ray's convention is to start your own names with a capital letter"));
        }
        if target.indices.is_empty() {
            if local {
                self.scopes.local_at(depth, &name.text, v);
            } else {
                self.scopes.declare_at(depth, &name.text, v);
            }
            return Ok(());
        }
        let indices = target
            .indices
            .iter()
            .map(|e| self.index(e))
            .collect::<EResult<Vec<_>>>()?;
        let Some(slot) = self.scopes.slot(&name.text).cloned() else {
            return Err(self.undeclared(name));
        };
        let mut current = slot.borrow_mut();
        let Value::Array(arr) = &mut *current else {
            return Err(Diagnostic::error(
                Code::EvalNotAnArray,
                format!("`{}` is {}, not an array", name.text, current.kind()),
            )
            .at(name.span, "indexed here"));
        };
        let flat = flat_index(&arr.dims, &indices, target, name.span)?;
        Rc::make_mut(arr).items[flat] = Some(v);
        Ok(())
    }

    pub(super) fn index(&mut self, e: &Expr) -> EResult<i64> {
        let f = self.float(e, "an array index")?;
        Ok(f.floor() as i64)
    }

    fn is_defined(&mut self, name: &LValue) -> EResult<bool> {
        if name.indices.is_empty() {
            return Ok(self.scopes.is_defined(&name.name.text));
        }
        let indices = name
            .indices
            .iter()
            .map(|e| self.index(e))
            .collect::<EResult<Vec<_>>>()?;
        match self.scopes.get(&name.name.text) {
            Some(Value::Array(arr)) => {
                let flat = flat_index(&arr.dims, &indices, name, name.name.span)?;
                Ok(arr.items[flat].is_some())
            }
            _ => Ok(false),
        }
    }

    pub(super) fn condition(&mut self, e: &Expr) -> EResult<bool> {
        Ok(truthy(self.float(e, "a condition")?))
    }

    /// One step of a counting built-in (`sum`, `prod`): it shares the loops' limit.
    pub(super) fn count_loop_step(&mut self, span: Span) -> EResult<()> {
        self.count_iteration(span)
    }

    fn count_iteration(&mut self, span: Span) -> EResult<()> {
        self.iterations += 1;
        if self.iterations > self.options.limits.max_iterations {
            return Err(Diagnostic::error(
                Code::LimitIterations,
                format!(
                    "the scene's loops ran more than {} iterations",
                    self.options.limits.max_iterations
                ),
            )
            .at(span, "this loop reached the limit")
            .help("check the loop's condition changes on each pass; raise the limit with --max-iterations if the scene really needs more"));
        }
        Ok(())
    }

    fn set_loop_var(&mut self, var: &Rc<str>, v: f64) {
        if self.scopes.is_defined(var) {
            self.scopes.declare(var, Value::Float(v));
        } else {
            self.scopes.local(var, Value::Float(v));
        }
    }

    // -----------------------------------------------------------------------------------------
    // Macros
    // -----------------------------------------------------------------------------------------

    /// Binds a macro's parameters in a new scope: a bare identifier argument shares the caller's
    /// slot (by reference); anything else was evaluated (by value) in the caller's scope, before
    /// the macro's scope exists.
    pub(super) fn bind_macro(
        &mut self,
        def: &Rc<MacroDef>,
        args: Vec<MacroArg>,
        span: Span,
    ) -> EResult<(usize, Vec<super::cursor::ElementRef>)> {
        if self.macro_depth >= self.options.limits.max_depth {
            return Err(Diagnostic::error(
                Code::LimitDepth,
                format!(
                    "macro calls nest more than {} deep",
                    self.options.limits.max_depth
                ),
            )
            .at(span, "this call is one too many")
            .help("a macro that calls itself needs a condition that stops it; raise the limit with --max-depth if the recursion is meant to go deeper"));
        }
        if args.len() > def.params.len() {
            return Err(Diagnostic::error(
                Code::EvalMacroArguments,
                format!(
                    "macro `{}` takes {} argument{}, found {}",
                    def.name.text,
                    def.params.len(),
                    if def.params.len() == 1 { "" } else { "s" },
                    args.len()
                ),
            )
            .at(span, "this call")
            .help(format!("its parameters are ({})", param_list(def))));
        }
        if let Some(missing) = def.params[args.len()..].iter().find(|p| !p.optional) {
            return Err(Diagnostic::error(
                Code::EvalMacroArguments,
                format!(
                    "macro `{}` needs its `{}` argument",
                    def.name.text, missing.name.text
                ),
            )
            .at(span, "this call")
            .help(format!("its parameters are ({})", param_list(def))));
        }
        enum Bound {
            Slot(super::scope::Slot),
            Element(super::scope::Slot, usize, Value),
            Value(Value),
        }
        let mut bound = Vec::with_capacity(args.len());
        for a in args {
            bound.push(match a {
                MacroArg::Name(name) => match self.scopes.slot(&name.text) {
                    Some(slot) => Bound::Slot(slot.clone()),
                    None => return Err(self.undeclared(&name)),
                },
                MacroArg::Element {
                    name,
                    indices,
                    value,
                } => {
                    let Some(slot) = self.scopes.slot(&name.text).cloned() else {
                        return Err(self.undeclared(&name));
                    };
                    let flat = match &*slot.borrow() {
                        Value::Array(arr) => flat_index(&arr.dims, &indices, &name, name.span)?,
                        _ => return Err(self.undeclared(&name)),
                    };
                    Bound::Element(slot, flat, value)
                }
                MacroArg::Value(v) => Bound::Value(v),
            });
        }
        let scope_depth = self.scopes.depth();
        self.scopes.push();
        let mut write_back = Vec::new();
        for (param, b) in def.params.iter().zip(bound) {
            match b {
                Bound::Slot(s) => self.scopes.bind(&param.name.text, s),
                Bound::Element(array, flat, v) => {
                    let param_slot: super::scope::Slot = Rc::new(std::cell::RefCell::new(v));
                    self.scopes.bind(&param.name.text, param_slot.clone());
                    write_back.push(super::cursor::ElementRef {
                        array,
                        flat,
                        param: param_slot,
                    });
                }
                Bound::Value(v) => self.scopes.local(&param.name.text, v),
            }
        }
        self.macro_depth += 1;
        Ok((scope_depth, write_back))
    }

    pub(super) fn undeclared(&self, name: &Name) -> Diagnostic {
        let mut d = Diagnostic::error(
            Code::EvalUndeclared,
            format!("`{}` is not declared", name.text),
        )
        .at(name.span, "unknown name");
        if let Some(s) = crate::diag::suggest(&name.text, self.scopes.names()) {
            d = d.help(format!("did you mean `{s}`?"));
        } else {
            d = d.help("declare it first with `#declare Name = ...;`, or check the spelling (names are case-sensitive)");
        }
        d
    }
}

fn for_continues(i: f64, end: f64, step: f64) -> bool {
    if step > 0.0 {
        i <= end + 1e-10
    } else {
        i >= end - 1e-10
    }
}

fn param_list(def: &MacroDef) -> String {
    def.params
        .iter()
        .map(|p| {
            if p.optional {
                format!("optional {}", p.name.text)
            } else {
                p.name.text.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

fn flat_index<T: std::fmt::Debug>(
    dims: &[usize],
    indices: &[i64],
    _what: &T,
    span: Span,
) -> EResult<usize> {
    if indices.len() != dims.len() {
        return Err(Diagnostic::error(
            Code::EvalArrayIndex,
            format!(
                "this array has {} dimension{}, indexed with {}",
                dims.len(),
                if dims.len() == 1 { "" } else { "s" },
                indices.len()
            ),
        )
        .at(span, "indexed here"));
    }
    let mut flat = 0usize;
    for (&i, &n) in indices.iter().zip(dims) {
        if i < 0 || i as usize >= n {
            return Err(Diagnostic::error(
                Code::EvalArrayIndex,
                format!("index {i} is outside the array (0 to {})", n - 1),
            )
            .at(span, "indexed here")
            .help("array indices start at 0"));
        }
        flat = flat * n + i as usize;
    }
    Ok(flat)
}

fn unknown_directive(name: &str, span: Span) -> Diagnostic {
    if directives::is_unsupported(name) {
        return Diagnostic::error(
            Code::UnsupportedDirective,
            format!("`#{}` is a POV-Ray directive Prism does not support", name),
        )
        .at(span, "not supported")
        .feature(format!("#{}", name))
        .help("see docs/porting.md for what Prism supports");
    }
    let mut d = Diagnostic::error(
        Code::ParseUnknownDirective,
        format!("unknown directive `#{}`", name),
    )
    .at(span, "no such directive");
    if let Some(s) = crate::diag::suggest(name, directives::supported_words()) {
        d = d.help(format!("did you mean `#{s}`?"));
    }
    d
}

/// `#else`, `#end`, ... with nothing open that it could close or continue.
fn stray(word: &str, span: Span) -> Diagnostic {
    Diagnostic::error(
        Code::ParseSyntax,
        format!("`#{word}` without an open directive"),
    )
    .at(span, "nothing to end or continue here")
    .help("`#else`, `#elseif` and `#end` close an `#if`, `#ifdef`, `#while`, `#for`, `#switch` or `#macro`")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_unsupported_directive_is_reported_as_a_feature_by_its_word() {
        let span = Span::new(0, 0, 1);
        for e in directives::DIRECTIVES.iter().filter(|e| e.runs.is_none()) {
            let d = unknown_directive(e.word, span);
            assert_eq!(d.code, Code::UnsupportedDirective, "{}", e.word);
            assert_eq!(d.feature.as_deref(), Some(&*format!("#{}", e.word)));
        }
        let d = unknown_directive("whille", span);
        assert_eq!(d.code, Code::ParseUnknownDirective);
        assert_eq!(d.help.as_deref(), Some("did you mean `#while`?"));
    }
}
