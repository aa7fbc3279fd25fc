// Objects with some parts textured and some not: the outer texture fills only the parts without
// one, through nested CSG and through a declared object used inside another union.
// Tests: texture inheritance through levels of CSG; parts left untextured wear the default.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-4, 9, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
#declare Inner = union {
  sphere { <0, 0.5, 0>, 0.5 }
  sphere { <0, 1.3, 0>, 0.35 pigment { color rgb <1, 1, 0> } }
}
union {
  object { Inner translate -0.6 * x }
  union {
    box { <-0.3, 0, -0.3>, <0.3, 0.6, 0.3> }
    torus { 0.4, 0.1 translate 0.8 * y pigment { color rgb <0.7, 0, 0.9> } }
    translate 0.6 * x
  }
  pigment { color rgb <0.1, 0.7, 0.9> }
  translate -1.6 * x
}
union {
  object { Inner translate -0.6 * x }
  box { <0.3, 0, -0.3>, <0.9, 0.6, 0.3> }
  translate 1.6 * x
}
