//! Blocks to scene types: camera, lights, objects and their modifiers, pigments, finishes,
//! textures, interiors, global settings. Each builder reads its block's elements in order through
//! the cursor, so directives and macro calls may stand between any two of them.

use std::rc::Rc;
use std::sync::Arc;

use glam::DVec3;

mod pigment;

use super::expr::{colour_of, type_error};
use super::value::{Material, Value};
use super::{EResult, Evaluator};
use crate::geometry::transform::Transform;
use crate::geometry::{BoxShape, Cone, Disc, Plane, Shape, Sphere, Torus, Triangle};
use crate::lang::ast::{Block, Element, Expr, Keyword};
use crate::lang::diagnostic::Diagnostic;
use crate::lang::source::{SourceRef, Span};
use crate::scene::camera::Projection;
use crate::scene::light::{AreaLight, LightKind, MAX_AREA_SAMPLES, Spot};
use crate::scene::{
    Camera, CsgOp, Finish, Geometry, Interior, Light, Object, Reflection, Rgbft, Texture,
};

/// POV-Ray features Prism does not support: a clear error instead of a syntax error.
const UNSUPPORTED: &[&str] = &[
    "isosurface",
    "media",
    "radiosity",
    "photons",
    "fog",
    "sky_sphere",
    "rainbow",
    "height_field",
    "text",
    "blob",
    "lathe",
    "sor",
    "prism",
    "superellipsoid",
    "julia_fractal",
    "bicubic_patch",
    "polygon",
    "sphere_sweep",
    "quadric",
    "poly",
    "cubic",
    "quartic",
    "parametric",
    "normal",
    "bump_map",
    "clipped_by",
    "function",
    "spline",
    "interior_texture",
    "material_map",
    "light_group",
    "subsurface",
    "irid",
    "scattering",
    "density",
    "looks_like",
    "projected_through",
    "pigment_map",
    "texture_map",
    "normal_map",
    "slope_map",
    "ovus",
    "lemon",
];

const OBJECT_MODIFIERS: &[&str] = &[
    "translate",
    "rotate",
    "scale",
    "matrix",
    "transform",
    "pigment",
    "finish",
    "texture",
    "interior",
    "material",
    "no_shadow",
    "no_image",
    "no_reflection",
    "inverse",
    "hollow",
    "double_illuminate",
    "bounded_by",
];

const FINISH_KEYWORDS: &[&str] = &[
    "ambient",
    "diffuse",
    "brilliance",
    "phong",
    "phong_size",
    "specular",
    "roughness",
    "metallic",
    "reflection",
    "conserve_energy",
    "emission",
    "crand",
    "reflection_exponent",
];

const CAMERA_KEYWORDS: &[&str] = &[
    "perspective",
    "orthographic",
    "location",
    "look_at",
    "up",
    "right",
    "sky",
    "direction",
    "angle",
    "translate",
    "rotate",
    "scale",
    "matrix",
    "transform",
];

const LIGHT_KEYWORDS: &[&str] = &[
    "color",
    "shadowless",
    "area_light",
    "adaptive",
    "jitter",
    "circular",
    "orient",
    "spotlight",
    "parallel",
    "point_at",
    "radius",
    "falloff",
    "tightness",
    "fade_distance",
    "fade_power",
    "translate",
    "rotate",
    "scale",
    "matrix",
    "transform",
];

const PIGMENT_KEYWORDS: &[&str] = &[
    "color",
    "rgb",
    "checker",
    "hexagon",
    "brick",
    "gradient",
    "radial",
    "marble",
    "wood",
    "bozo",
    "spotted",
    "granite",
    "image_map",
    "color_map",
    "uv_mapping",
    "frequency",
    "phase",
    "ramp_wave",
    "triangle_wave",
    "sine_wave",
    "scallop_wave",
    "cubic_wave",
    "poly_wave",
    "turbulence",
    "octaves",
    "omega",
    "lambda",
    "brick_size",
    "mortar",
    "warp",
    "translate",
    "rotate",
    "scale",
    "matrix",
    "transform",
    "quick_color",
];

const TEXTURE_KEYWORDS: &[&str] = &[
    "pigment",
    "uv_mapping",
    "finish",
    "translate",
    "rotate",
    "scale",
    "matrix",
    "transform",
];

const INTERIOR_KEYWORDS: &[&str] = &["ior", "fade_distance", "fade_power", "fade_color"];

const GLOBAL_KEYWORDS: &[&str] = &[
    "assumed_gamma",
    "ambient_light",
    "max_trace_level",
    "adc_bailout",
];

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

fn is_object_keyword(k: &str) -> bool {
    matches!(
        k,
        "sphere"
            | "plane"
            | "box"
            | "cylinder"
            | "cone"
            | "torus"
            | "disc"
            | "triangle"
            | "smooth_triangle"
            | "mesh"
            | "mesh2"
            | "object"
            | "union"
            | "merge"
            | "intersection"
            | "difference"
    )
}

