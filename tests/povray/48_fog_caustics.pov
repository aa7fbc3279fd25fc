// Two fogs at once: a thin constant fog with turbulence and a filtering colour, and a ground fog
// (offset, altitude, an `up` turned by a rotate) over a checkered floor running to the horizon;
// a mirror that sees the fog, a glass sphere with fake caustics and a bumpy glass slab whose
// shadows they brighten, a sky_sphere the fog hides.
// Tests: POV-Ray's fog attenuation and colour for both types, the ground fog's density
// integral along rays near the layer, turbulence shortening the fog, several fogs adding, fog
// on reflected rays and on rays that meet nothing, and caustics' 1 + |n·d|^(45 c).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -7> look_at <0, 0.8, 0> angle 70 }
light_source { <-6, 12, -4> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.8, 0.5, 0.3>] [1 rgb <0.1, 0.2, 0.8>] } } }
fog { distance 30 color rgbf <0.6, 0.7, 0.9, 0.3> turbulence 0.6 turb_depth 0.4 octaves 4 }
fog { fog_type 2 distance 6 color rgb <0.9, 0.9, 0.8> fog_offset 0.1 fog_alt 0.3 up <0, 1, 0.2> rotate x*5 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
sphere { <-2, 1.2, 1>, 1 pigment { rgb 0.1 } finish { reflection 0.8 } }
sphere { <0.6, 0.9, -1>, 0.8 pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { phong 0.6 } interior { ior 1.4 caustics 0.8 } }
box { <1.6, 0.05, 0.5>, <3.2, 1.6, 0.7> pigment { rgbt <0.8, 0.9, 1, 0.7> } normal { bumps 0.6 scale 0.2 } interior { caustics 0.5 } }
