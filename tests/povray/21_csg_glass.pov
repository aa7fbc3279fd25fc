// Glass solid geometry: the same two overlapping glass spheres as a union (the inner surfaces
// show) and as a merge (they do not), over a checker floor.
// Tests: merge drops internal surfaces, union keeps them, refraction through CSG, interior of the CSG.
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 2.5, -6> look_at <0, 0.9, 0> angle 55 }
light_source { <3, 8, -5> color rgb 1 }
plane { y, 0 pigment { checker color rgb <1, 0.85, 0.3> color rgb <0.1, 0.3, 0.6> scale 0.5 } }
plane { z, 4 pigment { checker color rgb 0.9 color rgb 0.4 } }
union {
  sphere { <-0.45, 0, 0>, 0.8 }
  sphere { <0.45, 0, 0>, 0.8 }
  pigment { color rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0.05 phong 0.8 phong_size 80 }
  interior { ior 1.5 }
  translate <-1.5, 0.9, 0>
}
merge {
  sphere { <-0.45, 0, 0>, 0.8 }
  sphere { <0.45, 0, 0>, 0.8 }
  pigment { color rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0.05 phong 0.8 phong_size 80 }
  interior { ior 1.5 }
  translate <1.5, 0.9, 0>
}
