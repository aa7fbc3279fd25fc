//! `light_source { ... }`: point, spot and parallel lights, area lights.

use std::sync::Arc;

use glam::DVec3;

use super::super::expr::{colour_of, type_error};
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::object::{ObjectOrLight, is_object_keyword};
use super::table::{Entry, Table};
use super::unsupported::unsupported;
use crate::diag::{Code, Diagnostic};
use crate::geometry::transform::Transform;
use crate::lang::ast::{Block, Element, Keyword};
use crate::scene::light::{AreaLight, LightKind, MAX_AREA_SAMPLES, Spot};
use crate::scene::{Light, Object};

/// The light's keywords (and its transforms).
pub(super) const LIGHT: Table<LightParts> = Table {
    block: "light_source",
    transforms: true,
    entries: &[
        Entry::takes("shadowless", |_, _, l| {
            l.light.shadowless = true;
            Ok(())
        }),
        Entry::takes("area_light", area_light),
        Entry::takes("adaptive", |ev, _, l| {
            let n = ev.expect_float("the adaptive level")?;
            l.area.adaptive = Some(n.clamp(0.0, 64.0) as u32);
            Ok(())
        }),
        // POV-Ray accepts the area flags on any light, before or after `area_light`, and
        // ignores them without one.
        Entry::takes("jitter", |_, _, l| {
            l.area.jitter = true;
            Ok(())
        }),
        Entry::takes("circular", |_, _, l| {
            l.area.circular = true;
            Ok(())
        }),
        Entry::takes("orient", |_, _, l| {
            l.area.orient = true;
            Ok(())
        }),
        Entry::takes("spotlight", |_, _, l| {
            l.kind = LightKindTag::Spot;
            Ok(())
        }),
        Entry::takes("parallel", |_, _, l| {
            l.kind = LightKindTag::Parallel;
            Ok(())
        }),
        Entry::takes("point_at", spot_parameter),
        Entry::takes("radius", spot_parameter),
        Entry::takes("falloff", spot_parameter),
        Entry::takes("tightness", spot_parameter),
        Entry::takes("fade_distance", |ev, _, l| {
            l.light.fade_distance = ev.expect_float("the fade distance")?;
            Ok(())
        }),
        Entry::takes("fade_power", |ev, _, l| {
            l.light.fade_power = ev.expect_float("the fade power")?;
            Ok(())
        }),
        Entry::takes("area_illumination", |ev, k, _| {
            let on = match ev.peek()? {
                Some(Element::Expr(_)) => ev.expect_float("on or off")? != 0.0,
                _ => true,
            };
            if on {
                ev.warn(
                    Diagnostic::warning(
                        Code::CompatAreaIllumination,
                        "`area_illumination on` is not supported: area lights light from their centre",
                    )
                    .at(k.span, "ignored")
                    .help("the soft shadows are POV-Ray's; the diffuse and highlights are as with `area_illumination off`"),
                );
            }
            Ok(())
        }),
        // Reported, and the light read on, so that check names every feature.
        Entry::reported("cylinder", |ev, k, _| {
            ev.report(unsupported(k).feature("cylinder light"));
            Ok(())
        }),
        Entry::reported("media_interaction", media_setting),
        Entry::reported("media_attenuation", media_setting),
        Entry::reported("projected_through", |_, k, _| Err(unsupported(k))),
        Entry::reported("photons", |_, k, _| Err(unsupported(k))),
    ],
};

/// What the light's errors say it takes: its colour first.
fn light_takes() -> Vec<&'static str> {
    std::iter::once("color").chain(LIGHT.takes()).collect()
}

