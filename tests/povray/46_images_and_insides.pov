// Surfaces read from images and pigments, defaults for normals, inner sides: bump_map from a
// palette image by its indices and by its colours (interpolated, once, a map type), from an RGB
// image, image_pattern (indices, colours) through colour maps and as a normal, pigment_pattern
// in a pigment and a normal, a material_map of four textures, interior_texture on an open
// cylinder and on a union, and `#default { normal { bump_size } }` reaching normals written after.
// Tests: POV-Ray's bump map rule (three texels, the frame around the normal), which of index and
// colour each block reads by default, undecoded image data, material numbers wrapping, and the
// normal a default gives.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at <0, 0, 0> right x*16 up y*12 }
light_source { <-10, 15, -20> color rgb 1 }
#macro At(X, Y) translate <X*4 - 6, 4 - Y*4, 0> #end
#macro Square(X, Y, T)
  box { <-1.9, -1.9, 0>, <1.9, 1.9, 0.1> texture { T } At(X, Y) }
#end
#declare Img = <3.77, 3.77, 1>; // texel edges off the pixel centres
Square(0, 0, texture { pigment { rgb 0.8 } normal { bump_map { png "palette.png" use_index bump_size 0.05 } translate -0.5 scale Img } finish { phong 0.5 } })
Square(1, 0, texture { pigment { rgb 0.8 } normal { bump_map { png "palette.png" bump_size 3 interpolate 2 } translate -0.5 scale Img } finish { phong 0.5 } })
Square(2, 0, texture { pigment { rgb 0.8 } normal { bump_map { png "uvgrid.png" bump_size 2 interpolate 4 once } translate -0.5 scale Img*0.8 } finish { phong 0.5 } })
Square(3, 0, texture { pigment { image_pattern { png "palette.png" } color_map { [0 rgb <0, 0, 0.3>] [0.03 rgb <1, 0.5, 0>] [0.05 rgb 1] } translate -0.5 scale Img } })
Square(0, 1, texture { pigment { image_pattern { png "uvgrid.png" interpolate 2 } color_map { [0 rgb <0.2, 0, 0>] [1 rgb <0.5, 1, 1>] } translate -0.5 scale Img } })
Square(1, 1, texture { pigment { rgb 0.7 } normal { image_pattern { png "palette.png" use_color } 1.5 translate -0.5 scale Img } finish { phong 0.4 } })
Square(2, 1, texture { pigment { pigment_pattern { checker rgb 1 rgb <0, 0.3, 0> scale 0.7 } turbulence 0.3 color_map { [0 rgb <0, 0, 1>] [1 rgb <1, 1, 0>] } } })
Square(3, 1, texture { pigment { rgb 0.8 } normal { pigment_pattern { gradient x color_map { [0 rgb 0] [1 rgb 1] } scale 0.5 } 2 } finish { phong 0.5 } })
Square(0, 2, texture { material_map { png "palette.png" texture { pigment { rgb <0.1, 0.1, 0.4> } } texture { pigment { rgb <1, 0.3, 0> } finish { phong 0.8 } } texture { pigment { checker rgb 1 rgb 0 scale 0.1 } } texture { pigment { rgb <0, 0.8, 0.2> } normal { bumps 0.8 scale 0.1 } } } translate -0.5 scale Img })
// The inner side of an open cylinder, and a union's inner sides where its parts show them.
cylinder { <0, -1.6, 0>, <0, 1.6, 0>, 1.3 open texture { pigment { rgb <0.9, 0.9, 1> } } interior_texture { pigment { rgb <1, 0.4, 0.1> } normal { bumps 0.6 scale 0.1 } } rotate x*-30 At(1, 2) }
union {
  difference { sphere { 0, 1.5 } box { <-2, 0.2, -2>, <2, 2, 0.2> } }
  texture { pigment { rgb <0.3, 0.7, 1> } } interior_texture { pigment { rgb <1, 1, 0.2> } }
  rotate x*-20 At(2, 2)
}
#default { normal { bump_size 1.2 } }
Square(3, 2, texture { pigment { rgb 0.8 } normal { gradient x normal_map { [0.5 bumps scale 0.2] [0.5 dents scale 0.3] } } finish { phong 0.5 } })
