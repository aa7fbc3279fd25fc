// A texture given to a declared union reaches its parts: `#declare S = union { ... }` and
// `object { S texture { T } }`; the same union used again bare wears the default texture.
// Tests: textures on declared CSG, a part's own texture winning over the outer one.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-4, 9, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
#declare S = union {
  box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> }
  sphere { <0, 1.7, 0>, 0.5 }
  cylinder { <0, 0, 0>, <0, 2.4, 0>, 0.15 pigment { color rgb <0.1, 0.3, 0.9> } }
}
object { S texture { pigment { checker color rgb <1, 0.3, 0.1> color rgb 1 scale 0.3 } finish { phong 0.5 } } translate -2 * x }
object { S pigment { color rgb <0.2, 0.8, 0.3> } }
object { S translate 2 * x }
