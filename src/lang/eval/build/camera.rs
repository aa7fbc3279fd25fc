//! `camera { ... }`: read into a `scene::camera::CameraSpec`, the camera as written; what it
//! means (POV-Ray's order of resolving it) is the scene's, `CameraSpec::resolve`.

use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::table::{Declared, Entry, Table};
use super::unsupported::unsupported;
use crate::diag::Span;
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::{Block, Element, Keyword};
pub use crate::scene::camera::CameraSpec;
use crate::scene::camera::Projection;

/// The camera's keywords (and its transforms).
pub(super) const CAMERA: Table<CameraSpec> = Table {
    block: "camera",
    transforms: true,
    entries: &[
        Entry::takes("perspective", |_, _, c| set(c, Projection::Perspective)),
        Entry::takes("orthographic", |_, _, c| set(c, Projection::Orthographic)),
        Entry::takes("fisheye", |_, _, c| set(c, Projection::Fisheye)),
        Entry::takes("ultra_wide_angle", |_, _, c| {
            set(c, Projection::UltraWideAngle)
        }),
        Entry::takes("omnimax", |_, _, c| set(c, Projection::Omnimax)),
        Entry::takes("panoramic", |_, _, c| set(c, Projection::Panoramic)),
        Entry::takes("spherical", |_, _, c| set(c, Projection::Spherical)),
        Entry::takes("cylinder", |ev, k, c| {
            let kind = ev.expect_float("the cylinder camera's type, 1 to 4")?;
            // POV-Ray truncates the type to an integer.
            match kind.trunc() {
                t @ 1.0..=4.0 => set(c, Projection::Cylinder(t as u8)),
                _ => Err(Diagnostic::error(
                    Code::EvalCamera,
                    format!("there is no cylinder camera of type {kind}"),
                )
                .at(k.span, "this camera type")
                .help("the cylinder cameras are types 1 to 4")),
            }
        }),
        Entry::takes("location", |ev, _, c| {
            c.location = ev.expect_vector("the camera's location")?;
            Ok(())
        }),
        Entry::takes("look_at", |ev, _, c| {
            c.look_at = Some(ev.expect_vector("the point to look at")?);
            Ok(())
        }),
        Entry::takes("up", |ev, _, c| {
            c.up = ev.expect_vector("the up vector")?;
            c.frame_given = true;
            Ok(())
        }),
        Entry::takes("right", |ev, _, c| {
            c.right = ev.expect_vector("the right vector")?;
            c.frame_given = true;
            Ok(())
        }),
        Entry::takes("sky", |ev, _, c| {
            c.sky = ev.expect_vector("the sky vector")?;
            Ok(())
        }),
        Entry::takes("direction", |ev, _, c| {
            c.direction = ev.expect_vector("the direction")?;
            Ok(())
        }),
        Entry::takes("angle", |ev, _, c| {
            c.angle = Some(ev.expect_float("the field of view in degrees")?);
            // `angle H, V` (the comma optional): the spherical camera's vertical angle too.
            let comma = matches!(ev.peek()?, Some(Element::Comma(_)));
            if comma {
                ev.advance();
            }
            if comma
                || (c.projection == Projection::Spherical
                    && matches!(ev.peek()?, Some(Element::Expr(_))))
            {
                c.v_angle = Some(ev.expect_float("the vertical angle in degrees")?);
            }
            Ok(())
        }),
        Entry::reported("aperture", |ev, k, _| {
            ev.report(unsupported(k).feature("focal blur"));
            ev.expect_float("a value")?;
            Ok(())
        }),
        Entry::reported("blur_samples", |ev, k, _| {
            ev.report(unsupported(k).feature("focal blur"));
            ev.expect_float("a value")?;
            if let Some(Element::Expr(_)) = ev.peek()? {
                ev.expect_float("a value")?;
            }
            Ok(())
        }),
        Entry::reported("focal_point", |ev, k, _| {
            ev.report(unsupported(k).feature("focal blur"));
            ev.expect_vector("the focal point")?;
            Ok(())
        }),
        Entry::reported("confidence", focal_blur_setting),
        Entry::reported("variance", focal_blur_setting),
    ],
};

fn set(c: &mut CameraSpec, p: Projection) -> EResult<()> {
    c.projection = p;
    Ok(())
}

/// `confidence` and `variance`: how focal blur samples.
fn focal_blur_setting(ev: &mut Evaluator<'_>, k: &Keyword, _: &mut CameraSpec) -> EResult<()> {
    ev.report(unsupported(k).feature("focal blur"));
    ev.expect_float("a value")?;
    Ok(())
}

impl Evaluator<'_> {
    pub(super) fn set_camera(&mut self, spec: &CameraSpec, span: Span) -> EResult<()> {
        match spec.resolve() {
            Ok(c) => {
                if self.camera_seen {
                    self.warn(
                        Diagnostic::warning(
                            Code::EvalSecondCamera,
                            "a second camera replaces the first",
                        )
                        .at(span, "this camera is used"),
                    );
                }
                self.camera_seen = true;
                self.scene.camera = c;
                Ok(())
            }
            Err(msg) => Err(Diagnostic::error(Code::EvalCamera, msg)
                .at(span, "this camera")
                .help("give the camera a location and a look_at point that differ")),
        }
    }

    pub(super) fn camera_block(
        &mut self,
        b: &Block,
        base: Option<CameraSpec>,
    ) -> EResult<CameraSpec> {
        self.in_block(b, |ev| {
            let mut c = base.unwrap_or_default();
            let declared: Declared<CameraSpec> = ("a camera", |v| match v {
                Value::Camera(spec) => Ok((*spec).clone()),
                other => Err(other),
            });
            ev.read_by_table(&CAMERA, &mut c, declared, |ev, el, c| {
                let t = match el {
                    Element::Block(bb) if bb.keyword.name == "transform" => {
                        ev.transform_block(bb)?
                    }
                    // The camera's `normal { }` and `mesh_camera { }`: named, and read on.
                    Element::Block(bb) if matches!(bb.keyword.name, "normal" | "mesh_camera") => {
                        let feature = if bb.keyword.name == "normal" {
                            "camera normal"
                        } else {
                            "mesh_camera"
                        };
                        ev.report(unsupported(&bb.keyword).feature(feature));
                        return Ok(true);
                    }
                    Element::Keyword(k) => match ev.transform_modifier(k)? {
                        Some(t) => t,
                        None => return Ok(false),
                    },
                    _ => return Ok(false),
                };
                c.transform = Some(c.transform.map_or(t, |old| old.then(&t)));
                Ok(true)
            })?;
            Ok(c)
        })
    }
}
