//! Pigments and textures: what colour a surface has at a point. A pigment's transform maps its
//! pattern space to world space; it includes every transform applied to the object after the
//! pigment was attached, so the pattern follows the object.

use std::sync::Arc;

use glam::{DVec2, DVec3};

use super::colour::Rgbft;
use super::image::ImageMap;
use super::material::Finish;
use super::normal::Normal;
use super::pattern::{ColourMap, Kind, Pattern, Pick, Warp, Warps, blend};
use crate::geometry::transform::Transform;

#[derive(Clone, Debug, PartialEq)]
pub enum PigmentKind {
    Solid(Rgbft),
    /// A pattern through a map of colours or pigments (an index pattern's list is a map with
    /// entries at 0, 1, 2, ...).
    Pattern {
        pattern: Box<Pattern>,
        map: PigmentMap,
    },
    Image(ImageMap),
}

/// What a pattern's value picks in a pigment.
#[derive(Clone, Debug, PartialEq)]
pub enum PigmentMap {
    Colours(Arc<ColourMap>),
    /// `pigment_map`, or an index pattern's list of pigments.
    Pigments(Arc<Vec<(f64, Pigment)>>),
}

impl PigmentMap {
    fn colour(&self, v: f64, q: DVec3) -> Rgbft {
        match self {
            PigmentMap::Colours(m) => m.lookup(v),
            PigmentMap::Pigments(e) => match blend::pick(e.iter().map(|x| x.0), v) {
                Pick::One(i) => e.get(i).map_or(Rgbft::BLACK, |x| x.1.eval(q)),
                Pick::Between { lo, hi, t } => e[lo].1.eval(q).lerp(e[hi].1.eval(q), t),
            },
        }
    }

    /// `average`: every entry, weighted by its value.
    fn average(&self, q: DVec3) -> Rgbft {
        let mut sum = Rgbft::BLACK;
        match self {
            PigmentMap::Colours(m) => {
                blend::for_each_share(&m.entries, None, |w, c| sum = sum + c.scale(w));
            }
            PigmentMap::Pigments(e) => {
                blend::for_each_share(e, None, |w, p| sum = sum + p.eval(q).scale(w));
            }
        }
        sum
    }

