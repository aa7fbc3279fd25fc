// Every pattern Prism shares with POV-Ray, each on a tile: hexagon, brick, gradient with a
// colour map and waves, radial, marble, wood, a declared colour map in the old two-value
// form, frequency and phase, and warp { repeat } with offset and flip.
// Tests: pattern values, colour map lookup (unsorted entries, sharp steps), wave shapes,
// default colour maps, pattern transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at <0, 0, 0> right x*16 up y*12 }
light_source { <0, 0, -20> color rgb 1 shadowless }
#declare Flat = finish { ambient 1 diffuse 0 }
#declare Map = color_map { [0.0, 0.3 color rgb <1, 0, 0> color rgb <1, 1, 0>] [0.3 rgb <0, 0.5, 1>] [0.7 rgb 1] [0.7 rgb 0] [1 rgb <0, 1, 0>] }
#macro Tile(X, Y, P)
  box { <-1.9, -1.9, 0>, <1.9, 1.9, 0.1> texture { pigment { P } finish { Flat } } translate <X, Y, 0> }
#end
Tile(-6, 4, pigment { hexagon color rgb <0.9, 0.2, 0.1> color rgb <0.1, 0.7, 0.2> color rgb <0.2, 0.3, 0.9> scale 0.45 rotate x*-90 })
Tile(-2, 4, pigment { brick color rgb 0.8 color rgb <0.7, 0.25, 0.15> brick_size <1, 0.4, 1> mortar 0.08 rotate x*-90 })
Tile( 2, 4, pigment { gradient x color_map { Map } scale 3.8 translate x*-1.9 })
Tile( 6, 4, pigment { gradient <1, 1, 0> sine_wave frequency 3 color_map { [0 rgb <0, 0, 0.4>] [1 rgb <1, 0.9, 0.5>] } })
Tile(-6, 0, pigment { radial frequency 6 color_map { [0 rgb 1] [0.5 rgb <0.8, 0, 0.2>] [1 rgb 1] } rotate x*-90 })
Tile(-2, 0, pigment { marble scale 1.5 rotate z*30 })
Tile( 2, 0, pigment { wood scale 0.4 translate <0.3, 0.2, 0> })
Tile( 6, 0, pigment { gradient y triangle_wave phase 0.25 color_map { [0.2 rgb <1, 0, 0>] [0.1 rgb <0, 1, 0>] [0.9 rgb <0, 0, 1>] } })
Tile(-6, -4, pigment { gradient x scallop_wave frequency 2 color_map { [0 rgb 0] [1 rgb <1, 0.8, 0.3>] } })
Tile(-2, -4, pigment { gradient x cubic_wave color_map { [0 rgb <0, 0.3, 0>] [1 rgb <0.9, 1, 0.9>] } scale 1.3 })
Tile( 2, -4, pigment { gradient y poly_wave 3 frequency 0.5 color_map { [0 rgb <0.2, 0, 0.3>] [1 rgb <1, 0.6, 0.9>] } })
Tile( 6, -4, pigment { checker color rgb <0.9, 0.9, 0.2> color rgb <0.1, 0.2, 0.6> scale 0.5 warp { repeat x*1.2 offset <0, 0.3, 0> flip x } })
