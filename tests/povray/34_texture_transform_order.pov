// `object { S }` with transforms before and after its texture: a transform written after the
// texture moves the pattern with the object, one written before does not.
// Tests: pattern transforms on declared CSG objects, in both orders, and on the parts.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-4, 9, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
#declare S = union {
  box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> }
  sphere { <0, 1.6, 0>, 0.45 }
}
#declare T = texture { pigment { checker color rgb <0.9, 0.1, 0.1> color rgb 1 scale 0.35 } }
object { S scale <1, 1.2, 1> rotate 30 * y texture { T } translate -2.2 * x }
object { S texture { T } scale <1, 1.2, 1> rotate 30 * y }
object { S texture { T } rotate 30 * y translate 2.2 * x scale 0.9 }
