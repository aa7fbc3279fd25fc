// Layered textures, on objects and declared, lit: a transparent top over an opaque layer
// (filter and transmit), three layers with their own finishes and a highlight, a layered
// texture through which light passes to a shadow, two turbulent wood layers as woods.inc makes them, a reflective
// layer under a clear one, transforms on the object and on the texture.
// Tests: layer compositing, each layer's own lighting, shadows filtered by every layer,
// reflection of a lower layer, the last written layer on top.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 0.5, 0> }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -10> color rgb 0.4 shadowless }
plane { y, -1 pigment { checker rgb 0.8 rgb 0.4 } }
sphere { <-3, 0.2, 0>, 1.1
  texture { pigment { rgb <1, 0, 0> } }
  texture { pigment { gradient y color_map { [0 rgbf <0, 0, 1, 1>] [1 rgbt <1, 1, 0, 0.6>] } scale 0.5 } finish { phong 1 } } }
#declare Three =
  texture { pigment { rgb <0.1, 0.6, 0.1> } finish { diffuse 0.9 } }
  texture { pigment { bozo color_map { [0 rgbt 1] [0.6 rgbt 1] [0.6 rgb <0.9, 0.9, 0.9>] [1 rgb 1] } scale 0.3 } finish { specular 0.8 roughness 0.02 } }
  texture { pigment { marble turbulence 0.5 color_map { [0 rgbf <0.2, 0.2, 1, 0.8>] [1 rgbt 1] } scale 0.5 } }
box { <-1, -1, -1>, <1, 1, 1> texture { Three } rotate y*30 translate <0, 0, 0.5> }
#declare Wood =
  texture { pigment { wood turbulence 0.04 octaves 3 scale <0.05, 0.05, 1>
    color_map { [0 rgb <0.88, 0.6, 0.3>] [0.3 rgb <0.5, 0.2, 0.05>] [1 rgb <0.88, 0.6, 0.3>] } } }
  texture { pigment { wood turbulence <0.1, 0.5, 1> octaves 5 lambda 3 scale <0.15, 0.5, 1>
    color_map { [0 rgbt <0.7, 0.4, 0.2, 0.3>] [0.5 rgbt <1, 1, 1, 1>] [1 rgbt <0.4, 0.1, 0, 0.5>] } } }
sphere { <3, 0.2, 0>, 1.1 texture { Wood scale 0.5 rotate x*80 } }
sphere { <1.5, 2.4, 1>, 0.8
  texture { pigment { rgb <0.8, 0.6, 0.2> } finish { reflection 0.5 } }
  texture { pigment { rgbt <1, 1, 1, 0.7> } } translate x*0.3 }
disc { <-1.5, 2.4, 1>, <0, 0, -1>, 0.8
  texture { pigment { rgbt <1, 0, 0, 0.5> } }
  texture { pigment { checker rgbt <0, 0, 1, 0.3> rgbt <1, 1, 1, 1> scale 0.3 } } }
