//! Expressions: numbers, vectors, colours and strings, with POV-Ray's promotion rules, and the
//! coercions the builders ask for ("expected a vector like <1, 2, 3>").

use glam::DVec3;

use super::value::{Value, VecN, truthy};
use super::{EResult, Evaluator};
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::*;
use crate::scene::Rgbft;
use crate::scene::colour::{grey, srgb_decode};

/// The error where a name whose declaration failed is used: never shown (the declaration's own
/// error says what went wrong), but it stops what uses the name.
pub(super) const FAILED_DECLARATION: Code = Code::EvalFailedDeclaration;

impl Evaluator<'_> {
    pub(super) fn eval(&mut self, e: &Expr) -> EResult<Value> {
        match e {
            Expr::Number(n, _) => Ok(Value::Float(*n)),
            Expr::Str(s, _) => Ok(Value::Str(s.clone())),
            Expr::Literal(l, _) => Ok(Value::Vector(VecN {
                len: l.len,
                c: l.values,
            })),
            Expr::Vector(comps, span) => {
                if comps.len() > 5 {
                    return Err(Diagnostic::error(
                        Code::EvalVectorTooLong,
                        format!("a vector has at most 5 components, found {}", comps.len()),
                    )
                    .at(*span, "this vector")
                    .help("only `matrix` takes 12 numbers; POV-Ray reads `<1 -2 3>` as `<1-2, 3>`: write commas between components"));
                }
                let mut c = [0.0; 5];
                for (slot, comp) in c.iter_mut().zip(comps) {
                    *slot = self.float(comp, "a vector component")?;
                }
                Ok(Value::Vector(VecN {
                    len: comps.len() as u8,
                    c,
                }))
            }
            Expr::Colour(parts, _) => Ok(Value::Colour(self.colour_parts(parts)?)),
            Expr::Const(c, _) => Ok(self.constant(*c)),
            Expr::Ident(name, indices, span) => {
                let Some(v) = self.scopes.get(&name.text) else {
                    return Err(self.undeclared(name));
                };
                self.indexed(name, v, indices, *span)
            }
            Expr::Value(name, v, indices, span) => {
                self.indexed(name, (**v).clone(), indices, *span)
            }
            Expr::Builtin(name, args, span) => self.builtin(name, args, *span),
            Expr::Call(name, value, args, span) => match value
                .as_deref()
                .cloned()
                .or_else(|| self.scopes.get(&name.text))
            {
                Some(Value::Function(f)) => self.call_function_value(&name.text, &f, args, *span),
                // A `spline` or `function` declaration Prism could not make, called.
                Some(Value::Unsupported(u)) => Err(self.use_of_unsupported(name, &u, *span)),
                Some(other) => Err(Diagnostic::error(
                    Code::EvalNotAMacro,
                    format!("`{}` is {}, not a macro", name.text, other.kind()),
                )
                .at(name.span, "called here")),
                None => Err(self.undeclared(name)),
            },
            Expr::Unary(op, inner, span) => {
                let v = self.eval(inner)?;
                let Some(n) = v.as_numeric() else {
                    return Err(type_error("a number or a vector", &v, *span));
                };
                let r = match op {
                    UnaryOp::Neg => n.map(|x| -x),
                    UnaryOp::Plus => n,
                    UnaryOp::Not => n.map(|x| if truthy(x) { 0.0 } else { 1.0 }),
                };
                Ok(rewrap(&v, r))
            }
            Expr::Binary(op, a, b, span) => {
                let va = self.eval(a)?;
                let vb = self.eval(b)?;
                binary(*op, &va, &vb, a.span(), b.span(), *span)
            }
            Expr::Ternary(c, a, b, _) => {
                if self.condition(c)? {
                    self.eval(a)
                } else {
                    self.eval(b)
                }
            }
            Expr::Member(base, name, span) => {
                let v = self.eval(base)?;
                member(&v, name, *span)
            }
        }
    }

    fn constant(&self, c: Constant) -> Value {
        let v3 = |x, y, z| Value::Vector(VecN::new(&[x, y, z]));
        match c {
            Constant::Pi => Value::Float(std::f64::consts::PI),
            Constant::Tau => Value::Float(std::f64::consts::TAU),
            Constant::True => Value::Float(1.0),
            Constant::False => Value::Float(0.0),
            Constant::X => v3(1.0, 0.0, 0.0),
            Constant::Y => v3(0.0, 1.0, 0.0),
            Constant::Z => v3(0.0, 0.0, 1.0),
            Constant::T => Value::Vector(VecN::new(&[0.0, 0.0, 0.0, 1.0])),
            Constant::U => Value::Vector(VecN::new(&[1.0, 0.0])),
            Constant::V => Value::Vector(VecN::new(&[0.0, 1.0])),
            Constant::Clock => Value::Float(self.options.clock),
            Constant::ClockDelta => Value::Float(0.0),
            Constant::ClockOn => Value::Float(0.0),
            Constant::FrameNumber => Value::Float(0.0),
            Constant::InitialClock => Value::Float(0.0),
            // What POV-Ray 3.7 gives a still image (tests/lang/13_povray_quirks.pov).
            Constant::FinalClock => Value::Float(0.0),
            Constant::InitialFrame => Value::Float(0.0),
            Constant::FinalFrame => Value::Float(0.0),
            Constant::ImageWidth => Value::Float(self.options.image_size.0 as f64),
            Constant::ImageHeight => Value::Float(self.options.image_size.1 as f64),
            Constant::Version => Value::Float(self.scene.settings.language_version.unwrap_or(3.7)),
            Constant::Now => {
                // 2000-01-01 00:00:00 UTC is 946684800 s after the Unix epoch.
                let unix = std::time::SystemTime::now()
                    .duration_since(std::time::UNIX_EPOCH)
                    .map_or(0.0, |d| d.as_secs_f64());
                Value::Float((unix - 946_684_800.0) / 86400.0)
            }
        }
    }

    fn colour_parts(&mut self, parts: &[ColourPart]) -> EResult<Rgbft> {
        let mut c = [0.0; 5];
        for part in parts {
            match part {
                ColourPart::Spec(kind, e, span) => {
                    let v = self.eval(e)?;
                    let n = match &v {
                        Value::Float(f) => VecN::splat(*f, 5),
                        Value::Vector(v) => *v,
                        Value::Colour(col) => VecN::new(&col.to_array()),
                        other => {
                            return Err(type_error("a vector like <1, 0.5, 0>", other, e.span()));
                        }
                    };
                    let want = 3 + kind.filter as u8 + kind.transmit as u8;
                    if !matches!(v, Value::Float(_)) && n.len < want {
                        return Err(Diagnostic::error(
                            Code::EvalColourComponents,
                            format!("this colour needs {want} components, found {}", n.len),
                        )
                        .at(*span, "too few components")
                        .help(match want {
                            3 => "rgb <r, g, b>",
                            4 if kind.filter => "rgbf <r, g, b, filter>",
                            4 => "rgbt <r, g, b, transmit>",
                            _ => "rgbft <r, g, b, filter, transmit>",
                        }));
                    }
                    let mut rgb = [n.c[0], n.c[1], n.c[2]];
                    if kind.srgb {
                        for x in &mut rgb {
                            *x = srgb_decode(*x);
                        }
                    }
                    c = [rgb[0], rgb[1], rgb[2], 0.0, 0.0];
                    match (kind.filter, kind.transmit) {
                        (true, true) => {
                            c[3] = n.c[3];
                            c[4] = n.c[4];
                        }
                        (true, false) => c[3] = n.c[3],
                        (false, true) => c[4] = n.c[3],
                        (false, false) => {}
                    }
                }
                ColourPart::Component(comp, e, _) => {
                    let f = self.float(e, "a colour component")?;
                    let i = match comp {
                        Component::Red => 0,
                        Component::Green => 1,
                        Component::Blue => 2,
                        Component::Filter => 3,
                        Component::Transmit => 4,
                    };
                    c[i] = f;
                }
                ColourPart::Base(e) => {
                    let v = self.eval(e)?;
                    c = match &v {
                        Value::Colour(col) => col.to_array(),
                        // POV-Ray: a bare float fills all five channels (`color 0.5` is
                        // half transparent); a vector fills the first ones.
                        Value::Float(f) => [*f; 5],
                        Value::Vector(n) => {
                            let mut a = [0.0; 5];
                            a[..n.len as usize].copy_from_slice(n.values());
                            a
                        }
                        other => return Err(type_error("a colour", other, e.span())),
                    };
                }
            }
        }
        Ok(Rgbft::from_array(c))
    }

    // -----------------------------------------------------------------------------------------
    // Coercions for builders
    // -----------------------------------------------------------------------------------------

    pub(super) fn float(&mut self, e: &Expr, what: &str) -> EResult<f64> {
        match self.eval(e)? {
            Value::Float(f) => Ok(f),
            other => Err(type_error("a float", &other, e.span())
                .help(format!("{what} is a number, like 0.5"))),
        }
    }

    /// A 3-vector; a float is promoted to all three components, a 2-D vector padded.
    pub(super) fn vector(&mut self, e: &Expr, what: &str) -> EResult<DVec3> {
        match self.eval(e)? {
            Value::Float(f) => Ok(DVec3::splat(f)),
            Value::Vector(v) if v.len <= 3 => Ok(v.vec3()),
            Value::Vector(v) => Err(Diagnostic::error(
                Code::EvalExpectedVector,
                format!("expected a 3-D vector, found a {}-D vector", v.len),
            )
            .at(e.span(), "too many components")
            .help(format!("{what} is a vector like <1, 2, 3>"))),
            other => Err(type_error("a vector", &other, e.span())
                .help(format!("{what} is a vector like <1, 2, 3>"))),
        }
    }

    pub(super) fn string(&mut self, e: &Expr, what: &str) -> EResult<String> {
        match self.eval(e)? {
            Value::Str(s) => Ok(s.to_string()),
            other => Err(type_error("a string", &other, e.span()).help(format!(
                "{what} is a string in double quotes, like \"file.inc\""
            ))),
        }
    }

    pub(super) fn colour(&mut self, e: &Expr) -> EResult<Rgbft> {
        colour_of(self.eval(e)?, e.span())
    }
}