impl Evaluator<'_> {
    /// One top-level element of the scene.
    pub(super) fn statement(&mut self, el: Element) -> EResult<()> {
        match &el {
            Element::Block(b) => {
                let k = b.keyword.name;
                match k {
                    "camera" => {
                        let spec = self.camera_block(b, None)?;
                        self.set_camera(&spec, b.span)
                    }
                    "light_source" => {
                        let l = self.light_block(b, None)?;
                        self.scene.lights.push(l);
                        Ok(())
                    }
                    "background" => {
                        self.scene.background = self.in_block(b, |ev| {
                            let c = ev.expect_colour("the background colour")?;
                            ev.expect_end("background")?;
                            Ok(c)
                        })?;
                        Ok(())
                    }
                    "global_settings" => self.global_settings(b),
                    _ if is_object_keyword(k) => {
                        match self.object_or_light(b)? {
                            ObjectOrLight::Object(mut o) => {
                                o.take_lights(&mut self.scene.lights);
                                if o.texture.is_none() {
                                    o.texture = self.defaults.texture.clone();
                                }
                                self.scene.objects.push(*o);
                            }
                            ObjectOrLight::Light(l) => self.scene.lights.push(l),
                        }
                        Ok(())
                    }
                    _ => Err(self.unknown_statement(&b.keyword)),
                }
            }
            Element::Keyword(k) => Err(self.unknown_statement(k)),
            Element::Expr(e) => {
                // A declared camera or light on its own is not POV-Ray either; say what is.
                let v = self.eval(e)?;
                Err(Diagnostic::error(
                    "prism::eval::stray_value",
                    format!("{} cannot stand on its own here", v.kind()),
                )
                .at(e.span(), "a value where a statement is expected")
                .help(match v {
                    Value::Object(_) => "place a declared object with `object { Name }`",
                    _ => "a statement is an object, a camera, a light_source, a #declare, ...",
                }))
            }
            Element::Comma(s) | Element::Semicolon(s) => Err(Diagnostic::error(
                "prism::parse::stray_punctuation",
                format!("unexpected `{}`", self.source_text(*s)),
            )
            .at(*s, "nothing expects this here")
            .help("a `;` ends a #declare of a number, vector or colour; commas separate values inside a block")),
            Element::Bracket(b) => Err(Diagnostic::error(
                "prism::parse::stray_bracket",
                "a `[ ... ]` entry outside a map",
            )
            .at(b.span, "not inside a color_map")),
            Element::Numbers(n) => Err(Diagnostic::error(
                "prism::eval::stray_value",
                "a list of vectors cannot stand on its own here",
            )
            .at(n.span, "vectors where a statement is expected")),
        }
    }

    fn set_camera(&mut self, spec: &CameraSpec, span: Span) -> EResult<()> {
        match spec.resolve() {
            Ok(c) => {
                if self.camera_seen {
                    self.warn(
                        Diagnostic::warning(
                            "prism::eval::second_camera",
                            "a second camera replaces the first",
                        )
                        .at(span, "this camera is used"),
                    );
                }
                self.camera_seen = true;
                self.scene.camera = c;
                Ok(())
            }
            Err(msg) => Err(Diagnostic::error("prism::eval::camera", msg)
                .at(span, "this camera")
                .help("give the camera a location and a look_at point that differ")),
        }
    }

    fn unknown_statement(&self, k: &Keyword) -> Diagnostic {
        if UNSUPPORTED.contains(&k.name) {
            return unsupported(k);
        }
        let mut d = Diagnostic::error(
            "prism::eval::unexpected_keyword",
            format!("`{}` cannot start a statement", k.name),
        )
        .at(k.span, "not a statement");
        let starts = [
            "camera",
            "light_source",
            "background",
            "global_settings",
            "sphere",
            "plane",
            "object",
            "union",
            "merge",
            "intersection",
            "difference",
        ];
        if let Some(s) = super::suggest(k.name, starts) {
            d = d.help(format!("did you mean `{s}`?"));
        } else {
            d = d.help("a statement is an object (sphere, plane, union, ...), a camera, a light_source, a background, global_settings or a directive");
        }
        d
    }

    /// Any block where a value is expected (`#declare X = block`, a macro argument).
    pub(super) fn block_value(&mut self, b: &Rc<Block>) -> EResult<Value> {
        let k = b.keyword.name;
        Ok(match k {
            "pigment" => Value::Pigment(Rc::new(self.pigment_block(b)?)),
            "color_map" | "colour_map" => Value::ColourMap(self.colour_map_block(b)?),
            "finish" => Value::Finish(Rc::new(self.finish_block(b, self.defaults.finish)?)),
            "texture" => Value::Texture(Rc::new(self.texture_block(b, None)?)),
            "interior" => Value::Interior(Rc::new(self.interior_block(b, Interior::default())?)),
            "camera" => Value::Camera(Rc::new(self.camera_block(b, None)?)),
            "light_source" => Value::Light(Rc::new(self.light_block(b, None)?)),
            "transform" => Value::Transform(Rc::new(self.transform_block(b)?)),
            "material" => Value::Material(Rc::new(self.material_value(b, None)?)),
            "color" | "colour" => {
                return Err(Diagnostic::error(
                    "prism::parse::colour_block",
                    "a colour is written without braces",
                )
                .at(b.span, "not a block")
                .help("write `color rgb <1, 0, 0>`"));
            }
            _ if is_object_keyword(k) => match self.object_or_light(b)? {
                ObjectOrLight::Object(o) => Value::Object(Rc::new(*o)),
                ObjectOrLight::Light(l) => Value::Light(Rc::new(l)),
            },
            _ => return Err(self.unknown_statement(&b.keyword)),
        })
    }

    // -----------------------------------------------------------------------------------------
    // Reading arguments
    // -----------------------------------------------------------------------------------------

    fn expect_expr(&mut self, what: &str, example: &str) -> EResult<Rc<Expr>> {
        match self.next()? {
            Some(Element::Expr(e)) => Ok(e),
            Some(other) => Err(Diagnostic::error(
                "prism::eval::expected_value",
                format!("expected {what}, found {}", describe(&other)),
            )
            .at(other.span(), format!("{what} is expected here"))
            .help(format!("write {what} like {example}"))),
            None => Err(Diagnostic::error(
                "prism::eval::expected_value",
                format!("expected {what}, found the end of the block"),
            )
            .at(self.end_span(), format!("{what} is missing"))
            .help(format!("write {what} like {example}"))),
        }
    }

    fn expect_float(&mut self, what: &str) -> EResult<f64> {
        let e = self.expect_expr(what, "0.5")?;
        self.float(&e, what)
    }

    fn expect_vector(&mut self, what: &str) -> EResult<DVec3> {
        let e = self.expect_expr(what, "<1, 2, 3>")?;
        self.vector(&e, what)
    }

    fn expect_colour(&mut self, what: &str) -> EResult<Rgbft> {
        let e = self.expect_expr(what, "rgb <1, 0.5, 0>")?;
        self.colour(&e)
    }

    /// Takes a bare flag keyword (`open`) if it comes next.
    fn take_flag(&mut self, name: &str) -> EResult<bool> {
        if let Some(Element::Keyword(k)) = self.peek()?
            && k.name == name
        {
            self.advance();
            return Ok(true);
        }
        Ok(false)
    }

    /// A keyword's optional value: `metallic` alone or `metallic 0.5`.
    fn optional_float(&mut self, default: f64) -> EResult<f64> {
        if let Some(Element::Expr(e)) = self.peek()? {
            self.advance();
            return self.float(&e, "this value");
        }
        Ok(default)
    }

    fn expect_end(&mut self, block: &str) -> EResult<()> {
        match self.peek()? {
            None => Ok(()),
            Some(el) => Err(Diagnostic::error(
                "prism::eval::unexpected",
                format!("{} is not expected in `{block}`", describe(&el)),
            )
            .at(el.span(), "nothing more is expected here")),
        }
    }

    /// A bare name that nothing declared: most likely a misspelt keyword.
    fn is_undeclared(&self, e: &Expr) -> bool {
        matches!(e, Expr::Ident(name, _, _) if !self.scopes.is_defined(&name.text))
    }

    /// An element a block's builder does not accept: names the likely intent.
    fn unexpected(&self, el: &Element, block: &str, valid: &[&str]) -> Diagnostic {
        match el {
            Element::Keyword(k) if UNSUPPORTED.contains(&k.name) => unsupported(k),
            Element::Keyword(k) => {
                let mut d = Diagnostic::error(
                    "prism::eval::unexpected_keyword",
                    format!("`{}` is not valid in `{block}`", k.name),
                )
                .at(k.span, format!("not valid in {block}"));
                if let Some(s) = super::suggest(k.name, valid.iter().copied()) {
                    d = d.help(format!("did you mean `{s}`?"));
                } else {
                    d = d.help(format!("`{block}` takes: {}", valid.join(", ")));
                }
                d
            }
            Element::Expr(e) => match &**e {
                Expr::Ident(name, _, _) if !self.scopes.is_defined(&name.text) => {
                    let mut d = Diagnostic::error(
                        "prism::eval::unknown_keyword",
                        format!("unknown keyword `{}` in `{block}`", name.text),
                    )
                    .at(name.span, "neither a keyword nor a declared name");
                    let candidates = valid.iter().copied().chain(self.scopes.names());
                    if let Some(s) = super::suggest(&name.text, candidates) {
                        d = d.help(format!("did you mean `{s}`?"));
                    } else {
                        d = d.help(format!("`{block}` takes: {}", valid.join(", ")));
                    }
                    d
                }
                _ => Diagnostic::error(
                    "prism::eval::unexpected_value",
                    format!("unexpected value in `{block}`"),
                )
                .at(e.span(), "a value where a keyword is expected")
                .help(format!(
                    "a value follows a keyword here, as in `translate <1, 0, 0>`; `{block}` takes: {}",
                    valid.join(", ")
                )),
            },
            other => Diagnostic::error(
                "prism::eval::unexpected",
                format!("{} is not expected in `{block}`", describe(other)),
            )
            .at(other.span(), "not expected here")
            .help(format!("`{block}` takes: {}", valid.join(", "))),
        }
    }

    /// `translate`, `rotate`, `scale`, `matrix`, `transform`: the transform, if `k` is one.
    fn transform_modifier(&mut self, k: &Keyword) -> EResult<Option<Transform>> {
        Ok(Some(match k.name {
            "translate" => Transform::translate(self.expect_vector("a translation")?),
            "rotate" => Transform::rotate(self.expect_vector("a rotation in degrees")?),
            "scale" => {
                let e = self.expect_expr("a scale", "2 or <1, 2, 1>")?;
                let mut v = self.vector(&e, "a scale")?;
                if v.x == 0.0 || v.y == 0.0 || v.z == 0.0 {
                    self.warn(
                        Diagnostic::warning(
                            "prism::eval::zero_scale",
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
                Transform::scale(v)
            }
            "matrix" => {
                let e = self.expect_expr("a matrix", "<1,0,0, 0,1,0, 0,0,1, 0,0,0>")?;
                self.matrix(&e)?
            }
            "transform" => match self.next()? {
                Some(Element::Block(b)) if b.keyword.name == "transform" => {
                    self.transform_block(&b)?
                }
                Some(Element::Expr(e)) => match self.eval(&e)? {
                    Value::Transform(t) => *t,
                    other => return Err(type_error("a transform", &other, e.span())),
                },
                Some(other) => {
                    return Err(Diagnostic::error(
                        "prism::eval::expected_transform",
                        "expected a transform",
                    )
                    .at(other.span(), "not a transform"));
                }
                None => {
                    return Err(Diagnostic::error(
                        "prism::eval::expected_transform",
                        "expected a transform after `transform`",
                    )
                    .at(k.span, "nothing follows"));
                }
            },
            _ => return Ok(None),
        }))
    }

    /// `matrix < 12 numbers >`: an expression of 12 components, written as a vector.
    fn matrix(&mut self, e: &Expr) -> EResult<Transform> {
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
                    "prism::eval::matrix",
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
                        "prism::eval::zero_scale",
                        "a matrix column of zeros changed to scale by 1, as POV-Ray does",
                    )
                    .at(e.span(), "a column of zeros"),
                );
            }
        }
        Transform::matrix(m).ok_or_else(|| {
            Diagnostic::error("prism::eval::matrix", "this matrix cannot be inverted")
                .at(e.span(), "singular matrix")
                .help("its first nine entries must not flatten space onto a plane")
        })
    }

    pub(super) fn transform_block(&mut self, b: &Block) -> EResult<Transform> {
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
                            return Err(ev.unexpected(
                                &el,
                                "transform",
                                &[
                                    "translate",
                                    "rotate",
                                    "scale",
                                    "matrix",
                                    "transform",
                                    "inverse",
                                ],
                            ));
                        }
                    },
                    Element::Expr(e) => match ev.eval(e)? {
                        Value::Transform(d) => t = t.then(&d),
                        other => return Err(type_error("a transform", &other, e.span())),
                    },
                    _ => {
                        return Err(ev.unexpected(
                            &el,
                            "transform",
                            &[
                                "translate",
                                "rotate",
                                "scale",
                                "matrix",
                                "transform",
                                "inverse",
                            ],
                        ));
                    }
                }
            }
            Ok(if inverse { t.inverse() } else { t })
        })
    }

    // -----------------------------------------------------------------------------------------
    // Camera, lights, settings
    // -----------------------------------------------------------------------------------------

    fn camera_block(&mut self, b: &Block, base: Option<CameraSpec>) -> EResult<CameraSpec> {
        self.in_block(b, |ev| {
            let mut c = base.unwrap_or_default();
            let mut first = true;
            while let Some(el) = ev.next()? {
                let was_first = std::mem::replace(&mut first, false);
                match &el {
                    Element::Expr(e) if ev.is_undeclared(e) => {
                        return Err(ev.unexpected(&el, "camera", CAMERA_KEYWORDS));
                    }
                    Element::Expr(e) if was_first => match ev.eval(e)? {
                        Value::Camera(spec) => c = (*spec).clone(),
                        other => return Err(type_error("a camera", &other, e.span())),
                    },
                    Element::Block(bb) if bb.keyword.name == "transform" => {
                        let t = ev.transform_block(bb)?;
                        c.transform = Some(c.transform.map_or(t, |old| old.then(&t)));
                    }
                    Element::Keyword(k) => match k.name {
                        "perspective" => c.projection = Projection::Perspective,
                        "orthographic" => c.projection = Projection::Orthographic,
                        "location" => c.location = ev.expect_vector("the camera's location")?,
                        "look_at" => c.look_at = Some(ev.expect_vector("the point to look at")?),
                        "up" => c.up = ev.expect_vector("the up vector")?,
                        "right" => c.right = ev.expect_vector("the right vector")?,
                        "sky" => c.sky = ev.expect_vector("the sky vector")?,
                        "direction" => c.direction = ev.expect_vector("the direction")?,
                        "angle" => c.angle = Some(ev.expect_float("the field of view in degrees")?),
                        // Reported, and the camera read on, so that check names every feature.
                        "fisheye" | "ultra_wide_angle" | "omnimax" | "panoramic" | "spherical" => {
                            ev.report(unsupported(k).feature(format!("{} camera", k.name)));
                        }
                        "cylinder" => {
                            ev.report(unsupported(k).feature("cylinder camera"));
                            ev.expect_float("the cylinder camera's type")?;
                        }
                        "aperture" | "blur_samples" => {
                            ev.report(unsupported(k).feature("focal blur"));
                            ev.expect_float("a value")?;
                            if k.name == "blur_samples"
                                && let Some(Element::Expr(_)) = ev.peek()?
                            {
                                ev.expect_float("a value")?;
                            }
                        }
                        "focal_point" => {
                            ev.report(unsupported(k).feature("focal blur"));
                            ev.expect_vector("the focal point")?;
                        }
                        _ => match ev.transform_modifier(k)? {
                            Some(t) => {
                                c.transform = Some(c.transform.map_or(t, |old| old.then(&t)));
                            }
                            None => return Err(ev.unexpected(&el, "camera", CAMERA_KEYWORDS)),
                        },
                    },
                    _ => return Err(ev.unexpected(&el, "camera", CAMERA_KEYWORDS)),
                }
            }
            Ok(c)
        })
    }

    fn light_block(&mut self, b: &Block, base: Option<Light>) -> EResult<Light> {
        self.in_block(b, |ev| {
            let mut light = match base {
                Some(l) => l,
                None => {
                    let first = ev.expect_expr("the light's position", "<10, 20, -10>")?;
                    match ev.eval(&first)? {
                        Value::Light(l) => *l,
                        other => {
                            let pos = match other {
                                Value::Float(f) => DVec3::splat(f),
                                Value::Vector(v) if v.len <= 3 => v.vec3(),
                                other => {
                                    return Err(type_error("a vector", &other, first.span())
                                        .help("a light_source starts with its position, like <10, 20, -10>"));
                                }
                            };
                            Light {
                                position: pos,
                                ..Light::default()
                            }
                        }
                    }
                }
            };
            // POV-Ray takes a light's modifiers in any order: the spot parameters and area
            // flags are kept aside (the aim moving with the light's transforms) and applied to
            // the kind and area the block ends with.
            let mut spot = Spot {
                point_at: DVec3::Z,
                radius: 30.0,
                falloff: 45.0,
                tightness: 0.0,
            };
            let mut kind = LightKindTag::Point;
            match light.kind {
                LightKind::Point => {}
                LightKind::Spot(s) => {
                    spot = s;
                    kind = LightKindTag::Spot;
                }
                LightKind::Parallel { point_at } => {
                    spot.point_at = point_at;
                    kind = LightKindTag::Parallel;
                }
            }
            light.kind = LightKind::Point;
            let mut area_flags = light.area.map_or(
                AreaFlags::default(),
                |a| AreaFlags {
                    adaptive: a.adaptive,
                    jitter: a.jitter,
                    circular: a.circular,
                    orient: a.orient,
                },
            );
            let move_light = |light: &mut Light, spot: &mut Spot, t: &Transform| {
                light.transform(t);
                spot.point_at = t.point(spot.point_at);
            };
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Comma(_) => {}
                    Element::Expr(e) => {
                        // The colour: `color rgb 1`, or a declared colour.
                        match ev.eval(e)? {
                            v @ (Value::Colour(_) | Value::Vector(_)) => {
                                light.colour = colour_of(v, e.span())?.rgb;
                            }
                            other => return Err(ev.unexpected_value_in(&other, e.span(), "light_source", LIGHT_KEYWORDS)),
                        }
                    }
                    Element::Block(bb) if bb.keyword.name == "transform" => {
                        let t = ev.transform_block(bb)?;
                        move_light(&mut light, &mut spot, &t);
                    }
                    Element::Block(bb)
                        if matches!(bb.keyword.name, "looks_like" | "photons" | "projected_through") =>
                    {
                        ev.report(unsupported(&bb.keyword));
                    }
                    Element::Keyword(k) => match k.name {
                        "shadowless" => light.shadowless = true,
                        "fade_distance" => light.fade_distance = ev.expect_float("the fade distance")?,
                        "fade_power" => light.fade_power = ev.expect_float("the fade power")?,
                        "spotlight" => kind = LightKindTag::Spot,
                        "parallel" => kind = LightKindTag::Parallel,
                        "point_at" | "radius" | "falloff" | "tightness"
                            if matches!(kind, LightKindTag::Point) =>
                        {
                            // POV-Ray 3.7 stops with "cannot be used with standard light
                            // source" here; Prism keeps the value for the kind named later.
                            ev.warn(
                                Diagnostic::warning(
                                    "prism::compat::spot_order",
                                    format!("`{}` before `spotlight` or `parallel`: POV-Ray 3.7 refuses this order", k.name),
                                )
                                .at(k.span, "Prism applies it, POV-Ray would not read the scene")
                                .help("write `spotlight` (or `parallel`) before `point_at`, `radius`, `falloff` and `tightness`"),
                            );
                            if k.name == "point_at" {
                                spot.point_at = ev.expect_vector("the point the light aims at")?;
                            } else {
                                let v = ev.expect_float("a spotlight angle")?;
                                match k.name {
                                    "radius" => spot.radius = v,
                                    "falloff" => spot.falloff = v,
                                    _ => spot.tightness = v,
                                }
                            }
                        }
                        "point_at" => {
                            spot.point_at = ev.expect_vector("the point the light aims at")?;
                        }
                        "radius" | "falloff" | "tightness" => {
                            let v = ev.expect_float("a spotlight angle")?;
                            match k.name {
                                "radius" => spot.radius = v,
                                "falloff" => spot.falloff = v,
                                _ => spot.tightness = v,
                            }
                        }
                        "area_light" => {
                            let a = ev.expect_vector("the area light's first axis")?;
                            ev.skip_comma()?;
                            let b = ev.expect_vector("the area light's second axis")?;
                            ev.skip_comma()?;
                            let count = |ev: &mut Self, what: &str| -> EResult<u32> {
                                let e = ev.expect_expr(what, "5")?;
                                let n = ev.float(&e, what)?;
                                if !(1.0..=MAX_AREA_SAMPLES as f64).contains(&n.trunc()) {
                                    return Err(Diagnostic::error(
                                        "prism::eval::area_light_samples",
                                        format!("an area light takes 1 to {MAX_AREA_SAMPLES} samples per side, found {n}"),
                                    )
                                    .at(e.span(), "this count"));
                                }
                                Ok(n as u32)
                            };
                            let n1 = count(ev, "the samples along the first axis")?;
                            ev.skip_comma()?;
                            let n2 = count(ev, "the samples along the second axis")?;
                            light.area = Some(AreaLight {
                                a,
                                b,
                                n1,
                                n2,
                                adaptive: None,
                                jitter: false,
                                circular: false,
                                orient: false,
                            });
                        }
                        "adaptive" | "jitter" | "circular" | "orient" => {
                            let adaptive = if k.name == "adaptive" {
                                let n = ev.expect_float("the adaptive level")?;
                                Some(n.clamp(0.0, 64.0) as u32)
                            } else {
                                None
                            };
                            // POV-Ray accepts these on any light, before or after `area_light`,
                            // and ignores them without one.
                            match k.name {
                                "adaptive" => area_flags.adaptive = adaptive,
                                "jitter" => area_flags.jitter = true,
                                "circular" => area_flags.circular = true,
                                _ => area_flags.orient = true,
                            }
                        }
                        "area_illumination" => {
                            let on = match ev.peek()? {
                                Some(Element::Expr(_)) => ev.expect_float("on or off")? != 0.0,
                                _ => true,
                            };
                            if on {
                                ev.warn(
                                    Diagnostic::warning(
                                        "prism::compat::area_illumination",
                                        "`area_illumination on` is not supported: area lights light from their centre",
                                    )
                                    .at(k.span, "ignored")
                                    .help("the soft shadows are POV-Ray's; the diffuse and highlights are as with `area_illumination off`"),
                                );
                            }
                        }
                        // Reported, and the light read on, so that check names every feature.
                        "cylinder" => ev.report(unsupported(k).feature("cylinder light")),
                        "media_interaction" | "media_attenuation" => {
                            ev.report(unsupported(k));
                            if let Some(Element::Expr(_)) = ev.peek()? {
                                ev.expect_float("on or off")?;
                            }
                        }
                        "looks_like" | "projected_through" | "photons" => {
                            return Err(unsupported(k));
                        }
                        _ => match ev.transform_modifier(k)? {
                            Some(t) => move_light(&mut light, &mut spot, &t),
                            None => return Err(ev.unexpected(&el, "light_source", LIGHT_KEYWORDS)),
                        },
                    },
                    _ => return Err(ev.unexpected(&el, "light_source", LIGHT_KEYWORDS)),
                }
            }
            light.kind = match kind {
                LightKindTag::Point => LightKind::Point,
                LightKindTag::Spot => LightKind::Spot(spot),
                LightKindTag::Parallel => LightKind::Parallel {
                    point_at: spot.point_at,
                },
            };
            if let Some(a) = &mut light.area {
                a.adaptive = area_flags.adaptive;
                a.jitter = area_flags.jitter;
                a.circular = area_flags.circular;
                a.orient = area_flags.orient;
            }
            Ok(light)
        })
    }

    fn unexpected_value_in(
        &self,
        v: &Value,
        span: Span,
        block: &str,
        valid: &[&str],
    ) -> Diagnostic {
        Diagnostic::error(
            "prism::eval::unexpected_value",
            format!("unexpected {} in `{block}`", v.kind()),
        )
        .at(span, format!("this is {}", v.kind()))
        .help(format!("`{block}` takes: {}", valid.join(", ")))
    }

    fn global_settings(&mut self, b: &Block) -> EResult<()> {
        self.in_block(b, |ev| {
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Keyword(k) => match k.name {
                        "assumed_gamma" => {
                            let g = ev.expect_float("the assumed gamma")?;
                            if g <= 0.0 {
                                return Err(Diagnostic::error(
                                    "prism::eval::gamma",
                                    format!("assumed_gamma must be positive, found {g}"),
                                )
                                .at(k.span, "here")
                                .help(
                                    "use assumed_gamma 1.0 for linear, physically based colours",
                                ));
                            }
                            ev.scene.settings.assumed_gamma = Some(g);
                        }
                        "ambient_light" => {
                            let c = ev.expect_colour("the ambient light colour")?;
                            ev.scene.settings.ambient_light = c.rgb;
                        }
                        "max_trace_level" => {
                            let n = ev.expect_float("the maximum trace level")?;
                            if n.is_nan() || n < 1.0 {
                                return Err(Diagnostic::error(
                                    "prism::eval::trace_level",
                                    format!("max_trace_level must be at least 1, found {n}"),
                                )
                                .at(k.span, "here"));
                            }
                            ev.scene.settings.max_trace_level = n.min(256.0) as u32;
                        }
                        "adc_bailout" => {
                            ev.scene.settings.adc_bailout =
                                ev.expect_float("the bailout weight")?;
                        }
                        "charset" | "hf_gray_16" | "irid_wavelength" | "max_intersections"
                        | "number_of_waves" | "noise_generator" => {
                            // Settings that change nothing Prism draws: read and ignore.
                            if let Some(Element::Expr(_)) = ev.peek()? {
                                ev.advance();
                            }
                            ev.warn(
                                Diagnostic::warning(
                                    "prism::eval::ignored_setting",
                                    format!("`{}` is ignored by Prism", k.name),
                                )
                                .at(k.span, "ignored"),
                            );
                        }
                        _ => return Err(ev.unexpected(&el, "global_settings", GLOBAL_KEYWORDS)),
                    },
                    Element::Block(bb) if UNSUPPORTED.contains(&bb.keyword.name) => {
                        ev.report(unsupported(&bb.keyword));
                    }
                    _ => return Err(ev.unexpected(&el, "global_settings", GLOBAL_KEYWORDS)),
                }
            }
            Ok(())
        })
    }

    // -----------------------------------------------------------------------------------------
    // Objects
    // -----------------------------------------------------------------------------------------

    fn object_or_light(&mut self, b: &Block) -> EResult<ObjectOrLight> {
        let k = b.keyword.name;
        let src = SourceRef(b.span);
        if k == "object" {
            return self.in_block(b, |ev| {
                // `object { sphere { ... } modifiers }`: an object written out in place.
                if matches!(ev.peek()?, Some(Element::Block(inner)) if is_object_keyword(inner.keyword.name))
                {
                    let Some(Element::Block(inner)) = ev.next()? else {
                        unreachable!("peeked a block");
                    };
                    return match ev.object_or_light(&inner)? {
                        ObjectOrLight::Object(mut o) => {
                            ev.object_modifiers(&mut o, "object")?;
                            Ok(ObjectOrLight::Object(o))
                        }
                        ObjectOrLight::Light(l) => {
                            Ok(ObjectOrLight::Light(ev.light_modifiers_from_object(l)?))
                        }
                    };
                }
                let e = ev.expect_expr("a declared object", "`object { MyObject }`")?;
                match ev.eval(&e)? {
                    Value::Object(o) => {
                        // A copy costs what it holds: the limit counts its primitives, so a
                        // loop that nests a declared object in itself ends.
                        ev.count_objects(o.primitive_count().max(1), b.span)?;
                        let mut o = (*o).clone();
                        ev.object_modifiers(&mut o, "object")?;
                        Ok(ObjectOrLight::Object(Box::new(o)))
                    }
                    Value::Light(l) => {
                        let l = ev.light_modifiers_from_object(*l)?;
                        Ok(ObjectOrLight::Light(l))
                    }
                    other => Err(type_error("an object", &other, e.span())
                        .help("`object { Name }` takes a name declared as an object, like `#declare Name = sphere { 0, 1 }`")),
                }
            });
        }
        self.count_object(b.span)?;
        if k == "mesh" {
            return Ok(ObjectOrLight::Object(Box::new(self.mesh_block(b)?)));
        }
        if k == "mesh2" {
            return Ok(ObjectOrLight::Object(Box::new(self.mesh2_block(b)?)));
        }
        let obj = self.in_block(b, |ev| {
            let mut obj = match k {
                "sphere" => {
                    let c = ev.expect_vector("the sphere's centre")?;
                    ev.skip_comma()?;
                    let r = ev.expect_float("the sphere's radius")?;
                    Object::new(Geometry::Shape(Shape::Sphere(Sphere::new(c, r))), src)
                }
                "plane" => {
                    let e = ev.expect_expr("the plane's normal", "y or <0, 1, 0>")?;
                    let n = ev.vector(&e, "the plane's normal")?;
                    ev.skip_comma()?;
                    let d = ev.expect_float("the plane's distance from the origin")?;
                    let plane = Plane::new(n, d).ok_or_else(|| {
                        Diagnostic::error(
                            "prism::eval::plane_normal",
                            "a plane's normal cannot be <0, 0, 0>",
                        )
                        .at(e.span(), "zero normal")
                        .help("give the direction the plane faces, like y")
                    })?;
                    Object::new(Geometry::Shape(Shape::Plane(plane)), src)
                }
                "box" => {
                    let a = ev.expect_vector("the box's first corner")?;
                    ev.skip_comma()?;
                    let b = ev.expect_vector("the box's opposite corner")?;
                    Object::new(Geometry::Shape(Shape::Box(BoxShape::new(a, b))), src)
                }
                "cylinder" | "cone" => {
                    let (pa, ra, pb, rb) = if k == "cylinder" {
                        let pa = ev.expect_vector("the cylinder's base point")?;
                        ev.skip_comma()?;
                        let pb = ev.expect_vector("the cylinder's cap point")?;
                        ev.skip_comma()?;
                        let r = ev.expect_float("the cylinder's radius")?;
                        (pa, r, pb, r)
                    } else {
                        let pa = ev.expect_vector("the cone's base point")?;
                        ev.skip_comma()?;
                        let ra = ev.expect_float("the cone's base radius")?;
                        ev.skip_comma()?;
                        let pb = ev.expect_vector("the cone's cap point")?;
                        ev.skip_comma()?;
                        let rb = ev.expect_float("the cone's cap radius")?;
                        (pa, ra, pb, rb)
                    };
                    let open = ev.take_flag("open")?;
                    let cone = Cone::new(pa, ra, pb, rb, open).ok_or_else(|| {
                        Diagnostic::error(
                            "prism::eval::degenerate_shape",
                            format!("a {k}'s two ends are the same point"),
                        )
                        .at(b.keyword.span, format!("this {k}"))
                        .help("give the base and the cap different points")
                    })?;
                    Object::new(Geometry::Shape(Shape::Cone(cone)), src)
                }
                "torus" => {
                    let major = ev.expect_float("the torus's major radius")?;
                    ev.skip_comma()?;
                    let minor = ev.expect_float("the torus's minor radius")?;
                    Object::new(Geometry::Shape(Shape::Torus(Torus::new(major, minor))), src)
                }
                "disc" => {
                    let c = ev.expect_vector("the disc's centre")?;
                    ev.skip_comma()?;
                    let e = ev.expect_expr("the disc's normal", "y")?;
                    let n = ev.vector(&e, "the disc's normal")?;
                    ev.skip_comma()?;
                    let r = ev.expect_float("the disc's radius")?;
                    let mut hole = 0.0;
                    if let Some(Element::Comma(_)) = ev.peek()? {
                        ev.advance();
                        hole = ev.expect_float("the disc's hole radius")?;
                    } else if let Some(Element::Expr(_)) = ev.peek()? {
                        hole = ev.expect_float("the disc's hole radius")?;
                    }
                    let disc = Disc::new(c, n, r, hole).ok_or_else(|| {
                        Diagnostic::error(
                            "prism::eval::disc_normal",
                            "a disc's normal cannot be <0, 0, 0>",
                        )
                        .at(e.span(), "zero normal")
                        .help("give the direction the disc faces, like y")
                    })?;
                    Object::new(Geometry::Shape(Shape::Disc(disc)), src)
                }
                "triangle" | "smooth_triangle" => {
                    let smooth = k == "smooth_triangle";
                    let mut corners = [DVec3::ZERO; 3];
                    let mut normals = [DVec3::ZERO; 3];
                    for i in 0..3 {
                        if i > 0 {
                            ev.skip_comma()?;
                        }
                        corners[i] = ev.expect_vector("a corner")?;
                        if smooth {
                            ev.skip_comma()?;
                            normals[i] = ev.expect_vector("the corner's normal")?;
                        }
                    }
                    let tri = Triangle::new(
                        corners[0],
                        corners[1],
                        corners[2],
                        smooth.then_some(normals),
                    )
                    .filter(|t| {
                        let ok = t.normals_consistent();
                        if !ok {
                            ev.warn(
                                Diagnostic::warning(
                                    "prism::eval::inconsistent_normals",
                                    "a smooth_triangle whose normals point to both sides is left out, as POV-Ray leaves it",
                                )
                                .at(b.keyword.span, "inconsistent normals"),
                            );
                        }
                        ok
                    });
                    match tri {
                        Some(t) => Object::new(Geometry::Shape(Shape::Triangle(Box::new(t))), src),
                        None => {
                            // POV-Ray drops a degenerate triangle with a warning.
                            ev.warn(
                                Diagnostic::warning(
                                    "prism::eval::degenerate_triangle",
                                    "a triangle with no area is left out",
                                )
                                .at(b.keyword.span, "degenerate"),
                            );
                            Object::new(Geometry::Csg(CsgOp::Union, Vec::new()), src)
                        }
                    }
                }
                "union" | "merge" | "intersection" | "difference" => {
                    let op = match k {
                        "union" => CsgOp::Union,
                        "merge" => CsgOp::Merge,
                        "intersection" => CsgOp::Intersection,
                        _ => CsgOp::Difference,
                    };
                    Object::new(Geometry::Csg(op, Vec::new()), src)
                }
                _ => unreachable!("object keyword {k}"),
            };
            ev.object_modifiers(&mut obj, k)?;
            if let Geometry::Csg(op, children) = &mut obj.geometry {
                // A left-out triangle; a union of light sources only, which POV-Ray allows
                // (its lights move with it).
                if children.is_empty()
                    && (matches!(k, "triangle" | "smooth_triangle") || !obj.lights.is_empty())
                {
                    return Ok(obj);
                }
                if children.is_empty() {
                    return Err(Diagnostic::error(
                        "prism::eval::empty_csg",
                        format!("`{k}` needs at least one object"),
                    )
                    .at(b.keyword.span, "empty")
                    .help(format!(
                        "put objects inside: `{k} {{ sphere {{ 0, 1 }} box {{ 0, 1 }} }}`"
                    )));
                }
                if matches!(op, CsgOp::Intersection | CsgOp::Difference)
                    && children.len() < 2
                    && *op == CsgOp::Difference
                {
                    // A difference of one object is that object, as in POV-Ray.
                }
            }
            Ok(obj)
        })?;
        Ok(ObjectOrLight::Object(Box::new(obj)))
    }

    fn light_modifiers_from_object(&mut self, mut l: Light) -> EResult<Light> {
        while let Some(el) = self.next()? {
            match &el {
                Element::Block(b) if b.keyword.name == "transform" => {
                    let t = self.transform_block(b)?;
                    l.transform(&t);
                }
                Element::Keyword(k) => match self.transform_modifier(k)? {
                    Some(t) => l.transform(&t),
                    None => {
                        return Err(self.unexpected(
                            &el,
                            "object",
                            &["translate", "rotate", "scale", "matrix", "transform"],
                        ));
                    }
                },
                _ => {
                    return Err(self.unexpected(
                        &el,
                        "object",
                        &["translate", "rotate", "scale", "matrix", "transform"],
                    ));
                }
            }
        }
        Ok(l)
    }

    /// The modifiers of any object (and, in CSG, its child objects), to the end of the block.
    pub(super) fn object_modifiers(&mut self, obj: &mut Object, block: &str) -> EResult<()> {
        let mut texture_seen = false;
        while let Some(el) = self.next()? {
            match &el {
                Element::Block(b) => {
                    let k = b.keyword.name;
                    match k {
                        "transform" => {
                            let t = self.transform_block(b)?;
                            obj.transform(&t);
                        }
                        "pigment" => {
                            let p = self.pigment_block(b)?;
                            self.texture_mut(obj).pigment = p;
                        }
                        "finish" => {
                            let base = obj
                                .texture
                                .as_ref()
                                .map_or(self.defaults.finish, |t| t.finish);
                            let f = self.finish_block(b, base)?;
                            self.texture_mut(obj).finish = f;
                        }
                        "texture" => {
                            if std::mem::replace(&mut texture_seen, true) {
                                // POV-Ray layers a second texture over the first; Prism's
                                // shading has one texture per surface.
                                self.warn(layered_texture(b.keyword.span));
                            }
                            let t = self.texture_block(b, None)?;
                            obj.texture = Some(Arc::new(t));
                        }
                        "interior" => {
                            let base = obj.interior.unwrap_or_default();
                            obj.interior = Some(self.interior_block(b, base)?);
                        }
                        "material" => self.material_block(b, obj)?,
                        "bounded_by" => {
                            // A bounding hint for POV-Ray's own intersection tests; Prism
                            // builds its own bounds. The contents are read and dropped.
                            self.in_block(b, |ev| {
                                while let Some(el) = ev.next()? {
                                    if let Element::Block(inner) = &el
                                        && is_object_keyword(inner.keyword.name)
                                    {
                                        ev.object_or_light(inner)?;
                                    }
                                }
                                Ok(())
                            })?;
                        }
                        _ if is_object_keyword(k) => {
                            let Geometry::Csg(_, children) = &mut obj.geometry else {
                                return Err(Diagnostic::error(
                                    "prism::eval::nested_object",
                                    format!("a `{k}` cannot stand inside a `{block}`"),
                                )
                                .at(b.keyword.span, "an object inside an object")
                                .help(
                                    "combine objects with union { ... }, difference { ... }, ...",
                                ));
                            };
                            match self.object_or_light(b)? {
                                ObjectOrLight::Object(o) => children.push(*o),
                                // A light in a union moves with it, as in POV-Ray.
                                ObjectOrLight::Light(l) => obj.lights.push(l),
                            }
                        }
                        "light_source" if matches!(obj.geometry, Geometry::Csg(..)) => {
                            let l = self.light_block(b, None)?;
                            obj.lights.push(l);
                        }
                        "light_source" => {
                            return Err(Diagnostic::error(
                                "prism::eval::light_in_shape",
                                format!("a light_source cannot stand inside a `{block}`"),
                            )
                            .at(b.span, "here")
                            .help("put the light and the shape in a union to move them together"));
                        }
                        _ if UNSUPPORTED.contains(&k) => self.report(unsupported(&b.keyword)),
                        _ => {
                            return Err(self.unexpected(
                                &Element::Keyword(b.keyword),
                                block,
                                OBJECT_MODIFIERS,
                            ));
                        }
                    }
                }
                Element::Keyword(k) => match k.name {
                    "no_shadow" => obj.flags.no_shadow = true,
                    "no_image" => obj.flags.no_image = true,
                    "no_reflection" => obj.flags.no_reflection = true,
                    "inverse" => obj.flags.inverse = !obj.flags.inverse,
                    "hollow" => {
                        obj.flags.hollow = self.optional_float(1.0).map(super::value::truthy)?;
                    }
                    "double_illuminate" => {
                        obj.flags.double_illuminate = true;
                        self.warn(
                            Diagnostic::warning(
                                "prism::compat::double_illuminate",
                                "`double_illuminate` has no effect in Prism",
                            )
                            .at(k.span, "ignored")
                            .help("Prism lights a surface only on the side that faces the light; POV-Ray also lights the shadow side"),
                        );
                    }
                    "sturm" if matches!(block, "torus") => {}
                    "open" if matches!(obj.geometry, Geometry::Shape(Shape::Cone(_))) => {
                        if let Geometry::Shape(Shape::Cone(c)) = &mut obj.geometry {
                            c.open = true;
                        }
                    }
                    "open" | "sturm" | "smooth" => {
                        return Err(self.unexpected(&el, block, OBJECT_MODIFIERS));
                    }
                    _ => match self.transform_modifier(k)? {
                        Some(t) => obj.transform(&t),
                        None => return Err(self.unexpected(&el, block, OBJECT_MODIFIERS)),
                    },
                },
                _ => return Err(self.unexpected(&el, block, OBJECT_MODIFIERS)),
            }
        }
        Ok(())
    }

    /// The object's own texture, made from the defaults if it has none yet.
    fn texture_mut<'o>(&self, obj: &'o mut Object) -> &'o mut Texture {
        let defaults = &self.defaults;
        Arc::make_mut(obj.texture.get_or_insert_with(|| {
            Arc::new(Texture {
                pigment: defaults.pigment.clone().unwrap_or_default(),
                finish: defaults.finish,
            })
        }))
    }

    /// `material { ... }` in an object: its texture and interior replace the object's.
    fn material_block(&mut self, b: &Block, obj: &mut Object) -> EResult<()> {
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
    fn material_value(&mut self, b: &Block, interior: Option<Interior>) -> EResult<Material> {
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

    // -----------------------------------------------------------------------------------------
    // Textures
    // -----------------------------------------------------------------------------------------

    pub(super) fn texture_block(&mut self, b: &Block, base: Option<Texture>) -> EResult<Texture> {
        self.in_block(b, |ev| {
            let mut t = base.unwrap_or_else(|| Texture {
                pigment: ev.defaults.pigment.clone().unwrap_or_default(),
                finish: ev.defaults.finish,
            });
            let mut first = true;
            let mut uv = false;
            while let Some(el) = ev.next()? {
                let was_first = std::mem::replace(&mut first, false);
                match &el {
                    Element::Keyword(k) if k.name == "uv_mapping" => uv = true,
                    Element::Expr(e) if ev.is_undeclared(e) => {
                        return Err(ev.unexpected(&el, "texture", TEXTURE_KEYWORDS));
                    }
                    Element::Expr(e) if was_first => match ev.eval(e)? {
                        Value::Texture(tex) => t = (*tex).clone(),
                        other => return Err(type_error("a texture", &other, e.span())),
                    },
                    Element::Block(bb) => match bb.keyword.name {
                        "transform" => {
                            let m = ev.transform_block(bb)?;
                            t.transform(&m);
                        }
                        "pigment" => t.pigment = ev.pigment_block(bb)?,
                        "finish" => t.finish = ev.finish_block(bb, t.finish)?,
                        k if UNSUPPORTED.contains(&k) => ev.report(unsupported(&bb.keyword)),
                        _ => {
                            return Err(ev.unexpected(
                                &Element::Keyword(bb.keyword),
                                "texture",
                                TEXTURE_KEYWORDS,
                            ));
                        }
                    },
                    // A patterned texture (`texture { gradient x texture_map { ... } }`)
                    // starts with its pattern: reported as the texture_map it leads to, with
                    // the rest of the block skipped.
                    Element::Keyword(k) if was_first && pigment::is_pattern_keyword(k.name) => {
                        let mut map = None;
                        while let Some(el) = ev.next()? {
                            if let Element::Block(bb) = &el
                                && bb.keyword.name == "texture_map"
                            {
                                map.get_or_insert(bb.keyword);
                            }
                        }
                        ev.report(match map {
                            Some(m) => unsupported(&m),
                            None => unsupported(k).feature("texture_map"),
                        });
                        return Ok(t);
                    }
                    Element::Keyword(k) => match ev.transform_modifier(k)? {
                        Some(m) => t.transform(&m),
                        None => {
                            return Err(ev.unexpected(
                                &el,
                                "texture",
                                &[
                                    "pigment",
                                    "finish",
                                    "translate",
                                    "rotate",
                                    "scale",
                                    "matrix",
                                    "transform",
                                ],
                            ));
                        }
                    },
                    _ => {
                        return Err(ev.unexpected(
                            &el,
                            "texture",
                            &[
                                "pigment",
                                "finish",
                                "translate",
                                "rotate",
                                "scale",
                                "matrix",
                                "transform",
                            ],
                        ));
                    }
                }
            }
            if uv {
                t.pigment.uv = true;
            }
            Ok(t)
        })
    }

    pub(super) fn finish_block(&mut self, b: &Block, base: Finish) -> EResult<Finish> {
        self.in_block(b, |ev| {
            let mut f = base;
            let mut first = true;
            while let Some(el) = ev.next()? {
                let was_first = std::mem::replace(&mut first, false);
                match &el {
                    Element::Expr(e) if ev.is_undeclared(e) => {
                        return Err(ev.unexpected(&el, "finish", FINISH_KEYWORDS));
                    }
                    Element::Expr(e) if was_first => match ev.eval(e)? {
                        Value::Finish(fin) => f = *fin,
                        other => return Err(type_error("a finish", &other, e.span())),
                    },
                    Element::Keyword(k) => match k.name {
                        "ambient" => {
                            let e = ev.expect_expr("the ambient amount", "0.1 or rgb <0.1, 0, 0>")?;
                            f.ambient = colour_of(ev.eval(&e)?, e.span())?.rgb;
                        }
                        "emission" => {
                            let e = ev.expect_expr("the emission", "0.5 or rgb <1, 0.5, 0>")?;
                            f.emission = colour_of(ev.eval(&e)?, e.span())?.rgb;
                        }
                        "diffuse" => f.diffuse = ev.expect_float("the diffuse amount")?,
                        "brilliance" => f.brilliance = ev.expect_float("the brilliance")?,
                        "phong" => f.phong = ev.expect_float("the phong amount")?,
                        "phong_size" => f.phong_size = ev.expect_float("the phong size")?,
                        "specular" => f.specular = ev.expect_float("the specular amount")?,
                        "roughness" => {
                            let r = ev.expect_float("the roughness")?;
                            if r <= 0.0 {
                                return Err(Diagnostic::error(
                                    "prism::eval::roughness",
                                    format!("roughness must be greater than 0, found {r}"),
                                )
                                .at(k.span, "here")
                                .help("small values (0.001) give tight highlights, large (0.5) broad ones"));
                            }
                            f.roughness = r;
                        }
                        "metallic" => f.metallic = ev.optional_float(1.0)?,
                        "conserve_energy" => {
                            f.conserve_energy = ev.optional_float(1.0).map(super::value::truthy)?;
                        }
                        "crand" => {
                            ev.expect_float("the crand amount")?;
                            ev.warn(
                                Diagnostic::warning("prism::eval::ignored", "`crand` is ignored by Prism")
                                    .at(k.span, "ignored"),
                            );
                        }
                        "reflection_exponent" => f.reflection.exponent = ev.expect_float("the reflection exponent")?,
                        "reflection" => {
                            let e = ev.expect_expr("the reflection", "0.3 or rgb <0.3, 0.3, 0.3>")?;
                            let c = colour_of(ev.eval(&e)?, e.span())?.rgb;
                            f.reflection.min = c;
                            f.reflection.max = c;
                        }
                        _ => return Err(ev.unexpected(&el, "finish", FINISH_KEYWORDS)),
                    },
                    Element::Block(bb) if bb.keyword.name == "reflection" => {
                        f.reflection = ev.reflection_block(bb, f.reflection)?;
                    }
                    Element::Block(bb) if UNSUPPORTED.contains(&bb.keyword.name) => {
                        ev.report(unsupported(&bb.keyword));
                    }
                    _ => return Err(ev.unexpected(&el, "finish", FINISH_KEYWORDS)),
                }
            }
            Ok(f)
        })
    }

    /// `reflection { [min,] max [fresnel [on]] [falloff F] [exponent E] [metallic [M]] }`.
    fn reflection_block(&mut self, b: &Block, base: Reflection) -> EResult<Reflection> {
        self.in_block(b, |ev| {
            let mut r = base;
            let mut colours = Vec::new();
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Comma(_) => {}
                    Element::Expr(e) if colours.len() < 2 => {
                        colours.push(colour_of(ev.eval(e)?, e.span())?.rgb);
                    }
                    Element::Keyword(k) => match k.name {
                        "fresnel" => {
                            r.fresnel = ev.optional_float(1.0).map(super::value::truthy)?
                        }
                        "falloff" => r.falloff = ev.expect_float("the falloff")?,
                        "exponent" => r.exponent = ev.expect_float("the exponent")?,
                        "metallic" => r.metallic = ev.optional_float(1.0)?,
                        _ => {
                            return Err(ev.unexpected(
                                &el,
                                "reflection",
                                &["fresnel", "falloff", "exponent", "metallic"],
                            ));
                        }
                    },
                    _ => {
                        return Err(ev.unexpected(
                            &el,
                            "reflection",
                            &["fresnel", "falloff", "exponent", "metallic"],
                        ));
                    }
                }
            }
            match colours.as_slice() {
                [max] if r.fresnel => {
                    r.min = DVec3::ZERO;
                    r.max = *max;
                }
                [only] => {
                    r.min = *only;
                    r.max = *only;
                }
                [min, max] => {
                    r.min = *min;
                    r.max = *max;
                }
                _ => {}
            }
            Ok(r)
        })
    }

    pub(super) fn interior_block(&mut self, b: &Block, base: Interior) -> EResult<Interior> {
        self.in_block(b, |ev| {
            let mut i = base;
            let mut first = true;
            while let Some(el) = ev.next()? {
                let was_first = std::mem::replace(&mut first, false);
                match &el {
                    Element::Expr(e) if ev.is_undeclared(e) => {
                        return Err(ev.unexpected(&el, "interior", INTERIOR_KEYWORDS));
                    }
                    Element::Expr(e) if was_first => match ev.eval(e)? {
                        Value::Interior(int) => i = *int,
                        other => return Err(type_error("an interior", &other, e.span())),
                    },
                    Element::Keyword(k) => match k.name {
                        "ior" => {
                            let v = ev.expect_float("the index of refraction")?;
                            if v <= 0.0 {
                                return Err(Diagnostic::error(
                                    "prism::eval::ior",
                                    format!("an index of refraction must be positive, found {v}"),
                                )
                                .at(k.span, "here")
                                .help("glass is about 1.5, water 1.33, air 1.0"));
                            }
                            i.ior = v;
                        }
                        "fade_distance" => {
                            i.fade_distance = ev.expect_float("the fade distance")?
                        }
                        "fade_power" => i.fade_power = ev.expect_float("the fade power")?,
                        "fade_color" | "fade_colour" => {
                            i.fade_colour = ev.expect_colour("the fade colour")?.rgb
                        }
                        "caustics" | "dispersion" | "dispersion_samples" => {
                            ev.expect_float("a value")?;
                            ev.warn(
                                Diagnostic::warning(
                                    "prism::eval::ignored",
                                    format!("`{}` is ignored by Prism", k.name),
                                )
                                .at(k.span, "ignored"),
                            );
                        }
                        _ => {
                            return Err(ev.unexpected(&el, "interior", INTERIOR_KEYWORDS));
                        }
                    },
                    Element::Block(bb) if UNSUPPORTED.contains(&bb.keyword.name) => {
                        ev.report(unsupported(&bb.keyword));
                    }
                    _ => {
                        return Err(ev.unexpected(&el, "interior", INTERIOR_KEYWORDS));
                    }
                }
            }
            Ok(i)
        })
    }
}

