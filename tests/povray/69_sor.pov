// sor: the manual's open vase, a capped vase with a slope set by its end points, a glass goblet
// tilted, a sor cut out of a box with uv_mapping on a second one. Tests: the cubic in the height
// between the points, caps, open, CSG, refraction, shadows and the sor's uv.
camera { location <0, 5, -11> look_at <0, 1.5, 0> angle 48 }
light_source { <10, 20, -10> rgb 1 }
light_source { <-10, 6, -4> rgb 0.5 }
background { rgb 0.2 }
plane { y, -0.01 pigment { checker rgb 0.9, rgb 0.6 } }
sor { 7, <0.000000, 0.000000>, <0.118143, 0.000000>, <0.620253, 0.540084>, <0.210970, 0.827004>,
  <0.194093, 0.962025>, <0.286920, 1.000000>, <0.468354, 1.033755>
  open pigment { rgb <1, 0.4, 0.2> } scale 3 translate <-4, 0, 0> }
sor { 6, <0.8, -0.5>, <0.5, 0>, <1.1, 1>, <0.5, 2.2>, <0.8, 3>, <0.2, 3.8>
  pigment { rgb <0.2, 0.8, 0.3> } translate <-1.2, 0, 1> }
sor { 8, <0, -0.3>, <0.7, 0>, <0.25, 0.3>, <0.22, 1.6>, <0.9, 2.1>, <1.0, 3>, <0.9, 3.3>, <0.5, 4>
  pigment { rgbf <1, 0.9, 0.6, 0.8> } interior { ior 1.4 } rotate 12*z translate <1.5, 0, 0> }
difference {
  box { <-1, 0, -1>, <1, 1.2, 1> }
  sor { 5, <0, -1>, <0.3, -0.2>, <0.9, 0.7>, <0.5, 1.6>, <0, 3> }
  pigment { rgb 0.8 } translate <0, 0, -3>
}
sor { 5, <1, -0.5>, <0.6, 0>, <0.9, 1>, <0.4, 2>, <0.2, 2.5>
  texture { uv_mapping pigment { checker rgb <0.1, 0.2, 0.8>, rgb 1 scale <0.125, 0.25> } }
  translate <4, 0, -1> }
