//! The recursive (Whitted) trace, as POV-Ray 3.7 defines it: nearest hit, local lighting with a
//! shadow ray per light, then transmitted (refracted, or straight on through ior 1) and reflected
//! rays, to `max_trace_level`, pruned by `adc_bailout`. The plan says which of these exist.

use glam::DVec3;

use super::intersect::Hit;
use super::optics::{fresnel, reflect_above, refract};
use super::prepare::{Prepared, Prim};
use super::shading;
use super::stats::Stats;
use crate::accel::bvh::Visit;
use crate::math::{Ray, offset_distance, offset_point};
use crate::scene::colour::grey;
use crate::scene::fog;
use crate::scene::light::LightKind;
use crate::scene::texture::Seen;
use crate::scene::{Light, Reflection, Rgbft};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RayKind {
    Camera,
    Reflected,
    Refracted,
    Shadow,
}

/// The interiors a ray is inside, innermost last (POV-Ray's per-ray container list).
#[derive(Clone, Copy, Debug, Default)]
pub struct Interiors {
    ids: [u32; 8],
    len: u8,
}

impl Interiors {
    pub fn from_slice(ids: &[u32]) -> Interiors {
        let mut s = Interiors::default();
        for &i in ids.iter().take(8) {
            s.ids[s.len as usize] = i;
            s.len += 1;
        }
        s
    }

    fn top(&self) -> Option<u32> {
        (self.len > 0).then(|| self.ids[self.len as usize - 1])
    }

    /// Crossing the surface of an object with interior `id`: the ratio n_from / n_to and the
    /// container list after the crossing.
    fn cross(&self, id: u32, iors: &[crate::scene::Interior]) -> (f64, Interiors) {
        let ior = |i: u32| iors[i as usize].ior;
        let mut next = *self;
        let pos = self.ids[..self.len as usize].iter().rposition(|&x| x == id);
        match pos {
            None => {
                let from = self.top().map_or(1.0, ior);
                if (next.len as usize) < next.ids.len() {
                    next.ids[next.len as usize] = id;
                    next.len += 1;
                }
                (from / ior(id), next)
            }
            Some(p) if p + 1 == self.len as usize => {
                next.len -= 1;
                let to = next.top().map_or(1.0, ior);
                (ior(id) / to, next)
            }
            Some(p) => {
                // Leaving an object that is not the innermost (overlapping objects).
                next.ids.copy_within(p + 1..self.len as usize, p);
                next.len -= 1;
                (1.0, next)
            }
        }
    }
}

pub struct Tracer<'a> {
    pub p: &'a Prepared,
    pub stats: Stats,
    /// The crossings of solid geometry, reused from ray to ray.
    scratch: Vec<Hit>,
    /// Rays continued straight through ior-1 surfaces on the current path: they do not count
    /// a trace level, so this bounds them (and the stack) on its own.
    straight: u32,
    /// Trace with the general kernel: set from the plan once (`Plan::direct_only` scenes get
    /// the kernel with every other effect compiled out); `render_general` sets it for
    /// `examples/plan_cost.rs`, which measures what the specialization saves.
    pub general: bool,
    /// An area light's samples at the current point, traced at most once each.
    area_cache: Vec<Option<DVec3>>,
    /// The layers of the surface being shaded (kept to save an allocation per hit; a ray
    /// spawned while shading takes a fresh one).
    layers: Vec<SeenLayer<'a>>,
}

/// One layer of a texture as a hit sees it.
struct SeenLayer<'a> {
    layer: &'a crate::scene::Texture,
    c: Rgbft,
    /// How much of its own colour shows.
    att: f64,
    /// The filter of the layers above it.
    above: DVec3,
    /// Its shading normal, tilted by its `normal { }`, facing the viewer.
    n: DVec3,
}

/// One area light seen from one point: where its samples are and how to subdivide.
struct AreaView {
    point: DVec3,
    normal: DVec3,
    from: DVec3,
    centre: DVec3,
    a: DVec3,
    b: DVec3,
    n1: u32,
    n2: u32,
    circular: bool,
    jitter: bool,
    adaptive: Option<u32>,
    colour: DVec3,
}

/// Most surfaces a ray passes straight through on one path. POV-Ray stops the render with "an
/// internal nesting limit was reached" between 500 and 600 such surfaces; Prism ends the ray.
pub const MAX_STRAIGHT: u32 = 512;

