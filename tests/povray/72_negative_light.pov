// Lights of negative colour take light away, as POV-Ray's do: a negative spotlight darkens a
// disc of the floor, a negative point light behind a sphere leaves a bright "shadow", and a
// negative light's highlights are dark. (crater_dat.pov shapes its crater with them.)
camera { location <0, 4, -7> look_at <0, 0.5, 0> angle 50 }
light_source { <-4, 8, -6> rgb 1 }
light_source { <0, 6, 0> rgb -0.6 spotlight point_at <1.5, 0, 1> radius 12 falloff 20 }
light_source { <5, 3, 2> rgb <-0.3, -0.2, -0.1> }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }
sphere { <-1, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.3> } finish { phong 0.8 specular 0.4 } }
box { <0.8, 0, -1>, <2, 1.5, 0.2> pigment { rgb <0.3, 0.6, 0.9> } }