    fn is_opaque(&self) -> bool {
        match self {
            PigmentMap::Colours(m) => m.entries.iter().all(|(_, c)| !c.is_transparent()),
            PigmentMap::Pigments(e) => e.iter().all(|(_, p)| p.is_opaque()),
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Pigment {
    pub kind: PigmentKind,
    /// Transforms and warps in written order.
    pub warps: Warps,
    /// `uv_mapping`: the pattern is read at (u, v, 0) of the surface, and the object's
    /// transforms do not reach it.
    pub uv: bool,
}

impl Default for Pigment {
    /// POV-Ray's default pigment is black.
    fn default() -> Self {
        Pigment::solid(Rgbft::BLACK)
    }
}

impl Pigment {
    pub fn solid(c: Rgbft) -> Pigment {
        Pigment {
            kind: PigmentKind::Solid(c),
            warps: Warps::default(),
            uv: false,
        }
    }

    /// A transform written in the pigment (or its texture): acts in pattern space, uv space
    /// included.
    pub fn transform(&mut self, t: &Transform) {
        self.warps.transform(t);
    }

    /// A transform of the object the pigment is on: the pattern follows it, unless it is read
    /// in the surface's uv coordinates.
    pub fn follow(&mut self, t: &Transform) {
        if !self.uv {
            self.transform(t);
        }
    }

    /// Whether reading this pigment needs surface coordinates (`uv_mapping` on it or on a
    /// pigment inside it).
    pub fn uses_uv(&self) -> bool {
        self.uv
            || match &self.kind {
                PigmentKind::Pattern {
                    map: PigmentMap::Pigments(e),
                    ..
                } => e.iter().any(|(_, p)| p.uses_uv()),
                _ => false,
            }
    }

    pub fn warp(&mut self, w: Warp) {
        self.warps.push(w);
    }

    /// The colour at world point `p`, whose surface coordinates are `uv`.
    pub fn colour_at(&self, p: DVec3, uv: DVec2) -> Rgbft {
        if self.uv {
            self.eval(DVec3::new(uv.x, uv.y, 0.0))
        } else {
            self.eval(p)
        }
    }

    /// The colour at `q` in the space around this pigment.
    pub(crate) fn eval(&self, q: DVec3) -> Rgbft {
        if let PigmentKind::Solid(c) = &self.kind {
            return *c;
        }
        let local = self.warps.apply(q);
        match &self.kind {
            PigmentKind::Solid(c) => *c,
            // Entries read their own warps on from the point this pattern read.
            PigmentKind::Pattern { pattern, map } => {
                let inner = pattern.inner(local);
                if pattern.kind == Kind::Average {
                    return map.average(inner);
                }
                map.colour(pattern.value_inner(inner), inner)
            }
            PigmentKind::Image(im) => im.colour(local),
        }
    }

    /// True if the pigment can never be transparent (no filter or transmit anywhere).
    pub fn is_opaque(&self) -> bool {
        match &self.kind {
            PigmentKind::Solid(c) => !c.is_transparent(),
            PigmentKind::Pattern { map, .. } => map.is_opaque(),
            PigmentKind::Image(im) => {
                !im.once
                    && im.filter_all == 0.0
                    && im.transmit_all == 0.0
                    && !im.image.has_transparency
            }
        }
    }
}

#[derive(Clone, Debug, PartialEq, Default)]
pub struct Texture {
    pub pigment: Pigment,
    /// `normal { }`: how the surface's shading normal tilts; None for the true normal.
    pub normal: Option<Arc<Normal>>,
    pub finish: Finish,
    /// The layers under this one, bottom first, so that laying another texture on top costs
    /// the same however many there are (`texture { A } texture { B }` puts B over A: the last
    /// written is the top). `layers()` gives them top first.
    pub below: Vec<Texture>,
    /// A patterned texture (`texture_map`, a list of textures after an index pattern, `average`,
    /// `tiles`): its pigment, normal and finish are unused, and it has no layers.
    pub map: Option<Arc<TextureMap>>,
}

/// What a patterned texture's value picks: whole textures, each shaded on its own and the
/// results blended (POV-Ray does not blend the textures' parts).
#[derive(Clone, Debug, PartialEq)]
pub struct TextureMap {
    pub pattern: Pattern,
    /// The space the pattern and the entries read: the entries' own transforms come on top.
    pub warps: Warps,
    pub entries: Vec<(f64, Texture)>,
}

impl TextureMap {
    /// The point the pattern and the entries read, for `p` in the space around the map.
    fn inner(&self, p: DVec3) -> DVec3 {
        self.pattern.inner(self.warps.apply(p))
    }

    /// What picks the entries at the inner point `q`: the pattern's value, or None for
    /// `average` (all of them).
    fn by(&self, q: DVec3) -> Option<f64> {
        (self.pattern.kind != Kind::Average).then(|| self.pattern.value_inner(q))
    }
}

/// A plain texture a point shows: how much of the point's colour it makes, the point its
/// pigments and normals read, and the map spaces it was reached through, outermost first.
#[derive(Clone, Debug)]
pub struct Seen<'a> {
    pub weight: f64,
    pub texture: &'a Texture,
    pub point: DVec3,
    pub spaces: Vec<&'a Warps>,
}

impl Seen<'_> {
    /// The shading normal of `layer` (one of this texture's layers) for the world normal `n`:
    /// tilted in the space the layer reads, and back in the world.
    pub fn normal(&self, layer: &Texture, n: DVec3, uv: DVec2) -> DVec3 {
        if self.spaces.is_empty() {
            return layer.shading_normal(n, self.point, uv);
        }
        let inside = self
            .spaces
            .iter()
            .fold(n, |m, w| w.normal_in(m).normalize_or(m));
        let tilted = layer.shading_normal(inside, self.point, uv);
        self.spaces
            .iter()
            .rev()
            .fold(tilted, |m, w| w.normal_out(m).normalize_or(m))
    }
}

impl Texture {
    /// A transform written in the texture: its layers move with it, and a patterned texture's
    /// entries (which read the space of its pattern).
    pub fn transform(&mut self, t: &Transform) {
        if let Some(m) = &mut self.map {
            Arc::make_mut(m).warps.transform(t);
            return;
        }
        self.pigment.transform(t);
        if let Some(n) = &mut self.normal {
            Arc::make_mut(n).transform(t);
        }
        for l in &mut self.below {
            l.transform(t);
        }
    }

