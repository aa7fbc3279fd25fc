//! From a scene to render-ready data: every primitive in world terms (its shape in object space,
//! the transform, the world bounds), materials shared by index, a BVH over the finite primitives,
//! and the plan. Everything per object that a ray would otherwise recompute is computed here.

use std::collections::HashMap;
use std::sync::Arc;

use glam::DVec3;

use super::intersect::{Csg, Leaf, Part};
use super::plan::Plan;
use super::sampling::Antialias;
use crate::accel::bvh::Bvh;
use crate::geometry::Shape;
use crate::math::Aabb;
use crate::scene::fog::Fog;
use crate::scene::sky::{Sky, background_seen};
use crate::scene::{
    Camera, CsgOp, Geometry, Interior, Light, Object, ObjectFlags, Scene, Settings, Texture,
};

/// A top-level primitive ready to intersect: one shape, or solid geometry over parts.
#[derive(Clone, Debug)]
pub struct Prim {
    pub part: Part,
    pub flags: ObjectFlags,
    pub bounds: Aabb,
    /// Every surface of it is opaque: light never passes.
    pub opaque: bool,
    /// The object is clipped: its box (the clipping objects' boxes intersected in) may be
    /// smaller than where its surface shows (a height field's inside goes below its box), and
    /// POV-Ray tests a ray against each object's own box before the object: a ray that misses
    /// the box sees nothing of it.
    pub cull: bool,
}

#[derive(Clone, Debug)]
pub struct Material {
    pub texture: Arc<Texture>,
    /// Some layer has no filter or transmit anywhere in its pigment: light never passes.
    pub opaque: bool,
    /// The top layer may let what is under it show: the layers below, or what is behind.
    pub see_through: bool,
}

#[derive(Debug)]
pub struct Prepared {
    pub camera: Camera,
    pub lights: Vec<Light>,
    pub prims: Vec<Prim>,
    pub materials: Vec<Material>,
    pub interiors: Vec<Interior>,
    /// Over the finite primitives; item `i` is `finite[i]`.
    pub bvh: Bvh,
    pub finite: Vec<u32>,
    pub infinite: Vec<u32>,
    /// The background as a miss sees it without a sky (`sky::background_seen`).
    pub background: DVec3,
    /// The sky sphere over the background, when the scene has one.
    pub sky: Option<Sky>,
    /// The scene's fogs (none: no fog code runs).
    pub fogs: Vec<Fog>,
    pub settings: Settings,
    pub plan: Plan,
    /// Interiors of the objects that contain the camera, outermost first.
    pub camera_interiors: Vec<u32>,
    pub legacy_opacity: bool,
}

/// Something in the scene Prism cannot render.
#[derive(Debug, Clone, PartialEq)]
pub struct PrepareError {
    pub message: String,
    pub source: crate::diag::SourceRef,
}

struct Builder {
    prims: Vec<Prim>,
    materials: Vec<Material>,
    material_ids: HashMap<*const Texture, u32>,
    interiors: Vec<Interior>,
    default_texture: Arc<Texture>,
    /// The bounds (`bounded_by`) of the unions being laid out as separate primitives, with their
    /// extents: each primitive inside is tested only along rays in every one of them.
    bounds: Vec<(Part, Aabb)>,
}

impl Builder {
    fn material(&mut self, t: &Arc<Texture>) -> u32 {
        let key = Arc::as_ptr(t);
        if let Some(&id) = self.material_ids.get(&key) {
            return id;
        }
        let id = self.materials.len() as u32;
        self.materials.push(Material {
            texture: t.clone(),
            opaque: t.is_opaque(),
            see_through: t.is_see_through(),
        });
        self.material_ids.insert(key, id);
        id
    }

    fn interior(&mut self, i: Interior) -> u32 {
        self.interiors.push(i);
        (self.interiors.len() - 1) as u32
    }

    /// The interior an object's parts have: its own (hollow if it or an object around it is),
    /// or the one it inherits.
    fn own_interior(&mut self, obj: &Object, inherited: Option<u32>, hollow: bool) -> Option<u32> {
        match obj.interior {
            Some(i) => Some(self.interior(Interior { hollow, ..i })),
            None => inherited,
        }
    }

