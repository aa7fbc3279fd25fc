// uv_mapping on every shape with surface coordinates: a sphere, a box (its unfolded cube
// cross), a torus, and a mesh2 with uv_vectors, each with the same image and a checker in uv
// space, turned so that the seams and poles show. Object transforms after the texture do not
// move a uv pattern; transforms inside the pigment act in uv space.
// Tests: uv_mapping, uv of sphere/box/torus/mesh2, pattern transforms in uv space.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> angle 55 }
light_source { <-4, 9, -7> color rgb 1 }
light_source { <6, 2, -6> color rgb 0.5 shadowless }
plane { y, -0.5 pigment { color rgb 0.5 } }
sphere { 0, 1
  pigment { uv_mapping image_map { png "uvgrid.png" interpolate 2 } }
  rotate <20, -70, 0> translate <-2.4, 1.2, 0>
}
box { -1, 1
  texture { uv_mapping pigment { checker color rgb <0.9, 0.8, 0.2> color rgb <0.2, 0.3, 0.8> scale 1/12 } }
  rotate <-25, 35, 0> scale 0.8 translate <0, 0.8, 0>
}
torus { 0.9, 0.35
  pigment { uv_mapping image_map { png "uvgrid.png" } scale <0.5, 1, 1> }
  rotate x*-60 translate <2.4, 1, 0>
}
mesh2 {
  vertex_vectors { 4, <-1, 0, 0>, <1, 0, 0>, <1, 1.2, 0>, <-1, 1.2, 0> }
  uv_vectors { 4, <0, 0>, <2, 0>, <2, 1>, <0, 1> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  pigment { uv_mapping image_map { png "uvgrid.png" interpolate 2 } }
  rotate y*15 translate <0, -0.45, -2.2>
}