    /// A transform of the object the texture is on.
    pub fn follow(&mut self, t: &Transform) {
        if let Some(m) = &mut self.map {
            Arc::make_mut(m).warps.transform(t);
            return;
        }
        self.pigment.follow(t);
        if let Some(n) = &mut self.normal {
            Arc::make_mut(n).follow(t);
        }
        for l in &mut self.below {
            l.follow(t);
        }
    }

    /// This texture laid over `under` (and the layers under it). A patterned texture neither
    /// lies over nor under another (POV-Ray refuses both): it takes the other's place.
    pub fn over(mut self, mut under: Texture) -> Texture {
        if self.map.is_some() || under.map.is_some() {
            return self;
        }
        let mut layers = std::mem::take(&mut under.below);
        layers.push(under);
        layers.append(&mut self.below);
        self.below = layers;
        self
    }

    /// The shading normal at `p` for the unit normal `n` facing the viewer.
    pub fn shading_normal(&self, n: DVec3, p: DVec3, uv: DVec2) -> DVec3 {
        match &self.normal {
            Some(b) => b.perturb(n, p, uv),
            None => n,
        }
    }

    /// The layers, top first.
    pub fn layers(&self) -> impl Iterator<Item = &Texture> {
        std::iter::once(self).chain(self.below.iter().rev())
    }

    /// True if no light passes: some layer is opaque everywhere (every entry, for a patterned
    /// texture).
    pub fn is_opaque(&self) -> bool {
        match &self.map {
            Some(m) => m.entries.iter().all(|(_, t)| t.is_opaque()),
            None => self.layers().any(|l| l.pigment.is_opaque()),
        }
    }

    /// Whether the top layer may let what is under it show (some entry's, for a patterned
    /// texture).
    pub fn is_see_through(&self) -> bool {
        match &self.map {
            Some(m) => m.entries.iter().any(|(_, t)| t.is_see_through()),
            None => !self.pigment.is_opaque(),
        }
    }

    /// Every plain texture in it: itself, or a patterned texture's entries, all the way down.
    pub fn plain(&self) -> Vec<&Texture> {
        let mut out = Vec::new();
        self.collect_plain(&mut out);
        out
    }

    fn collect_plain<'a>(&'a self, out: &mut Vec<&'a Texture>) {
        match &self.map {
            Some(m) => m.entries.iter().for_each(|(_, t)| t.collect_plain(out)),
            None => out.push(self),
        }
    }

    /// Every layer of every plain texture in it.
    pub fn all_layers(&self) -> Vec<&Texture> {
        self.plain().into_iter().flat_map(|t| t.layers()).collect()
    }

    /// Whether reading it needs surface coordinates.
    pub fn uses_uv(&self) -> bool {
        self.all_layers().iter().any(|l| l.pigment.uses_uv())
    }