/// A value where a colour is wanted: colours as they are, vectors as rgb(ft), floats as grey.
pub(super) fn colour_of(v: Value, span: crate::diag::Span) -> EResult<Rgbft> {
    match v {
        Value::Colour(c) => Ok(c),
        Value::Vector(n) => {
            let mut a = [0.0; 5];
            a[..n.len as usize].copy_from_slice(n.values());
            Ok(Rgbft::from_array(a))
        }
        Value::Float(f) => Ok(Rgbft::rgb(DVec3::splat(f))),
        other => Err(type_error("a colour", &other, span)
            .help("a colour is written `rgb <1, 0.5, 0>` or `color Red`")),
    }
}

pub(super) fn type_error(expected: &str, found: &Value, span: crate::diag::Span) -> Diagnostic {
    let code = match expected {
        "a float" => Code::EvalExpectedFloat,
        "a vector" => Code::EvalExpectedVector,
        "a colour" => Code::EvalExpectedColour,
        "a string" => Code::EvalExpectedString,
        _ => Code::EvalType,
    };
    Diagnostic::error(code, format!("expected {expected}, found {}", found.kind()))
        .at(span, format!("this is {}", found.kind()))
}

/// The result keeps the kind of its operand: a colour stays a colour.
fn rewrap(like: &Value, n: VecN) -> Value {
    match like {
        Value::Float(_) => Value::Float(n.c[0]),
        Value::Colour(_) => Value::Colour(Rgbft::from_array(n.c)),
        _ => Value::Vector(n),
    }
}

