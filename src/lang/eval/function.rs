//! `function { ... }`: a user-defined function read and compiled where it is declared, as
//! POV-Ray compiles it. The names in its body that are not its parameters take their values
//! there and then (a float becomes a constant of the code; a function becomes a call of it), so
//! declaring them again later changes nothing. A part of the body that reads no parameter is
//! worked out once, by the interpreter, and kept as a constant.
//!
//! The body is one of: a float expression; `internal(N)`; `pattern { ... }`, a float function
//! of x, y, z; `pigment { ... }`, a colour function of x, y, z; `transform { ... }`, a vector
//! function of a point.

use std::rc::Rc;
use std::sync::Arc;

use glam::DVec3;

use super::value::{Value, VecN};
use super::{EResult, Evaluator};
use crate::diag::{Code, Diagnostic, Span};
use crate::geometry::transform::Transform;
use crate::lang::ast::{Arg, BinaryOp, Constant, Element, Expr, Name, UnaryOp};
use crate::scene::function::{Assembler, Channel, Function, Internal, Math1, Math2, Op, PatternFn};
use crate::scene::texture::{Pigment, PigmentKind};

/// What a `function { }` declaration makes.
#[derive(Debug)]
pub enum FunctionValue {
    /// A float function (expressions, `internal`, `pattern`).
    Float(Arc<Function>),
    /// `function { pigment { ... } }`: the colour at x, y, z.
    Pigment(Arc<Pigment>),
    /// `function { transform { ... } }`: the point x, y, z transformed.
    Transform(Transform),
}

impl FunctionValue {
    /// How many arguments a call passes.
    pub fn params(&self) -> usize {
        match self {
            FunctionValue::Float(f) => f.params,
            FunctionValue::Pigment(_) | FunctionValue::Transform(_) => 3,
        }
    }

    /// The value of a call at parse time.
    pub fn call(&self, args: &[f64]) -> Value {
        let p = DVec3::new(args[0], args[1], args[2]);
        match self {
            FunctionValue::Float(f) => Value::Float(f.eval(args)),
            // Single precision, as POV-Ray keeps colours.
            FunctionValue::Pigment(pg) => {
                let c = pg.eval(p).to_array().map(|v| v as f32 as f64);
                Value::Colour(crate::scene::Rgbft::from_array(c))
            }
            FunctionValue::Transform(t) => Value::Vector(VecN::from3(t.point(p))),
        }
    }
}

const HELP: &str = "a function's body is a float expression of its parameters, internal(N), \
                    or a pattern, pigment or transform block";

/// The names a body reads as its parameters and locals, innermost last.
struct Slots {
    names: Vec<(Rc<str>, u16)>,
}

impl Slots {
    fn find(&self, name: &str) -> Option<u16> {
        self.names
            .iter()
            .rev()
            .find(|(n, _)| &**n == name)
            .map(|&(_, s)| s)
    }

    /// The slot `x`, `y`, `z`, `u` or `v` stands for: `x` and `u` are one, as are `y` and `v`.
    fn coordinate(&self, c: Constant) -> Option<u16> {
        let (a, b) = match c {
            Constant::X | Constant::U => ("x", "u"),
            Constant::Y | Constant::V => ("y", "v"),
            Constant::Z => ("z", "z"),
            _ => return None,
        };
        self.find(a).or_else(|| self.find(b))
    }
}

