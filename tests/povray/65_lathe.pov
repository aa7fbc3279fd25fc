// lathe: a linear tube (the manual's), quadratic and cubic vases, a glass Bézier bottle tilted,
// a cubic lathe cut out of a box. Tests: each spline's curve turned about y, normals on both
// sides, CSG, refraction and shadows.
camera { location <0, 6, -12> look_at <0, 2, 0> angle 50 }
light_source { <10, 20, -10> rgb 1 }
light_source { <-10, 5, -3> rgb 0.5 }
background { rgb 0.2 }
plane { y, -0.01 pigment { checker rgb 0.9, rgb 0.6 } }
lathe { linear_spline 5, <2, 0>, <3, 0>, <3, 5>, <2, 5>, <2, 0>
  pigment { rgb <1, 0.3, 0.2> } scale 0.5 translate <-4, 0, 0> }
lathe { quadratic_spline 6, <0, -1>, <1, 0>, <1.5, 1>, <0.7, 2>, <1.2, 3.5>, <0, 4>
  pigment { rgb <0.2, 0.8, 0.3> } translate <-1.3, 0, 0> }
lathe { cubic_spline 7, <0, -1>, <0.5, 0>, <1.5, 1>, <0.7, 2.2>, <1.2, 3.5>, <0.1, 4>, <0, 5>
  pigment { rgb <0.3, 0.4, 1> } translate <1.3, 0, 0> }
lathe { bezier_spline 8, <0, 0>, <1.5, 0>, <2, 1>, <1, 2>,  <1, 2>, <0, 3>, <1, 3.5>, <0, 4>
  pigment { rgbf <1, 0.9, 0.5, 0.8> } interior { ior 1.3 } translate <4, 0, 0> rotate 10*z }
difference {
  box { <-1, 0, -1>, <1, 1.2, 1> }
  lathe { cubic_spline 6, <0, -1>, <0.5, -0.5>, <1, 0.6>, <0.6, 1.5>, <0, 2>, <0, 3> }
  pigment { rgb 0.8 } translate <0, 0, 3>
}