fn binary(
    op: BinaryOp,
    a: &Value,
    b: &Value,
    sa: crate::diag::Span,
    sb: crate::diag::Span,
    span: crate::diag::Span,
) -> EResult<Value> {
    // POV-Ray 3.7 compares strings (`#if (S != "")`) as C's strcmp orders them.
    if let (Value::Str(x), Value::Str(y)) = (a, b) {
        let order = super::cfmt::strcmp(x, y).cmp(&0);
        let holds = match op {
            BinaryOp::Eq => order.is_eq(),
            BinaryOp::Ne => order.is_ne(),
            BinaryOp::Lt => order.is_lt(),
            BinaryOp::Le => order.is_le(),
            BinaryOp::Gt => order.is_gt(),
            BinaryOp::Ge => order.is_ge(),
            _ => return Err(operand_error(op, a, sa)),
        };
        return Ok(Value::Float(if holds { 1.0 } else { 0.0 }));
    }
    let Some(na) = a.as_numeric() else {
        return Err(operand_error(op, a, sa));
    };
    let Some(nb) = b.as_numeric() else {
        return Err(operand_error(op, b, sb));
    };
    if op == BinaryOp::Div && nb.values().contains(&0.0) {
        return Err(
            Diagnostic::error(Code::EvalDivisionByZero, "division by zero")
                .at(sb, "this is zero")
                .help("POV-Ray answers a huge number here; Prism stops instead, so the mistake is seen"),
        );
    }
    let f = |x: f64, y: f64| -> f64 {
        let t = |c: bool| if c { 1.0 } else { 0.0 };
        match op {
            BinaryOp::Add => x + y,
            BinaryOp::Sub => x - y,
            BinaryOp::Mul => x * y,
            BinaryOp::Div => x / y,
            BinaryOp::Lt => t(x < y),
            BinaryOp::Gt => t(x > y),
            BinaryOp::Le => t(x <= y + 1e-10),
            BinaryOp::Ge => t(x >= y - 1e-10),
            BinaryOp::Eq => t((x - y).abs() <= 1e-10),
            BinaryOp::Ne => t((x - y).abs() > 1e-10),
            BinaryOp::And => t(truthy(x) && truthy(y)),
            BinaryOp::Or => t(truthy(x) || truthy(y)),
            BinaryOp::Pow => x.powf(y),
        }
    };
    let _ = span;
    Ok(match (a, b) {
        (Value::Float(x), Value::Float(y)) => Value::Float(f(*x, *y)),
        _ => {
            // Promote a float to every component of the other operand.
            let (len, colour) = match (a, b) {
                (Value::Colour(_), _) | (_, Value::Colour(_)) => (5, true),
                _ => (na.len.max(nb.len), false),
            };
            let promote = |v: &Value, n: VecN| match v {
                Value::Float(x) => VecN::splat(*x, len),
                _ => VecN { len, c: n.c },
            };
            let r = promote(a, na).zip(promote(b, nb), f);
            if colour {
                Value::Colour(Rgbft::from_array(r.c))
            } else {
                Value::Vector(r)
            }
        }
    })
}

