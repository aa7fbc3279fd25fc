// Maps of normals, each on a tile lit from the upper left with a highlight: lists of normals
// after checker and hexagon, normal_map on a value pattern and on bumps (whose value then picks
// the entries), average with weights given and left out, slope_map (heights and slopes, a
// float entry, sharp steps), with turbulence and a parent's transforms over the entries.
// Tests: how POV-Ray blends its entries' tilts, weights an average, bends a value through a
// slope map; that a parent's bump size is unused and its transforms reach the entries.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at <0, 0, 0> right x*16 up y*12 }
light_source { <-10, 15, -20> color rgb 1 }
#macro Tile(X, Y, N)
  box { <-1.9, -1.9, 0>, <1.9, 1.9, 0.1> texture { pigment { rgb 0.8 } normal { N } finish { phong 0.5 } } translate <X*4 - 6, 4 - Y*4, 0> }
#end
Tile(0, 0, normal { checker normal { bumps 0.8 scale 0.2 } normal { gradient y 1 scale 0.3 } scale 0.7 })
Tile(1, 0, normal { gradient x normal_map { [0.3 bumps 0.8 scale 0.2] [0.7 dents 1 scale 0.3] } scale 2 })
Tile(2, 0, normal { average normal_map { [1 gradient x 1 scale 0.4] [2, gradient y 1 scale 0.3] [bumps 1 scale 0.2] } })
Tile(3, 0, normal { marble slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } bump_size 0.6 turbulence 0.4 scale 0.7 })
Tile(0, 1, normal { gradient x slope_map { [0 <0, 0>] [0.25 <1, 1>] [0.5 <0, -1>] [1, 0.5] } scale 0.8 })
Tile(1, 1, normal { hexagon normal { bumps 1 scale 0.1 }, normal { wrinkles 0.5 scale 0.3 }, normal { dents 0.6 scale 0.2 } 3 scale 0.5 rotate x*90 })
Tile(2, 1, normal { bumps normal_map { [0.4 granite 0.3] [0.6 ripples 0.8 frequency 4] } scale 0.8 })
Tile(3, 1, normal { spiral1 3 slope_map { [0 0] [0.5 <1, 2>] [1 0] } bump_size 1 scale 0.5 })
Tile(0, 2, normal { bozo normal_map { [0 waves 0.6 frequency 3] [0.5 quilted 0.8 scale 0.3] [1 crackle 0.7 scale 0.4] } turbulence 0.3 scale 0.6 })
Tile(1, 2, normal { average normal_map { [ripples 0.7 frequency 2] [waves 0.7 frequency 3 translate x] } scale 0.9 })
Tile(2, 2, normal { granite slope_map { [0 <0, 0>] [0.3 <1, 0>] [0.3 <0, 0>] [1 <1, 0>] } bump_size 0.3 scale 2 })
Tile(3, 2, normal { radial frequency 6 normal_map { [0 bumps 0.6 scale 0.15] [0.5 agate 0.4] [1 bumps 0.6 scale 0.15] } rotate x*90 })
