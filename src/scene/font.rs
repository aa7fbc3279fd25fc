//! TrueType fonts for `text { ttf ... }`: a string laid out as POV-Ray 3.7 lays it out, into
//! glyph outlines for `geometry::Text`. The outlines are read with `ttf-parser`; the layout rules
//! (scale, where the first glyph starts, kerning, the offset, which character map) are
//! POV-Ray's, measured against it (`min_extent`/`max_extent` and `trace()` on its own fonts):
//!
//! - One em is one unit; the baseline is y = 0.
//! - The first glyph is moved so that its ink starts at x = 0 (its left side bearing dropped);
//!   after it the pen stands at its advance less its side bearing.
//! - Each later glyph is kerned against the one before by the `kern` table's horizontal
//!   format-0 pairs (their sum never below minus one em), then the pen moves by its advance
//!   plus that kerning.
//! - After every glyph, the first included, the pen moves by the offset's x and y.
//! - Characters come from the first character map of the first platform found in the order
//!   Macintosh, Windows, Unicode, in formats 0, 4 or 6 only; one that map lacks is glyph 0 (the
//!   font's "missing" box). Symbol fonts' maps (a format-4 map holding U+F000 upwards) are
//!   looked up at code + 0xF000 when the code itself is missing.
//! - POV-Ray 3.7 reads strings as ASCII (the default `charset`): each byte of a character
//!   beyond ASCII becomes a space (`Layout::replaced` counts them, for a warning).

use std::collections::HashMap;

use glam::DVec2;
use ttf_parser::{Face, GlyphId, OutlineBuilder, cmap, kern};

use crate::geometry::text::{Glyph, Segment};

/// A font file's bytes, checked to be a font Prism can read.
#[derive(Debug)]
pub struct Font {
    data: Vec<u8>,
    /// The horizontal format-0 kerning pairs, summed over the subtables, in font units. Read
    /// into a map once: fonts (POV-Ray's timrom.ttf among them) do not always sort their pairs,
    /// which a binary search needs.
    kerning: HashMap<(u16, u16), f64>,
}

/// A string's glyphs, placed.
#[derive(Debug)]
pub struct Layout {
    pub glyphs: Vec<Glyph>,
    /// The box POV-Ray gives the string in x and y: each glyph's box as its font states it
    /// (widened to its outline's points), and a point where each space stands.
    pub min: DVec2,
    pub max: DVec2,
    /// Bytes of characters beyond ASCII, each drawn as a space.
    pub replaced: usize,
}

impl Font {
    /// The font in `data`: the first face of a TrueType file (or collection), with outlines.
    pub fn new(data: Vec<u8>) -> Result<Font, String> {
        let face = Face::parse(&data, 0).map_err(|e| format!("not a TrueType font ({e})"))?;
        if face.tables().glyf.is_none() && face.tables().cff.is_none() {
            return Err("the font has no glyph outlines".into());
        }
        if face.units_per_em() == 0 {
            return Err("the font's units per em is 0".into());
        }
        let mut kerning = HashMap::new();
        if let Some(table) = face.tables().kern {
            for sub in table.subtables {
                let kern::Format::Format0(pairs) = sub.format else {
                    continue;
                };
                if !sub.horizontal || sub.has_cross_stream {
                    continue;
                }
                let mut seen = std::collections::HashSet::new();
                for p in pairs.pairs {
                    // The first of a pair written twice in one subtable.
                    if seen.insert(p.pair) {
                        *kerning.entry((p.left().0, p.right().0)).or_insert(0.0) +=
                            f64::from(p.value);
                    }
                }
            }
        }
        Ok(Font { data, kerning })
    }

    fn face(&self) -> Face<'_> {
        Face::parse(&self.data, 0).expect("checked in Font::new")
    }

    /// `text` laid out with `offset` added after each character.
    pub fn layout(&self, text: &str, offset: DVec2) -> Layout {
        let face = self.face();
        let f = 1.0 / f64::from(face.units_per_em());
        let map = CharMap::choose(&face);
        let mut out = Layout {
            glyphs: Vec::new(),
            min: DVec2::splat(f64::INFINITY),
            max: DVec2::splat(f64::NEG_INFINITY),
            replaced: 0,
        };
        let mut pen = DVec2::ZERO;
        let mut previous: Option<GlyphId> = None;
        for ch in text.chars() {
            let codes = if ch.is_ascii() {
                1
            } else {
                out.replaced += ch.len_utf8();
                ch.len_utf8()
            };
            let code = if ch.is_ascii() { ch as u32 } else { 0x20 };
            for _ in 0..codes {
                let id = map
                    .as_ref()
                    .and_then(|m| m.glyph(code))
                    .unwrap_or(GlyphId(0));
                let advance = f64::from(face.glyph_hor_advance(id).unwrap_or(0));
                let bearing = f64::from(face.glyph_hor_side_bearing(id).unwrap_or(0));
                // A space has no outline, and a box of nothing at its origin.
                let (contours, (lo, hi)) = if code == 0x20 {
                    (Vec::new(), (DVec2::ZERO, DVec2::ZERO))
                } else {
                    outline(&face, id)
                };
                let x_min = lo.x;
                let origin = match previous {
                    None => {
                        let origin = DVec2::new(-x_min * f, 0.0);
                        pen.x = (advance - bearing) * f;
                        origin
                    }
                    Some(left) => {
                        let k = self
                            .kerning
                            .get(&(left.0, id.0))
                            .map_or(0.0, |k| k.max(-f64::from(face.units_per_em())));
                        let origin = DVec2::new(pen.x + (bearing - x_min + k) * f, pen.y);
                        pen.x += (advance + k) * f;
                        origin
                    }
                };
                pen += offset;
                previous = Some(id);
                out.min = out.min.min(origin + lo * f);
                out.max = out.max.max(origin + hi * f);
                let placed: Vec<Vec<Segment>> = contours
                    .iter()
                    .map(|c| c.iter().map(|s| place(*s, f, origin)).collect())
                    .collect();
                if let Some(g) = Glyph::new(&placed) {
                    out.glyphs.push(g);
                }
            }
        }
        if out.min.x > out.max.x {
            (out.min, out.max) = (DVec2::ZERO, DVec2::ZERO);
        }
        out
    }
}

