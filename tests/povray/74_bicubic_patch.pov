// bicubic_patch: the manual's patch cut coarse (u_steps 1, facets in the outline, smooth
// shading) and by flatness after a scale, a warped patch with uv_mapping through skewed
// uv_vectors, one seen from behind, a glass one. Tests: the cut, the blended normals, the
// (v, u) mapping, shadows from the flat triangles.
camera { location <0, 5, -10> look_at <0, 0.5, 0> angle 50 }
light_source { <-6, 10, -8> rgb 1 }
light_source { <7, 4, -6> rgb 0.4 }
background { rgb <0.2, 0.25, 0.3> }
plane { y, -1 pigment { checker rgb 0.85, rgb 0.55 } }
#declare Manual = bicubic_patch { type 1 flatness 0.1 u_steps 8 v_steps 8
  <0, 0, 2>, <1, 0, 0>, <2, 0, 0>, <3, 0, -2>,
  <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0>,
  <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, <3, 2, 0>,
  <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2> }
object { Manual pigment { rgb <1, 0.5, 0.3> } finish { phong 0.8 } translate <-1.5, -1.5, 0> scale 0.8 rotate <60, -20, 0> translate <-3.5, 0.6, 0> }
bicubic_patch { type 0 u_steps 1 v_steps 1
  <0, 0, 2>, <1, 0, 0>, <2, 0, 0>, <3, 0, -2>,
  <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0>,
  <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, <3, 2, 0>,
  <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2>
  pigment { rgb <0.4, 0.8, 0.4> } finish { phong 0.8 } translate <-1.5, -1.5, 0> scale 0.8 rotate <60, 20, 0> translate <0, 0.6, 0> }
bicubic_patch { type 1 flatness 0.02 u_steps 5 v_steps 3 uv_vectors <0, 0>, <1, 0.2>, <1.2, 1>, <0, 1>
  <0, 0, 0>, <1, 0.5, 0>, <2, -0.3, 0>, <3, 0, 0>,
  <0, 0.4, 1>, <1, 1.5, 1>, <2, 0.8, 1>, <3, 0.2, 1>,
  <0, -0.2, 2>, <1, 0.6, 2>, <2, 1.7, 2>, <3, 0.5, 2>,
  <0, 0, 3>, <1, 0.3, 3>, <2, 0.1, 3>, <3, 0.4, 3>
  texture { uv_mapping pigment { checker rgb <0.2, 0.3, 0.9>, rgb 1 scale 0.125 } }
  scale 0.7 translate <2.2, -0.6, -0.5> }
object { Manual pigment { rgbf <0.9, 0.95, 1, 0.8> } interior { ior 1.3 } translate <-1.5, -1.5, 0> scale 0.6 rotate <-30, 180, 0> translate <1.2, 1.6, 2.5> }
