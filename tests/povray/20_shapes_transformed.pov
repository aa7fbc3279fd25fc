// Every shape under a non-uniform scale and a rotation, each with a checker that follows it.
// Tests: box, cylinder, cone, torus, disc, triangle, smooth_triangle, sphere transformed; normals by the inverse transpose.
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.6, 0> angle 58 }
light_source { <-5, 9, -7> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.3 shadowless }
plane { y, -0.5 pigment { color rgb <0.75, 0.75, 0.7> } }
#declare Check = pigment { checker color rgb <0.95, 0.9, 0.8> color rgb <0.8, 0.2, 0.15> scale 0.25 }
box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5> pigment { Check } finish { phong 0.5 }
  scale <1.4, 0.6, 0.8> rotate <20, 35, 10> translate <-3, 0.3, 1> }
cylinder { <0, -0.5, 0>, <0, 0.5, 0>, 0.5 pigment { Check } finish { phong 0.5 }
  scale <0.6, 1.5, 1.2> rotate <30, 0, 40> translate <-1, 0.6, 1.2> }
cone { <0, -0.6, 0>, 0.6, <0, 0.6, 0>, 0.15 pigment { Check } finish { specular 0.5 }
  scale <1.2, 1, 0.7> rotate <-25, 20, 15> translate <1, 0.5, 1.2> }
torus { 0.6, 0.2 pigment { Check } finish { phong 0.7 }
  scale <1.3, 1, 0.8> rotate <50, 20, 0> translate <3, 0.6, 1> }
disc { <0, 0, 0>, <0, 1, 0>, 0.7, 0.25 pigment { Check } finish { phong 0.5 }
  scale <1, 1, 0.6> rotate <-60, 10, 0> translate <-2.2, 0.4, -1.6> }
triangle { <-0.6, -0.5, 0>, <0.6, -0.5, 0>, <0, 0.7, 0> pigment { Check }
  scale <1.3, 1, 1> rotate <0, 30, 10> translate <0, 0.3, -1.5> }
smooth_triangle { <-0.6, -0.5, 0>, <-0.5, 0, -1>, <0.6, -0.5, 0>, <0.5, 0, -1>, <0, 0.7, 0>, <0, 0.6, -1>
  pigment { color rgb <0.3, 0.6, 0.9> } finish { phong 0.8 phong_size 20 }
  scale <1, 1.2, 1> rotate <10, -30, 0> translate <2.2, 0.3, -1.5> }
sphere { 0, 0.5 pigment { Check } finish { phong 0.6 } scale <1.6, 0.7, 1> rotate <0, -40, 25> translate <0, 0.4, 2.8> }