fn operand_error(op: BinaryOp, v: &Value, span: crate::diag::Span) -> Diagnostic {
    let mut d = Diagnostic::error(
        Code::EvalOperand,
        format!("`{}` cannot be applied to {}", op.symbol(), v.kind()),
    )
    .at(span, format!("this is {}", v.kind()));
    if matches!(v, Value::Str(_)) {
        d = d.help("join strings with concat(\"a\", \"b\"); compare them with strcmp");
    }
    d
}

fn member(v: &Value, name: &Name, span: crate::diag::Span) -> EResult<Value> {
    let Some(n) = v.as_numeric() else {
        return Err(Diagnostic::error(
            Code::EvalMember,
            format!("`.{}` cannot be taken of {}", name.text, v.kind()),
        )
        .at(span, "here"));
    };
    if matches!(v, Value::Float(_)) {
        return Err(Diagnostic::error(
            Code::EvalMember,
            format!("`.{}` cannot be taken of a float", name.text),
        )
        .at(span, "a float has no components")
        .help("`.x`, `.y`, `.z` apply to vectors, `.red` ... `.transmit` to colours"));
    }
    let idx = match &*name.text {
        "x" | "u" | "red" => 0,
        "y" | "v" | "green" => 1,
        "z" | "blue" => 2,
        "t" | "filter" => 3,
        "transmit" => 4,
        "gray" | "grey" => return Ok(Value::Float(grey(n.vec3()))),
        other => {
            let known = [
                "x", "y", "z", "t", "u", "v", "red", "green", "blue", "filter", "transmit", "gray",
            ];
            let mut d =
                Diagnostic::error(Code::EvalMember, format!("unknown component `.{other}`"))
                    .at(name.span, "no such component");
            if let Some(s) = crate::diag::suggest(other, known) {
                d = d.help(format!("did you mean `.{s}`?"));
            }
            return Err(d);
        }
    };
    let len = if matches!(v, Value::Colour(_)) {
        5
    } else {
        n.len as usize
    };
    if idx >= len {
        return Err(Diagnostic::error(
            Code::EvalMember,
            format!(
                "`.{}` needs at least {} components; this has {len}",
                name.text,
                idx + 1
            ),
        )
        .at(span, "too few components"));
    }
    Ok(Value::Float(n.c[idx]))
}

