// A texture on a difference colours the cut surfaces (which belong to the subtracted shape)
// too, unless the subtracted shape has a texture of its own; the same for an intersection.
// Tests: textures filling the parts of difference and intersection, declared and inline.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-4, 9, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
#declare D = difference {
  box { <-0.8, 0, -0.8>, <0.8, 1.6, 0.8> }
  sphere { <0, 1.6, -0.8>, 0.9 }
}
object { D pigment { color rgb <0.9, 0.5, 0.1> } translate -2.2 * x }
difference {
  box { <-0.8, 0, -0.8>, <0.8, 1.6, 0.8> }
  sphere { <0, 1.6, -0.8>, 0.9 pigment { color rgb <0.2, 0.4, 1> } }
  pigment { color rgb <0.9, 0.5, 0.1> }
}
object {
  intersection { sphere { <0, 0.8, 0>, 0.9 } box { <-0.7, 0, -0.7>, <0.7, 1.6, 0.7> } }
  texture { pigment { gradient y color_map { [0 color rgb <1, 0, 0>] [1 color rgb <1, 1, 0>] } scale 1.6 } }
  translate 2.2 * x
}
