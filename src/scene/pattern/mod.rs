//! Patterns: the functions of pattern space that pick or blend a pigment's colours, with
//! POV-Ray 3.7's conventions measured point by point (docs/language.md lists them).
//!
//! Block patterns (`checker`, `hexagon`, `brick`) choose one of a list of pigments. The others
//! give a value that goes through POV-Ray's pipeline: `frequency` and `phase`, a wrap into
//! 0..1 (POV-Ray's `fmod(t, 1.00001)`, negatives lifted by one), a wave shape, then a colour
//! map. Noise (`bozo`, `granite`, `turbulence`) is Prism's own gradient noise: it looks like
//! POV-Ray's but is not the same function (POV-Ray's comes from its internal tables).

use glam::DVec3;

use super::colour::Rgbft;

pub mod noise;
mod noise_table;

/// Patterns that choose one entry of a list.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BlockPattern {
    /// Parity of floor(x) + floor(y) + floor(z); even picks the first entry.
    Checker,
    /// Hexagons of side 1 in the x-z plane, three entries.
    Hexagon,
    /// Bricks of `size` with `mortar` between them: entry 0 is the mortar, 1 the brick.
    Brick { size: DVec3, mortar: f64 },
}

impl BlockPattern {
    /// Which entry applies at `p` (pattern space).
    pub fn select(self, p: DVec3) -> usize {
        match self {
            BlockPattern::Checker => {
                // POV-Ray 3.7 nudges coordinates by 1e-10 so a surface at an integer (a floor at
                // y = 0) does not flicker between cells from rounding.
                const NUDGE: f64 = 1e-10;
                let s = (p.x + NUDGE).floor() + (p.y + NUDGE).floor() + (p.z + NUDGE).floor();
                (s.rem_euclid(2.0) != 0.0) as usize
            }
            BlockPattern::Hexagon => hexagon(p.x, p.z),
            BlockPattern::Brick { size, mortar } => brick(p, size, mortar),
        }
    }

    pub fn entries(self) -> usize {
        match self {
            BlockPattern::Hexagon => 3,
            _ => 2,
        }
    }

    /// POV-Ray's colours when the pattern is given none.
    pub fn default_colours(self) -> Vec<Rgbft> {
        let rgb = |r, g, b| Rgbft::rgb(DVec3::new(r, g, b));
        match self {
            BlockPattern::Checker => vec![rgb(0.0, 0.0, 1.0), rgb(0.0, 1.0, 0.0)],
            BlockPattern::Hexagon => {
                vec![rgb(0.0, 0.0, 1.0), rgb(0.0, 1.0, 0.0), rgb(1.0, 0.0, 0.0)]
            }
            BlockPattern::Brick { .. } => vec![rgb(0.5, 0.5, 0.5), rgb(0.6, 0.15, 0.15)],
        }
    }
}

/// The hexagon (0, 1 or 2) holding (x, z): regular hexagons of circumradius 1 centred on the
/// lattice i·(1.5, √3/2) + j·(0, √3), coloured (j − i) mod 3; the one at the origin is 0.
fn hexagon(x: f64, z: f64) -> usize {
    let h = 3f64.sqrt() / 2.0;
    // Lattice coordinates of the point, then the nearest of the candidate centres around it.
    let fi = x / 1.5;
    let fj = (z - fi * h) / (2.0 * h);
    let (i0, j0) = (fi.floor() as i64, fj.floor() as i64);
    let mut best = (f64::INFINITY, 0i64, 0i64);
    for di in -1..=2 {
        for dj in -1..=2 {
            let (i, j) = (i0 + di, j0 + dj);
            let cx = 1.5 * i as f64;
            let cz = h * i as f64 + 2.0 * h * j as f64;
            let d = (x - cx).powi(2) + (z - cz).powi(2);
            if d < best.0 {
                best = (d, i, j);
            }
        }
    }
    (best.2 - best.1).rem_euclid(3) as usize
}

