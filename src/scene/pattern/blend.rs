//! Blend maps: `color_map`, `pigment_map`, `normal_map`, `texture_map`, `slope_map`. Entries
//! stay in written order (POV-Ray does not sort them) and are read by POV-Ray's rule, shared by
//! every kind of map.

use super::super::colour::Rgbft;

/// What a map gives at a value: one entry, or two blended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Pick {
    One(usize),
    /// Entries `lo` and `hi` (the one before it), `t` of the way from `lo` to `hi`.
    Between {
        lo: usize,
        hi: usize,
        t: f64,
    },
}

/// Which entries apply at `v`, for entries at `positions`: at or past the last entry's value,
/// the last; otherwise the first entry whose value `v` does not exceed, blended with the one
/// before it (so below the first, the first; at a value several entries share, the first of
/// them; just above it, the last of them starts the next blend).
pub fn pick(positions: impl ExactSizeIterator<Item = f64> + Clone, v: f64) -> Pick {
    let n = positions.len();
    if n == 0 {
        return Pick::One(0);
    }
    if positions.clone().last().is_some_and(|last| v >= last) {
        return Pick::One(n - 1);
    }
    let mut prev = (0, f64::NAN);
    for (i, e) in positions.enumerate() {
        if v > e {
            prev = (i, e);
            continue;
        }
        if v == e || i == 0 {
            return Pick::One(i);
        }
        let t = (v - prev.1) / (e - prev.1);
        return Pick::Between {
            lo: prev.0,
            hi: i,
            t,
        };
    }
    Pick::One(n - 1)
}

/// Each entry of `map` that a value picks, with its share of the result: with `by` a value,
/// the entry at it or the two around it (blended as `pick` says); with `by` None (`average`),
/// every entry, weighted by its value over their sum.
pub fn for_each_share<'a, T>(map: &'a [(f64, T)], by: Option<f64>, mut f: impl FnMut(f64, &'a T)) {
    let Some(v) = by else {
        let total: f64 = map.iter().map(|e| e.0).sum();
        for (w, e) in map {
            f(w / total, e);
        }
        return;
    };
    match pick(map.iter().map(|e| e.0), v) {
        Pick::One(i) => {
            if let Some(e) = map.get(i) {
                f(1.0, &e.1);
            }
        }
        Pick::Between { lo, hi, t } => {
            f(1.0 - t, &map[lo].1);
            f(t, &map[hi].1);
        }
    }
}

/// `color_map { [v colour] ... }`.
#[derive(Clone, Debug, PartialEq)]
pub struct ColourMap {
    pub entries: Vec<(f64, Rgbft)>,
}

/// POV-Ray's longest map.
pub const MAX_MAP_ENTRIES: usize = 256;

impl ColourMap {
    pub fn lookup(&self, v: f64) -> Rgbft {
        if self.entries.is_empty() {
            return Rgbft::BLACK;
        }
        match pick(self.entries.iter().map(|e| e.0), v) {
            Pick::One(i) => self.entries[i].1,
            Pick::Between { lo, hi, t } => self.entries[lo].1.lerp(self.entries[hi].1, t),
        }
    }

    pub fn gray() -> ColourMap {
        ColourMap {
            entries: vec![(0.0, Rgbft::BLACK), (1.0, Rgbft::WHITE)],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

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
        // At or past the last entry's value, the last entry, wherever the others are.
        let m = ColourMap {
            entries: vec![(0.0, red), (1.0, green), (0.5, blue)],
        };
        assert_eq!(m.lookup(0.7), blue);
    }
}
