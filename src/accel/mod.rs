//! Acceleration structures: which objects or triangles a ray may hit, without testing them all.
//! `bvh` over a scene's objects, `tri_bvh` over a mesh's triangles (collapsed into `wide`, four
//! children a node, for traversal), `octree` the report's structure kept as the baseline.

pub mod bvh;
pub mod octree;
pub mod simd;
pub mod tri_bvh;
pub mod wide;