/// POV-Ray's brick: 0 in the mortar, 1 in a brick. Mortar fills the top `mortar` of each cell
/// on every axis; odd rows shift by half a brick in x, even rows in z.
fn brick(p: DVec3, size: DVec3, mortar: f64) -> usize {
    // POV-Ray nudges the point by 1e-10, as for checker.
    let p = p + DVec3::splat(1e-10);
    let m = |v: f64, s: f64| v - s * (v / s).floor();
    let row = (p.y / size.y).floor();
    if p.y - row * size.y >= size.y - mortar {
        return 0;
    }
    let (mut x, mut z) = (p.x, p.z);
    if row.rem_euclid(2.0) != 0.0 {
        x += size.x / 2.0;
    } else {
        z += size.z / 2.0;
    }
    if m(x, size.x) >= size.x - mortar || m(z, size.z) >= size.z - mortar {
        0
    } else {
        1
    }
}

/// Patterns that give a value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ValuePattern {
    /// Along a unit axis.
    Gradient(DVec3),
    /// Around the y axis, decreasing from +x toward +z.
    Radial,
    /// `x`, with a triangle wave by default.
    Marble,
    /// Rings around the z axis.
    Wood,
    /// Smooth noise.
    Bozo,
    /// A fractal sum of noise.
    Granite,
}

impl ValuePattern {
    /// The pattern's value before frequency, phase and wave.
    fn raw(self, p: DVec3, turb: Option<&Turbulence>) -> f64 {
        match self {
            ValuePattern::Gradient(axis) => {
                let v = p.dot(axis);
                // POV-Ray wraps a gradient above 1 itself (so x = 1 is exactly 1).
                if v > 1.0 { v % 1.0 } else { v }
            }
            ValuePattern::Radial => p.x.atan2(p.z) / std::f64::consts::TAU + 0.75,
            ValuePattern::Marble => p.x + turb.map_or(0.0, |t| t.scalar(p)),
            ValuePattern::Wood => {
                let v = (p.x * p.x + p.y * p.y).sqrt();
                v + turb.map_or(0.0, |t| t.scalar(p))
            }
            ValuePattern::Bozo => noise(p),
            ValuePattern::Granite => {
                let mut sum = 0.0;
                let mut freq = 1.0;
                for _ in 0..6 {
                    sum += (2.0 * noise(p * freq * 4.0) - 1.0).abs() / freq;
                    freq *= 2.0;
                }
                sum.clamp(0.0, 1.0)
            }
        }
    }

    /// Marble and wood apply turbulence to their value; the others displace the point.
    fn turbulence_in_value(self) -> bool {
        matches!(self, ValuePattern::Marble | ValuePattern::Wood)
    }

    pub fn default_wave(self) -> Wave {
        match self {
            ValuePattern::Marble | ValuePattern::Wood => Wave::Triangle,
            _ => Wave::Ramp,
        }
    }

    pub fn uses_noise(self) -> bool {
        matches!(self, ValuePattern::Bozo | ValuePattern::Granite)
    }

    /// POV-Ray's colour map for the pattern when it is given none.
    pub fn default_map(self) -> ColourMap {
        let rgb = |r, g, b| Rgbft::rgb(DVec3::new(r, g, b));
        let entries = match self {
            ValuePattern::Radial => vec![
                (0.0, rgb(0.0, 1.0, 1.0)),
                (1.0 / 3.0, rgb(1.0, 1.0, 0.0)),
                (2.0 / 3.0, rgb(1.0, 0.0, 1.0)),
                (1.0, rgb(0.0, 1.0, 1.0)),
            ],
            ValuePattern::Marble => vec![
                (0.0, rgb(0.9, 0.8, 0.8)),
                (0.9, rgb(0.9, 0.08, 0.08)),
                (0.9, rgb(0.0, 0.0, 0.0)),
                (1.0, rgb(0.0, 0.0, 0.0)),
            ],
            ValuePattern::Wood => vec![
                (0.0, rgb(0.666, 0.312, 0.2)),
                (0.6, rgb(0.666, 0.312, 0.2)),
                (0.6, rgb(0.4, 0.1333, 0.066)),
                (1.0, rgb(0.4, 0.1333, 0.066)),
            ],
            ValuePattern::Bozo => {
                let (w, g, b, r) = (
                    rgb(1.0, 1.0, 1.0),
                    rgb(0.0, 1.0, 0.0),
                    rgb(0.0, 0.0, 1.0),
                    rgb(1.0, 0.0, 0.0),
                );
                vec![
                    (0.0, w),
                    (0.4, w),
                    (0.4, g),
                    (0.6, g),
                    (0.6, b),
                    (0.8, b),
                    (0.8, r),
                    (1.0, r),
                ]
            }
            _ => vec![(0.0, Rgbft::BLACK), (1.0, rgb(1.0, 1.0, 1.0))],
        };
        ColourMap { entries }
    }
}

