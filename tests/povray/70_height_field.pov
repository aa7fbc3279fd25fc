// height_field: one surface read from each file kind (8- and 16-bit grey PNG, palette PNG and GIF,
// RGB PNG, TGA and PPM as red and green bytes, PGM, POT), smooth and flat, a water level, a
// function and a pigment sampled on a grid, a field cut by a sphere and one seen from below
// through glass. Tests: the grid, the cell's diagonal, each kind's heights, smooth normals under
// a scale that is not the same each way, water, CSG with the field's inside, shadows.
// The images are made by heights/make.py.
camera { location <0, 9, -10> look_at <0, 0, 0.3> angle 52 }
light_source { <-8, 14, -6> rgb 1 }
light_source { <10, 6, -10> rgb 0.4 }
background { rgb <0.2, 0.25, 0.3> }
plane { y, -0.3 pigment { checker rgb 0.8, rgb 0.5 } }
#declare T = texture { pigment { gradient y color_map { [0 rgb <0.2, 0.5, 0.2>] [1 rgb <1, 0.9, 0.7>] } }
  finish { phong 0.4 } }
#macro Field(F, X, Z) object { F texture { T scale <1, 2, 1> } translate <-0.5, 0, -0.5> scale <2.2, 1.5, 1.7> translate <X, 0, Z> } #end
Field(height_field { png "heights/gray8.png" smooth }, -4.8, 2.4)
Field(height_field { "heights/gray16.png" smooth }, -2.4, 2.4)
Field(height_field { png "heights/palette.png" }, 0, 2.4)
Field(height_field { gif "heights/palette.gif" smooth water_level 0.3 }, 2.4, 2.4)
Field(height_field { png "heights/rgb.png" smooth }, 4.8, 2.4)
Field(height_field { tga "heights/rgb.tga" }, -4.8, 0)
Field(height_field { ppm "heights/rgb.ppm" smooth }, -2.4, 0)
Field(height_field { pgm "heights/gray8.pgm" }, 0, 0)
Field(height_field { pot "heights/heights.pot" smooth }, 2.4, 0)
Field(height_field { function 30, 20 { 0.5 + 0.4 * sin(x * 7) * cos(y * 5) } smooth }, 4.8, 0)
Field(height_field { function 40, 40 { pigment { checker rgb 1, rgb 0.3 scale 0.25 } } }, -3.6, -2.6)
difference {
  height_field { png "heights/gray16.png" smooth }
  sphere { <0.5, 0.6, 0.5>, 0.35 }
  texture { T } translate <-0.5, 0, -0.5> scale <2.2, 1.5, 1.7> translate <-0.6, 0, -2.6>
}
intersection {
  height_field { png "heights/palette.png" smooth }
  box { <0.1, -1, 0.1>, <0.9, 2, 0.9> }
  pigment { rgbf <0.8, 0.9, 1, 0.8> } interior { ior 1.3 }
  translate <-0.5, 0, -0.5> scale <2.2, -1.2, 1.7> translate <2.4, 1.4, -2.6>
}
