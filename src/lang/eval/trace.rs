//! `trace(Object, Start, Direction [, Normal])`: where a ray first meets an object, while the
//! scene is read. The object is prepared for rendering on its own the first time it is traced
//! (scenes trace one object thousands of times, to scatter things over it) and kept.

use std::rc::Rc;

use glam::DVec3;

use super::value::{Value, VecN};
use super::{EResult, Evaluator};
use crate::diag::{Code, Diagnostic, Span};
use crate::lang::ast::{Arg, Expr};
use crate::render::{Antialias, Prepared};
use crate::scene::{Object, Scene};

/// The objects traced so far, each prepared on its own.
#[derive(Default)]
pub(super) struct Traced {
    objects: Vec<(Rc<Object>, Prepared)>,
}

impl Evaluator<'_> {
    /// The hit point (`<0, 0, 0>` on a miss); the normal there goes into the fourth argument,
    /// a name, declared if it is not (`<0, 0, 0>` on a miss).
    pub(super) fn trace_call(&mut self, args: &[Arg], span: Span) -> EResult<Value> {
        let Arg::Expr(first) = &args[0];
        let object = match self.eval(first)? {
            Value::Object(o) => o,
            other => return Err(super::expr::type_error("an object", &other, first.span())),
        };
        let Arg::Expr(a) = &args[1];
        let start = self.vector(a, "the ray's start")?;
        let Arg::Expr(b) = &args[2];
        let dir = self.vector(b, "the ray's direction")?;
        if dir.length_squared() == 0.0 || !dir.is_finite() || !start.is_finite() {
            return Err(
                Diagnostic::error(Code::EvalDegenerateShape, "trace needs a direction")
                    .at(b.span(), "this direction is zero")
                    .help("give the ray a direction, like -y"),
            );
        }
        let normal_name = match args.get(3) {
            None => None,
            Some(Arg::Expr(Expr::Ident(n, ix, _) | Expr::Value(n, _, ix, _))) if ix.is_empty() => {
                Some(n.text.clone())
            }
            Some(Arg::Expr(e)) => {
                return Err(Diagnostic::error(
                    Code::EvalExpectedValue,
                    "trace's fourth argument is the name its normal goes into",
                )
                .at(e.span(), "not a name")
                .help("write trace(Object, Start, Direction, Normal) with Normal a name"));
            }
        };
        let index = match self
            .traced
            .objects
            .iter()
            .position(|(o, _)| Rc::ptr_eq(o, &object))
        {
            Some(i) => i,
            None => {
                let scene = Scene {
                    objects: vec![(*object).clone()],
                    ..Scene::default()
                };
                let prepared = crate::render::prepare(&scene, &Antialias::off()).map_err(|e| {
                    Diagnostic::error(Code::RenderUnsupported, e.message)
                        .at(span, "this trace")
                        .help("trace() prepares the object as a render would")
                })?;
                self.traced.objects.push((object, prepared));
                self.traced.objects.len() - 1
            }
        };
        let hit = crate::render::first_hit(&self.traced.objects[index].1, start, dir);
        let (point, normal) = hit.unwrap_or((DVec3::ZERO, DVec3::ZERO));
        if let Some(name) = normal_name {
            self.scopes
                .declare(&name, Value::Vector(VecN::from3(normal)));
        }
        Ok(Value::Vector(VecN::from3(point)))
    }
}
