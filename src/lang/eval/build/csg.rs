//! `union`, `merge`, `intersection`, `difference`: the object registry's CSG entries. Their
//! children are read with the other object modifiers (`object_modifiers`).

use super::super::{EResult, Evaluator};
use super::object::{ObjectEntry, ObjectOrLight};
use crate::diag::SourceRef;
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::Block;
use crate::scene::{CsgOp, Geometry, Object};

/// The CSG operations.
pub(super) const CSG: &[ObjectEntry] = &[
    ObjectEntry::new("union", |ev, b| ev.csg(b, CsgOp::Union)),
    ObjectEntry::new("merge", |ev, b| ev.csg(b, CsgOp::Merge)),
    ObjectEntry::new("intersection", |ev, b| ev.csg(b, CsgOp::Intersection)),
    ObjectEntry::new("difference", |ev, b| ev.csg(b, CsgOp::Difference)),
];

impl Evaluator<'_> {
    /// A CSG block: at least one object, with the modifiers every object takes. (A difference
    /// of one object is that object, as in POV-Ray.)
    fn csg(&mut self, b: &Block, op: CsgOp) -> EResult<ObjectOrLight> {
        self.count_object(b.span)?;
        let k = b.keyword.name;
        let obj = self.in_block(b, |ev| {
            let unsupported_before = ev.unsupported_uses;
            let mut obj = Object::new(Geometry::Csg(op, Vec::new()), SourceRef(b.span));
            ev.object_modifiers(&mut obj, k)?;
            // A union of light sources only is allowed, as in POV-Ray (its lights move with it);
            // one whose parts were all unsupported features has been reported already.
            if let Geometry::Csg(_, children) = &obj.geometry
                && children.is_empty()
                && obj.lights.is_empty()
                && ev.unsupported_uses == unsupported_before
            {
                return Err(Diagnostic::error(
                    Code::EvalEmptyCsg,
                    format!("`{k}` needs at least one object"),
                )
                .at(b.keyword.span, "empty")
                .help(format!(
                    "put objects inside: `{k} {{ sphere {{ 0, 1 }} box {{ 0, 1 }} }}`"
                )));
            }
            Ok(obj)
        })?;
        Ok(ObjectOrLight::Object(Box::new(obj)))
    }
}
