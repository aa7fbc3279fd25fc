// Two facing mirrors that would reflect a sphere forever, cut by adc_bailout (POV-Ray's ray-tree
// pruning by weight) before max_trace_level; a glass sphere between them, whose rays lose weight
// by filter as well as by reflection.
// Tests: adc_bailout with reflection and transmission weights, max_trace_level above it. With
// the default adc_bailout (1/255) the image differs by RMSE 0.005 from this one.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 40 adc_bailout 0.06 }
camera { location <0.6, 2.2, -3.4> look_at <0, 1.2, 2> angle 60 }
light_source { <0, 6, -1> color rgb 1 }
light_source { <-3, 3, -3> color rgb 0.3 shadowless }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } finish { ambient 0.1 diffuse 0.7 } }
box { <-3, 0, 3>, <3, 3, 3.1> pigment { color rgb <0.9, 0.95, 1> } finish { ambient 0 diffuse 0.05 reflection 0.8 } }
box { <-3, 0, -4.1>, <3, 3, -4> pigment { color rgb <1, 0.95, 0.9> } finish { ambient 0 diffuse 0.05 reflection 0.75 } }
sphere { <0.8, 0.7, 1>, 0.7 pigment { color rgb <1, 0.3, 0.2> } finish { phong 0.7 phong_size 60 } }
sphere { <-0.8, 0.9, 0.5>, 0.9
  pigment { color rgbf <0.9, 1, 0.9, 0.85> }
  finish { ambient 0 diffuse 0.05 reflection 0.1 phong 0.8 phong_size 120 }
  interior { ior 1.45 }
}
