// prism's splines on the manual's frame: linear, quadratic and cubic, each with a hole.
// Tests: how POV-Ray makes the curve from the points for each spline (the quadratic's slope
// at a piece's start is half the chord between its neighbours).
camera { location <3, 10, -9> look_at <3, 0, 3> angle 60 }
light_source { <10, 20, -10> rgb 1 }
light_source { <-10, 5, -3> rgb 0.5 }
background { rgb 0.2 }
plane { y, -0.01 pigment { checker rgb 0.9, rgb 0.6 } }
prism { linear_spline 0, 1, 10,
  <0,0>, <6,0>, <6,8>, <0,8>, <0,0>, <1,1>, <5,1>, <5,7>, <1,7>, <1,1>
  pigment { rgb <1, 0.3, 0.2> } translate <-7, 0, 0> }
prism { quadratic_spline 0, 1, 12,
  <1,-1>, <0,0>, <6,0>, <6,8>, <0,8>, <0,0>, <2,0>, <1,1>, <5,1>, <5,7>, <1,7>, <1,1>
  pigment { rgb <0.2, 0.8, 0.3> } }
prism { cubic_spline 0, 1, 14,
  <1,-1>, <0,0>, <6,0>, <6,8>, <0,8>, <0,0>, <-1,1>,
  <2,0>, <1,1>, <5,1>, <5,7>, <1,7>, <1,1>, <0,2>
  pigment { rgb <0.3, 0.4, 1> } translate <7, 0, 0> }
