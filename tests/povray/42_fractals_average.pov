// The fractal patterns and `average`, each on a tile: mandel with POV-Ray's own map, with
// exponents 3 and 7 and exterior types; julia with interior types; magnet 1 and 2 of both
// kinds; an average of three pigments (weights given and left out); mandel as a normal.
// Tests: the iterations, exponents, interior and exterior values, default maps, average.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at <0, 0, 0> right x*16 up y*12 }
light_source { <-10, 15, -20> color rgb 1 }
#declare Map = color_map { [0 rgb <0, 0, 0.3>] [0.3 rgb <1, 0.5, 0>] [1 rgb 1] }
#macro Tile(X, Y, P)
  box { <-1.9, -1.9, 0>, <1.9, 1.9, 0.1> texture { pigment { P } finish { ambient 1 diffuse 0 } } translate <X*4 - 6, 4 - Y*4, 0> }
#end
Tile(0, 0, pigment { mandel 40 translate <-0.5, 0, 0> scale 1.2 })
Tile(1, 0, pigment { mandel 30 exponent 3 exterior 6, 0.3 color_map { Map } scale 1.3 })
Tile(2, 0, pigment { mandel 25 exponent 7 exterior 7, 5 color_map { Map } scale 1.5 })
Tile(3, 0, pigment { mandel 60 exterior 2, 0.5 interior 1, 2 color_map { Map } translate <-0.7, 0, 0> scale 1.3 })
Tile(0, 1, pigment { julia <0.353, 0.288>, 30 color_map { Map } scale 1.4 })
Tile(1, 1, pigment { julia <-0.8, 0.156>, 40 interior 6, 0.5 exterior 8, 4 color_map { Map } scale 1.3 })
Tile(2, 1, pigment { julia <0.3, 0.5>, 20 exponent 4 interior 3, 1 exterior 3, 1 color_map { Map } scale 1.5 })
Tile(3, 1, pigment { magnet 1 mandel 30 color_map { Map } translate <-1, 0, 0> scale 0.9 })
Tile(0, 2, pigment { magnet 2 mandel 30 color_map { Map } translate <-1, 0, 0> scale 0.9 })
Tile(1, 2, pigment { magnet 1 julia <1.2, 0.4>, 30 interior 5, 2 color_map { Map } scale 0.9 })
Tile(2, 2, pigment { average pigment_map { [1, gradient x color_map { Map }] [2 rgb <0, 0.4, 1>] [gradient y sine_wave scale 0.7] } translate 0.01 })
box { <-1.9, -1.9, 0>, <1.9, 1.9, 0.1> texture { pigment { rgb 0.8 } normal { mandel 50, 2 scale 1.5 } finish { phong 0.5 } } translate <6, -4, 0> }
