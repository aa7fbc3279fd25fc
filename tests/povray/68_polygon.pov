// polygon: the manual's letter P (a hole) and its triangle with three holes and three islands,
// a pentagon given in 3D, tilted and left unclosed (closed, as POV-Ray closes it with a
// warning), all casting shadows.
// Tests: sub-polygons closed where their first point comes again, the even-odd rule, flat
// shapes lit from either side, shadows.
camera { location <3, 4, -9> look_at <3, 2.5, 0> angle 55 }
light_source { <5, 10, -10> rgb 1 }
light_source { <-5, 3, -2> rgb 0.4 }
background { rgb 0.2 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }
polygon { 12,
  <0, 0>, <0, 6>, <4, 6>, <4, 3>, <1, 3>, <1, 0>, <0, 0>,
  <1, 4>, <1, 5>, <3, 5>, <3, 4>, <1, 4>
  pigment { rgb <1, 0.3, 0.2> } scale 0.7 translate <-1, 0.5, 0> }
polygon { 28,
  <0, 0> <1, 0> <0, 1> <0, 0>
  <.3, .7> <.4, .7> <.3, .8> <.3, .7>
  <.5, .5> <.6, .5> <.5, .6> <.5, .5>
  <.7, .3> <.8, .3> <.7, .4> <.7, .3>
  <.5, .2> <.6, .2> <.5, .3> <.5, .2>
  <.2, .5> <.3, .5> <.2, .6> <.2, .5>
  <.1, .1> <.2, .1> <.1, .2> <.1, .1>
  pigment { rgb <0.2, 0.7, 1> } scale 4 rotate -20*y translate <2.5, 0.3, 1> }
polygon { 5, <0, 0, 0>, <1, 0, 0>, <1.3, 1, 0>, <0.5, 1.6, 0>, <-0.3, 1, 0>
  pigment { rgb <0.9, 0.8, 0.2> } rotate <-60, 30, 0> translate <6, 1.5, -1> }
