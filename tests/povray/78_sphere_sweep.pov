// sphere_sweep: a linear zigzag of cones and spheres, a b_spline tube, the sample template's
// cubic_spline (tolerance 0.1) scaled unevenly and turned, a glass cubic_spline loop, and a
// fat linear sweep minus a box (the cut face shows POV-Ray's inside test: a hole where the
// point is inside every sphere of its segment); shadows on and from them.
camera { location <0, 3.2, -8> look_at <0, 0.5, 0> angle 52 }
light_source { <12, 18, -10> rgb 1 }
light_source { <-10, 6, -6> rgb 0.3 }
background { rgb <0.2, 0.25, 0.3> }
plane { y, -0.6 pigment { checker rgb 0.9 rgb 0.6 } }

sphere_sweep { linear_spline 5,
  <-4, -0.3, 0.5>, 0.3, <-3.4, 1.2, 0.8>, 0.12, <-2.8, 0, 0.4>, 0.35,
  <-2.3, 1.5, 1>, 0.1, <-1.6, 1.3, 0.2>, 0.2
  pigment { rgb <1, 0.5, 0.3> } finish { phong 0.6 }
}

sphere_sweep { b_spline 7,
  <-1.5, 0, 2>, 0.3, <-0.8, -0.2, 1.5>, 0.3, <-0.2, 1.2, 2>, 0.2, <0.6, 0.2, 2.4>, 0.4,
  <1.3, 1.4, 2>, 0.15, <2, 0.3, 1.6>, 0.3, <2.6, 1, 2.2>, 0.2
  pigment { rgb <0.3, 0.9, 0.4> } finish { phong 0.5 }
}

sphere_sweep { cubic_spline 6,
  < 0.50, 1.00, 0>, 0.35, <-0.50, 1.00, 0>, 0.25, <-0.50, 0.00, 0>, 0.15,
  < 0.50, 0.00, 0>, 0.25, < 0.50, 1.00, 0>, 0.15, <-0.50, 1.00, 0>, 0.10
  tolerance 0.1
  pigment { rgb <1, 0.8, 0.2> } finish { phong 1 }
  scale <1.4, 1, 0.8> rotate <0, -30, 10> translate <2.6, -0.1, -0.6>
}

sphere_sweep { cubic_spline 7,
  <1, 0, -1>, 0.2, <0, 0, -1>, 0.25, <-1, 0.6, 0>, 0.3, <0, 1.2, 1>, 0.2,
  <1, 0.6, 0>, 0.3, <0, 0, -1>, 0.25, <-1, 0, 0>, 0.2
  pigment { rgbf <1, 1, 1, 0.9> } finish { reflection 0.1 phong 0.8 } interior { ior 1.5 }
  scale 0.8 translate <0.2, 0.1, -2.2>
}

difference {
  sphere_sweep { linear_spline 2, <-2.9, 0, -1.8>, 0.85, <-1.8, 0.1, -2.3>, 0.8 }
  box { <-5, 0.25, -5>, <0, 2, 0> }
  pigment { rgb <0.5, 0.7, 1> } finish { phong 0.4 }
}