impl<'a> Tracer<'a> {
    pub fn new(p: &'a Prepared) -> Tracer<'a> {
        Tracer {
            p,
            stats: Stats::default(),
            scratch: Vec::new(),
            straight: 0,
            area_cache: Vec::new(),
            layers: Vec::new(),
            general: !p.plan.direct_only(),
        }
    }

    /// The colour seen through screen point (`sx`, `sy`).
    pub fn camera_ray(&mut self, sx: f64, sy: f64) -> DVec3 {
        // Where the projection traces no ray (outside a fisheye's circle) POV-Ray's pixel is
        // black.
        let Some(ray) = self.p.camera.ray(sx, sy) else {
            return DVec3::ZERO;
        };
        self.stats.camera_rays += 1;
        let inside = Interiors::from_slice(&self.p.camera_interiors);
        if !self.general {
            self.trace::<false>(&ray, 0, 1.0, inside, RayKind::Camera, false)
                .0
        } else {
            self.trace::<true>(&ray, 0, 1.0, inside, RayKind::Camera, false)
                .0
        }
    }

    fn visible(prim: &Prim, kind: RayKind) -> bool {
        match kind {
            RayKind::Camera => !prim.flags.no_image,
            RayKind::Reflected => !prim.flags.no_reflection,
            RayKind::Shadow => !prim.flags.no_shadow,
            RayKind::Refracted => true,
        }
    }

    /// Whether the ray meets the primitive's own box (tested only where it can matter, see
    /// `Prim::cull`): the tree's leaves hold several primitives and test only their union.
    #[inline]
    fn in_box(prim: &Prim, ray: &Ray, tmax: f64) -> bool {
        !prim.cull
            || prim
                .bounds
                .ray_range(ray.origin, ray.dir.recip(), 0.0, tmax)
                .is_some()
    }

    fn hit_prim(
        stats: &mut Stats,
        scratch: &mut Vec<Hit>,
        prim: &Prim,
        index: u32,
        ray: &Ray,
        tmax: f64,
    ) -> Option<Hit> {
        let mut h = prim.part.nearest(ray, tmax, scratch, stats)?;
        h.prim = index;
        Some(h)
    }

    /// The nearest hit before `tmax` among primitives visible to rays of `kind`.
    #[inline(always)]
    pub fn closest(&mut self, ray: &Ray, tmax: f64, kind: RayKind) -> Option<Hit> {
        let p = self.p;
        let stats = &mut self.stats;
        let scratch = &mut self.scratch;
        let mut best: Option<Hit> = None;
        let mut tmax = tmax;
        for &i in &p.infinite {
            let prim = &p.prims[i as usize];
            if !Self::visible(prim, kind) {
                continue;
            }
            if let Some(h) = Self::hit_prim(stats, scratch, prim, i, ray, tmax) {
                tmax = h.t;
                best = Some(h);
            }
        }
        p.bvh
            .traverse(ray.origin, ray.dir, 0.0, tmax, |item, tmax| {
                let i = p.finite[item as usize];
                let prim = &p.prims[i as usize];
                if !Self::visible(prim, kind) || !Self::in_box(prim, ray, tmax) {
                    return Visit::Continue;
                }
                match Self::hit_prim(stats, scratch, prim, i, ray, tmax) {
                    Some(h) => {
                        let t = h.t;
                        best = Some(h);
                        Visit::Closer(t)
                    }
                    None => Visit::Continue,
                }
            });
        best
    }

    /// Whether anything casting shadows lies on the ray before `tmax`.
    fn occluded(&mut self, ray: &Ray, tmax: f64) -> bool {
        let p = self.p;
        let stats = &mut self.stats;
        let scratch = &mut self.scratch;
        for &i in &p.infinite {
            let prim = &p.prims[i as usize];
            if Self::visible(prim, RayKind::Shadow) && prim.part.any_hit(ray, tmax, scratch, stats)
            {
                return true;
            }
        }
        let mut hit = false;
        p.bvh
            .traverse(ray.origin, ray.dir, 0.0, tmax, |item, tmax| {
                let i = p.finite[item as usize];
                let prim = &p.prims[i as usize];
                if Self::visible(prim, RayKind::Shadow)
                    && Self::in_box(prim, ray, tmax)
                    && prim.part.any_hit(ray, tmax, scratch, stats)
                {
                    hit = true;
                    return Visit::Stop;
                }
                Visit::Continue
            });
        hit
    }

    /// Traces a ray. `level` is the trace level before this ray (0 for camera rays);
    /// `continued` rays (straight through an ior-1 surface) do not count a new level.
    /// Returns the colour and the distance to the hit (infinite on a miss).
    ///
    /// `FX` false compiles out every effect beyond ambient, diffuse and opaque shadows from
    /// point lights; `camera_ray` takes that kernel when the plan says the scene has no more.
    pub fn trace<const FX: bool>(
        &mut self,
        ray: &Ray,
        level: u32,
        weight: f64,
        inside: Interiors,
        kind: RayKind,
        continued: bool,
    ) -> (DVec3, f64) {
        let settings = &self.p.settings;
        if level >= settings.max_trace_level || weight < settings.adc_bailout {
            self.stats.depth_cutoffs += 1;
            return (DVec3::ZERO, f64::INFINITY);
        }
        if continued && self.straight >= MAX_STRAIGHT {
            self.stats.depth_cutoffs += 1;
            return (DVec3::ZERO, f64::INFINITY);
        }
        let level = if continued { level } else { level + 1 };
        self.stats.deepest = self.stats.deepest.max(level);
        self.straight += continued as u32;
        let mut out = match self.closest(ray, f64::INFINITY, kind) {
            None => (self.sky(ray.dir), f64::INFINITY),
            Some(h) => (self.shade::<FX>(ray, &h, level, weight, inside), h.t),
        };
        if FX && self.p.plan.fog && self.hollow(inside) {
            out.0 = fog::through(
                &self.p.fogs,
                ray.origin,
                ray.dir,
                out.1.min(fog::MISS_DEPTH),
                out.0,
                false,
                self.p.settings.noise_generator,
            );
        }
        self.straight -= continued as u32;
        out
    }

    /// Whether a ray inside `inside` is in the open air, as POV-Ray's fog asks: inside no
    /// object, or only inside hollow ones.
    fn hollow(&self, inside: Interiors) -> bool {
        inside.ids[..inside.len as usize]
            .iter()
            .all(|&i| self.p.interiors[i as usize].hollow)
    }

    /// What a ray along `dir` that meets nothing sees.
    fn sky(&self, dir: DVec3) -> DVec3 {
        match &self.p.sky {
            None => self.p.background,
            Some(s) => s.colour(dir),
        }
    }

    fn shade<const FX: bool>(
        &mut self,
        ray: &Ray,
        hit: &Hit,
        level: u32,
        weight: f64,
        inside: Interiors,
    ) -> DVec3 {
        let p = self.p;
        let tex = &p.materials[hit.material as usize].texture;
        if tex.map.is_none() {
            let seen = Seen {
                weight: 1.0,
                texture: tex,
                point: hit.point,
                spaces: Vec::new(),
            };
            return self.shade_seen::<FX>(ray, hit, level, weight, inside, &seen);
        }
        // A patterned texture: each texture it picks is shaded on its own, and the colours
        // blended, as POV-Ray does.
        let mut col = DVec3::ZERO;
        for seen in tex.seen(hit.point) {
            if seen.weight != 0.0 {
                col += seen.weight * self.shade_seen::<FX>(ray, hit, level, weight, inside, &seen);
            }
        }
        col
    }

    /// The colour of one plain texture at a hit.
    fn shade_seen<const FX: bool>(
        &mut self,
        ray: &Ray,
        hit: &Hit,
        level: u32,
        weight: f64,
        inside: Interiors,
        seen: &Seen<'a>,
    ) -> DVec3 {
        let p = self.p;
        let tex = seen.texture;
        let plan = &p.plan;
        // POV-Ray turns the normal to face the incoming ray: the shading normal by its own side
        // (as POV-Ray does with a smooth triangle's), the geometric one (which places spawned
        // rays) by its.
        let mut n = hit.shading;
        if n.dot(ray.dir) > 0.0 {
            n = -n;
        }
        let raw = n;
        let mut ng = hit.normal;
        if ng.dot(ray.dir) > 0.0 {
            ng = -ng;
        }
        let transmission = FX && plan.transmission;

        // The layers seen, top first: each one's colour, its opacity, and the filter of the
        // layers above it. A layer is seen through the filter and transmit of those above;
        // below a layer that lets through less than the bailout, nothing is.
        let mut layers = std::mem::take(&mut self.layers);
        layers.clear();
        let mut filter = DVec3::ONE;
        let mut through = 1.0;
        for layer in tex.layers() {
            let c = layer.pigment.colour_at(seen.point, hit.uv);
            let att = if transmission {
                shading::opacity(&c, p.legacy_opacity)
            } else {
                1.0
            };
            layers.push(SeenLayer {
                layer,
                c,
                att,
                above: filter,
                n: seen.normal(layer, n, hit.uv),
            });
            if !transmission {
                break;
            }
            filter *= c.transmitted();
            through = grey(filter).abs().min(1.0);
            if through <= p.settings.adc_bailout {
                break;
            }
        }
        if !transmission {
            filter = DVec3::ZERO;
        }

        let mut col = DVec3::ZERO;
        for s in &layers {
            col +=
                s.above * shading::ambient(&s.c, &s.layer.finish, p.settings.ambient_light, s.att);
        }

        // Direct light: each light's shadow once, lighting every layer seen.
        let lit = layers.iter().any(|s| {
            let f = &s.layer.finish;
            f.diffuse != 0.0 || (FX && (f.phong != 0.0 || f.specular != 0.0))
        });
        if lit {
            // POV-Ray's double_illuminate: lights behind the surface light it too, by the cosine
            // of their angle to the normal's other side.
            let both_sides = p.prims[hit.prim as usize].flags.double_illuminate;
            for (li, light) in p.lights.iter().enumerate() {
                let Some((l, dist, mut lc)) = light_at(light, hit.point) else {
                    continue;
                };
                // A layer whose (tilted) normal faces away from the light gets none of it.
                if !both_sides && layers.iter().all(|s| s.n.dot(l) < 1e-10) {
                    continue;
                }
                if plan.shadow_lights[li] {
                    // Off the surface on the side the light is: where the shading and the
                    // geometric normals disagree (a smooth mesh seen through a hole, a
                    // terminator) the shadow ray still skips only its own surface, as POV-Ray's
                    // depth tolerance makes it.
                    // The direct-only kernel (FX false) has no shadow-casting area light
                    // (`Plan::direct_only`), so its copy of this loop leaves the area code out.
                    if let Some(area) = light.area.as_ref().filter(|_| FX) {
                        lc *= self.area_shadow(hit.point, ng, ray.origin, light, area);
                    } else {
                        let origin = offset_point(hit.point, ng, l, ray.origin);
                        let tmax =
                            dist * (1.0 - 1e-9) - offset_distance(light.position, DVec3::ZERO);
                        lc *= self.shadow::<FX>(origin, l, tmax);
                    }
                    // Shadowed out (a negative light, which darkens, is not).
                    if lc == DVec3::ZERO {
                        continue;
                    }
                }
                for s in &layers {
                    let mut cos_l = s.n.dot(l);
                    if cos_l < 1e-10 {
                        if !both_sides {
                            continue;
                        }
                        cos_l = cos_l.abs();
                    }
                    let fin = &s.layer.finish;
                    let mut lit = DVec3::ZERO;
                    if fin.diffuse != 0.0 {
                        lit += shading::diffuse(&s.c, fin, cos_l, s.att, lc);
                    }
                    // POV-Ray: a shadowless light is a fill light, and fill lights make no
                    // highlights.
                    if FX && plan.highlights && !light.shadowless {
                        let h = shading::phong(fin, ray.dir, s.n, l)
                            + shading::specular(fin, ray.dir, s.n, l);
                        if h != 0.0 {
                            lit += lc * shading::metallic_tint(fin.metallic, s.c.rgb, cos_l) * h;
                        }
                    }
                    if let Some(irid) = &fin.irid {
                        lit *= shading::iridescence(irid, s.n, l, ray.dir, hit.point, &p.settings);
                    }
                    col += s.above * lit;
                }
            }
        }

        if !FX || (!plan.reflection && !plan.transmission) {
            self.layers = layers;
            return col;
        }
        let top = &layers[0];
        // Reflection and refraction follow the top layer's normal.
        let n = top.n;
        let cos_i = -ray.dir.dot(n);
        let fresnel = layers.iter().any(|s| s.layer.finish.reflection.fresnel);
        let needs_eta = (transmission && top.c.is_transparent()) || fresnel;
        let crossing = needs_eta.then(|| inside.cross(hit.interior, &p.interiors));

        // How much reflects: every layer seen reflects in full, not filtered by those above.
        let mut reflec = DVec3::ZERO;
        let mut reflect_weight = 0.0f64;
        if plan.reflection {
            for s in &layers {
                let r = &s.layer.finish.reflection;
                if r.is_none() {
                    continue;
                }
                let (a, w) = reflectivity(
                    r,
                    cos_i,
                    crossing.map(|(eta, _)| 1.0 / eta),
                    s.c.rgb,
                    weight,
                );
                reflec += a;
                reflect_weight = reflect_weight.max(w);
            }
        }
        let conserve = top.layer.finish.conserve_energy;
        self.layers = layers;

        // Transmitted light: through the surface, bent by Snell's law unless ior is 1.
        let mut tir = false;
        if let Some((eta, after)) = crossing.filter(|_| transmission && through > 0.0) {
            let mut fil = filter;
            if conserve {
                fil *= (DVec3::ONE - reflec).min(DVec3::ONE);
            }
            let trans = grey(fil).abs().min(1.0);
            if trans > p.settings.adc_bailout {
                let w = weight * fil.abs().max_element();
                if (eta - 1.0).abs() < 1e-10 {
                    let o = offset_point(hit.point, ng, ray.dir, ray.origin);
                    self.stats.transmitted_rays += 1;
                    let (rc, d) = self.trace::<true>(
                        &Ray::new(o, ray.dir),
                        level,
                        w,
                        after,
                        RayKind::Refracted,
                        true,
                    );
                    col += fade(p, after, d) * rc * fil;
                } else {
                    match refract(ray.dir, n, eta) {
                        Some(t) => {
                            let o = offset_point(hit.point, ng, t, ray.origin);
                            self.stats.refracted_rays += 1;
                            let (rc, d) = self.trace::<true>(
                                &Ray::new(o, t),
                                level,
                                w,
                                after,
                                RayKind::Refracted,
                                false,
                            );
                            col += fade(p, after, d) * rc * fil;
                        }
                        None => {
                            // Total internal reflection: POV-Ray adds the reflected light at
                            // full strength (not filtered) and skips the finish's reflection.
                            tir = true;
                            let r = reflect_above(ray.dir, n, raw);
                            let o = offset_point(hit.point, ng, r, ray.origin);
                            self.stats.reflected_rays += 1;
                            let (rc, d) = self.trace::<true>(
                                &Ray::new(o, r),
                                level,
                                w,
                                inside,
                                RayKind::Reflected,
                                false,
                            );
                            col += fade(p, inside, d) * rc;
                        }
                    }
                }
            }
        }

        // Mirror reflection.
        if !tir && reflec != DVec3::ZERO {
            let r = reflect_above(ray.dir, n, raw);
            let o = offset_point(hit.point, ng, r, ray.origin);
            self.stats.reflected_rays += 1;
            let (rc, _) = self.trace::<true>(
                &Ray::new(o, r),
                level,
                reflect_weight,
                inside,
                RayKind::Reflected,
                false,
            );
            let e = tex.finish.reflection.exponent;
            let rc = if e == 1.0 {
                rc
            } else {
                rc.max(DVec3::ZERO).powf(1.0 / e)
            };
            col += reflec * rc;
        }
        col
    }

    /// The light reaching along a shadow ray from `origin` toward a light `tmax` away: 1 when
    /// nothing is in the way, 0 behind anything opaque, tinted by every transparent surface
    /// crossed (POV-Ray ignores refraction for shadows).
    fn shadow<const FX: bool>(&mut self, origin: DVec3, dir: DVec3, tmax: f64) -> DVec3 {
        self.stats.shadow_rays += 1;
        if tmax <= 0.0 {
            return DVec3::ONE;
        }
        let mut ray = Ray::new(origin, dir);
        if !FX || !self.p.plan.transparent_shadows {
            return if self.occluded(&ray, tmax) {
                DVec3::ZERO
            } else {
                DVec3::ONE
            };
        }
        let mut filter = DVec3::ONE;
        let mut remaining = tmax;
        // Where the ray entered the fading interior it is in (POV-Ray fades shadow rays too,
        // over the distance they travel inside, when the fade has a power above 0).
        let mut entered: Option<(u32, f64)> = None;
        for _ in 0..64 {
            let Some(h) = self.closest(&ray, remaining, RayKind::Shadow) else {
                return filter;
            };
            let mat = &self.p.materials[h.material as usize];
            if mat.opaque {
                return DVec3::ZERO;
            }
            filter *= mat.texture.transmitted(h.point, h.uv);
            let interior = &self.p.interiors[h.interior as usize];
            if interior.caustics != 0.0 {
                // The true normal turned to face where the shadow ray comes from.
                let n = if h.normal.dot(dir) > 0.0 {
                    -h.normal
                } else {
                    h.normal
                };
                filter *= mat
                    .texture
                    .caustic_gain(h.point, h.uv, n, dir, interior.caustics);
            }
            if interior.fade_power > 0.0 && interior.fade_distance != 0.0 {
                let at = tmax - remaining + h.t;
                if h.normal.dot(dir) > 0.0 {
                    let from = match entered.take() {
                        Some((i, t)) if i == h.interior => t,
                        _ => 0.0,
                    };
                    filter *= interior.fade(at - from);
                } else {
                    entered = Some((h.interior, at));
                }
            }
            if filter.max_element() < 1e-10 {
                return DVec3::ZERO;
            }
            let next = offset_point(h.point, h.normal, dir, ray.origin);
            remaining -= (next - ray.origin).dot(dir);
            if remaining <= 0.0 {
                return filter;
            }
            ray = Ray::new(next, dir);
        }
        filter
    }
}

impl Tracer<'_> {
    /// The colour through screen point (`sx`, `sy`) with every effect but ambient, diffuse and
    /// opaque shadows from point lights compiled out: the baseline `examples/plan_cost.rs`
    /// compares the planned tracer with on a scene that asks for nothing more. Not for images.
    pub fn camera_ray_baseline(&mut self, sx: f64, sy: f64) -> DVec3 {
        let p = self.p;
        let Some(ray) = p.camera.ray(sx, sy) else {
            return DVec3::ZERO;
        };
        self.stats.camera_rays += 1;
        let Some(hit) = self.closest(&ray, f64::INFINITY, RayKind::Camera) else {
            return p.background;
        };
        let tex = &p.materials[hit.material as usize].texture;
        let fin = &tex.finish;
        let n = if hit.shading.dot(ray.dir) > 0.0 {
            -hit.shading
        } else {
            hit.shading
        };
        let ng = if hit.normal.dot(ray.dir) > 0.0 {
            -hit.normal
        } else {
            hit.normal
        };
        let c = tex.pigment.colour_at(hit.point, hit.uv);
        let mut col = shading::ambient(&c, fin, p.settings.ambient_light, 1.0);
        for light in &p.lights {
            let Some((l, dist, lc)) = light_at(light, hit.point) else {
                continue;
            };
            let cos_l = n.dot(l);
            if cos_l < 1e-10 {
                continue;
            }
            let origin = offset_point(hit.point, ng, l, ray.origin);
            let tmax = dist * (1.0 - 1e-9) - offset_distance(light.position, DVec3::ZERO);
            self.stats.shadow_rays += 1;
            if !light.shadowless && self.occluded(&Ray::new(origin, l), tmax) {
                continue;
            }
            col += shading::diffuse(&c, fin, cos_l, 1.0, lc);
        }
        col
    }

