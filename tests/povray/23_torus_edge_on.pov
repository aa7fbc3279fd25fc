// Tori seen exactly edge-on and at grazing angles, near and far: the quartic must not lose
// hits or speckle at the silhouette.
// Tests: torus intersection robustness, edge-on view, grazing rays, a torus far away.
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -8> look_at <0, 0, 0> angle 50 }
light_source { <-5, 6, -8> color rgb 1 }
light_source { <5, -3, -6> color rgb 0.3 shadowless }
background { color rgb <0.2, 0.25, 0.35> }
torus { 2, 0.3 pigment { color rgb <0.9, 0.4, 0.2> } finish { phong 0.8 phong_size 60 } translate <0, 1.2, 0> }
torus { 1.2, 0.5 pigment { checker color rgb 1 color rgb <0.2, 0.4, 0.9> scale 0.2 } rotate <2, 0, 0> translate <-1.8, -1.3, 0> }
torus { 1.2, 0.5 pigment { color rgb <0.3, 0.8, 0.3> } finish { specular 0.6 roughness 0.02 } rotate <0, 0, 90> translate <2, -1.3, 0> }
torus { 60, 12 pigment { color rgb <0.8, 0.8, 0.3> } finish { phong 0.5 } rotate <-88, 0, 0> translate <0, 0, 1500> }
