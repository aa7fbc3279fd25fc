//! `material { ... }`: a texture and an interior given together.

use std::sync::Arc;

use super::super::expr::type_error;
use super::super::value::{Material, Value};
use super::super::{EResult, Evaluator};
use crate::lang::ast::{Block, Element};
use crate::scene::{Interior, Object};

impl Evaluator<'_> {
    /// `material { ... }` in an object: its texture and interior replace the object's.
    pub(super) fn material_block(&mut self, b: &Block, obj: &mut Object) -> EResult<()> {
        let m = self.material_value(b, obj.interior)?;
        if let Some(t) = m.texture {
            obj.texture = Some(Arc::new(t));
        }
        if m.interior.is_some() {
            obj.interior = m.interior;
        }
        Ok(())
    }

    /// A `material` block: `[MATERIAL_IDENTIFIER] [texture { ... }] [interior { ... }]`. An
    /// interior block modifies `interior` (the object's, or the declared material's).
    pub(super) fn material_value(
        &mut self,
        b: &Block,
        interior: Option<Interior>,
    ) -> EResult<Material> {
        self.in_block(b, |ev| {
            let mut m = Material {
                texture: None,
                interior,
            };
            let mut first = true;
            while let Some(el) = ev.next()? {
                let was_first = std::mem::replace(&mut first, false);
                match &el {
                    Element::Expr(e) if was_first && !ev.is_undeclared(e) => match ev.eval(e)? {
                        Value::Material(d) => {
                            m.texture = d.texture.clone().or(m.texture);
                            m.interior = d.interior.or(m.interior);
                        }
                        other => return Err(type_error("a material", &other, e.span())),
                    },
                    Element::Block(bb) if bb.keyword.name == "texture" => {
                        m.texture = Some(ev.texture_block(bb, None)?);
                    }
                    Element::Block(bb) if bb.keyword.name == "interior" => {
                        let base = m.interior.unwrap_or_default();
                        m.interior = Some(ev.interior_block(bb, base)?);
                    }
                    _ => return Err(ev.unexpected(&el, "material", &["texture", "interior"])),
                }
            }
            Ok(m)
        })
    }
}
