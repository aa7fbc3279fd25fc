//! Counters of what a render did: rays by kind, intersection tests, samples. Each worker counts
//! into its own `Stats` (plain integers, no atomics on the per-ray path) and the totals are summed
//! once per tile.

use std::ops::AddAssign;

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
    /// Ray-object intersection tests, by shape.
    pub tests_sphere: u64,
    pub tests_plane: u64,
    pub tests_other: u64,
    /// Rays cut short by max_trace_level or adc_bailout.
    pub depth_cutoffs: u64,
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
        self.tests_sphere + self.tests_plane + self.tests_other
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
        self.tests_sphere += o.tests_sphere;
        self.tests_plane += o.tests_plane;
        self.tests_other += o.tests_other;
        self.depth_cutoffs += o.depth_cutoffs;
    }
}