    /// Adds an object as top-level primitives: a union's parts each become one (so the BVH
    /// sees them), other solid geometry one primitive over its parts.
    ///
    /// A part without a texture of its own takes the nearest enclosing object's (`inherited`),
    /// as POV-Ray fills in the textures a CSG's or a declared object's parts lack.
    fn add(
        &mut self,
        obj: &Object,
        inherited: Textures,
        inherited_interior: Option<u32>,
        flags: ObjectFlags,
    ) {
        let flags = merge_flags(flags, obj.flags);
        if let Geometry::Csg(CsgOp::Union, children) = &obj.geometry
            && !flags.inverse
            && obj.clip.is_empty()
        {
            let texture = inherited.under(obj);
            let interior = self.own_interior(obj, inherited_interior, flags.hollow);
            // A bound around the union bounds each of its parts: whether a ray is in it does
            // not depend on the part.
            let bound = self.bound_part(obj);
            let pushed = bound.is_some();
            if let Some(b) = bound {
                let extent = obj
                    .bound
                    .iter()
                    .map(Object::bounds)
                    .fold(Aabb::EMPTY, Aabb::union);
                self.bounds.push((b, extent));
            }
            for c in children {
                self.add(c, texture, interior, flags);
            }
            if pushed {
                self.bounds.pop();
            }
            return;
        }
        let mut part = self.part(obj, inherited, inherited_interior, false, flags.hollow);
        let mut bounds = obj.bounds();
        for (b, extent) in self.bounds.iter().rev() {
            part = Part::Csg(Csg {
                op: CsgOp::Bound,
                parts: vec![part, b.clone()],
            });
            bounds = bounds.intersect(*extent);
        }
        let mut opaque = true;
        part.for_each_leaf(&mut |l| opaque &= self.materials[l.material as usize].opaque);
        self.prims.push(Prim {
            part,
            // The inverse flag lives in the parts; the rest applies to the whole object.
            flags: ObjectFlags {
                inverse: false,
                ..flags
            },
            bounds,
            opaque,
            cull: !obj.clip.is_empty(),
        });
    }

    /// An object as a part of solid geometry (or a primitive on its own).
    fn part(
        &mut self,
        obj: &Object,
        inherited: Textures,
        inherited_interior: Option<u32>,
        flip: bool,
        hollow: bool,
    ) -> Part {
        let part = self.unbounded_part(obj, inherited, inherited_interior, flip, hollow);
        match self.bound_part(obj) {
            Some(bound) => Part::Csg(Csg {
                op: CsgOp::Bound,
                parts: vec![part, bound],
            }),
            None => part,
        }
    }

    /// The object's `bounded_by` as one part (a union of the bounding objects), or `None`
    /// where it has none or it cannot matter: where everything the object has lies inside one
    /// convex bounding shape, every ray that meets the object meets the bound or starts in it.
    fn bound_part(&mut self, obj: &Object) -> Option<Part> {
        if obj.bound.is_empty() {
            return None;
        }
        let extent = obj.unbounded_bounds();
        let convex_around = |b: &Object| {
            let convex = matches!(
                &b.geometry,
                Geometry::Shape(Shape::Sphere(_) | Shape::Box(_))
            ) && !b.flags.inverse
                && b.clip.is_empty();
            convex
                && extent.min.is_finite()
                && extent.max.is_finite()
                && (0..8).all(|i| {
                    let pick = |a: usize| {
                        if i >> a & 1 == 0 {
                            extent.min[a]
                        } else {
                            extent.max[a]
                        }
                    };
                    b.inside(DVec3::new(pick(0), pick(1), pick(2)))
                })
        };
        if obj.bound.iter().any(convex_around) {
            return None;
        }
        let parts = obj
            .bound
            .iter()
            .map(|b| self.part(b, Textures::default(), None, false, false))
            .collect();
        Some(Part::Csg(Csg {
            op: CsgOp::Union,
            parts,
        }))
    }