/// The shape applied to a pattern's value after wrapping it into 0..1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Wave {
    Ramp,
    Triangle,
    Sine,
    Scallop,
    Cubic,
    Poly(f64),
}

impl Wave {
    pub fn apply(self, t: f64) -> f64 {
        match self {
            Wave::Ramp => t,
            Wave::Triangle => {
                if t < 0.5 {
                    2.0 * t
                } else {
                    2.0 * (1.0 - t)
                }
            }
            Wave::Sine => (1.0 + (std::f64::consts::TAU * t).sin()) / 2.0,
            Wave::Scallop => (std::f64::consts::PI * t).sin().abs(),
            Wave::Cubic => t * t * (3.0 - 2.0 * t),
            Wave::Poly(e) => t.powf(e),
        }
    }
}

/// `color_map { [v colour] ... }`: entries in written order (POV-Ray does not sort them).
#[derive(Clone, Debug, PartialEq)]
pub struct ColourMap {
    pub entries: Vec<(f64, Rgbft)>,
}

/// POV-Ray's longest colour map.
pub const MAX_MAP_ENTRIES: usize = 256;

impl ColourMap {
    /// The colour at `w`: the first entry at or above `w`, blended with the one before it.
    pub fn lookup(&self, w: f64) -> Rgbft {
        let e = &self.entries;
        let Some(&(v0, c0)) = e.first() else {
            return Rgbft::BLACK;
        };
        if w <= v0 {
            return c0;
        }
        for i in 1..e.len() {
            let (v, c) = e[i];
            if w <= v {
                let (pv, pc) = e[i - 1];
                let span = v - pv;
                if span <= 0.0 {
                    return c;
                }
                let f = (w - pv) / span;
                return pc.lerp(c, f);
            }
        }
        e[e.len() - 1].1
    }
}

/// `turbulence` with `octaves`, `omega` and `lambda`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Turbulence {
    pub amount: DVec3,
    pub octaves: u32,
    pub omega: f64,
    pub lambda: f64,
}

impl Default for Turbulence {
    fn default() -> Self {
        Turbulence {
            amount: DVec3::ZERO,
            octaves: 6,
            omega: 0.5,
            lambda: 2.0,
        }
    }
}

impl Turbulence {
    pub fn is_none(&self) -> bool {
        self.amount == DVec3::ZERO
    }

    /// The point moved by the vector turbulence.
    pub fn displace(&self, p: DVec3) -> DVec3 {
        let mut sum = DVec3::ZERO;
        let (mut amp, mut freq) = (1.0, 1.0);
        for _ in 0..self.octaves {
            let q = p * freq;
            sum += amp * DVec3::new(snoise(q), snoise(q + OFF1), snoise(q + OFF2));
            amp *= self.omega;
            freq *= self.lambda;
        }
        p + sum * self.amount
    }

    /// The scalar turbulence marble and wood add to their value.
    pub fn scalar(&self, p: DVec3) -> f64 {
        let mut sum = 0.0;
        let (mut amp, mut freq) = (1.0, 1.0);
        for _ in 0..self.octaves {
            sum += amp * snoise(p * freq).abs();
            amp *= self.omega;
            freq *= self.lambda;
        }
        sum * self.amount.x.abs()
    }
}

const OFF1: DVec3 = DVec3::new(31.416, -47.853, 12.793);
const OFF2: DVec3 = DVec3::new(-93.989, 24.525, 61.283);

/// A value pattern with its modifiers.
#[derive(Clone, Debug, PartialEq)]
pub struct Mapped {
    pub pattern: ValuePattern,
    pub map: std::sync::Arc<ColourMap>,
    pub wave: Wave,
    pub frequency: f64,
    pub phase: f64,
    pub turbulence: Option<Turbulence>,
}

impl Mapped {
    pub fn new(pattern: ValuePattern) -> Mapped {
        Mapped {
            pattern,
            map: std::sync::Arc::new(pattern.default_map()),
            wave: pattern.default_wave(),
            frequency: 1.0,
            phase: 0.0,
            turbulence: None,
        }
    }

