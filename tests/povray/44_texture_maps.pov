// Patterned textures: a list of textures after checker (one entry layered, one reflective), a
// texture_map whose entries have their own normals, finishes and transforms, an average of a
// solid and a half-transparent reflective texture (casting a tinted shadow), tiles, and a
// mirror-like surface with a strong normal, whose tilted reflections POV-Ray keeps above it.
// Tests: each entry shaded on its own and the colours blended, entries in the map's space,
// shadows through blended entries, reflection directions kept above the surface.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 0.5, 0> angle 50 }
light_source { <-10, 15, -20> color rgb 1 }
plane { y, -1 texture { checker texture { pigment { rgb <0.8, 0.7, 0.6> } } texture { pigment { rgb 0.3 } finish { reflection 0.3 } } scale 2 } }
sphere { <-2.5, 1, 0>, 1.2 texture { gradient x texture_map { [0.2 pigment { rgb <1, 0, 0> } finish { phong 1 }] [0.8 pigment { bozo scale 0.2 } normal { bumps 0.5 scale 0.2 }] } scale 1.5 translate -0.5*x } }
sphere { <0, 1, 0>, 1.2 texture { average texture_map { [1 pigment { rgb <0, 0, 1> }] [3 pigment { rgbt <1, 1, 0, 0.5> } finish { reflection 0.5 }] } } }
sphere { <2.5, 1, 0>, 1.2 texture { tiles { texture { pigment { rgb <0, 1, 0> } } tile2 texture { pigment { rgb 1 } finish { phong 0.8 } } texture { pigment { checker rgbt 1 rgb <1, 0, 1> scale 0.1 } } } scale 0.5 } }
box { <-4, -1, 2>, <4, 2.5, 2.5> texture { pigment { rgb 0.2 } normal { gradient x, 5 scale 0.3 } finish { reflection 0.6 phong 1 phong_size 200 } } }
cylinder { <-3.5, -1, -2>, <-3.5, 0.2, -2>, 0.6 texture { radial frequency 8 texture_map { [0.5 pigment { rgb <1, 0.5, 0> }] [0.5 pigment { rgb 0.1 } normal { ripples 0.8 frequency 10 } finish { reflection 0.4 }] } rotate y*10 } }
