//! Built-in functions: maths, vectors, strings, arrays. Each checks its argument count and types
//! and reports at the argument that is wrong.

use glam::DVec3;

use super::cfmt;
use super::random::RandomStream;
use super::value::{Value, VecN};
use super::{EResult, Evaluator};
use crate::diag::Span;
use crate::diag::{Code, Diagnostic};
use crate::geometry::transform::Transform;
use crate::lang::ast::{Arg, Expr};
use crate::scene::pattern::noise::Octaves;

/// POV-Ray's built-in functions, sorted: a reserved word that, followed by `(`, is a call. Each
/// with the fewest and the most arguments it takes, for "takes 2 arguments" reports (an
/// unsupported one takes any number: its call is reported as unsupported).
pub(super) const BUILTINS: &[(&str, usize, usize)] = &[
    ("abs", 1, 1),
    ("acos", 1, 1),
    ("acosh", 1, 1),
    ("asc", 1, 1),
    ("asin", 1, 1),
    ("asinh", 1, 1),
    ("atan", 1, 2),
    ("atan2", 2, 2),
    ("atanh", 1, 1),
    ("bitwise_and", 2, MANY),
    ("bitwise_or", 2, MANY),
    ("bitwise_xor", 2, MANY),
    ("ceil", 1, 1),
    ("chr", 1, 1),
    ("concat", 1, MANY),
    ("cos", 1, 1),
    ("cosh", 1, 1),
    ("datetime", 1, 2),
    ("defined", 1, 1),
    ("degrees", 1, 1),
    ("dimension_size", 2, 2),
    ("dimensions", 1, 1),
    ("div", 2, 2),
    ("exp", 1, 1),
    ("file_exists", 1, 1),
    ("floor", 1, 1),
    ("inside", 2, 2),
    ("int", 1, 1),
    ("ln", 1, 1),
    ("log", 1, 1),
    ("max", 1, MANY),
    ("max_extent", 1, 1),
    ("min", 1, MANY),
    ("min_extent", 1, 1),
    ("mod", 2, 2),
    ("pow", 2, 2),
    ("prod", 4, 4),
    ("radians", 1, 1),
    ("rand", 1, 1),
    ("seed", 1, 1),
    ("select", 3, 4),
    ("sin", 1, 1),
    ("sinh", 1, 1),
    ("sqrt", 1, 1),
    ("str", 3, 3),
    ("strcmp", 2, 2),
    ("strlen", 1, 1),
    ("strlwr", 1, 1),
    ("strupr", 1, 1),
    ("substr", 3, 3),
    ("sum", 4, 4),
    ("tan", 1, 1),
    ("tanh", 1, 1),
    ("trace", 3, 4),
    ("val", 1, 1),
    ("vaxis_rotate", 3, 3),
    ("vcross", 2, 2),
    ("vdot", 2, 2),
    ("vlength", 1, 1),
    ("vnormalize", 1, 1),
    ("vrotate", 2, 2),
    ("vstr", 5, 5),
    ("vturbulence", 4, 4),
];

/// As many arguments as a call has.
const MANY: usize = usize::MAX;

/// Whether a reserved word names a built-in function.
pub(super) fn is_builtin(word: &str) -> bool {
    BUILTINS.binary_search_by(|(n, ..)| n.cmp(&word)).is_ok()
}

/// The fewest and the most arguments a built-in function takes.
pub(super) fn arity(name: &str) -> (usize, usize) {
    match BUILTINS.binary_search_by(|(n, ..)| n.cmp(&name)) {
        Ok(i) => (BUILTINS[i].1, BUILTINS[i].2),
        Err(_) => (0, MANY),
    }
}