    /// How much of an area light reaches `point`: POV-Ray's recursive blocks over the sample
    /// grid. A block's four corner samples are traced (each sample once); the block is split in
    /// four while it spans more than one cell and it is above the `adaptive` level or two
    /// corners along an edge differ by more than 0.1; its value is the mean of its corners, or
    /// of its four parts.
    fn area_shadow(
        &mut self,
        point: DVec3,
        normal: DVec3,
        from: DVec3,
        light: &Light,
        area: &crate::scene::light::AreaLight,
    ) -> DVec3 {
        let (a, b) = if area.orient {
            // Turned to face the point, both axes as long as the first.
            let d = (light.position - point).normalize_or_zero();
            let r = if d.z.abs() > 0.99 { DVec3::Y } else { DVec3::Z };
            let len = area.a.length();
            let a = d.cross(r).normalize_or_zero() * len;
            (a, d.cross(a).normalize_or_zero() * len)
        } else {
            (area.a, area.b)
        };
        let view = AreaView {
            point,
            normal,
            from,
            centre: light.position,
            a,
            b,
            n1: area.n1.max(1),
            n2: area.n2.max(1),
            circular: area.circular || area.orient,
            jitter: area.jitter,
            adaptive: area.adaptive,
            colour: light.colour,
        };
        self.area_cache.clear();
        self.area_cache.resize((view.n1 * view.n2) as usize, None);
        self.area_block(&view, (0, 0, view.n1 - 1, view.n2 - 1), 0)
    }

