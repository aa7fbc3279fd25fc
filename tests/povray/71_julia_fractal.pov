// julia_fractal: quaternion sqr and cube, hypercomplex sqr, a slice other than
// the default, one cut by a box, a glass one, turned and scaled. Tests: the slice, the escape
// bounds, the march's steps and precision, the iterates' normals, first crossings on their own
// and every crossing in CSG, self-shadowing, refraction through the set. (The other
// hypercomplex functions make dust, whose every point depends on the last bit of the
// arithmetic: not compared here.)
camera { location <0, 3, -11> look_at <0, 0.6, 0> angle 46 }
light_source { <-6, 12, -8> rgb 1 }
light_source { <8, 4, -6> rgb 0.4 }
background { rgb <0.25, 0.3, 0.35> }
plane { y, -1.3 pigment { checker rgb 0.85, rgb 0.55 } }
#declare Shiny = finish { phong 0.6 phong_size 40 }
julia_fractal { <-0.083, 0, -0.83, -0.025> quaternion sqr max_iteration 8 precision 15
  pigment { rgb <1, 0.5, 0.3> } finish { Shiny } translate <-3.2, 1.6, 0> }
julia_fractal { <-0.03, 0.5, -0.2, -0.5> quaternion cube max_iteration 8 precision 15
  pigment { rgb <0.4, 0.8, 0.4> } finish { Shiny } rotate y*90 scale 1.3 translate <0, 1.6, 0> }
julia_fractal { <-0.745, 0, 0.113, 0.05> hypercomplex sqr max_iteration 9 precision 20
  pigment { rgb <0.5, 0.6, 1> } finish { Shiny } scale <1, 2, 1> rotate <135, -30, 0> scale 0.9
  translate <3.2, 1.4, 0> }
julia_fractal { <-0.2, 0.6, 0.2, 0> quaternion sqr max_iteration 10 precision 25
  slice <1, 0.5, 0, 1>, 0.3
  pigment { rgbf <0.9, 0.95, 1, 0.85> } interior { ior 1.4 } rotate <30, 20, 0> translate <1.1, -0.4, -1.5> }
intersection {
  julia_fractal { <-0.54, 0.57, 0, -0.37> max_iteration 8 precision 20 cube }
  box { <-3, -3, -3>, <3, 3, 0.2> }
  pigment { rgb <0.9, 0.4, 0.7> } finish { Shiny } rotate <0, 30, 110> translate <-1.0, -0.4, 0.5>
}