impl Evaluator<'_> {
    /// `function [(params)] { body }` after `function`.
    pub(super) fn function_value(&mut self, span: Span) -> EResult<Value> {
        let mut params = Vec::new();
        if self.next_is_op("(") {
            self.raw_advance();
            if !self.next_token_is(")")? {
                loop {
                    let name = self.directive_name("function (")?;
                    if params.iter().any(|p: &Name| p.text == name.text) {
                        return Err(Diagnostic::error(
                            Code::EvalFunctionArguments,
                            format!("the parameter `{}` is named twice", name.text),
                        )
                        .at(name.span, "named again here")
                        .help("give each parameter its own name"));
                    }
                    params.push(name);
                    if self.next_token_is(",")? {
                        self.raw_advance();
                    } else {
                        break;
                    }
                }
            }
            self.expect_op(")", "to close the function's parameters")?;
        }
        let open = self.expect_op("{", "to start the function's body")?;
        let key = span.to(open);
        self.open_level("}", key, open);
        let f = self.in_level(key, |ev| ev.function_body(&params, span))?;
        Ok(Value::Function(Rc::new(f)))
    }

    /// `function { ... }` read as a block (a pattern's `function { }`, a height field's).
    pub(super) fn function_block(&mut self, b: &crate::lang::ast::Block) -> EResult<Arc<Function>> {
        match self.in_block(b, |ev| ev.function_body(&[], b.keyword.span))? {
            FunctionValue::Float(f) => Ok(f),
            _ => Err(Diagnostic::error(
                Code::EvalFunction,
                "a float function is needed here, not a pigment or transform function",
            )
            .at(b.span, "this function")
            .help("write a float expression of x, y and z, or pattern { ... }")),
        }
    }

    /// What a function's braces hold.
    fn function_body(&mut self, params: &[Name], span: Span) -> EResult<FunctionValue> {
        // `internal(N)`: one of POV-Ray's own functions.
        if self.raw_peek().is_some_and(|t| t.is_reserved("internal")) {
            let at = self.raw_next().map_or(span, |t| t.span);
            self.expect_op("(", "after `internal`")?;
            let e = self.parse_full_expr(1)?;
            let end = self.expect_op(")", "to close `internal(`")?;
            let n = self.float(&e, "the internal function's number")?;
            let Some(i) = Internal::new(n, self.default_generator()) else {
                return Err(Diagnostic::error(
                    Code::UnsupportedFunction,
                    format!("POV-Ray's internal function {n} is not supported by Prism"),
                )
                .at(at.to(end), "this internal function")
                .feature("internal functions")
                .help("functions.inc names the internal functions by number"));
            };
            let mut a = Assembler::new(3 + i.extra_params());
            for s in 0..3 + i.extra_params() {
                a.push(Op::Load(s as u16));
            }
            a.push(Op::Internal(i));
            return Ok(FunctionValue::Float(Arc::new(
                a.finish(3 + i.extra_params()),
            )));
        }
        // A block: pattern, pigment, transform, spline.
        if self
            .raw_peek()
            .is_some_and(|t| matches!(t.tok, crate::lang::lexer::Tok::Reserved(_)))
            && self.raw_peek2().is_some_and(|t| t.is_op("{"))
        {
            let Some(Element::Block(b)) = self.next()? else {
                unreachable!("a keyword and `{{` are a block");
            };
            return self.special_function(&b);
        }
        let names: Vec<Rc<str>> = if params.is_empty() {
            ["x", "y", "z"].iter().map(|&n| Rc::from(n)).collect()
        } else {
            params.iter().map(|p| p.text.clone()).collect()
        };
        let outer = std::mem::replace(&mut self.function_params, names.clone());
        let e = self.parse_full_expr(1);
        self.function_params = outer;
        let e = e?;
        let mut slots = Slots {
            names: names
                .iter()
                .enumerate()
                .map(|(i, n)| (n.clone(), i as u16))
                .collect(),
        };
        let mut a = Assembler::new(names.len());
        self.compile(&e, &mut a, &mut slots)?;
        Ok(FunctionValue::Float(Arc::new(a.finish(names.len()))))
    }

    /// `pattern { }`, `pigment { }`, `transform { }` as a function's body.
    fn special_function(&mut self, b: &Rc<crate::lang::ast::Block>) -> EResult<FunctionValue> {
        match b.keyword.name {
            "pattern" => {
                // A pattern block reads as a pigment's does; its colours play no part.
                let pigment = self.pigment_block(b)?;
                let PigmentKind::Pattern { pattern, .. } = pigment.kind else {
                    return Err(Diagnostic::error(
                        Code::EvalFunction,
                        "a pattern function needs a pattern",
                    )
                    .at(b.span, "no pattern in this block")
                    .help("write function { pattern { granite scale 2 } }"));
                };
                let p = PatternFn {
                    warps: pigment.warps,
                    pattern: *pattern,
                };
                let mut a = Assembler::new(3);
                for s in 0..3 {
                    a.push(Op::Load(s));
                }
                a.push(Op::Pattern(Arc::new(p)));
                Ok(FunctionValue::Float(Arc::new(a.finish(3))))
            }
            "pigment" => Ok(FunctionValue::Pigment(Arc::new(self.pigment_block(b)?))),
            "transform" => Ok(FunctionValue::Transform(self.transform_block(b)?)),
            "spline" => {
                self.in_block(b, |ev| {
                    while ev.next()?.is_some() {}
                    Ok(())
                })?;
                Err(Diagnostic::error(
                    Code::UnsupportedFunction,
                    "spline functions are not supported by this build of Prism",
                )
                .at(b.keyword.span, "not supported yet")
                .feature("spline")
                .help(HELP))
            }
            _ => Err(Diagnostic::error(
                Code::EvalFunction,
                format!("a function's body cannot be a `{}` block", b.keyword.name),
            )
            .at(b.keyword.span, "not a function's body")
            .help(HELP)),
        }
    }

    // -----------------------------------------------------------------------------------------
    // Compiling expressions
    // -----------------------------------------------------------------------------------------

    /// Appends code that pushes the value of `e`.
    fn compile(&mut self, e: &Expr, a: &mut Assembler, slots: &mut Slots) -> EResult<()> {
        if !reads_slots(e, slots) {
            let v = self.float(e, "a function's constant")?;
            a.push(Op::Const(v));
            return Ok(());
        }
        match e {
            Expr::Const(c, span) => match slots.coordinate(*c) {
                Some(s) => a.push(Op::Load(s)),
                None => {
                    // POV-Ray reads a coordinate its function does not take as 0.
                    let name = format!("{c:?}").to_lowercase();
                    self.warn(
                        Diagnostic::warning(
                            Code::EvalFunction,
                            format!("`{name}` is not a parameter of this function: it reads as 0"),
                        )
                        .at(*span, "not among its parameters")
                        .help("name it in the parameter list: function(x, y, z, k) { ... }"),
                    );
                    a.push(Op::Const(0.0));
                }
            },
            Expr::Ident(name, indices, span) => {
                if !indices.is_empty() {
                    return Err(Diagnostic::error(
                        Code::EvalFunction,
                        "a function's parameter has no elements",
                    )
                    .at(*span, "indexed here")
                    .help("a parameter is a float: write it without brackets"));
                }
                match slots.find(&name.text) {
                    Some(s) => a.push(Op::Load(s)),
                    None => return Err(self.undeclared(name)),
                }
            }
            Expr::Unary(op, inner, _) => {
                self.compile(inner, a, slots)?;
                match op {
                    UnaryOp::Plus => {}
                    UnaryOp::Neg => a.push(Op::Unary(Math1::Neg)),
                    UnaryOp::Not => a.push(Op::Unary(Math1::Not)),
                }
            }
            Expr::Binary(op, l, r, _) => {
                self.compile(l, a, slots)?;
                self.compile(r, a, slots)?;
                a.push(Op::Binary(binary(*op)));
            }
            Expr::Ternary(c, t, f, _) => {
                self.compile(c, a, slots)?;
                let to_else = a.here();
                a.push(Op::JumpIfZero(0));
                let depth = a.depth();
                self.compile(t, a, slots)?;
                let to_end = a.here();
                a.push(Op::Jump(0));
                a.land(to_else);
                a.set_depth(depth);
                self.compile(f, a, slots)?;
                a.land(to_end);
            }
            Expr::Builtin(name, args, span) => self.compile_builtin(name, args, *span, a, slots)?,
            Expr::Call(name, value, args, span) => {
                let f = self.called_function(name, value.as_deref())?;
                let FunctionValue::Float(f) = &*f else {
                    return Err(Diagnostic::error(
                        Code::EvalFunction,
                        format!(
                            "`{}` gives a colour or a vector: take one of its components",
                            name.text
                        ),
                    )
                    .at(*span, "this call")
                    .help(format!("write {}(x, y, z).red or .gray", name.text)));
                };
                self.compile_args(args, f.params, &name.text, *span, a, slots)?;
                a.push(Op::Call(f.clone()));
            }
            Expr::Member(base, member, span) => {
                let Expr::Call(name, value, args, call_span) = &**base else {
                    return Err(Diagnostic::error(
                        Code::EvalFunction,
                        format!("`.{}` of this cannot be taken in a function", member.text),
                    )
                    .at(*span, "here")
                    .help("in a function, components are taken of pigment functions' calls"));
                };
                let f = self.called_function(name, value.as_deref())?;
                let ch = Channel::from_member(&member.text).ok_or_else(|| {
                    Diagnostic::error(
                        Code::EvalMember,
                        format!("unknown component `.{}`", member.text),
                    )
                    .at(member.span, "no such component")
                    .help("a pigment function's call gives .red, .green, .blue, .filter, .transmit or .gray")
                })?;
                match &*f {
                    FunctionValue::Pigment(p) => {
                        self.compile_args(args, 3, &name.text, *call_span, a, slots)?;
                        a.push(Op::Pigment(p.clone(), ch));
                    }
                    _ => {
                        return Err(Diagnostic::error(
                            Code::EvalFunction,
                            format!(
                                "`.{}` of `{}` cannot be taken in a function",
                                member.text, name.text
                            ),
                        )
                        .at(*span, "here")
                        .help("components are taken of pigment functions' calls"));
                    }
                }
            }
            other => {
                return Err(Diagnostic::error(
                    Code::EvalFunction,
                    "a function's body is made of floats",
                )
                .at(other.span(), "not a float of the function's parameters")
                .help(HELP));
            }
        }
        Ok(())
    }

    /// The function a call in a body names.
    fn called_function(
        &mut self,
        name: &Name,
        value: Option<&Value>,
    ) -> EResult<Rc<FunctionValue>> {
        match value.cloned().or_else(|| self.scopes.get(&name.text)) {
            Some(Value::Function(f)) => Ok(f),
            Some(Value::Unsupported(u)) => Err(self.use_of_unsupported(name, &u, name.span)),
            Some(other) => Err(Diagnostic::error(
                Code::EvalNotAMacro,
                format!("`{}` is {}, not a function", name.text, other.kind()),
            )
            .at(name.span, "called here")
            .help("declare it with #declare Name = function { ... }")),
            None => Err(self.undeclared(name)),
        }
    }

    fn compile_args(
        &mut self,
        args: &[Arg],
        want: usize,
        name: &str,
        span: Span,
        a: &mut Assembler,
        slots: &mut Slots,
    ) -> EResult<()> {
        if args.len() != want {
            return Err(wrong_arguments(name, want, args.len(), span));
        }
        for Arg::Expr(e) in args {
            self.compile(e, a, slots)?;
        }
        Ok(())
    }

    fn compile_builtin(
        &mut self,
        name: &str,
        args: &[Arg],
        span: Span,
        a: &mut Assembler,
        slots: &mut Slots,
    ) -> EResult<()> {
        let exprs: Vec<&Expr> = args.iter().map(|Arg::Expr(e)| e).collect();
        let (min, max) = super::builtin::arity(name);
        if exprs.len() < min || exprs.len() > max {
            return Err(Diagnostic::error(
                Code::EvalFunctionArguments,
                format!("`{name}` takes {}, found {}", count(min, max), exprs.len()),
            )
            .at(span, "this call")
            .help("pass one value for each of the function's parameters"));
        }
        if let Some(m) = Math1::from_name(name) {
            if name == "atan" && exprs.len() == 2 {
                self.compile(exprs[0], a, slots)?;
                self.compile(exprs[1], a, slots)?;
                a.push(Op::Binary(Math2::Atan2));
                return Ok(());
            }
            self.compile(exprs[0], a, slots)?;
            a.push(Op::Unary(m));
            return Ok(());
        }
        let two = match name {
            "atan2" => Some(Math2::Atan2),
            "mod" => Some(Math2::Mod),
            "pow" => Some(Math2::Pow),
            "min" => Some(Math2::Min),
            "max" => Some(Math2::Max),
            _ => None,
        };
        if let Some(m) = two {
            // min and max take any number: folded pairwise.
            self.compile(exprs[0], a, slots)?;
            for e in &exprs[1..] {
                self.compile(e, a, slots)?;
                a.push(Op::Binary(m));
            }
            return Ok(());
        }
        match name {
            "select" => {
                // select(c, a, b): c < 0 ? a : b; select(c, a, b, d): c < 0 ? a : c = 0 ? b : d.
                let t = a.local();
                self.compile(exprs[0], a, slots)?;
                a.push(Op::Store(t));
                a.push(Op::Load(t));
                let to_else = a.here();
                a.push(Op::JumpIfNegative(0));
                let depth = a.depth();
                let (neg, rest) = (exprs[1], &exprs[2..]);
                // Not negative: zero or positive.
                let mut ends = Vec::new();
                if rest.len() == 2 {
                    a.push(Op::Load(t));
                    let to_pos = a.here();
                    a.push(Op::JumpIfZero(0));
                    self.compile(rest[1], a, slots)?;
                    ends.push(a.here());
                    a.push(Op::Jump(0));
                    a.land(to_pos);
                    a.set_depth(depth);
                    self.compile(rest[0], a, slots)?;
                } else {
                    self.compile(rest[0], a, slots)?;
                }
                ends.push(a.here());
                a.push(Op::Jump(0));
                a.land(to_else);
                a.set_depth(depth);
                self.compile(neg, a, slots)?;
                for end in ends {
                    a.land(end);
                }
                Ok(())
            }
            "sum" | "prod" => {
                // sum(i, from, to, body): the counter steps by one while it is at most `to`.
                let Expr::Ident(counter, ix, _) = exprs[0] else {
                    return Err(Diagnostic::error(
                        Code::EvalFunction,
                        format!("`{name}`'s first argument is the name of its counter"),
                    )
                    .at(exprs[0].span(), "not a name")
                    .help(format!("write {name}(i, 1, 10, i * x)")));
                };
                if !ix.is_empty() {
                    return Err(Diagnostic::error(
                        Code::EvalFunction,
                        format!("`{name}`'s counter is a plain name"),
                    )
                    .at(exprs[0].span(), "indexed")
                    .help(format!("write {name}(i, 1, 10, i * x)")));
                }
                let (i, end, acc) = (a.local(), a.local(), a.local());
                self.compile(exprs[1], a, slots)?;
                a.push(Op::Store(i));
                self.compile(exprs[2], a, slots)?;
                a.push(Op::Store(end));
                let neutral = if name == "sum" { 0.0 } else { 1.0 };
                a.push(Op::Const(neutral));
                a.push(Op::Store(acc));
                let head = a.label();
                a.push(Op::Load(i));
                a.push(Op::Load(end));
                a.push(Op::Binary(Math2::Le));
                let to_done = a.here();
                a.push(Op::JumpIfZero(0));
                slots.names.push((counter.text.clone(), i));
                let body = self.compile(exprs[3], a, slots);
                slots.names.pop();
                body?;
                a.push(Op::Load(acc));
                a.push(Op::Binary(if name == "sum" {
                    Math2::Add
                } else {
                    Math2::Mul
                }));
                a.push(Op::Store(acc));
                a.push(Op::Load(i));
                a.push(Op::Const(1.0));
                a.push(Op::Binary(Math2::Add));
                a.push(Op::Store(i));
                a.push(Op::Jump(head));
                a.land(to_done);
                a.push(Op::Load(acc));
                Ok(())
            }
            _ => Err(Diagnostic::error(
                Code::EvalFunction,
                format!("`{name}` cannot be used in a function"),
            )
            .at(span, "not available in functions")
            .help(
                "functions take POV-Ray's float maths: abs, sin, pow, min, select, sum, ... \
                 (see docs/language.md)",
            )),
        }
    }

    /// A declared function called at parse time with evaluated arguments.
    pub(super) fn call_function_value(
        &mut self,
        name: &str,
        f: &FunctionValue,
        args: &[Arg],
        span: Span,
    ) -> EResult<Value> {
        let want = f.params();
        if args.len() != want {
            return Err(wrong_arguments(name, want, args.len(), span));
        }
        let mut values = vec![0.0; want.max(3)];
        for (slot, Arg::Expr(e)) in values.iter_mut().zip(args) {
            *slot = self.float(e, "a function argument")?;
        }
        Ok(f.call(&values))
    }
}