    fn area_block(
        &mut self,
        v: &AreaView,
        (u1, v1, u2, v2): (u32, u32, u32, u32),
        level: u32,
    ) -> DVec3 {
        let c = [
            self.area_sample(v, u1, v1),
            self.area_sample(v, u2, v1),
            self.area_sample(v, u1, v2),
            self.area_sample(v, u2, v2),
        ];
        let big = u2 - u1 > 1 || v2 - v1 > 1;
        let differ = |x: DVec3, y: DVec3| ((x - y) * v.colour).abs().element_sum() > 0.1;
        let split = big
            && (v.adaptive.is_none_or(|n| level < n)
                || differ(c[0], c[1])
                || differ(c[0], c[2])
                || differ(c[1], c[3])
                || differ(c[2], c[3]));
        if !split {
            return (c[0] + c[1] + c[2] + c[3]) / 4.0;
        }
        // Halves share the middle index when the span is even.
        let (ua, ub) = ((u1 + u2) / 2, (u1 + u2).div_ceil(2));
        let (va, vb) = ((v1 + v2) / 2, (v1 + v2).div_ceil(2));
        let l = level + 1;
        (self.area_block(v, (u1, v1, ua, va), l)
            + self.area_block(v, (ub, v1, u2, va), l)
            + self.area_block(v, (u1, vb, ua, v2), l)
            + self.area_block(v, (ub, vb, u2, v2), l))
            / 4.0
    }

