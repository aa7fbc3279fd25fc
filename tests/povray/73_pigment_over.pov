// A pigment block where a pigment is already set changes that pigment, as POV-Ray reads it:
// in a texture after a declared texture (turned, scaled, its turbulence's octaves changed),
// on an object after its texture, after a declared pigment, and after #default's.
camera { location <0, 0, -6> look_at 0 angle 50 }
light_source { <-3, 4, -8> rgb 1 }
#default { texture { pigment { gradient x color_map { [0 rgb <0.2, 0.3, 0.9>] [1 rgb 1] } } finish { ambient 0.3 } } }
#declare T = texture { pigment { checker rgb <1, 0.2, 0.1> rgb <0.1, 0.3, 1> } finish { ambient 0.4 } }
#declare M = texture { pigment { marble turbulence 1 color_map { [0 rgb 0.2] [1 rgb <1, 0.9, 0.6>] } scale 0.5 } }
#declare P = pigment { checker rgb <1, 1, 0> rgb <0, 1, 1> }
box { <-2.6, 0.1, 0>, <-0.1, 2.4, 1> texture { T pigment { scale 0.25 rotate 30*z } } }
box { <0.1, 0.1, 0>, <2.6, 2.4, 1> texture { M pigment { octaves 2 rotate 90*z } } }
box { <-2.6, -2.4, 0>, <-0.1, -0.1, 1> texture { T } pigment { scale 0.5 } }
box { <0.1, -2.4, 0>, <2.6, -0.1, 1> pigment { P } pigment { rotate 45*z scale 0.7 } }
sphere { <0, 0, -1>, 0.6 pigment { scale 0.3 } }
