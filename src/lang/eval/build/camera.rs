//! `camera { ... }`: the camera as written (`CameraSpec`) and POV-Ray's order of resolving it.

use glam::DVec3;

use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::table::{Declared, Entry, Table};
use super::unsupported::unsupported;
use crate::diag::Span;
use crate::diag::{Code, Diagnostic};
use crate::geometry::transform::Transform;
use crate::lang::ast::{Block, Element, Keyword};
use crate::scene::Camera;
use crate::scene::camera::Projection;

/// The camera's keywords (and its transforms).
pub(super) const CAMERA: Table<CameraSpec> = Table {
    block: "camera",
    transforms: true,
    entries: &[
        Entry::takes("perspective", |_, _, c| {
            c.projection = Projection::Perspective;
            Ok(())
        }),
        Entry::takes("orthographic", |_, _, c| {
            c.projection = Projection::Orthographic;
            Ok(())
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
            Ok(())
        }),
        Entry::takes("right", |ev, _, c| {
            c.right = ev.expect_vector("the right vector")?;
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
            Ok(())
        }),
        // Reported, and the camera read on, so that check names every feature.
        Entry::reported("fisheye", other_projection),
        Entry::reported("ultra_wide_angle", other_projection),
        Entry::reported("omnimax", other_projection),
        Entry::reported("panoramic", other_projection),
        Entry::reported("spherical", other_projection),
        Entry::reported("cylinder", |ev, k, _| {
            ev.report(unsupported(k).feature("cylinder camera"));
            ev.expect_float("the cylinder camera's type")?;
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
    ],
};

/// A projection Prism does not have.
fn other_projection(ev: &mut Evaluator<'_>, k: &Keyword, _: &mut CameraSpec) -> EResult<()> {
    ev.report(unsupported(k).feature(format!("{} camera", k.name)));
    Ok(())
}

/// A camera as written: POV-Ray applies its modifiers in a fixed order once the block ends, and a
/// declared camera can be modified again (`camera { Cam rotate y*30 }`).
#[derive(Clone, Debug, PartialEq)]
pub struct CameraSpec {
    pub projection: Projection,
    pub location: DVec3,
    pub direction: DVec3,
    pub up: DVec3,
    pub right: DVec3,
    pub sky: DVec3,
    pub look_at: Option<DVec3>,
    pub angle: Option<f64>,
    pub transform: Option<Transform>,
}

impl Default for CameraSpec {
    fn default() -> Self {
        let c = Camera::default();
        CameraSpec {
            projection: Projection::Perspective,
            location: c.location,
            direction: c.direction,
            up: c.up,
            right: c.right,
            sky: DVec3::Y,
            look_at: None,
            angle: None,
            transform: None,
        }
    }
}

impl CameraSpec {
    /// POV-Ray's order: right and direction as given, then `angle` (only the direction's
    /// length; for an orthographic camera, the size of the view), then `look_at` (turning all
    /// three, keeping their lengths and the handedness), then the transforms.
    pub fn resolve(&self) -> Result<Camera, String> {
        let mut d = self.direction;
        let mut r = self.right;
        let mut u = self.up;
        if d.length_squared() == 0.0 {
            return Err("the camera's direction is <0, 0, 0>".into());
        }
        if let Some(angle) = self.angle
            && self.projection == Projection::Perspective
        {
            if !(angle > 0.0 && angle < 180.0) {
                return Err(format!(
                    "a perspective camera's angle must be between 0 and 180, found {angle}"
                ));
            }
            d = d.normalize() * (r.length() / (2.0 * (angle.to_radians() / 2.0).tan()));
        }
        if let Some(target) = self.look_at {
            let (dl, ul, rl) = (d.length(), u.length(), r.length());
            let handed = u.cross(d).dot(r);
            let dir = target - self.location;
            if dir.length_squared() < 1e-10 {
                return Err("the camera's location and look_at are the same point".into());
            }
            let dn = dir.normalize();
            let cross = self.sky.cross(dn);
            let rn = if cross.abs().max_element() < 1e-10 {
                r.normalize_or_zero()
            } else {
                cross.normalize()
            };
            let un = dn.cross(rn);
            d = dn * dl;
            r = rn * if handed > 0.0 { rl } else { -rl };
            u = un * ul;
        }
        // POV-Ray 3.7: an orthographic camera's `angle` sets the view's width to what a
        // perspective camera of that angle sees at the look_at point (default <0, 0, 1>),
        // keeping the up/right aspect.
        if let Some(angle) = self.angle
            && self.projection == Projection::Orthographic
        {
            if !(angle > 0.0 && angle < 180.0) {
                return Err(format!(
                    "an orthographic camera's angle must be between 0 and 180, found {angle}"
                ));
            }
            let dist = (self.look_at.unwrap_or(DVec3::Z) - self.location).length();
            let width = 2.0 * dist * (angle.to_radians() / 2.0).tan();
            if dist > 0.0 && r.length() > 0.0 {
                let k = width / r.length();
                r *= k;
                u *= k;
            }
        }
        let mut cam = Camera {
            projection: self.projection,
            location: self.location,
            direction: d,
            right: r,
            up: u,
        };
        if let Some(t) = &self.transform {
            cam.location = t.point(cam.location);
            cam.direction = t.vector(cam.direction);
            cam.right = t.vector(cam.right);
            cam.up = t.vector(cam.up);
        }
        Ok(cam)
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn the_default_camera_looks_along_z_with_right_1_33() {
        let c = CameraSpec::default().resolve().unwrap();
        assert!(close(c.direction, DVec3::Z));
        assert!(close(c.right, DVec3::new(1.33, 0.0, 0.0)));
        assert!(close(c.up, DVec3::Y));
    }

    #[test]
    fn angle_sets_the_direction_length_from_the_right_vector() {
        // 90 degrees horizontally: |d| = |r| / (2 tan 45) = |r| / 2.
        let spec = CameraSpec {
            angle: Some(90.0),
            right: DVec3::new(4.0 / 3.0, 0.0, 0.0),
            ..CameraSpec::default()
        };
        let c = spec.resolve().unwrap();
        assert!((c.direction.length() - 2.0 / 3.0).abs() < 1e-12);
    }

    #[test]
    fn look_at_turns_the_frame_keeping_lengths_and_handedness() {
        let spec = CameraSpec {
            location: DVec3::new(0.0, 0.0, 0.0),
            look_at: Some(DVec3::new(5.0, 0.0, 0.0)),
            ..CameraSpec::default()
        };
        let c = spec.resolve().unwrap();
        assert!(close(c.direction, DVec3::X));
        // Left-handed: looking along +x with y up, right is -z.
        assert!(close(c.right, DVec3::new(0.0, 0.0, -1.33)));
        assert!(close(c.up, DVec3::Y));
        // A right-handed camera (right -x) stays mirrored.
        let spec = CameraSpec {
            right: DVec3::new(-1.33, 0.0, 0.0),
            look_at: Some(DVec3::new(5.0, 0.0, 0.0)),
            ..CameraSpec::default()
        };
        assert!(close(
            spec.resolve().unwrap().right,
            DVec3::new(0.0, 0.0, 1.33)
        ));
    }

    #[test]
    fn sky_tilts_the_up_vector() {
        let spec = CameraSpec {
            location: DVec3::new(0.0, 0.0, -5.0),
            look_at: Some(DVec3::ZERO),
            sky: DVec3::X,
            ..CameraSpec::default()
        };
        let c = spec.resolve().unwrap();
        assert!(close(c.up, DVec3::X));
    }

    #[test]
    fn look_at_the_location_is_refused() {
        let spec = CameraSpec {
            look_at: Some(DVec3::ZERO),
            ..CameraSpec::default()
        };
        assert!(spec.resolve().is_err());
    }
}