    /// The plain textures world point `p` shows, with their shares (one, unless a patterned
    /// texture blends two or averages several).
    pub fn seen(&self, p: DVec3) -> Vec<Seen<'_>> {
        let mut out = Vec::new();
        self.seen_into(p, 1.0, &mut Vec::new(), &mut out);
        out
    }

    fn seen_into<'a>(
        &'a self,
        p: DVec3,
        weight: f64,
        spaces: &mut Vec<&'a Warps>,
        out: &mut Vec<Seen<'a>>,
    ) {
        let Some(m) = &self.map else {
            out.push(Seen {
                weight,
                texture: self,
                point: p,
                spaces: spaces.clone(),
            });
            return;
        };
        let q = m.inner(p);
        spaces.push(&m.warps);
        blend::for_each_share(&m.entries, m.by(q), |w, t| {
            t.seen_into(q, weight * w, spaces, out);
        });
        spaces.pop();
    }

    /// What light passing through the surface at `p` keeps: each layer's filter and transmit
    /// (a patterned texture's entries' blended as their colours are).
    /// POV-Ray's fake caustics: how much brighter the light a shadow ray along `dir` brings
    /// through this surface at `p` is, for the interior's `caustics` exponent `c`: each layer
    /// multiplies it by 1 + |n·dir|^c, n the true normal `n` tilted by the layer's normal.
    pub fn caustic_gain(&self, p: DVec3, uv: DVec2, n: DVec3, dir: DVec3, c: f64) -> f64 {
        let gain = |m: DVec3| 1.0 + m.dot(dir).abs().powf(c);
        match &self.map {
            Some(_) => gain(n),
            None => self
                .layers()
                .map(|l| gain(l.normal.as_ref().map_or(n, |nn| nn.perturb(n, p, uv))))
                .product(),
        }
    }

    pub fn transmitted(&self, p: DVec3, uv: DVec2) -> DVec3 {
        match &self.map {
            Some(m) => {
                let q = m.inner(p);
                let mut sum = DVec3::ZERO;
                blend::for_each_share(&m.entries, m.by(q), |w, t| sum += w * t.transmitted(q, uv));
                sum
            }
            None => self
                .layers()
                .map(|l| l.pigment.colour_at(p, uv).transmitted())
                .product(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::pattern::Block;

    fn checker() -> Pigment {
        Pigment {
            kind: PigmentKind::Pattern {
                pattern: Box::new(Pattern::new(Kind::Block(Block::Checker))),
                map: PigmentMap::Pigments(Arc::new(vec![
                    (0.0, Pigment::solid(Rgbft::rgb(DVec3::ONE))),
                    (1.0, Pigment::solid(Rgbft::BLACK)),
                ])),
            },
            warps: Warps::default(),
            uv: false,
        }
    }

    #[test]
    fn pattern_follows_its_transform() {
        let mut p = checker();
        p.transform(&Transform::scale(DVec3::splat(0.5)));
        // Cells are now half as big: x = 0.75 is in the second cell.
        let at = |p: &Pigment, x| p.colour_at(DVec3::new(x, 0.1, 0.1), DVec2::ZERO).rgb;
        assert_eq!(at(&p, 0.75), DVec3::ZERO);
        assert_eq!(at(&p, 0.25), DVec3::ONE);
    }

    #[test]
    fn transforms_apply_in_written_order() {
        // gradient x scale 2 translate 0.5x reads frac((x - 0.5) / 2).
        let mut p = Pigment {
            kind: PigmentKind::Pattern {
                pattern: Box::new(Pattern::new(Kind::Gradient(DVec3::X))),
                map: PigmentMap::Colours(Arc::new(ColourMap::gray())),
            },
            warps: Warps::default(),
            uv: false,
        };
        p.transform(&Transform::scale(DVec3::splat(2.0)));
        p.transform(&Transform::translate(DVec3::new(0.5, 0.0, 0.0)));
        let v = p.colour_at(DVec3::new(1.3, 0.0, 0.0), DVec2::ZERO).rgb.x;
        assert!((v - 0.4).abs() < 1e-12, "{v}");
    }

    #[test]
    fn uv_mapped_pigments_ignore_object_transforms() {
        let mut p = checker();
        p.uv = true;
        p.transform(&Transform::scale(DVec3::splat(0.5))); // in uv space
        p.follow(&Transform::translate(DVec3::new(0.5, 0.0, 0.0))); // the object's: ignored
        let at = |u, v| p.colour_at(DVec3::new(9.0, 9.0, 9.0), DVec2::new(u, v)).rgb;
        assert_eq!(at(0.25, 0.25), DVec3::ONE);
        assert_eq!(at(0.75, 0.25), DVec3::ZERO);
    }
}