enum ObjectOrLight {
    Object(Box<Object>),
    Light(Light),
}

/// The warning for a second texture where Prism keeps one.
pub(super) fn layered_texture(span: Span) -> Diagnostic {
    Diagnostic::warning(
        "prism::compat::layered_texture",
        "layered textures are not supported: only the last `texture` is used",
    )
    .at(span, "replaces the texture before it")
    .help("write one texture: POV-Ray shows the earlier layers through the filter and transmit of the later ones")
}

fn unsupported(k: &Keyword) -> Diagnostic {
    Diagnostic::error(
        "prism::unsupported::feature",
        format!("`{}` is a POV-Ray feature Prism does not support", k.name),
    )
    .at(k.span, "not supported")
    .feature(k.name)
    .help("see docs/porting.md for what Prism supports and how to work around the rest")
}

pub(super) fn describe(el: &Element) -> String {
    match el {
        Element::Block(b) => format!("a `{}` block", b.keyword.name),
        Element::Keyword(k) => format!("`{}`", k.name),
        Element::Expr(_) => "a value".into(),
        Element::Comma(_) => "`,`".into(),
        Element::Semicolon(_) => "`;`".into(),
        Element::Bracket(_) => "a `[ ... ]` entry".into(),
        Element::Numbers(_) => "a list of vectors".into(),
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

/// Which kind a `light_source` block ends as (its parameters are gathered separately).
#[derive(Clone, Copy)]
enum LightKindTag {
    Point,
    Spot,
    Parallel,
}

/// The area light flags written in a `light_source`, before or after its `area_light`.
#[derive(Clone, Copy, Default)]
struct AreaFlags {
    adaptive: Option<u32>,
    jitter: bool,
    circular: bool,
    orient: bool,
}
