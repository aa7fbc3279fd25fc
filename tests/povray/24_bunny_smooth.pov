// The Stanford bunny as mesh2 with per-vertex normals (smooth shading), over a checker floor, lit
// by two lights with Phong highlights, so the interpolated normals show in the shading, in the
// highlights and at the shadow terminator.
// Tests: mesh2 normal_vectors/normal_indices, smooth shading, mesh transforms, shadows of a mesh.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
#include "bunny_smooth.inc"
camera { location <0, 8, -20> look_at <0, 4, 0> angle 40 }
light_source { <-15, 30, -25> color rgb 1 }
light_source { <20, 12, -10> color rgb <0.3, 0.3, 0.35> }
plane { y, 0
  pigment { checker color rgb 0.85 color rgb <0.35, 0.4, 0.45> scale 2 }
  finish { ambient 0.1 diffuse 0.7 }
}
object { Bunny
  pigment { color rgb <0.9, 0.7, 0.5> }
  finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 40 }
  rotate y*-20
  translate x*0.5
}
