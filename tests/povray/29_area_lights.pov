// Soft shadows from area lights as POV-Ray samples them: a 5x5 grid subdivided everywhere, a
// 9x9 adaptive 1, and a circular, oriented 6x6 adaptive 0; plus a spotlight with fade.
// Tests: area_light grid positions and weights, adaptive subdivision, circular, orient,
// fade_distance/fade_power, spotlight radius/falloff/tightness.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -9> look_at <0, 0.5, 0> angle 50 }
light_source { <-4, 7, -2> color rgb 0.6 area_light <3, 0, 0>, <0, 0, 3>, 5, 5 }
light_source { <5, 5, 1> color rgb <0.5, 0.4, 0.3> area_light <2, 0, 0>, <0, 2, 0>, 9, 9 adaptive 1 }
light_source { <0, 8, 4> color rgb <0.2, 0.3, 0.5> area_light <2.5, 0, 0>, <0, 0, 2.5>, 6, 6 adaptive 0 circular orient }
light_source { <1, 6, -5> color rgb <0.6, 0.6, 0.5>
  spotlight point_at <0.5, 0, 0> radius 12 falloff 25 tightness 5
  fade_distance 6 fade_power 2 }
plane { y, 0 pigment { color rgb 0.9 } finish { ambient 0.05 diffuse 0.8 } }
sphere { <-1.2, 1, 0>, 1 pigment { color rgb <0.8, 0.3, 0.2> } finish { phong 0.5 } }
box { <0.6, 0, -0.6>, <2, 2.2, 0.8> pigment { color rgb <0.3, 0.6, 0.8> } rotate y*20 }
cylinder { <-0.2, 0, -2>, <-0.2, 1.6, -2>, 0.15 pigment { color rgb 0.9 } }
sphere { <2.2, 0.4, -2>, 0.4 pigment { color rgbt <0.4, 1, 0.4, 0.6> } }