    /// The light that arrives from sample (`i`, `j`): the transmittance of its shadow ray.
    fn area_sample(&mut self, v: &AreaView, i: u32, j: u32) -> DVec3 {
        let k = (j * v.n1 + i) as usize;
        if let Some(t) = self.area_cache[k] {
            return t;
        }
        let coord = |i: u32, n: u32, axis: u64| {
            if n <= 1 {
                return 0.0;
            }
            let mut c = i as f64 / (n - 1) as f64 - 0.5;
            if v.jitter {
                c += jitter(v.point, i, j, axis) / (n - 1) as f64;
            }
            c
        };
        let (mut x, mut y) = (coord(i, v.n1, 0), coord(j, v.n2, 1));
        if v.circular {
            // POV-Ray shifts the grid by 0.001 and pushes each square ring onto a circle.
            let (cx, cy) = (2.0 * x + 0.002, 2.0 * y + 0.002);
            let h = cx.hypot(cy);
            let m = cx.abs().max(cy.abs());
            let (cx, cy) = if h > 0.0 {
                (cx * m / h, cy * m / h)
            } else {
                (0.0, 0.0)
            };
            (x, y) = (cx / 2.0, cy / 2.0);
        }
        let s = v.centre + x * v.a + y * v.b;
        let to = s - v.point;
        let dist = to.length();
        let t = if dist == 0.0 {
            DVec3::ONE
        } else {
            let dir = to / dist;
            let origin = offset_point(v.point, v.normal, dir, v.from);
            let tmax = (s - origin).dot(dir) * (1.0 - 1e-9) - offset_distance(s, DVec3::ZERO);
            self.shadow::<true>(origin, dir, tmax)
        };
        self.area_cache[k] = Some(t);
        t
    }
}

