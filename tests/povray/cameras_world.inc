// The world the camera scenes (53-61) look at: a room with differently coloured walls, floor
// and ceiling, and objects on every side of the camera, so that each projection's whole field
// (behind it too) shows something that tells left from right and up from down.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <1, 0, 1> }
light_source { <2, 3.5, -2> color rgb 1 }
light_source { <-3, 1, 3> color rgb 0.4 }
box { <-5, -2, -6>, <6, 4, 5> inverse
  pigment { checker rgb <0.9, 0.85, 0.7> rgb <0.35, 0.45, 0.6> }
  finish { ambient 0.25 diffuse 0.7 } }
// Floor tiles in a gradient, so where the floor is shows in the colour too.
plane { y, -1.99 pigment { gradient x color_map { [0 rgb <0.8, 0.2, 0.1>] [0.5 rgb <0.1, 0.7, 0.2>] [1 rgb <0.1, 0.2, 0.8>] } scale 11 translate -5*x } finish { ambient 0.2 } }
sphere { <0, 0, 3>, 1 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.8 } }
box { <2, -2, -0.5>, <3, 0, 0.5> rotate y*20 pigment { rgb <0.2, 0.8, 0.3> } }
cylinder { <-3, -2, 0>, <-3, 2, 0>, 0.5 pigment { rgb <0.3, 0.4, 1> } finish { phong 0.5 } }
torus { 1, 0.25 rotate x*90 translate <0, 0.5, -4> pigment { rgb <1, 0.9, 0.2> } }
cone { <1, 3.9, 1>, 0.8, <1, 2.5, 1>, 0 pigment { rgb <0.9, 0.5, 1> } }
sphere { <-1.5, -1.5, -1.5>, 0.5 pigment { rgb <0.2, 0.9, 0.9> } finish { reflection 0.3 } }
