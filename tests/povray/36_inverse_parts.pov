// Inverted parts inside an intersection reach beyond their own shape's bounds: an arc cut
// from a ring (`cylinder { ... inverse }`, as chars.inc writes its parentheses), a box with an
// inverted sphere bitten out, and an inverted union.
// Tests: bounds of inverted objects (everything outside the shape), inverse in CSG.
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -9> look_at <0, 2, 0> angle 55 }
light_source { <-4, 9, -16> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
intersection {
  cylinder { <7, 2.5, 0>, <7, 2.5, 1>, 7.5 }
  cylinder { <7, 2.5, -0.1>, <7, 2.5, 1.1>, 6.5 inverse }
  box { <-2, 0, -0.1>, <2, 5, 1.1> }
  pigment { color rgb <1, 0.5, 0.1> }
  translate -3 * x
}
intersection {
  box { <-1, 0, -1>, <1, 2, 1> }
  sphere { <1, 2, -1>, 1.2 inverse }
  pigment { color rgb <0.2, 0.5, 1> }
}
intersection {
  box { <-1, 0, -1>, <1, 3, 1> }
  union { sphere { <1, 3, -1>, 1 } sphere { <-1, 0, -1>, 1 } inverse }
  pigment { color rgb <0.3, 0.9, 0.4> }
  translate 3 * x
}
