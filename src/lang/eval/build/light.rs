//! `light_source { ... }`: point, spot and parallel lights, area lights.

use glam::DVec3;

use super::super::expr::{colour_of, type_error};
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::unsupported::unsupported;
use crate::geometry::transform::Transform;
use crate::lang::ast::{Block, Element};
use crate::lang::diagnostic::Diagnostic;
use crate::scene::Light;
use crate::scene::light::{AreaLight, LightKind, MAX_AREA_SAMPLES, Spot};

pub(super) const LIGHT_KEYWORDS: &[&str] = &[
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

impl Evaluator<'_> {
    pub(super) fn light_block(&mut self, b: &Block, base: Option<Light>) -> EResult<Light> {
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