impl Evaluator<'_> {
    /// The error where a declaration that used an unsupported feature is used.
    pub(super) fn use_of_unsupported(
        &self,
        name: &Name,
        u: &super::value::UnsupportedDecl,
        span: crate::diag::Span,
    ) -> Diagnostic {
        if u.is_failure() {
            return Diagnostic::error(
                FAILED_DECLARATION,
                format!("`{}` is used here, but its declaration failed", name.text),
            )
            .at(span, "used here");
        }
        let list = u
            .features
            .iter()
            .map(|f| format!("`{f}`"))
            .collect::<Vec<_>>()
            .join(", ");
        let (file, line) = {
            let f = self.sources.file(u.at.file);
            (f.name.clone(), f.line_col(u.at.start).0)
        };
        Diagnostic::error(
            Code::UnsupportedFeature,
            format!(
                "`{}` is used here, but its declaration uses {list}, which Prism does not support",
                name.text
            ),
        )
        .at(span, "used here")
        .feature(u.features[0].clone())
        .help(format!(
            "`{}` is declared at {file}:{line}; see docs/porting.md for what Prism supports",
            name.text
        ))
    }

    /// A name's value, indexed by `indices` when it is an array.
    fn indexed(
        &mut self,
        name: &Name,
        v: Value,
        indices: &[Expr],
        span: crate::diag::Span,
    ) -> EResult<Value> {
        if let Value::Unsupported(u) = &v {
            return Err(self.use_of_unsupported(name, u, span));
        }
        if indices.is_empty() {
            return Ok(v);
        }
        let Value::Array(arr) = &v else {
            return Err(Diagnostic::error(
                Code::EvalNotAnArray,
                format!("`{}` is {}, not an array", name.text, v.kind()),
            )
            .at(name.span, "indexed here"));
        };
        let idx = indices
            .iter()
            .map(|i| self.index(i))
            .collect::<EResult<Vec<_>>>()?;
        if idx.len() != arr.dims.len() {
            return Err(Diagnostic::error(
                Code::EvalArrayIndex,
                format!(
                    "`{}` has {} dimension(s), indexed with {}",
                    name.text,
                    arr.dims.len(),
                    idx.len()
                ),
            )
            .at(span, "indexed here"));
        }
        let mut flat = 0usize;
        for (&i, &n) in idx.iter().zip(&arr.dims) {
            if i < 0 || i as usize >= n {
                return Err(Diagnostic::error(
                    Code::EvalArrayIndex,
                    format!("index {i} is outside `{}` (0 to {})", name.text, n - 1),
                )
                .at(span, "indexed here")
                .help("array indices start at 0"));
            }
            flat = flat * n + i as usize;
        }
        let item = arr.items[flat].clone().ok_or_else(|| {
            Diagnostic::error(
                Code::EvalArrayUnset,
                format!("this element of `{}` was never set", name.text),
            )
            .at(span, "unset element")
        })?;
        // An element declared with an unsupported feature (`#declare A[1] = text { .. }`).
        if let Value::Unsupported(u) = &item {
            return Err(self.use_of_unsupported(name, u, span));
        }
        Ok(item)
    }
}
