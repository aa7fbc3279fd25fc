// Functions as patterns: a pigment `function { }` through a colour map (wrapped above 1 and
// below 0 as POV-Ray wraps it), with frequency and a turbulence; a function calling a declared
// function with parameters and sum; a pigment function's channels read in another pigment; a
// pattern function scaled; a normal `function { }` with a bump size; functions written by a
// macro.
camera { location <0, 5, -7> look_at <0, 0, 0.5> angle 55 }
light_source { <10, 20, -15> rgb 1 }
light_source { <-10, 5, -5> rgb 0.3 }
#declare Ripple = function(a, b, k) { sin(k * sqrt(a*a + b*b)) * 0.5 + 0.5 }
#declare Bands = function { sum(i, 1, 3, sin(i * 3 * x) / i) * 0.4 + 0.5 }
#declare Wood = function { pigment { wood turbulence 0.1 scale 0.3 color_map {
  [0 rgb <0.9, 0.6, 0.3>] [1 rgb <0.4, 0.2, 0.1>] } } }
#declare Cells = function { pattern { crackle scale 0.4 } }
#macro Warped(Fn, Amount) function { Fn(x, y, z) + Amount * sin(y * 7) } #end
#declare W = Warped(Bands, 0.2)
box { <-4, -1, -1>, <-1.5, 0, 1.5>
  pigment { function { Ripple(x, z, 9) } color_map { [0 rgb <0.1, 0.2, 0.6>] [1 rgb 1] } } }
box { <-1.2, -1, -1>, <1.2, 0, 1.5>
  pigment { function { x * 1.7 - z } frequency 2 color_map { [0 rgb <1, 0.3, 0.2>]
    [0.5 rgb <1, 1, 0.4>] [1 rgb <0.2, 0.6, 1>] } } }
box { <1.5, -1, -1>, <4, 0, 1.5>
  pigment { function { Wood(x, y, z).red * 0.5 + Wood(x, y, z).gray * 0.5 }
    color_map { [0 rgb 0] [1 rgb <1, 0.8, 0.6>] } } }
sphere { <-2.6, 0.9, 3>, 0.9
  pigment { function { Cells(x, y, z) } color_map { [0 rgb <0.2, 0.5, 0.2>] [1 rgb <1, 1, 0.6>] } } }
sphere { <0, 0.9, 3>, 0.9 pigment { rgb <0.9, 0.8, 0.7> }
  normal { function { Ripple(x, y, 12) } 0.6 } finish { phong 0.5 } }
sphere { <2.6, 0.9, 3>, 0.9
  pigment { function { W(x, y, z) } turbulence 0.2 color_map { [0 rgb <0.6, 0.1, 0.4>]
    [1 rgb <1, 0.9, 0.8>] } } }
plane { y, -1 pigment { function { abs(x) * 0.3 } color_map { [0 rgb 0.4] [1 rgb 0.8] } } }