/// Whether `e` reads a parameter or a local (so that it cannot be worked out now).
fn reads_slots(e: &Expr, slots: &Slots) -> bool {
    match e {
        Expr::Const(c, _) => matches!(
            c,
            Constant::X | Constant::Y | Constant::Z | Constant::U | Constant::V
        ),
        Expr::Ident(name, indices, _) => {
            slots.find(&name.text).is_some() || indices.iter().any(|i| reads_slots(i, slots))
        }
        Expr::Value(_, _, indices, _) => indices.iter().any(|i| reads_slots(i, slots)),
        // sum and prod name their counter; a call of a function may be worked out now only if
        // all its arguments can.
        Expr::Builtin(name, args, _) => {
            matches!(*name, "sum" | "prod") || args.iter().any(|Arg::Expr(x)| reads_slots(x, slots))
        }
        Expr::Call(_, _, args, _) => args.iter().any(|Arg::Expr(x)| reads_slots(x, slots)),
        Expr::Unary(_, x, _) => reads_slots(x, slots),
        Expr::Binary(_, l, r, _) => reads_slots(l, slots) || reads_slots(r, slots),
        Expr::Ternary(c, t, f, _) => {
            reads_slots(c, slots) || reads_slots(t, slots) || reads_slots(f, slots)
        }
        Expr::Member(b, _, _) => reads_slots(b, slots),
        Expr::Vector(v, _) => v.iter().any(|x| reads_slots(x, slots)),
        Expr::Number(..) | Expr::Str(..) | Expr::Literal(..) | Expr::Colour(..) => false,
    }
}