/// A value in -0.5..0.5 from a point, a sample and an axis: an area light's jitter, the same
/// for the same point on every render.
fn jitter(p: DVec3, i: u32, j: u32, axis: u64) -> f64 {
    let mut z = p.x.to_bits()
        ^ p.y.to_bits().rotate_left(21)
        ^ p.z.to_bits().rotate_left(42)
        ^ ((i as u64) << 32 | j as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ axis.wrapping_mul(0xD1B5_4A32_D192_ED03);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64 - 0.5
}

/// The direction to a light, its distance and its colour at `p` (fade and spot cone applied);
/// `None` if no light arrives.
#[inline]
fn light_at(light: &Light, p: DVec3) -> Option<(DVec3, f64, DVec3)> {
    let (l, dist) = match light.kind {
        LightKind::Parallel { point_at } => {
            let axis = (point_at - light.position).normalize_or_zero();
            let l = -axis;
            (l, (light.position - p).dot(l).max(0.0))
        }
        _ => {
            let to = light.position - p;
            let d = to.length();
            if d == 0.0 {
                return None;
            }
            (to / d, d)
        }
    };
    let mut lc = light.colour * light.fade(dist);
    if let LightKind::Spot(s) = &light.kind {
        let axis = (s.point_at - light.position).normalize_or_zero();
        let cos = (-l).dot(axis);
        if cos <= 0.0 {
            return None;
        }
        let mut k = if s.tightness == 0.0 {
            1.0
        } else {
            cos.powf(s.tightness)
        };
        let cos_r = s.radius.to_radians().cos();
        let cos_f = s.falloff.to_radians().cos();
        if cos < cos_r {
            if cos <= cos_f {
                return None;
            }
            let t = ((cos - cos_f) / (cos_r - cos_f)).clamp(0.0, 1.0);
            k *= (3.0 - 2.0 * t) * t * t;
        }
        lc *= k;
    }
    // A light of negative colour takes light away, as POV-Ray's do: only none is nothing.
    (lc != DVec3::ZERO).then_some((l, dist, lc))
}

/// The interior fade over a distance travelled inside the innermost container of `inside`.
fn fade(p: &Prepared, inside: Interiors, d: f64) -> DVec3 {
    match inside.top() {
        Some(i) => p.interiors[i as usize].fade(d),
        None => DVec3::ONE,
    }
}

/// POV-Ray's reflectivity: the amount reflected (per channel) and the weight of the reflected
/// ray. `relative_ior` is n_inside / n_outside for `fresnel`.
fn reflectivity(
    r: &Reflection,
    cos_i: f64,
    relative_ior: Option<f64>,
    colour: DVec3,
    weight: f64,
) -> (DVec3, f64) {
    let (mut amount, w) = if r.fresnel {
        let f = fresnel(cos_i, relative_ior.unwrap_or(1.0));
        let a = r.max * f + r.min * (1.0 - f);
        (a, weight * a.max_element())
    } else {
        let frac = if r.falloff == 1.0 {
            1.0 - cos_i
        } else {
            (1.0 - cos_i).max(0.0).powf(r.falloff)
        };
        let a = if frac.abs() < 1e-10 {
            r.min
        } else if (frac - 1.0).abs() < 1e-10 {
            r.max
        } else {
            r.max * frac + r.min * (1.0 - frac)
        };
        (a, weight * r.max.max_element().max(r.min.max_element()))
    };
    if r.metallic != 0.0 {
        amount *= shading::metallic_tint(r.metallic, colour, cos_i);
    }
    (amount, w)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Interior;

    fn iors(v: &[f64]) -> Vec<Interior> {
        v.iter()
            .map(|&ior| Interior {
                ior,
                ..Interior::default()
            })
            .collect()
    }

    #[test]
    fn entering_and_leaving_glass_inverts_the_ratio() {
        let i = iors(&[1.5]);
        let (eta_in, inside) = Interiors::default().cross(0, &i);
        assert!((eta_in - 1.0 / 1.5).abs() < 1e-15);
        let (eta_out, outside) = inside.cross(0, &i);
        assert!((eta_out - 1.5).abs() < 1e-15);
        assert_eq!(outside.len, 0);
    }

    #[test]
    fn an_air_bubble_in_glass_goes_from_glass_to_air() {
        let i = iors(&[1.5, 1.0]);
        let (_, in_glass) = Interiors::default().cross(0, &i);
        let (eta, in_bubble) = in_glass.cross(1, &i);
        assert!((eta - 1.5).abs() < 1e-15);
        let (eta, back) = in_bubble.cross(1, &i);
        assert!((eta - 1.0 / 1.5).abs() < 1e-15);
        assert_eq!(back.top(), Some(0));
    }

    #[test]
    fn standard_reflection_is_constant_without_falloff_or_fresnel() {
        let r = Reflection {
            min: DVec3::splat(0.3),
            max: DVec3::splat(0.3),
            ..Reflection::default()
        };
        for cos in [1.0, 0.5, 0.01] {
            let (a, w) = reflectivity(&r, cos, None, DVec3::ONE, 1.0);
            assert!((a - DVec3::splat(0.3)).length() < 1e-15);
            assert!((w - 0.3).abs() < 1e-15);
        }
    }
}