impl Evaluator<'_> {
    pub(super) fn builtin(
        &mut self,
        name: &'static str,
        args: &[Arg],
        span: Span,
    ) -> EResult<Value> {
        let (lo, hi) = arity(name);
        if args.len() < lo || args.len() > hi {
            let want = if lo == hi {
                format!("{lo}")
            } else if hi == usize::MAX {
                format!("at least {lo}")
            } else {
                format!("{lo} or {hi}")
            };
            return Err(Diagnostic::error(
                Code::EvalFunctionArguments,
                format!("`{name}` takes {want} argument(s), found {}", args.len()),
            )
            .at(span, "this call"));
        }
        // Functions whose argument is a name, not a value.
        match name {
            "defined" => {
                if let Arg::Expr(Expr::Value(..)) = &args[0] {
                    return Ok(Value::Float(1.0));
                }
                let Arg::Expr(Expr::Ident(n, indices, _)) = &args[0] else {
                    return Err(Diagnostic::error(
                        Code::EvalFunctionArguments,
                        "`defined` takes a name",
                    )
                    .at(args[0].span(), "not a name"));
                };
                if !indices.is_empty() {
                    return Ok(Value::Float(bool_f(self.scopes.is_defined(&n.text))));
                }
                return Ok(Value::Float(bool_f(self.scopes.is_defined(&n.text))));
            }
            "sum" | "prod" => {
                let Arg::Expr(Expr::Ident(var, idx, _)) = &args[0] else {
                    return Err(Diagnostic::error(
                        Code::EvalFunctionArguments,
                        format!("`{name}` takes a name first: {name}(I, start, end, expression)"),
                    )
                    .at(args[0].span(), "not a name"));
                };
                if !idx.is_empty() {
                    return Err(Diagnostic::error(
                        Code::EvalFunctionArguments,
                        format!("`{name}`'s counter is a plain name"),
                    )
                    .at(args[0].span(), "indexed"));
                }
                let (from, to) = (self.farg(args, 1)?, self.farg(args, 2)?);
                let Arg::Expr(body) = &args[3];
                let scope_depth = self.scopes.depth();
                self.scopes.push();
                let mut acc = if name == "sum" { 0.0 } else { 1.0 };
                let mut i = from;
                let mut result = Ok(());
                while i <= to + 1e-10 {
                    if let Err(d) = self.count_loop_step(span) {
                        result = Err(d);
                        break;
                    }
                    self.scopes.local(&var.text, Value::Float(i));
                    match self.float(body, "the expression") {
                        Ok(x) => acc = if name == "sum" { acc + x } else { acc * x },
                        Err(d) => {
                            result = Err(d);
                            break;
                        }
                    }
                    i += 1.0;
                }
                self.scopes.truncate(scope_depth);
                result?;
                return Ok(Value::Float(acc));
            }
            "seed" => {
                let s = self.farg(args, 0)?;
                return Ok(Value::Seed(std::rc::Rc::new(RandomStream::new(s))));
            }
            "rand" => {
                return match self.arg_value(&args[0])? {
                    Value::Seed(stream) => Ok(Value::Float(stream.next_unit())),
                    other => Err(Diagnostic::error(
                        Code::EvalExpectedSeed,
                        format!("`rand` takes a random stream, found {}", other.kind()),
                    )
                    .at(args[0].span(), "not a stream from `seed`")
                    .help("make a stream once with `#declare R = seed(42);`, then call `rand(R)`")),
                };
            }
            _ => {}
        }
        let f1 = |ev: &mut Self| ev.farg(args, 0);
        let v = match name {
            "abs" => Value::Float(f1(self)?.abs()),
            "sqrt" => {
                let x = f1(self)?;
                if x < 0.0 {
                    return Err(domain(name, x, &args[0], "a number ≥ 0"));
                }
                Value::Float(x.sqrt())
            }
            "exp" => Value::Float(f1(self)?.exp()),
            "ln" | "log" => {
                let x = f1(self)?;
                if x <= 0.0 {
                    return Err(domain(name, x, &args[0], "a number > 0"));
                }
                Value::Float(if name == "ln" { x.ln() } else { x.log10() })
            }
            "sin" => Value::Float(f1(self)?.sin()),
            "cos" => Value::Float(f1(self)?.cos()),
            "tan" => Value::Float(f1(self)?.tan()),
            "asin" | "acos" => {
                let x = f1(self)?;
                if !(-1.0..=1.0).contains(&x) {
                    return Err(domain(name, x, &args[0], "a number from -1 to 1"));
                }
                Value::Float(if name == "asin" { x.asin() } else { x.acos() })
            }
            "atan" if args.len() == 2 => {
                Value::Float(self.farg(args, 0)?.atan2(self.farg(args, 1)?))
            }
            "atan" => Value::Float(f1(self)?.atan()),
            "atan2" => Value::Float(self.farg(args, 0)?.atan2(self.farg(args, 1)?)),
            "sinh" => Value::Float(f1(self)?.sinh()),
            "cosh" => Value::Float(f1(self)?.cosh()),
            "tanh" => Value::Float(f1(self)?.tanh()),
            "asinh" => Value::Float(f1(self)?.asinh()),
            "acosh" => Value::Float(f1(self)?.acosh()),
            "atanh" => Value::Float(f1(self)?.atanh()),
            "radians" => Value::Float(f1(self)?.to_radians()),
            "degrees" => Value::Float(f1(self)?.to_degrees()),
            "floor" => Value::Float(f1(self)?.floor()),
            "ceil" => Value::Float(f1(self)?.ceil()),
            "int" => Value::Float(c_int(f1(self)?)),
            "pow" => {
                let (a, b) = (self.farg(args, 0)?, self.farg(args, 1)?);
                Value::Float(a.powf(b))
            }
            "mod" | "div" => {
                let (a, b) = (self.farg(args, 0)?, self.farg(args, 1)?);
                if b == 0.0 {
                    return Err(Diagnostic::error(
                        Code::EvalDivisionByZero,
                        format!("`{name}` by zero"),
                    )
                    .at(args[1].span(), "this is zero")
                    .help("POV-Ray answers a huge number here; Prism stops instead, so the mistake is seen"));
                }
                Value::Float(if name == "mod" {
                    a % b
                } else {
                    (a / b).trunc()
                })
            }
            "min" | "max" => {
                let mut acc = self.farg(args, 0)?;
                for i in 1..args.len() {
                    let x = self.farg(args, i)?;
                    acc = if name == "min" {
                        acc.min(x)
                    } else {
                        acc.max(x)
                    };
                }
                Value::Float(acc)
            }
            "select" => {
                let a = self.farg(args, 0)?;
                let pick = if args.len() == 3 {
                    if a < 0.0 { 1 } else { 2 }
                } else if a < 0.0 {
                    1
                } else if a == 0.0 {
                    2
                } else {
                    3
                };
                self.arg_value(&args[pick])?
            }
            "bitwise_and" | "bitwise_or" | "bitwise_xor" => {
                let mut acc = self.farg(args, 0)? as i64;
                for i in 1..args.len() {
                    let x = self.farg(args, i)? as i64;
                    acc = match name {
                        "bitwise_and" => acc & x,
                        "bitwise_or" => acc | x,
                        _ => acc ^ x,
                    };
                }
                Value::Float(acc as f64)
            }
            "vlength" => Value::Float(self.varg(args, 0)?.length()),
            "vnormalize" => {
                let v = self.varg(args, 0)?;
                if v.length_squared() == 0.0 {
                    return Err(Diagnostic::error(
                        Code::EvalDomain,
                        "`vnormalize` of a zero-length vector",
                    )
                    .at(args[0].span(), "this vector is <0, 0, 0>"));
                }
                vec3(v.normalize())
            }
            "vdot" => Value::Float(self.varg(args, 0)?.dot(self.varg(args, 1)?)),
            "vcross" => vec3(self.varg(args, 0)?.cross(self.varg(args, 1)?)),
            "vturbulence" => {
                // vturbulence(Lambda, Omega, Octaves, Point): the vector turbulence warps use.
                let lambda = self.farg(args, 0)?;
                let omega = self.farg(args, 1)?;
                let octaves = self.farg(args, 2)?;
                let p = self.varg(args, 3)?;
                vec3(Octaves::new(octaves, omega, lambda).vector(p))
            }
            "vrotate" => {
                let v = self.varg(args, 0)?;
                let r = self.varg(args, 1)?;
                vec3(Transform::rotate(r).vector(v))
            }
            "vaxis_rotate" => {
                let v = self.varg(args, 0)?;
                let axis = self.varg(args, 1)?;
                let deg = self.farg(args, 2)?;
                if axis.length_squared() == 0.0 {
                    return Err(Diagnostic::error(
                        Code::EvalDomain,
                        "`vaxis_rotate` about a zero-length axis",
                    )
                    .at(args[1].span(), "this axis is <0, 0, 0>"));
                }
                vec3(Transform::axis_rotate(axis.normalize(), deg).vector(v))
            }
            "strlen" => Value::Float(self.sarg(args, 0)?.chars().count() as f64),
            "strupr" => Value::Str(self.sarg(args, 0)?.to_uppercase().into()),
            "strlwr" => Value::Str(self.sarg(args, 0)?.to_lowercase().into()),
            "chr" => {
                let n = self.farg(args, 0)?;
                let c = char::from_u32(n as u32).unwrap_or('\u{FFFD}');
                Value::Str(c.to_string().into())
            }
            "asc" => Value::Float(
                self.sarg(args, 0)?
                    .chars()
                    .next()
                    .map_or(0.0, |c| c as u32 as f64),
            ),
            "val" => {
                let s = self.sarg(args, 0)?;
                Value::Float(cfmt::atof(&s))
            }
            "strcmp" => {
                let (a, b) = (self.sarg(args, 0)?, self.sarg(args, 1)?);
                Value::Float(f64::from(cfmt::strcmp(&a, &b)))
            }
            "concat" => {
                let mut s = String::new();
                for i in 0..args.len() {
                    s.push_str(&self.sarg(args, i)?);
                    if s.len() > MAX_STRING {
                        return Err(long_string(span));
                    }
                }
                Value::Str(s.into())
            }
            "substr" => {
                let s = self.sarg(args, 0)?;
                let start = self.farg(args, 1)? as i64;
                let len = self.farg(args, 2)? as i64;
                let n = s.chars().count() as i64;
                if start < 1 || len < 0 || start + len - 1 > n {
                    return Err(Diagnostic::error(
                        Code::EvalDomain,
                        format!(
                            "`substr` from {start} for {len} is outside a string of {n} characters"
                        ),
                    )
                    .at(span, "this call")
                    .help("positions start at 1"));
                }
                Value::Str(
                    s.chars()
                        .skip(start as usize - 1)
                        .take(len as usize)
                        .collect::<String>()
                        .into(),
                )
            }
            "str" => {
                let x = self.farg(args, 0)?;
                let width = self.farg(args, 1)? as i64;
                let prec = self.farg(args, 2)? as i64;
                Value::Str(cfmt::format_number(x, width, prec).into())
            }
            "vstr" => {
                let n = self.farg(args, 0)? as usize;
                let v = self.numeric_arg(args, 1)?;
                let sep = self.sarg(args, 2)?;
                let width = self.farg(args, 3)? as i64;
                let prec = self.farg(args, 4)? as i64;
                // POV-Ray prints two components at least, five at most.
                let parts: Vec<String> = (0..n.clamp(2, 5))
                    .map(|i| cfmt::format_number(v.c[i], width, prec))
                    .collect();
                Value::Str(parts.join(&sep).into())
            }
            "datetime" => {
                let days = self.farg(args, 0)?;
                let format = match args.len() {
                    1 => "%Y-%m-%d %H:%M:%SZ".to_string(),
                    _ => self.sarg(args, 1)?,
                };
                Value::Str(cfmt::datetime(days, &format).into())
            }
            "file_exists" => {
                let name = self.sarg(args, 0)?;
                Value::Float(bool_f(self.resolve_file(&name, args[0].span()).is_ok()))
            }
            "dimensions" => match self.arg_value(&args[0])? {
                Value::Array(a) => Value::Float(a.dims.len() as f64),
                other => return Err(super::expr::type_error("an array", &other, args[0].span())),
            },
            "dimension_size" => {
                let a = self.arg_value(&args[0])?;
                let d = self.farg(args, 1)? as usize;
                match a {
                    Value::Array(a) if d >= 1 && d <= a.dims.len() => {
                        Value::Float(a.dims[d - 1] as f64)
                    }
                    Value::Array(a) => {
                        return Err(Diagnostic::error(
                            Code::EvalDomain,
                            format!("this array has dimensions 1 to {}", a.dims.len()),
                        )
                        .at(args[1].span(), "no such dimension"));
                    }
                    other => {
                        return Err(super::expr::type_error("an array", &other, args[0].span()));
                    }
                }
            }
            "min_extent" | "max_extent" => {
                let b = match self.arg_value(&args[0])? {
                    Value::Object(o) => o.bounds(),
                    other => {
                        return Err(super::expr::type_error("an object", &other, args[0].span()));
                    }
                };
                vec3(if name == "min_extent" { b.min } else { b.max })
            }
            "trace" => self.trace_call(args, span)?,
            "inside" => {
                let inside = match self.arg_value(&args[0])? {
                    Value::Object(o) => {
                        let p = self.varg(args, 1)?;
                        o.inside(p)
                    }
                    other => {
                        return Err(super::expr::type_error("an object", &other, args[0].span()));
                    }
                };
                Value::Float(bool_f(inside))
            }
            other => {
                return Err(Diagnostic::error(
                    Code::UnsupportedFunction,
                    format!("`{other}` is a POV-Ray function Prism does not support"),
                )
                .at(span, "not supported")
                .feature(format!("{other}()"))
                .help("see docs/language.md for the functions Prism has"));
            }
        };
        Ok(v)
    }

    fn arg_value(&mut self, a: &Arg) -> EResult<Value> {
        match a {
            Arg::Expr(e) => self.eval(e),
        }
    }

    fn farg(&mut self, args: &[Arg], i: usize) -> EResult<f64> {
        match &args[i] {
            Arg::Expr(e) => self.float(e, "this argument"),
        }
    }

    fn varg(&mut self, args: &[Arg], i: usize) -> EResult<DVec3> {
        match &args[i] {
            Arg::Expr(e) => self.vector(e, "this argument"),
        }
    }

    fn numeric_arg(&mut self, args: &[Arg], i: usize) -> EResult<VecN> {
        let v = self.arg_value(&args[i])?;
        v.as_numeric()
            .ok_or_else(|| super::expr::type_error("a vector", &v, args[i].span()))
    }

    fn sarg(&mut self, args: &[Arg], i: usize) -> EResult<String> {
        match &args[i] {
            Arg::Expr(e) => self.string(e, "this argument"),
        }
    }
}

