//! Directives: `#declare`, `#local`, `#undef`, `#if`, `#ifdef`, `#while`, `#for`, `#switch`,
//! `#macro` and macro calls, `#include`, `#version`, `#debug`/`#warning`/`#error`, `#default`,
//! `#break`. Each pushes frames for the cursor to walk, or changes the scopes; none of them
//! re-parses text.

use std::rc::Rc;
use std::sync::Arc;

use super::value::{Array, Value, truthy};
use super::{EResult, Evaluator, FrameKind};
use crate::lang::ast::*;
use crate::lang::diagnostic::Diagnostic;
use crate::lang::source::Span;

/// The most elements an array may hold (each takes 48 bytes).
const MAX_ARRAY: usize = 4_000_000;

/// Directives POV-Ray has that Prism does not.
const UNSUPPORTED_DIRECTIVES: &[&str] =
    &["fopen", "fclose", "read", "write", "statistics", "render"];
const DIRECTIVES: &[&str] = &[
    "declare", "local", "undef", "if", "ifdef", "ifndef", "elseif", "else", "end", "while", "for",
    "switch", "case", "range", "break", "macro", "include", "version", "debug", "warning", "error",
    "default",
];

impl Evaluator<'_> {
    pub(super) fn directive(&mut self, d: &Rc<Directive>) -> EResult<()> {
        match &d.kind {
            DirectiveKind::Declare {
                local,
                target,
                value,
            } => {
                let v = self.decl_value(value)?;
                self.assign(*local, target, v)
            }
            DirectiveKind::Undef(name) => {
                self.scopes.undef(&name.text);
                Ok(())
            }
            DirectiveKind::If {
                branches,
                otherwise,
            } => {
                for (cond, body) in branches {
                    if self.condition(cond)? {
                        self.push_frame(body.clone(), FrameKind::Branch);
                        return Ok(());
                    }
                }
                if let Some(body) = otherwise {
                    self.push_frame(body.clone(), FrameKind::Branch);
                }
                Ok(())
            }
            DirectiveKind::IfDef {
                negate,
                name,
                then,
                otherwise,
            } => {
                let defined = self.is_defined(name)?;
                if defined != *negate {
                    self.push_frame(then.clone(), FrameKind::Branch);
                } else if let Some(body) = otherwise {
                    self.push_frame(body.clone(), FrameKind::Branch);
                }
                Ok(())
            }
            DirectiveKind::While { cond, body } => {
                if self.condition(cond)? {
                    self.count_iteration(d.head)?;
                    self.push_frame(body.clone(), FrameKind::While(d.clone()));
                }
                Ok(())
            }
            DirectiveKind::For {
                var,
                from,
                to,
                step,
                body,
            } => {
                let start = self.float(from, "the loop's start")?;
                let end = self.float(to, "the loop's end")?;
                let step = match step {
                    Some(s) => self.float(s, "the loop's step")?,
                    None => 1.0,
                };
                if step == 0.0 {
                    return Err(Diagnostic::error(
                        "prism::directive::zero_step",
                        "a `#for` loop's step cannot be 0",
                    )
                    .at(step_span(step_expr(d)), "this step")
                    .help("use a positive step to count up, a negative one to count down"));
                }
                self.set_loop_var(&var.text, start);
                if for_continues(start, end, step) {
                    self.count_iteration(d.head)?;
                    self.push_frame(
                        body.clone(),
                        FrameKind::For {
                            var: var.text.clone(),
                            end,
                            step,
                            span: d.head,
                        },
                    );
                }
                Ok(())
            }
            DirectiveKind::Switch {
                value,
                clauses,
                otherwise,
            } => self.switch(value, clauses, otherwise.as_ref()),
            DirectiveKind::Macro(def) => {
                self.scopes
                    .declare(&def.name.text, Value::Macro(def.clone()));
                Ok(())
            }
            DirectiveKind::Include(e) => self.include(e, d.span),
            DirectiveKind::Version(e) => {
                let v = self.float(e, "the version")?;
                self.scene.settings.language_version = Some(v);
                Ok(())
            }
            DirectiveKind::Message { level, text } => {
                let s = self.string(text, "the message")?;
                match level {
                    MessageLevel::Debug => {
                        if self.options.echo_debug {
                            eprint!("{s}");
                        }
                        self.debug_output.push_str(&s);
                        Ok(())
                    }
                    MessageLevel::Warning => {
                        self.warn(
                            Diagnostic::warning(
                                "prism::directive::warning",
                                s.trim_end().to_string(),
                            )
                            .at(d.head, "#warning"),
                        );
                        Ok(())
                    }
                    MessageLevel::Error => Err(Diagnostic::error(
                        "prism::directive::error_directive",
                        s.trim_end().to_string(),
                    )
                    .at(d.head, "the scene stopped here with #error")),
                }
            }
            DirectiveKind::Default(body) => self.default_directive(body),
            DirectiveKind::Break => self.break_out(d.head),
            DirectiveKind::Unknown(name) => Err(unknown_directive(name, d.head)),
            DirectiveKind::FileIo(name) => Err(Diagnostic::error(
                "prism::unsupported::directive",
                format!("`#{}` is a POV-Ray directive Prism does not support", name.text),
            )
            .at(d.head, "file input and output are not supported")
            .feature(format!("#{}", name.text))
            .help("a scene cannot read or write files in Prism; declare the data in the scene or an #include file")),
        }
    }

    fn decl_value(&mut self, value: &DeclValue) -> EResult<Value> {
        match value {
            DeclValue::Expr(e) => self.eval(e),
            DeclValue::Block(b) => self.block_value(b),
            DeclValue::Array(a) => self.array_value(a),
            DeclValue::Function(f) => Ok(Value::Function(f.clone())),
        }
    }

    fn assign(&mut self, local: bool, target: &LValue, v: Value) -> EResult<()> {
        let name = &target.name;
        if name.reserved {
            return Err(Diagnostic::error(
                "prism::eval::reserved_name",
                format!("`{}` is a reserved word and cannot be declared", name.text),
            )
            .at(name.span, "reserved word")
            .help("choose another name; POV-Ray's convention is to start your own names with a capital letter"));
        }
        if target.indices.is_empty() {
            if local {
                self.scopes.local(&name.text, v);
            } else {
                self.scopes.declare(&name.text, v);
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
                "prism::eval::not_an_array",
                format!("`{}` is {}, not an array", name.text, current.kind()),
            )
            .at(name.span, "indexed here"));
        };
        let flat = flat_index(&arr.dims, &indices, target, name.span)?;
        Rc::make_mut(arr).items[flat] = Some(v);
        Ok(())
    }

    fn array_value(&mut self, a: &ArrayDecl) -> EResult<Value> {
        let mut dims = Vec::new();
        for d in &a.dims {
            let n = self.float(d, "the array's size")?;
            if !(1.0..=MAX_ARRAY as f64).contains(&n) {
                return Err(Diagnostic::error(
                    "prism::eval::array_size",
                    format!("an array size must be at least 1, found {n}"),
                )
                .at(d.span(), "this size"));
            }
            dims.push(n as usize);
        }
        let total = dims
            .iter()
            .try_fold(1usize, |acc, &d| acc.checked_mul(d))
            .filter(|&t| t <= MAX_ARRAY);
        let Some(total) = total else {
            return Err(
                Diagnostic::error("prism::eval::array_size", "this array is too large")
                    .at(a.span, "this array")
                    .help(format!("arrays hold at most {MAX_ARRAY} elements")),
            );
        };
        let mut items = vec![None; total];
        if let Some(init) = &a.items {
            let mut flat = Vec::new();
            self.flatten_items(init, &dims, 0, a.span, &mut flat)?;
            for (slot, v) in items.iter_mut().zip(flat) {
                *slot = Some(v);
            }
        }
        Ok(Value::Array(Rc::new(Array { dims, items })))
    }

    fn flatten_items(
        &mut self,
        items: &[ArrayItem],
        dims: &[usize],
        level: usize,
        span: Span,
        out: &mut Vec<Value>,
    ) -> EResult<()> {
        if items.len() != dims[level] {
            return Err(Diagnostic::error(
                "prism::eval::array_init",
                format!(
                    "this array level has {} elements, but its size is {}",
                    items.len(),
                    dims[level]
                ),
            )
            .at(span, "initialiser")
            .help("give exactly as many elements as the array's size"));
        }
        for item in items {
            match item {
                ArrayItem::Nested(inner, s) if level + 1 < dims.len() => {
                    self.flatten_items(inner, dims, level + 1, *s, out)?;
                }
                ArrayItem::Nested(_, s) => {
                    return Err(Diagnostic::error(
                        "prism::eval::array_init",
                        "too many levels of braces for this array",
                    )
                    .at(*s, "here"));
                }
                ArrayItem::Expr(e) if level + 1 == dims.len() => out.push(self.eval(e)?),
                ArrayItem::Block(b) if level + 1 == dims.len() => out.push(self.block_value(b)?),
                ArrayItem::Expr(e) => {
                    return Err(Diagnostic::error(
                        "prism::eval::array_init",
                        "this array needs a nested `{ ... }` here",
                    )
                    .at(e.span(), "a value where a row is expected"));
                }
                ArrayItem::Block(b) => {
                    return Err(Diagnostic::error(
                        "prism::eval::array_init",
                        "this array needs a nested `{ ... }` here",
                    )
                    .at(b.span, "a value where a row is expected"));
                }
            }
        }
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
                "prism::limit::iterations",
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

    pub(super) fn loop_again_while(&mut self, d: &Rc<Directive>, body: Body) -> EResult<()> {
        let DirectiveKind::While { cond, .. } = &d.kind else {
            unreachable!("a while frame holds a #while");
        };
        if self.condition(cond)? {
            self.count_iteration(d.head)?;
            self.push_frame(body, FrameKind::While(d.clone()));
        }
        Ok(())
    }

    pub(super) fn loop_again_for(
        &mut self,
        var: Rc<str>,
        end: f64,
        step: f64,
        span: Span,
        body: Body,
    ) -> EResult<()> {
        let current = match self.scopes.get(&var) {
            Some(Value::Float(f)) => f,
            Some(other) => {
                return Err(Diagnostic::error(
                    "prism::eval::type",
                    format!("the `#for` variable `{var}` became {}", other.kind()),
                )
                .at(span, "this loop")
                .help("do not redeclare a loop's variable as another kind of value"));
            }
            None => {
                return Err(Diagnostic::error(
                    "prism::eval::undeclared",
                    format!("the `#for` variable `{var}` was undefined inside its loop"),
                )
                .at(span, "this loop"));
            }
        };
        let next = current + step;
        self.set_loop_var(&var, next);
        if for_continues(next, end, step) {
            self.count_iteration(span)?;
            self.push_frame(
                body,
                FrameKind::For {
                    var,
                    end,
                    step,
                    span,
                },
            );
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

    fn switch(
        &mut self,
        value: &Expr,
        clauses: &[SwitchClause],
        otherwise: Option<&Body>,
    ) -> EResult<()> {
        let v = self.float(value, "the #switch value")?;
        let mut start = None;
        for (i, c) in clauses.iter().enumerate() {
            let matched = match &c.test {
                SwitchTest::Case(e) => (self.float(e, "a #case value")? - v).abs() < 1e-10,
                SwitchTest::Range(lo, hi) => {
                    let lo = self.float(lo, "a #range bound")?;
                    let hi = self.float(hi, "a #range bound")?;
                    lo <= v && v <= hi
                }
            };
            if matched {
                start = Some(i);
                break;
            }
        }
        // Falls through, as in C, from the first match to a #break or the #end.
        let mut run: Vec<Element> = Vec::new();
        match start {
            Some(i) => {
                for c in &clauses[i..] {
                    run.extend(c.body.iter().cloned());
                }
                if let Some(b) = otherwise {
                    run.extend(b.iter().cloned());
                }
            }
            None => {
                if let Some(b) = otherwise {
                    run.extend(b.iter().cloned());
                }
            }
        }
        if !run.is_empty() {
            self.push_frame(run.into(), FrameKind::Case);
        }
        Ok(())
    }

    fn break_out(&mut self, span: Span) -> EResult<()> {
        // Leave the innermost #switch case or loop; never cross a block, macro or file.
        let target = self.frames.iter().rposition(|f| {
            matches!(
                f.kind,
                FrameKind::Case | FrameKind::While(_) | FrameKind::For { .. }
            )
        });
        let barrier = self.frames.iter().rposition(|f| {
            matches!(
                f.kind,
                FrameKind::Block
                    | FrameKind::File
                    | FrameKind::Macro { .. }
                    | FrameKind::Include { .. }
            )
        });
        match (target, barrier) {
            (Some(t), b) if b.is_none_or(|b| b < t) => {
                while self.frames.len() > t {
                    self.pop_frame();
                }
                Ok(())
            }
            (_, Some(b)) if matches!(self.frames[b].kind, FrameKind::Macro { .. }) => {
                // POV-Ray: a #break outside any loop or case returns from the macro.
                while self.frames.len() > b {
                    self.pop_frame();
                }
                Ok(())
            }
            _ => Err(Diagnostic::error(
                "prism::directive::break_outside",
                "`#break` outside a `#switch`, `#while` or `#for`",
            )
            .at(span, "nothing to break out of")
            .help("`#break` ends a #case, a #range or a loop")),
        }
    }

    fn include(&mut self, e: &Expr, span: Span) -> EResult<()> {
        let name = self.string(e, "the include file's name")?;
        if self.include_depth >= self.options.limits.max_depth {
            return Err(Diagnostic::error(
                "prism::limit::depth",
                format!(
                    "include files nest more than {} deep",
                    self.options.limits.max_depth
                ),
            )
            .at(span, "this include is one too many")
            .help(
                "an include file probably includes itself; raise the limit with --max-depth if not",
            ));
        }
        let resolved = self.resolve_file(&name, e.span())?;
        let (_, body) = self.load_file(resolved, &name, e.span())?;
        let scope_depth = self.scopes.depth();
        self.scopes.push();
        self.include_depth += 1;
        self.push_frame(
            body,
            FrameKind::Include {
                scope_depth,
                directive: span,
            },
        );
        Ok(())
    }

    fn default_directive(&mut self, body: &Body) -> EResult<()> {
        self.in_block(body, |ev| {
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
                    Element::Block(b) if b.keyword.name == "texture" => {
                        let t = ev.texture_block(b, None)?;
                        ev.defaults.finish = t.finish;
                        ev.defaults.pigment = Some(t.pigment.clone());
                    }
                    other => {
                        return Err(Diagnostic::error(
                            "prism::eval::unexpected",
                            "`#default` takes `texture`, `pigment` or `finish` blocks",
                        )
                        .at(other.span(), "not one of those"));
                    }
                }
            }
            ev.defaults.texture = Some(Arc::new(crate::scene::Texture {
                pigment: ev.defaults.pigment.clone().unwrap_or_default(),
                finish: ev.defaults.finish,
            }));
            Ok(())
        })
    }

    // -----------------------------------------------------------------------------------------
    // Macros
    // -----------------------------------------------------------------------------------------

    /// Binds a macro's parameters in a new scope: a bare identifier argument shares the caller's
    /// slot (by reference); anything else is evaluated (by value). Arguments are evaluated in the
    /// caller's scope, before the macro's scope exists.
    fn bind_macro(&mut self, def: &Rc<MacroDef>, args: &[Arg], span: Span) -> EResult<usize> {
        if self.macro_depth >= self.options.limits.max_depth {
            return Err(Diagnostic::error(
                "prism::limit::depth",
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
                "prism::eval::macro_arguments",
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
                "prism::eval::macro_arguments",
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
            Value(Value),
        }
        let mut bound = Vec::with_capacity(args.len());
        for a in args {
            bound.push(match a {
                Arg::Expr(Expr::Ident(name, indices, _)) if indices.is_empty() => {
                    match self.scopes.slot(&name.text) {
                        Some(slot) => Bound::Slot(slot.clone()),
                        None => return Err(self.undeclared(name)),
                    }
                }
                Arg::Expr(e) => Bound::Value(self.eval(e)?),
                Arg::Block(b) => Bound::Value(self.block_value(b)?),
            });
        }
        let scope_depth = self.scopes.depth();
        self.scopes.push();
        for (param, b) in def.params.iter().zip(bound) {
            match b {
                Bound::Slot(s) => self.scopes.bind(&param.name.text, s),
                Bound::Value(v) => self.scopes.local(&param.name.text, v),
            }
        }
        self.macro_depth += 1;
        Ok(scope_depth)
    }

    /// A macro call where an element stands: its body's elements take its place.
    pub(super) fn invoke_macro_inline(
        &mut self,
        def: &Rc<MacroDef>,
        args: &[Arg],
        span: Span,
    ) -> EResult<()> {
        let scope_depth = self.bind_macro(def, args, span)?;
        self.push_frame(
            def.body.clone(),
            FrameKind::Macro {
                scope_depth,
                name: def.name.text.clone(),
                call: span,
            },
        );
        Ok(())
    }

    /// A macro call inside an expression: its body must produce exactly one value.
    pub(super) fn invoke_macro_value(
        &mut self,
        def: &Rc<MacroDef>,
        args: &[Arg],
        span: Span,
    ) -> EResult<Value> {
        let depth = self.frames.len();
        let outer_scope = self.scopes.depth();
        // A boundary below the macro's frame, so reading its value cannot run past its end.
        self.push_frame(Rc::from(Vec::new()), FrameKind::Block);
        let result = (|| {
            let scope_depth = self.bind_macro(def, args, span)?;
            self.push_frame(
                def.body.clone(),
                FrameKind::Macro {
                    scope_depth,
                    name: def.name.text.clone(),
                    call: span,
                },
            );
            let Some(first) = self.next()? else {
                return Err(Diagnostic::error(
                    "prism::eval::macro_no_value",
                    format!("macro `{}` produces no value", def.name.text),
                )
                .at(span, "used as a value here")
                .help("a macro used in an expression must end with the value it stands for"));
            };
            let v = self.element_value(&first)?;
            if let Some(extra) = self.peek()? {
                return Err(Diagnostic::error(
                    "prism::eval::macro_many_values",
                    format!("macro `{}` produces more than one value", def.name.text),
                )
                .at(extra.span(), "this is left over")
                .help("a macro used in an expression must produce exactly one value"));
            }
            Ok(v)
        })()
        .map_err(|d| self.traced(d));
        self.unwind_to(depth, outer_scope);
        result
    }

    pub(super) fn undeclared(&self, name: &Name) -> Diagnostic {
        let mut d = Diagnostic::error(
            "prism::eval::undeclared",
            format!("`{}` is not declared", name.text),
        )
        .at(name.span, "unknown name");
        if let Some(s) = super::suggest(&name.text, self.scopes.names()) {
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

fn step_expr(d: &Directive) -> Option<&Expr> {
    match &d.kind {
        DirectiveKind::For { step, .. } => step.as_ref(),
        _ => None,
    }
}

fn step_span(e: Option<&Expr>) -> Span {
    e.map(Expr::span).unwrap_or_default()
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
            "prism::eval::array_index",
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
                "prism::eval::array_index",
                format!("index {i} is outside the array (0 to {})", n - 1),
            )
            .at(span, "indexed here")
            .help("array indices start at 0"));
        }
        flat = flat * n + i as usize;
    }
    Ok(flat)
}

fn unknown_directive(name: &Name, span: Span) -> Diagnostic {
    if UNSUPPORTED_DIRECTIVES.contains(&&*name.text) {
        return Diagnostic::error(
            "prism::unsupported::directive",
            format!(
                "`#{}` is a POV-Ray directive Prism does not support",
                name.text
            ),
        )
        .at(span, "not supported")
        .feature(format!("#{}", name.text))
        .help("see docs/porting.md for what Prism supports");
    }
    let mut d = Diagnostic::error(
        "prism::parse::unknown_directive",
        format!("unknown directive `#{}`", name.text),
    )
    .at(span, "no such directive");
    if let Some(s) = super::suggest(&name.text, DIRECTIVES.iter().copied()) {
        d = d.help(format!("did you mean `#{s}`?"));
    }
    d
}
