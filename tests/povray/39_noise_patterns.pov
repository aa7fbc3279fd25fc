// The noise patterns and the patterns new with POV-Ray's noise, each on a tile: bozo (its
// default map), granite, agate, marble and wood with turbulence, spotted, dents, wrinkles,
// crackle (default, metric 1, solid), cells, leopard, onion, spiral1, spiral2, ripples, waves,
// quilted, boxed, spherical, square, triangular, cubic, noise_generator 1 and 3.
// Tests: POV-Ray's noise through every pattern that reads it, turbulence as a warp and in a
// value, default colour maps.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at <0, 0, 0> right x*24 up y*18 }
light_source { <0, 0, -20> color rgb 1 shadowless }
#declare Flat = finish { ambient 1 diffuse 0 }
#declare Map = color_map { [0 rgb <0.1, 0, 0.3>] [0.5 rgb <0.9, 0.5, 0.1>] [1 rgb <1, 1, 0.8>] }
#macro Tile(X, Y, P)
  box { <-1.45, -1.45, 0>, <1.45, 1.45, 0.1> texture { pigment { P } finish { Flat } } translate <X*3 - 10.5, 7.5 - Y*3, 0> }
#end
Tile(0, 0, pigment { bozo scale 0.4 })
Tile(1, 0, pigment { granite color_map { Map } scale 2 })
Tile(2, 0, pigment { agate scale 0.8 })
Tile(3, 0, pigment { marble turbulence 0.8 color_map { Map } scale 0.7 })
Tile(4, 0, pigment { wood turbulence 0.1 octaves 3 color_map { Map } scale 0.2 })
Tile(5, 0, pigment { spotted color_map { Map } scale 0.3 })
Tile(6, 0, pigment { dents color_map { Map } scale 0.3 })
Tile(7, 0, pigment { wrinkles color_map { Map } scale 0.5 })
Tile(0, 1, pigment { crackle color_map { Map } scale 0.5 })
Tile(1, 1, pigment { crackle metric 1 offset 0.1 color_map { Map } scale 0.5 })
Tile(2, 1, pigment { crackle solid color_map { Map } scale 0.5 })
Tile(3, 1, pigment { cells color_map { Map } scale 0.4 })
Tile(4, 1, pigment { leopard color_map { Map } scale 0.1 })
Tile(5, 1, pigment { onion color_map { Map } scale 0.5 })
Tile(6, 1, pigment { spiral1 3 color_map { Map } })
Tile(7, 1, pigment { spiral2 4 turbulence 0.3 color_map { Map } scale 0.6 })
Tile(0, 2, pigment { ripples frequency 5 color_map { Map } })
Tile(1, 2, pigment { waves frequency 3 color_map { Map } })
Tile(2, 2, pigment { quilted control0 0.3 control1 0.8 color_map { Map } scale 0.7 })
Tile(3, 2, pigment { boxed color_map { Map } scale 1.4 })
Tile(4, 2, pigment { spherical color_map { Map } scale 1.4 })
Tile(5, 2, pigment { square scale 0.5 rotate x*-90 })
Tile(6, 2, pigment { triangular scale 0.5 rotate x*-90 })
Tile(7, 2, pigment { cubic translate <0.2, 0.1, -1> })
Tile(0, 3, pigment { bozo noise_generator 1 color_map { Map } scale 0.4 })
Tile(1, 3, pigment { bozo noise_generator 3 color_map { Map } scale 0.4 })
Tile(2, 3, pigment { granite noise_generator 1 color_map { Map } scale 2 })
Tile(3, 3, pigment { gradient x turbulence <0.5, 0.2, 0> omega 0.7 lambda 2.5 color_map { Map } })
Tile(4, 3, pigment { gradient x color_map { Map } warp { turbulence 0.4 octaves 4 } scale 0.8 })
Tile(5, 3, pigment { checker rgb 1 rgb 0 scale 0.3 warp { black_hole <0, 0, 0>, 1.2 strength 1.5 } })
Tile(6, 3, pigment { gradient y color_map { Map } warp { cylindrical } scale 0.3 })
Tile(7, 3, pigment { agate agate_turb 0.5 octaves 3 color_map { Map } scale 0.5 })
Tile(0, 4, pigment { gradient x pigment_map { [0 bozo scale 0.1] [0.5 rgb <0, 0.4, 0>] [1 checker rgb 1 rgb <0.5, 0, 0> scale 0.3] } scale 2.9 translate x*-1.45 })
Tile(1, 4, pigment { hexagon pigment { granite scale 2 } pigment { rgb <0.2, 0.4, 0.9> } pigment { wood turbulence 0.2 scale 0.1 } scale 0.5 rotate x*-90 })
Tile(2, 4, pigment { gradient x color_map { Map } warp { spherical } scale 0.5 })
Tile(3, 4, pigment { gradient x color_map { Map } warp { toroidal major_radius 0.8 } scale 0.5 })
Tile(4, 4, pigment { checker rgb 1 rgb 0 warp { planar } scale 0.4 })
Tile(5, 4, pigment { checker rgb 1 rgb 0 warp { cubic } scale 0.2 translate -z })
Tile(6, 4, pigment { bumps color_map { Map } scale 0.3 })
Tile(7, 4, pigment { cylindrical color_map { Map } scale 1.4 rotate x*90 })