/// The longest string a scene may build.
const MAX_STRING: usize = 1 << 24;

fn long_string(span: Span) -> Diagnostic {
    Diagnostic::error(
        Code::LimitString,
        format!("a string longer than {} MiB", MAX_STRING >> 20),
    )
    .at(span, "this call")
    .help("strings are for names and messages; is a loop doubling one?")
}

fn vec3(v: DVec3) -> Value {
    Value::Vector(VecN::from3(v))
}

fn bool_f(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

fn domain(name: &str, x: f64, arg: &Arg, wants: &str) -> Diagnostic {
    Diagnostic::error(Code::EvalDomain, format!("`{name}` of {x} is undefined"))
        .at(arg.span(), format!("this is {x}"))
        .help(format!("`{name}` takes {wants}"))
}

/// C's `(int)x` as a float: toward zero, and never -0 (POV-Ray's `int(-0.2)` prints `0`).
fn c_int(x: f64) -> f64 {
    x.trunc() + 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtins_are_sorted_reserved_words_with_a_range_of_arguments() {
        for w in BUILTINS.windows(2) {
            assert!(w[0].0 < w[1].0, "{} before {}", w[0].0, w[1].0);
        }
        for &(name, lo, hi) in BUILTINS {
            assert_eq!(crate::lang::keywords::reserved(name), Some(name));
            assert!(lo <= hi, "{name}");
            assert!(is_builtin(name));
        }
        assert!(!is_builtin("sphere"));
    }
}
