// A sky_sphere of three layers (a gradient, clouds that let it through by filter and transmit,
// a stripe), turned as a whole and with a pigment's own transforms, `emission`, seen directly,
// in a mirror sphere and through a glass one; a background under it.
// Tests: which way the layers stack, how filter and transmit let the lower layers and the
// background through (POV-Ray 3.7's rule), that the sky's transforms act on the direction as
// a point, and that reflected and refracted rays see the sky too.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 1.2, 0> angle 80 }
light_source { <-10, 15, -20> color rgb 1 }
background { rgbt <0.3, 0.1, 0, 0.4> }
sky_sphere {
  pigment { gradient y color_map { [0 rgb <0.9, 0.6, 0.3>] [0.5 rgb <0.2, 0.4, 0.9>] [1 rgb <0, 0, 0.3>] } }
  pigment { bozo turbulence 0.6 color_map { [0 rgbf <1, 1, 1, 0.8>] [0.5 rgbt <1, 1, 1, 0.7>] [0.6 rgbt 1] [1 rgbt 1] } scale <0.4, 0.1, 0.4> }
  pigment { gradient x color_map { [0 rgbt 1] [0.9 rgbt 1] [0.9 rgb <1, 0, 0>] [1 rgb <1, 0, 0>] } scale 0.5 rotate z*20 }
  rotate y*30 translate <0, -0.2, 0>
  emission rgb <1, 0.9, 0.8>
}
sphere { <-1.6, 1.2, 0>, 1 pigment { rgb 0.2 } finish { reflection 0.9 phong 0.8 } }
sphere { <1.6, 1.2, 0>, 1 pigment { rgbf <1, 1, 1, 0.95> } finish { phong 0.8 } interior { ior 1.5 } }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } finish { reflection 0.2 } }
