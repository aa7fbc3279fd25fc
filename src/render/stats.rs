//! Counters of what a render did: rays by kind, intersection tests by shape, samples. Each
//! worker counts into its own `Stats` (plain integers, no atomics on the per-ray path) and the
//! totals are summed once per tile.

use std::ops::AddAssign;

use crate::geometry::Shape;

/// The shapes counted separately, in the order of `Stats::tests`.
pub const SHAPE_NAMES: [&str; Shape::NAMES.len()] = Shape::NAMES;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    pub camera_rays: u64,
    pub shadow_rays: u64,
    pub reflected_rays: u64,
    pub refracted_rays: u64,
    /// Transparent surfaces passed straight through (ior 1), which POV-Ray does not count as a
    /// new trace level.
    pub transmitted_rays: u64,
    /// Primary samples beyond one per pixel.
    pub supersamples: u64,
    /// Ray-shape intersection tests, by shape (see `SHAPE_NAMES`).
    pub tests: [u64; SHAPE_NAMES.len()],
    /// Triangles tested inside meshes.
    pub triangle_tests: u64,
    /// Rays cut short by max_trace_level or adc_bailout (or after passing straight through too
    /// many ior-1 surfaces).
    pub depth_cutoffs: u64,
    /// The deepest trace level reached (1: camera rays only).
    pub deepest: u32,
}

impl Stats {
    pub fn total_rays(&self) -> u64 {
        self.camera_rays
            + self.shadow_rays
            + self.reflected_rays
            + self.refracted_rays
            + self.transmitted_rays
    }

    pub fn total_tests(&self) -> u64 {
        self.tests.iter().sum()
    }

    pub fn count_test(&mut self, shape: &Shape) {
        self.tests[shape.index()] += 1;
    }

    /// The tests of the shape called `name`.
    pub fn tests_of(&self, name: &str) -> u64 {
        SHAPE_NAMES
            .iter()
            .position(|&n| n == name)
            .map_or(0, |i| self.tests[i])
    }
}

impl AddAssign for Stats {
    fn add_assign(&mut self, o: Stats) {
        self.camera_rays += o.camera_rays;
        self.shadow_rays += o.shadow_rays;
        self.reflected_rays += o.reflected_rays;
        self.refracted_rays += o.refracted_rays;
        self.transmitted_rays += o.transmitted_rays;
        self.supersamples += o.supersamples;
        for (a, b) in self.tests.iter_mut().zip(o.tests) {
            *a += b;
        }
        self.triangle_tests += o.triangle_tests;
        self.depth_cutoffs += o.depth_cutoffs;
        self.deepest = self.deepest.max(o.deepest);
    }
}
