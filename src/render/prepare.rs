//! From a scene to render-ready data: every primitive in world terms (its shape in object space,
//! the transform, the world bounds), materials shared by index, a BVH over the finite primitives,
//! and the plan. Everything per object that a ray would otherwise recompute is computed here.

use std::collections::HashMap;
use std::sync::Arc;

use glam::DVec3;

use super::plan::Plan;
use crate::accel::bvh::Bvh;
use crate::geometry::Shape;
use crate::geometry::transform::Transform;
use crate::math::Aabb;
use crate::scene::{
    Camera, CsgOp, Geometry, Interior, Light, Object, ObjectFlags, Scene, Settings, Texture,
};

/// A primitive ready to intersect.
#[derive(Clone, Debug)]
pub struct Prim {
    pub shape: Shape,
    /// `None` when the shape is already in world space.
    pub xform: Option<Transform>,
    pub material: u32,
    pub interior: u32,
    pub flags: ObjectFlags,
    pub bounds: Aabb,
}

#[derive(Clone, Debug)]
pub struct Material {
    pub texture: Arc<Texture>,
    /// No filter or transmit anywhere in the pigment: light never passes.
    pub opaque: bool,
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
    /// The background as a miss sees it: POV-Ray composites its transmit over black.
    pub background: DVec3,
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
    pub source: crate::lang::source::SourceRef,
}

struct Builder {
    prims: Vec<Prim>,
    materials: Vec<Material>,
    material_ids: HashMap<*const Texture, u32>,
    interiors: Vec<Interior>,
    default_texture: Arc<Texture>,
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
            opaque: t.pigment.is_opaque(),
        });
        self.material_ids.insert(key, id);
        id
    }

    fn interior(&mut self, i: Interior) -> u32 {
        self.interiors.push(i);
        (self.interiors.len() - 1) as u32
    }

    /// Adds an object's primitives, inheriting the enclosing CSG's interior and flags.
    fn add(
        &mut self,
        obj: &Object,
        inherited_interior: Option<u32>,
        flags: ObjectFlags,
    ) -> Result<(), PrepareError> {
        let flags = ObjectFlags {
            no_shadow: flags.no_shadow || obj.flags.no_shadow,
            no_image: flags.no_image || obj.flags.no_image,
            no_reflection: flags.no_reflection || obj.flags.no_reflection,
            inverse: flags.inverse != obj.flags.inverse,
            hollow: flags.hollow || obj.flags.hollow,
            double_illuminate: flags.double_illuminate || obj.flags.double_illuminate,
        };
        let interior = match (obj.interior, inherited_interior) {
            (Some(i), _) => Some(self.interior(i)),
            (None, inherited) => inherited,
        };
        match &obj.geometry {
            Geometry::Shape(shape) => {
                let texture = obj
                    .texture
                    .clone()
                    .unwrap_or_else(|| self.default_texture.clone());
                let material = self.material(&texture);
                let interior = match interior {
                    Some(i) => i,
                    None => self.interior(Interior::default()),
                };
                let xform = (!obj.transform.is_identity()).then_some(obj.transform);
                let local = shape.bounds();
                let bounds = match &xform {
                    Some(t) => t.bounds(&local),
                    None => local,
                };
                self.prims.push(Prim {
                    shape: shape.clone(),
                    xform,
                    material,
                    interior,
                    flags,
                    bounds,
                });
                Ok(())
            }
            Geometry::Csg(CsgOp::Union, children) => {
                for c in children {
                    self.add(c, interior, flags)?;
                }
                Ok(())
            }
            Geometry::Csg(op, _) => Err(PrepareError {
                message: format!(
                    "`{}` is not supported by this build of Prism yet",
                    csg_name(*op)
                ),
                source: obj.source,
            }),
        }
    }
}

fn csg_name(op: CsgOp) -> &'static str {
    match op {
        CsgOp::Union => "union",
        CsgOp::Merge => "merge",
        CsgOp::Intersection => "intersection",
        CsgOp::Difference => "difference",
    }
}

/// Prepares a scene for rendering with `supersample` x `supersample` samples per pixel.
pub fn prepare(scene: &Scene, supersample: u32) -> Result<Prepared, PrepareError> {
    let mut b = Builder {
        prims: Vec::new(),
        materials: Vec::new(),
        material_ids: HashMap::new(),
        interiors: Vec::new(),
        default_texture: Arc::new(Texture::default()),
    };
    for obj in &scene.objects {
        b.add(obj, None, ObjectFlags::default())?;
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
        .filter(|p| {
            let local = p.xform.as_ref().map_or(scene.camera.location, |t| {
                t.inv_point(scene.camera.location)
            });
            p.shape.inside(local) != p.flags.inverse && !matches!(p.shape, Shape::Plane(_))
        })
        .map(|p| p.interior)
        .collect();
    let plan = make_plan(scene, &b, supersample);
    let bg = scene.background;
    Ok(Prepared {
        camera: scene.camera,
        lights: scene.lights.clone(),
        background: bg.rgb * (1.0 - bg.transmit),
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

fn make_plan(scene: &Scene, b: &Builder, supersample: u32) -> Plan {
    let casters = b.prims.iter().filter(|p| !p.flags.no_shadow).count();
    let shadow_lights = scene
        .lights
        .iter()
        .map(|l| !l.shadowless && casters > 0)
        .collect();
    let transparent_shadows = b
        .prims
        .iter()
        .any(|p| !p.flags.no_shadow && !b.materials[p.material as usize].opaque);
    let reflection = b
        .materials
        .iter()
        .any(|m| !m.texture.finish.reflection.is_none());
    let transmission = b.materials.iter().any(|m| !m.opaque);
    let refraction = b.prims.iter().any(|p| {
        !b.materials[p.material as usize].opaque && b.interiors[p.interior as usize].ior != 1.0
    });
    let highlights = b
        .materials
        .iter()
        .any(|m| m.texture.finish.phong != 0.0 || m.texture.finish.specular != 0.0);
    Plan {
        shadow_lights,
        transparent_shadows,
        reflection,
        transmission,
        refraction,
        highlights,
        supersample: supersample.max(1),
        light_count: scene.lights.len(),
        shadowless_lights: scene.lights.iter().filter(|l| l.shadowless).count(),
        object_count: b.prims.len(),
        no_shadow_objects: b.prims.len() - casters,
    }
}
