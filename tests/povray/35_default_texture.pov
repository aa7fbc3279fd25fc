// `#default { texture { ... } }`: objects and CSG parts without a texture wear the default in
// force when the object statement ends, untransformed by the object's own transforms.
// Tests: #default texture, pigment and finish on declared and inline objects.
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-4, 9, -6> color rgb 1 }
#default { texture { pigment { gradient y color_map { [0 color rgb 0.3] [1 color rgb 1] } scale 0.4 rotate 20 * z } finish { ambient 0.3 diffuse 0.6 } } }
#declare Column = union {
  cylinder { 0, 1.5 * y, 0.5 }
  sphere { 1.8 * y, 0.4 pigment { color rgb <0.2, 0.5, 1> } }
}
object { Column translate -2 * x }
object { Column rotate 40 * z translate 0.3 * y }
plane { y, 0 }
#default { pigment { color rgb <1, 0.6, 0.2> } }
object { Column translate 2 * x }