    /// An object as a part, before what bounds it.
    fn unbounded_part(
        &mut self,
        obj: &Object,
        inherited: Textures,
        inherited_interior: Option<u32>,
        flip: bool,
        hollow: bool,
    ) -> Part {
        let part = self.unclipped_part(obj, inherited, inherited_interior, flip, hollow);
        if obj.clip.is_empty() {
            return part;
        }
        // `clipped_by`: the part's surface inside every clipping object; those are never
        // inverted with the part, and lend it nothing but their insides.
        let mut parts = vec![part];
        for c in &obj.clip {
            parts.push(self.part(c, Textures::default(), inherited_interior, false, hollow));
        }
        Part::Csg(Csg {
            op: CsgOp::Clip,
            parts,
        })
    }

    /// An object as a part, before what clips it.
    fn unclipped_part(
        &mut self,
        obj: &Object,
        inherited: Textures,
        inherited_interior: Option<u32>,
        flip: bool,
        hollow: bool,
    ) -> Part {
        let textures = inherited.under(obj);
        let hollow = hollow || obj.flags.hollow;
        let plain = Interior {
            hollow,
            ..Interior::default()
        };
        let interior = self.own_interior(obj, inherited_interior, hollow);
        let inverse = obj.flags.inverse != flip;
        match &obj.geometry {
            Geometry::Shape(shape) => {
                let texture = textures.outer.unwrap_or(&self.default_texture).clone();
                let material = self.material(&texture);
                let inside_material = textures.inner.map(|t| self.material(t));
                let interior = match interior {
                    Some(i) => i,
                    None => self.interior(plain),
                };
                let slot_materials = obj.mesh_textures.iter().map(|t| self.material(t)).collect();
                let needs_uv = texture.uses_uv()
                    || textures.inner.is_some_and(|t| t.uses_uv())
                    || obj.mesh_textures.iter().any(|t| t.uses_uv());
                Part::Leaf(Leaf {
                    shape: shape
                        .seen_through(&obj.transform)
                        .unwrap_or_else(|| shape.clone()),
                    xform: (!obj.transform.is_identity()).then_some(obj.transform),
                    material,
                    inside_material,
                    slot_materials,
                    interior,
                    inverse,
                    needs_uv,
                })
            }
            Geometry::Csg(op, children) => {
                // An object with no interior of its own gives its parts one shared interior, as
                // POV-Ray's CSG does.
                let interior = interior.or_else(|| Some(self.interior(plain)));
                // A difference is an intersection with the later parts inverted; an inverted
                // CSG inverts every part and swaps union for intersection, intersection for merge.
                let (op, parts): (CsgOp, Vec<Part>) = match op {
                    CsgOp::Difference => (
                        CsgOp::Intersection,
                        children
                            .iter()
                            .enumerate()
                            .map(|(i, c)| {
                                self.part(c, textures, interior, (i > 0) != inverse, hollow)
                            })
                            .collect(),
                    ),
                    _ => (
                        *op,
                        children
                            .iter()
                            .map(|c| self.part(c, textures, interior, inverse, hollow))
                            .collect(),
                    ),
                };
                let op = match (op, inverse) {
                    (CsgOp::Union | CsgOp::Merge, true) => CsgOp::Intersection,
                    (CsgOp::Intersection, true) => CsgOp::Merge,
                    (op, _) => op,
                };
                Part::Csg(Csg { op, parts })
            }
        }
    }
}

/// The textures a part takes from the objects around it where it has none of its own: POV-Ray
/// fills in a CSG's or a declared object's parts' missing textures, and interior textures alike.
#[derive(Clone, Copy, Default)]
struct Textures<'a> {
    outer: Option<&'a Arc<Texture>>,
    inner: Option<&'a Arc<Texture>>,
}