    /// The pattern's value at `p` after frequency, phase, wrap and wave: what the map reads.
    pub fn value(&self, p: DVec3) -> f64 {
        let turb = self.turbulence.as_ref().filter(|t| !t.is_none());
        let (p, tv) = match turb {
            Some(t) if !self.pattern.turbulence_in_value() => (t.displace(p), None),
            t => (p, t),
        };
        let raw = self.pattern.raw(p, tv);
        let mut t = (raw * self.frequency + self.phase) % 1.00001;
        if t < 0.0 {
            t += 1.0;
        }
        if t < 0.0 {
            t += 1.0;
        }
        self.wave.apply(t)
    }

    pub fn colour(&self, p: DVec3) -> Rgbft {
        self.map.lookup(self.value(p))
    }
}

/// Noise in 0..1 with the default generator, as `bozo` reads it.
pub fn noise(p: DVec3) -> f64 {
    noise::noise(p, noise::Generator::default())
}

/// Noise in about -1..1.
pub fn snoise(p: DVec3) -> f64 {
    2.0 * noise(p) - 1.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mapped(p: ValuePattern) -> Mapped {
        Mapped::new(p)
    }

    #[test]
    fn checker_cell_at_origin_is_the_first_colour() {
        let c = BlockPattern::Checker;
        assert_eq!(c.select(DVec3::new(0.5, 0.0, 0.5)), 0);
        assert_eq!(c.select(DVec3::new(1.5, 0.0, 0.5)), 1);
        assert_eq!(c.select(DVec3::new(-0.5, 0.0, 0.5)), 1);
        // A hit on plane y = 0 computed as y = -1e-17 stays in the cell above.
        assert_eq!(c.select(DVec3::new(0.5, -1e-17, 0.5)), 0);
        assert_eq!(c.select(DVec3::new(0.5, -1e-9, 0.5)), 1);
    }

    #[test]
    fn hexagons_are_coloured_as_pov_ray_colours_them() {
        let h = |x, z| BlockPattern::Hexagon.select(DVec3::new(x, 7.0, z));
        // The cell at the origin, its corners at (±1, 0) and flat sides at z = ±√3/2.
        assert_eq!(h(0.0, 0.0), 0);
        assert_eq!(h(0.95, 0.0), 0);
        assert_eq!(h(0.0, 0.85), 0);
        assert_eq!(h(0.0, 3f64.sqrt()), 1);
        assert_eq!(h(1.5, 3f64.sqrt() / 2.0), 2);
        assert_eq!(h(0.0, 0.9), 1);
        assert_eq!(h(1.5, -3f64.sqrt() / 2.0), 1);
    }

    #[test]
    fn bricks_have_mortar_on_top_and_alternate_rows() {
        let b = |x, y, z| {
            BlockPattern::Brick {
                size: DVec3::new(8.0, 3.0, 4.5),
                mortar: 0.5,
            }
            .select(DVec3::new(x, y, z))
        };
        assert_eq!(b(1.0, 1.0, 1.0), 1);
        assert_eq!(b(1.0, 2.6, 1.0), 0); // the top half-unit of the row
        // Row 0 shifts z by half a brick: mortar where z + 2.25 is in 4.0..4.5.
        assert_eq!(b(1.0, 1.0, 1.9), 0);
        assert_eq!(b(1.0, 1.0, 1.7), 1);
        // Row 1 shifts x by 4: mortar where x + 4 is in 7.5..8.
        assert_eq!(b(3.6, 4.0, 1.0), 0);
        assert_eq!(b(3.4, 4.0, 1.0), 1);
        // Mortar is closed below, open above: x = 7.5 is mortar, x = 8 is brick (row 0, no shift).
        assert_eq!(b(7.5, 1.0, 1.0), 0);
        assert_eq!(b(8.0, 1.0, 1.0), 1);
        // Points are nudged by 1e-10 first (measured on POV-Ray): y = -0.99e-10 is row 0.
        assert_eq!(b(1.0, -0.99e-10, 1.0), 1);
        assert_eq!(b(1.0, -1.01e-10, 1.0), 0);
        assert_eq!(b(7.5 - 1.01e-10, 1.0, 1.0), 1);
        assert_eq!(b(7.5 - 0.99e-10, 1.0, 1.0), 0);
    }

    #[test]
    fn gradient_wraps_as_pov_ray_does() {
        let g = mapped(ValuePattern::Gradient(DVec3::X));
        let v = |x: f64| g.value(DVec3::new(x, 0.0, 0.0));
        assert_eq!(v(0.25), 0.25);
        assert_eq!(v(1.0), 1.0);
        assert!((v(1.25) - 0.25).abs() < 1e-15);
        // Negative values go through fmod(t, 1.00001) and are lifted by one.
        assert!((v(-1.25) - 0.75001).abs() < 1e-12);
        assert!((v(-2.0) - 0.00001).abs() < 1e-12);
    }

    #[test]
    fn radial_decreases_from_x_toward_z() {
        let r = mapped(ValuePattern::Radial);
        let v = |x: f64, z: f64| r.value(DVec3::new(x, 3.0, z));
        assert_eq!(v(1.0, 0.0), 1.0);
        assert!((v(-1.0, 0.0) - 0.5).abs() < 1e-12);
        assert!((v(0.0, 1.0) - 0.75).abs() < 1e-12);
        assert!((v(0.0, -1.0) - 0.25).abs() < 1e-4);
    }

    #[test]
    fn marble_and_wood_use_a_triangle_wave() {
        let m = mapped(ValuePattern::Marble);
        assert!((m.value(DVec3::new(0.25, 0.0, 0.0)) - 0.5).abs() < 1e-12);
        assert!((m.value(DVec3::new(0.5, 0.0, 0.0)) - 1.0).abs() < 1e-12);
        let w = mapped(ValuePattern::Wood);
        assert!((w.value(DVec3::new(0.3, 0.4, 9.0)) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn waves() {
        assert_eq!(Wave::Triangle.apply(0.25), 0.5);
        assert_eq!(Wave::Sine.apply(0.25), 1.0);
        assert!((Wave::Scallop.apply(0.5) - 1.0).abs() < 1e-15);
        assert_eq!(Wave::Cubic.apply(0.5), 0.5);
        assert_eq!(Wave::Poly(2.0).apply(0.5), 0.25);
    }

    #[test]
    fn colour_maps_read_entries_in_written_order() {
        let rgb = |r, g, b| Rgbft::rgb(DVec3::new(r, g, b));
        let (red, green, blue) = (rgb(1.0, 0.0, 0.0), rgb(0.0, 1.0, 0.0), rgb(0.0, 0.0, 1.0));
        let m = ColourMap {
            entries: vec![(0.4, red), (0.2, green), (0.8, blue)],
        };
        assert_eq!(m.lookup(0.1), red);
        assert_eq!(m.lookup(0.4), red);
        // Above 0.4 the first entry at or above w is blue, blended from green.
        let c = m.lookup(0.5);
        assert!((c.rgb - DVec3::new(0.0, 0.5, 0.5)).length() < 1e-12);
        assert_eq!(m.lookup(0.9), blue);
        // A repeated value is a sharp step.
        let m = ColourMap {
            entries: vec![(0.4, green), (0.4, blue), (1.0, red)],
        };
        assert_eq!(m.lookup(0.4), green);
        assert!((m.lookup(0.4 + 1e-9).rgb - blue.rgb).length() < 1e-6);
    }

    #[test]
    fn zero_turbulence_leaves_a_pattern_unchanged() {
        let mut m = mapped(ValuePattern::Marble);
        let p = DVec3::new(0.3, 1.7, -2.2);
        let before = m.value(p);
        m.turbulence = Some(Turbulence::default());
        assert_eq!(m.value(p), before);
        m.turbulence = Some(Turbulence {
            amount: DVec3::splat(0.5),
            ..Turbulence::default()
        });
        assert_ne!(m.value(p), before);
    }

    #[test]
    fn noise_is_smooth_and_in_range() {
        let mut prev = noise(DVec3::new(0.0, 0.37, -1.3));
        for i in 1..2000 {
            let p = DVec3::new(i as f64 * 0.001, 0.37, -1.3);
            let n = noise(p);
            assert!((0.0..=1.0).contains(&n));
            assert!((n - prev).abs() < 0.01, "jump at {p}");
            prev = n;
        }
    }
}