/// `point_at`, `radius`, `falloff`, `tightness`: kept for the kind the block ends with.
fn spot_parameter(ev: &mut Evaluator<'_>, k: &Keyword, l: &mut LightParts) -> EResult<()> {
    if matches!(l.kind, LightKindTag::Point) {
        // POV-Ray 3.7 stops with "cannot be used with standard light source" here; Prism
        // keeps the value for the kind named later.
        ev.warn(
            Diagnostic::warning(
                Code::CompatSpotOrder,
                format!(
                    "`{}` before `spotlight` or `parallel`: POV-Ray 3.7 refuses this order",
                    k.name
                ),
            )
            .at(k.span, "Prism applies it, POV-Ray would not read the scene")
            .help("write `spotlight` (or `parallel`) before `point_at`, `radius`, `falloff` and `tightness`"),
        );
    }
    if k.name == "point_at" {
        l.spot.point_at = ev.expect_vector("the point the light aims at")?;
        return Ok(());
    }
    let v = ev.expect_float("a spotlight angle")?;
    match k.name {
        "radius" => l.spot.radius = v,
        "falloff" => l.spot.falloff = v,
        _ => l.spot.tightness = v,
    }
    Ok(())
}

/// `area_light A, B, N1, N2`.
fn area_light(ev: &mut Evaluator<'_>, _: &Keyword, l: &mut LightParts) -> EResult<()> {
    let a = ev.expect_vector("the area light's first axis")?;
    ev.skip_comma()?;
    let b = ev.expect_vector("the area light's second axis")?;
    ev.skip_comma()?;
    let count = |ev: &mut Evaluator<'_>, what: &str| -> EResult<u32> {
        let e = ev.expect_expr(what, "5")?;
        let n = ev.float(&e, what)?;
        if !(1.0..=MAX_AREA_SAMPLES as f64).contains(&n.trunc()) {
            return Err(Diagnostic::error(
                Code::EvalAreaLightSamples,
                format!("an area light takes 1 to {MAX_AREA_SAMPLES} samples per side, found {n}"),
            )
            .at(e.span(), "this count"));
        }
        Ok(n as u32)
    };
    let n1 = count(ev, "the samples along the first axis")?;
    ev.skip_comma()?;
    let n2 = count(ev, "the samples along the second axis")?;
    l.light.area = Some(AreaLight {
        a,
        b,
        n1,
        n2,
        adaptive: None,
        jitter: false,
        circular: false,
        orient: false,
    });
    Ok(())
}

/// `media_interaction` and `media_attenuation`, with their optional on or off.
fn media_setting(ev: &mut Evaluator<'_>, k: &Keyword, _: &mut LightParts) -> EResult<()> {
    ev.report(unsupported(k));
    if let Some(Element::Expr(_)) = ev.peek()? {
        ev.expect_float("on or off")?;
    }
    Ok(())
}

impl Evaluator<'_> {
    pub(super) fn light_block(&mut self, b: &Block, base: Option<Light>) -> EResult<Light> {
        self.in_block(b, |ev| {
            let light = match base {
                Some(l) => l,
                None => {
                    let first = ev.expect_expr("the light's position", "<10, 20, -10>")?;
                    match ev.eval(&first)? {
                        Value::Light(l) => (*l).clone(),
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
            let mut l = LightParts::new(light);
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Comma(_) => {}
                    Element::Expr(e) => {
                        // The colour: `color rgb 1`, a declared colour, or a float (grey, as
                        // POV-Ray promotes it: `light_source { <10, 50, -30>, 1 }`).
                        match ev.eval(e)? {
                            v @ (Value::Colour(_) | Value::Vector(_) | Value::Float(_)) => {
                                l.light.colour = colour_of(v, e.span())?.rgb;
                            }
                            other => {
                                return Err(ev.unexpected_value_in(
                                    &other,
                                    e.span(),
                                    LIGHT.block,
                                    &light_takes(),
                                ));
                            }
                        }
                    }
                    Element::Block(bb) if bb.keyword.name == "transform" => {
                        let t = ev.transform_block(bb)?;
                        l.transform(&t);
                    }
                    Element::Block(bb) if bb.keyword.name == "looks_like" => {
                        if l.light.looks_like.is_some() {
                            return Err(Diagnostic::error(
                                Code::EvalUnexpectedKeyword,
                                "a light_source takes one looks_like",
                            )
                            .at(bb.keyword.span, "a second looks_like")
                            .help("put the shapes in one union inside a single looks_like"));
                        }
                        let o = ev.looks_like_block(bb, l.light.position)?;
                        l.light.looks_like = Some(Arc::new(o));
                    }
                    Element::Block(bb)
                        if matches!(bb.keyword.name, "photons" | "projected_through") =>
                    {
                        ev.report(unsupported(&bb.keyword));
                    }
                    Element::Keyword(k) => match LIGHT.get(k.name) {
                        Some(read) => read(ev, k, &mut l)?,
                        None => match ev.transform_modifier(k)? {
                            Some(t) => l.transform(&t),
                            None => {
                                return Err(ev.unexpected(&el, LIGHT.block, &light_takes()));
                            }
                        },
                    },
                    _ => return Err(ev.unexpected(&el, LIGHT.block, &light_takes())),
                }
            }
            Ok(l.finish())
        })
    }
}

