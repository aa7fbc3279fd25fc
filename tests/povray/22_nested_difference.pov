// Nested differences and intersections: a cube minus a sphere, minus a slot, with a cylinder
// hole, each part keeping its own texture; the cut surfaces take the texture of the part cut away.
// Tests: nested CSG, texture of the part hit, difference with several subtrahends, inverse.
global_settings { assumed_gamma 1.0 }
camera { location <3, 4, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 9, -6> color rgb 1 }
light_source { <5, 3, -2> color rgb 0.3 shadowless }
plane { y, -0.6 pigment { checker color rgb 0.8 color rgb 0.6 } }
difference {
  difference {
    box { <-1, -0.6, -1>, <1, 1.4, 1> pigment { color rgb <0.9, 0.5, 0.2> } }
    sphere { <0, 0.4, 0>, 1.3 pigment { color rgb <0.2, 0.5, 0.9> } }
  }
  box { <-2, 0.25, -0.2>, <2, 0.55, 0.2> pigment { color rgb <0.3, 0.8, 0.3> } }
  cylinder { <0, -1, 0>, <0, 2, 0>, 0.3 pigment { color rgb <0.9, 0.9, 0.2> } }
  finish { phong 0.4 }
  rotate <0, 25, 0>
}
intersection {
  sphere { 0, 0.6 pigment { color rgb <0.8, 0.2, 0.6> } }
  box { -0.45, 0.45 pigment { color rgb <0.2, 0.8, 0.8> } }
  sphere { <0, 0, -0.5>, 0.4 inverse pigment { color rgb 1 } }
  translate <-2.2, 0, -0.5>
}
