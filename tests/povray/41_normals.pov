// Normals, each on a tile lit from the upper left with a highlight: the patterns with normals
// of their own (bumps, dents, wrinkles, ripples, waves, quilted) and the slope of others
// (granite, marble with turbulence, gradient, checker, agate with its accuracy, crackle).
// Tests: how POV-Ray tilts the shading normal, bump sizes, a normal's transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at <0, 0, 0> right x*16 up y*12 }
light_source { <-10, 15, -20> color rgb 1 }
#macro Tile(X, Y, N)
  box { <-1.9, -1.9, 0>, <1.9, 1.9, 0.1> texture { pigment { rgb 0.8 } normal { N } finish { phong 0.5 } } translate <X*4 - 6, 4 - Y*4, 0> }
#end
Tile(0, 0, normal { bumps 0.5 scale 0.3 })
Tile(1, 0, normal { dents 0.8 scale 0.4 })
Tile(2, 0, normal { wrinkles 0.6 scale 0.5 })
Tile(3, 0, normal { ripples 0.5 frequency 3 })
Tile(0, 1, normal { waves 0.5 frequency 2 })
Tile(1, 1, normal { quilted 0.6 scale 0.5 })
Tile(2, 1, normal { granite 0.4 scale 2 })
Tile(3, 1, normal { marble 0.5 turbulence 0.5 scale 0.5 })
Tile(0, 2, normal { gradient x 0.5 scale 0.5 })
Tile(1, 2, normal { checker 0.5 scale 0.5 })
Tile(2, 2, normal { agate 0.3 accuracy 0.05 })
Tile(3, 2, normal { crackle 0.6 scale 0.4 rotate z*30 })