/// A segment in font units, scaled and moved to `origin`.
fn place(s: Segment, f: f64, origin: DVec2) -> Segment {
    let p = |v: DVec2| origin + v * f;
    match s {
        Segment::Line(a, b) => Segment::Line(p(a), p(b)),
        Segment::Quad(a, c, b) => Segment::Quad(p(a), p(c), p(b)),
    }
}

/// The glyph's contours in font units, and its box: the box in the glyph's header widened to
/// every point of its outline, as POV-Ray takes it (some fonts' headers are short of the
/// outline, some beyond it).
fn outline(face: &Face<'_>, id: GlyphId) -> (Vec<Vec<Segment>>, (DVec2, DVec2)) {
    let mut b = Contours::default();
    let computed = face.outline_glyph(id, &mut b);
    let header = face.tables().glyf.and_then(|g| g.bbox(id));
    let boxed = [computed, header]
        .into_iter()
        .flatten()
        .map(|r| {
            (
                p(r.x_min.into(), r.y_min.into()),
                p(r.x_max.into(), r.y_max.into()),
            )
        })
        .reduce(|(a, b), (c, d)| (a.min(c), b.max(d)))
        .unwrap_or((DVec2::ZERO, DVec2::ZERO));
    b.close();
    (b.done, boxed)
}

/// The character map POV-Ray reads.
struct CharMap<'a> {
    table: cmap::Subtable<'a>,
}

impl<'a> CharMap<'a> {
    fn choose(face: &Face<'a>) -> Option<CharMap<'a>> {
        use ttf_parser::PlatformId::{Macintosh, Unicode, Windows};
        let maps = face.tables().cmap?;
        [Macintosh, Windows, Unicode]
            .into_iter()
            .find_map(|platform| {
                maps.subtables
                    .into_iter()
                    .find(|s| {
                        s.platform_id == platform
                            && matches!(
                                s.format,
                                cmap::Format::ByteEncodingTable(_)
                                    | cmap::Format::SegmentMappingToDeltaValues(_)
                                    | cmap::Format::TrimmedTableMapping(_)
                            )
                    })
                    .map(|table| CharMap { table })
            })
    }

    fn glyph(&self, code: u32) -> Option<GlyphId> {
        self.table.glyph_index(code).or_else(|| {
            let symbol = matches!(
                self.table.format,
                cmap::Format::SegmentMappingToDeltaValues(_)
            );
            (symbol && code < 0x100)
                .then(|| self.table.glyph_index(code + 0xF000))
                .flatten()
        })
    }
}

/// Collects an outline as closed contours of segments, in font units. Cubic curves (in
/// OpenType fonts with CFF outlines, which POV-Ray cannot read) become quadratics, four to a
/// cubic.
#[derive(Default)]
struct Contours {
    done: Vec<Vec<Segment>>,
    current: Vec<Segment>,
    start: DVec2,
    at: DVec2,
}

impl Contours {
    fn push(&mut self, s: Segment) {
        self.current.push(s);
    }
}

fn p(x: f32, y: f32) -> DVec2 {
    DVec2::new(f64::from(x), f64::from(y))
}

impl OutlineBuilder for Contours {
    fn move_to(&mut self, x: f32, y: f32) {
        self.close();
        self.start = p(x, y);
        self.at = self.start;
    }

    fn line_to(&mut self, x: f32, y: f32) {
        let to = p(x, y);
        if to != self.at {
            self.push(Segment::Line(self.at, to));
        }
        self.at = to;
    }

    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        let to = p(x, y);
        self.push(Segment::Quad(self.at, p(x1, y1), to));
        self.at = to;
    }

    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        let (a, c1, c2, b) = (self.at, p(x1, y1), p(x2, y2), p(x, y));
        let cubic = |t: f64| {
            let u = 1.0 - t;
            a * (u * u * u) + c1 * (3.0 * u * u * t) + c2 * (3.0 * u * t * t) + b * (t * t * t)
        };
        let tangent = |t: f64| {
            let u = 1.0 - t;
            (c1 - a) * (3.0 * u * u) + (c2 - c1) * (6.0 * u * t) + (b - c2) * (3.0 * t * t)
        };
        // Each quarter as the quadratic with the cubic's ends and its mean end tangent.
        const PIECES: usize = 4;
        for i in 0..PIECES {
            let (t0, t1) = (i as f64 / PIECES as f64, (i + 1) as f64 / PIECES as f64);
            let (p0, p1) = (cubic(t0), cubic(t1));
            let h = (t1 - t0) / 2.0;
            let c = ((p0 + tangent(t0) * h) + (p1 - tangent(t1) * h)) / 2.0;
            self.push(Segment::Quad(p0, c, p1));
        }
        self.at = b;
    }

    fn close(&mut self) {
        if self.current.is_empty() {
            return;
        }
        if self.at != self.start {
            self.push(Segment::Line(self.at, self.start));
        }
        self.at = self.start;
        self.done.push(std::mem::take(&mut self.current));
    }
}
