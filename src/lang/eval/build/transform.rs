//! `translate`, `rotate`, `scale`, `matrix` and `transform { ... }`: the transforms every
//! block takes.

use glam::DVec3;

use super::super::expr::type_error;
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use crate::diag::{Code, Diagnostic};
use crate::geometry::transform::Transform;
use crate::lang::ast::{Block, Element, Expr, Keyword};

/// Reads a transform keyword's argument.
type TransformReader = fn(&mut Evaluator<'_>, &Keyword) -> EResult<Transform>;

/// The transform keywords, in the order errors list them: every block that takes one takes all.
pub(super) const TRANSFORMS: &[(&str, TransformReader)] = &[
    ("translate", |ev, _| {
        Ok(Transform::translate(ev.expect_vector("a translation")?))
    }),
    ("rotate", |ev, _| {
        Ok(Transform::rotate(
            ev.expect_vector("a rotation in degrees")?,
        ))
    }),
    ("scale", |ev, _| ev.scale()),
    ("matrix", |ev, _| {
        let e = ev.expect_expr("a matrix", "<1,0,0, 0,1,0, 0,0,1, 0,0,0>")?;
        ev.matrix(&e)
    }),
    ("transform", |ev, k| ev.transform_argument(k)),
];

/// The names of `TRANSFORMS`.
pub(super) fn transform_names() -> impl Iterator<Item = &'static str> {
    TRANSFORMS.iter().map(|(name, _)| *name)
}

/// What `transform { ... }` takes.
fn transform_block_takes() -> Vec<&'static str> {
    transform_names().chain(["inverse"]).collect()
}

impl Evaluator<'_> {
    /// `translate`, `rotate`, `scale`, `matrix`, `transform`: the transform, if `k` is one.
    pub(super) fn transform_modifier(&mut self, k: &Keyword) -> EResult<Option<Transform>> {
        match TRANSFORMS.iter().find(|(name, _)| *name == k.name) {
            Some((_, read)) => read(self, k).map(Some),
            None => Ok(None),
        }
    }

    /// `scale S`: a zero component becomes 1, as in POV-Ray.
    fn scale(&mut self) -> EResult<Transform> {
        let e = self.expect_expr("a scale", "2 or <1, 2, 1>")?;
        let mut v = self.vector(&e, "a scale")?;
        if v.x == 0.0 || v.y == 0.0 || v.z == 0.0 {
            self.warn(
                Diagnostic::warning(
                    Code::EvalZeroScale,
                    "scaling by 0 changed to 1, as POV-Ray does",
                )
                .at(e.span(), "a zero component"),
            );
            v = DVec3::new(
                if v.x == 0.0 { 1.0 } else { v.x },
                if v.y == 0.0 { 1.0 } else { v.y },
                if v.z == 0.0 { 1.0 } else { v.z },
            );
        }
        Ok(Transform::scale(v))
    }

    /// `transform { ... }` or `transform Name` after an object's `transform` keyword.
    fn transform_argument(&mut self, k: &Keyword) -> EResult<Transform> {
        match self.next()? {
            Some(Element::Block(b)) if b.keyword.name == "transform" => self.transform_block(&b),
            Some(Element::Expr(e)) => match self.eval(&e)? {
                Value::Transform(t) => Ok(*t),
                other => Err(type_error("a transform", &other, e.span())),
            },
            Some(other) => Err(Diagnostic::error(
                Code::EvalExpectedTransform,
                "expected a transform",
            )
            .at(other.span(), "not a transform")),
            None => Err(Diagnostic::error(
                Code::EvalExpectedTransform,
                "expected a transform after `transform`",
            )
            .at(k.span, "nothing follows")),
        }
    }

    /// `matrix < 12 numbers >`: an expression of 12 components, written as a vector.
    pub(super) fn matrix(&mut self, e: &Expr) -> EResult<Transform> {
        let comps: Vec<f64> = match e {
            Expr::Vector(cs, _) if cs.len() == 12 => {
                let mut out = Vec::with_capacity(12);
                for c in cs {
                    out.push(self.float(c, "a matrix entry")?);
                }
                out
            }
            _ => {
                return Err(Diagnostic::error(
                    Code::EvalMatrix,
                    "a matrix needs 12 numbers",
                )
                .at(e.span(), "not 12 numbers")
                .help("write matrix <m00, m01, m02, m10, m11, m12, m20, m21, m22, m30, m31, m32>"));
            }
        };
        let mut m = [0.0; 12];
        m.copy_from_slice(&comps);
        // POV-Ray: a column of zeros (a scale by 0) becomes a 1 on the diagonal, with a warning.
        for i in 0..3 {
            if [m[i], m[3 + i], m[6 + i]].iter().all(|v| v.abs() < 1e-10) {
                m[4 * i] = 1.0;
                self.warn(
                    Diagnostic::warning(
                        Code::EvalZeroScale,
                        "a matrix column of zeros changed to scale by 1, as POV-Ray does",
                    )
                    .at(e.span(), "a column of zeros"),
                );
            }
        }
        Transform::matrix(m).ok_or_else(|| {
            Diagnostic::error(Code::EvalMatrix, "this matrix cannot be inverted")
                .at(e.span(), "singular matrix")
                .help("its first nine entries must not flatten space onto a plane")
        })
    }

    pub(in crate::lang::eval) fn transform_block(&mut self, b: &Block) -> EResult<Transform> {
        self.in_block(b, |ev| {
            let mut t = Transform::IDENTITY;
            // POV-Ray 3.7: `inverse` anywhere in the block inverts the whole block.
            let mut inverse = false;
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Keyword(k) if k.name == "inverse" => inverse = true,
                    Element::Block(bb) if bb.keyword.name == "transform" => {
                        t = t.then(&ev.transform_block(bb)?);
                    }
                    Element::Keyword(k) => match ev.transform_modifier(k)? {
                        Some(m) => t = t.then(&m),
                        None => {
                            return Err(ev.unexpected(&el, "transform", &transform_block_takes()));
                        }
                    },
                    Element::Expr(e) => match ev.eval(e)? {
                        Value::Transform(d) => t = t.then(&d),
                        other => return Err(type_error("a transform", &other, e.span())),
                    },
                    _ => {
                        return Err(ev.unexpected(&el, "transform", &transform_block_takes()));
                    }
                }
            }
            Ok(if inverse { t.inverse() } else { t })
        })
    }
}
