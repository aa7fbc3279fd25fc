//! Acceleration structures: which objects a ray may hit, without testing them all.

pub mod bvh;
