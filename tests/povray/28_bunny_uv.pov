// The Stanford bunny as mesh2 with per-vertex normals and uv vectors (a cylindrical projection,
// make_bunny_uv.py), with a checker in uv space: the checker follows the surface, not space.
// Tests: mesh2 uv_vectors, barycentric uv interpolation, uv_mapping on a mesh, smooth shading.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
#include "bunny_uv.inc"
camera { location <0, 8, -20> look_at <0, 4, 0> angle 40 }
light_source { <-15, 30, -25> color rgb 1 }
light_source { <20, 12, -10> color rgb <0.3, 0.3, 0.35> }
plane { y, 0 pigment { color rgb 0.7 } finish { ambient 0.1 diffuse 0.7 } }
object { Bunny
  texture {
    uv_mapping
    pigment { checker color rgb <0.95, 0.75, 0.4> color rgb <0.6, 0.2, 0.15> scale <1/24, 1/12, 1> }
    finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 30 }
  }
  rotate y*-30
}