impl Evaluator<'_> {
    /// `looks_like { OBJECT [modifiers] }`: the object, moved to the light's position before
    /// the modifiers written after it (as POV-Ray does), casting no shadow.
    fn looks_like_block(&mut self, b: &Block, position: DVec3) -> EResult<Object> {
        self.in_block(b, |ev| {
            let mut o = match ev.next()? {
                Some(Element::Block(inner)) if is_object_keyword(inner.keyword.name) => {
                    match ev.object_or_light(&inner)? {
                        ObjectOrLight::Object(o) => *o,
                        ObjectOrLight::Light(_) => {
                            return Err(Diagnostic::error(
                                Code::EvalLightInShape,
                                "a light_source cannot look like a light_source",
                            )
                            .at(inner.keyword.span, "a light here")
                            .help("give looks_like an object, like sphere { 0, 0.2 }"));
                        }
                    }
                }
                Some(Element::Expr(e)) => match ev.eval(&e)? {
                    Value::Object(o) => {
                        ev.count_objects(o.primitive_count().max(1), b.span)?;
                        (*o).clone()
                    }
                    other => {
                        return Err(type_error("an object", &other, e.span())
                            .help("looks_like takes an object, like looks_like { Lamp }"));
                    }
                },
                Some(el) => return Err(ev.unexpected(&el, "looks_like", &["an object"])),
                None => {
                    return Err(
                        Diagnostic::error(Code::EvalExpectedValue, "looks_like is empty")
                            .at(b.span, "no object in it")
                            .help(
                                "give looks_like an object, like looks_like { sphere { 0, 0.2 } }",
                            ),
                    );
                }
            };
            o.transform(&Transform::translate(position));
            ev.object_modifiers(&mut o, "looks_like")?;
            o.flags.no_shadow = true;
            Ok(o)
        })
    }
}

/// A light being read. POV-Ray takes a light's modifiers in any order: the spot parameters and
/// area flags are kept aside (the aim moving with the light's transforms) and applied to the
/// kind and area the block ends with.
pub(super) struct LightParts {
    light: Light,
    spot: Spot,
    kind: LightKindTag,
    area: AreaFlags,
}

impl LightParts {
    /// A declared light's parts, to be modified (or a new light's, as `Light::default`).
    fn new(mut light: Light) -> Self {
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
        let area = light.area.map_or(AreaFlags::default(), |a| AreaFlags {
            adaptive: a.adaptive,
            jitter: a.jitter,
            circular: a.circular,
            orient: a.orient,
        });
        LightParts {
            light,
            spot,
            kind,
            area,
        }
    }

    /// Moves the light and its aim.
    fn transform(&mut self, t: &Transform) {
        self.light.transform(t);
        self.spot.point_at = t.point(self.spot.point_at);
    }

    /// The light the block ends with.
    fn finish(self) -> Light {
        let LightParts {
            mut light,
            spot,
            kind,
            area,
        } = self;
        light.kind = match kind {
            LightKindTag::Point => LightKind::Point,
            LightKindTag::Spot => LightKind::Spot(spot),
            LightKindTag::Parallel => LightKind::Parallel {
                point_at: spot.point_at,
            },
        };
        if let Some(a) = &mut light.area {
            a.adaptive = area.adaptive;
            a.jitter = area.jitter;
            a.circular = area.circular;
            a.orient = area.orient;
        }
        light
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
