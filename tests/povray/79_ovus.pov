// ovus: the usual egg (bottom radius larger), the other way up (top larger), equal radii, one
// scaled unevenly and turned, a glass one, one cut by a box, uv_mapping on another, and radii
// that make it a sphere (with POV-Ray's warning); shadows.
camera { location <0, 4, -9> look_at <0, 0.6, 0> angle 55 }
light_source { <20, 30, -20> rgb 1 }
light_source { <-15, 8, -5> rgb 0.3 }
background { rgb <0.2, 0.25, 0.3> }
plane { y, -1 pigment { checker rgb 0.9 rgb 0.6 } }
ovus { 1, 0.5 pigment { rgb <1, 0.6, 0.3> } finish { phong 0.6 } translate <-3.2, 0, 1.5> }
ovus { 0.6, 1 pigment { rgb <0.3, 0.9, 0.4> } translate <-0.9, -0.4, 1.8> }
ovus { 0.8, 0.8 pigment { rgb <0.4, 0.6, 1> } translate <1.4, -0.2, 2> }
ovus { 1, 0.6 pigment { rgb <0.9, 0.4, 0.8> } scale <0.6, 0.9, 0.8> rotate <0, 0, 40>
  translate <3.4, -0.3, 1.2> }
ovus { 0.7, 0.45 pigment { rgbf <1, 1, 1, 0.9> } finish { reflection 0.1 } interior { ior 1.5 }
  translate <-1.8, -0.3, -1.5> }
difference {
  ovus { 0.8, 0.5 }
  box { <0, -2, -2>, <2, 2, 0> }
  pigment { rgb <1, 0.9, 0.3> } rotate 30*y translate <0.6, -0.2, -1.8>
}
ovus { 0.7, 0.4 pigment { uv_mapping checker rgb <0.2, 0.2, 0.6> rgb 1 scale <0.125, 0.25, 1> }
  translate <2.6, -0.3, -1.6> }
ovus { 0.3, 0.7 pigment { rgb <0.6, 1, 0.9> } translate <0, 2.2, 3> }
