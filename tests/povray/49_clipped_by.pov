// clipped_by: a sphere cut open by a box (its inside seen through the cut), a plane clipped to
// a disc by a cylinder and then turned (the transform after the clipped_by moves the clip), a
// torus clipped by an inverted box, a clipped sphere used in a difference, and a union clipped
// as a whole.
// Tests: that only the clipped object's surface shows, that transforms before the clipped_by
// leave the clip where it is and those after move it, inverse clips, and a clipped object's
// inside in CSG.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 0.6, 0> angle 60 }
light_source { <-5, 10, -8> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
plane { y, -1 pigment { checker rgb 0.8 rgb 0.4 } }
sphere { <-3, 0.5, 0>, 1.2 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.6 } clipped_by { box { <-5, -1, -5>, <5, 0.9, 5> } } }
plane { z, 0 pigment { rgb <0.3, 0.6, 1> } clipped_by { cylinder { <0, 0, -1>, <0, 0, 1>, 1 } } translate <0, 1.3, 1> rotate y*30 translate <0.2, 0, 0> }
torus { 1, 0.35 pigment { rgb <0.2, 0.9, 0.3> } scale 1.2 clipped_by { box { <0, -1, -2>, <2, 1, 0> inverse } } translate <3, 0, 0> rotate y*-20 }
difference {
  box { <-1, -1, -0.5>, <1, 0.4, 0.5> }
  sphere { <0, 0.4, -0.5>, 0.7 clipped_by { plane { x, 0.2 } } }
  pigment { rgb <1, 0.9, 0.4> } translate <0, -0.5, -2>
}
union {
  sphere { <-0.5, 0, 0>, 0.5 } sphere { <0.5, 0, 0>, 0.5 }
  clipped_by { plane { y, 0.2 } }
  pigment { rgb <0.8, 0.4, 1> } translate <-1.5, -0.5, -3>
}