fn binary(op: BinaryOp) -> Math2 {
    match op {
        BinaryOp::Add => Math2::Add,
        BinaryOp::Sub => Math2::Sub,
        BinaryOp::Mul => Math2::Mul,
        BinaryOp::Div => Math2::Div,
        BinaryOp::Pow => Math2::Pow,
        BinaryOp::Lt => Math2::Lt,
        BinaryOp::Le => Math2::Le,
        BinaryOp::Gt => Math2::Gt,
        BinaryOp::Ge => Math2::Ge,
        BinaryOp::Eq => Math2::Eq,
        BinaryOp::Ne => Math2::Ne,
        BinaryOp::And => Math2::And,
        BinaryOp::Or => Math2::Or,
    }
}

fn count(min: usize, max: usize) -> String {
    match (min, max) {
        (1, 1) => "1 argument".into(),
        (a, b) if a == b => format!("{a} arguments"),
        (a, usize::MAX) => format!("at least {a} arguments"),
        (a, b) => format!("{a} to {b} arguments"),
    }
}

/// A call with other than as many arguments as its function takes.
fn wrong_arguments(name: &str, want: usize, found: usize, span: Span) -> Diagnostic {
    Diagnostic::error(
        Code::EvalFunctionArguments,
        format!("function `{name}` takes {want} argument(s), found {found}"),
    )
    .at(span, "this call")
    .help("pass one value for each of the function's parameters")
}
