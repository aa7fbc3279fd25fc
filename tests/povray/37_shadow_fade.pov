// Shadows through fading glass: POV-Ray fades a shadow ray by the distance it travels inside an
// interior whose fade_power is above 0 (with 0, only the rays seen through it fade), linear,
// cubic and exponential (1001), with a fade colour, and through a sphere the ray enters.
// Tests: interior fade on shadow rays, as interior/atten1.pov shows it.
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 20, -6> look_at 0 right 20*x up 15*y }
light_source { <-60, 100, -30> color rgb 1 parallel point_at 0 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.6 } finish { ambient 0.1 diffuse 0.9 } }
#macro Slab(P, X)
  box { <-1.2, 2, -1.2>, <1.2, 4, 1.2>
    pigment { rgbt <1, 1, 1, 0.9> } finish { ambient 0 diffuse 0 }
    interior { fade_distance 1.5 fade_power P fade_color rgb <0.2, 0.6, 1> }
    translate X * x }
#end
Slab(0, -6)
Slab(1, -2)
Slab(3, 2)
Slab(1001, 6)
sphere { <0, 3, 4>, 1.5
  pigment { rgbt <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 phong 0.5 }
  interior { ior 1.2 fade_distance 1 fade_power 2 } }