impl<'a> Textures<'a> {
    /// The textures of `obj`, inside these.
    fn under(self, obj: &'a Object) -> Textures<'a> {
        Textures {
            outer: obj.texture.as_ref().or(self.outer),
            inner: obj.interior_texture.as_ref().or(self.inner),
        }
    }
}

fn merge_flags(outer: ObjectFlags, own: ObjectFlags) -> ObjectFlags {
    ObjectFlags {
        no_shadow: outer.no_shadow || own.no_shadow,
        no_image: outer.no_image || own.no_image,
        no_reflection: outer.no_reflection || own.no_reflection,
        inverse: outer.inverse != own.inverse,
        hollow: outer.hollow || own.hollow,
        double_illuminate: outer.double_illuminate || own.double_illuminate,
    }
}

/// Prepares a scene for rendering with antialiasing `aa` (which the plan reports).
pub fn prepare(scene: &Scene, aa: &Antialias) -> Result<Prepared, PrepareError> {
    let mut b = Builder {
        prims: Vec::new(),
        materials: Vec::new(),
        material_ids: HashMap::new(),
        interiors: Vec::new(),
        default_texture: Arc::new(Texture::default()),
        bounds: Vec::new(),
    };
    for obj in &scene.objects {
        b.add(obj, Textures::default(), None, ObjectFlags::default());
    }
    let mut finite = Vec::new();
    let mut infinite = Vec::new();
    let mut boxes = Vec::new();
    for (i, p) in b.prims.iter().enumerate() {
        if p.bounds.is_finite() && !p.bounds.is_empty() {
            finite.push(i as u32);
            boxes.push(p.bounds);
        } else {
            infinite.push(i as u32);
        }
    }
    let bvh = Bvh::build(&boxes);
    let camera_interiors = b
        .prims
        .iter()
        .filter(|p| p.part.inside(scene.camera.location))
        .map(|p| p.part.first_interior())
        .collect();
    let plan = make_plan(scene, &b, aa);
    let bg = scene.background;
    Ok(Prepared {
        camera: scene.camera,
        lights: scene.lights.clone(),
        background: background_seen(bg, scene.settings.legacy_opacity()),
        fogs: scene.fogs.clone(),
        sky: scene.sky_sphere.as_ref().map(|s| Sky {
            sphere: s.clone(),
            background: bg,
            legacy: scene.settings.legacy_opacity(),
        }),
        prims: b.prims,
        materials: b.materials,
        interiors: b.interiors,
        bvh,
        finite,
        infinite,
        settings: scene.settings.clone(),
        plan,
        camera_interiors,
        legacy_opacity: scene.settings.legacy_opacity(),
    })
}

fn make_plan(scene: &Scene, b: &Builder, aa: &Antialias) -> Plan {
    let casters = b.prims.iter().filter(|p| !p.flags.no_shadow).count();
    let shadow_lights = scene
        .lights
        .iter()
        .map(|l| !l.shadowless && casters > 0)
        .collect();
    let transparent_shadows = b.prims.iter().any(|p| !p.flags.no_shadow && !p.opaque);
    let reflection = b.materials.iter().any(|m| {
        m.texture
            .all_layers()
            .iter()
            .any(|l| !l.finish.reflection.is_none())
    });
    let transmission = b.materials.iter().any(|m| m.see_through);
    let mut refraction = false;
    for p in &b.prims {
        p.part.for_each_leaf(&mut |l| {
            refraction |= !b.materials[l.material as usize].opaque
                && b.interiors[l.interior as usize].ior != 1.0;
        });
    }
    let highlights = b.materials.iter().any(|m| {
        m.texture
            .all_layers()
            .iter()
            .any(|l| l.finish.phong != 0.0 || l.finish.specular != 0.0)
    });
    let area_lights = scene
        .lights
        .iter()
        .filter(|l| !l.shadowless && casters > 0)
        .filter_map(|l| l.area.map(|a| (a.n1 * a.n2, a.adaptive)))
        .collect();
    Plan {
        fog: !scene.fogs.is_empty(),
        sky: scene.sky_sphere.is_some(),
        area_lights,
        max_trace_level: scene.settings.max_trace_level,
        adc_bailout: scene.settings.adc_bailout,
        shadow_lights,
        transparent_shadows,
        reflection,
        transmission,
        refraction,
        highlights,
        aa: *aa,
        light_count: scene.lights.len(),
        shadowless_lights: scene.lights.iter().filter(|l| l.shadowless).count(),
        object_count: b.prims.len(),
        no_shadow_objects: b.prims.len() - casters,
    }
}
