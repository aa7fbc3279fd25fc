// Image maps of every map type, interpolation and format: planar (png, no interpolation) on the
// back wall, spherical (tga, normalized distance), cylindrical (ppm, once, bilinear), toroidal
// (jpeg, bilinear), and a png with alpha plus filter all / transmit all on a box in front.
// Tests: image_map map_type 0 1 2 5, interpolate 0 2 4, once, filter all, transmit all, the
// gamma POV-Ray 3.7 gives each format, image transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -7> look_at <0, 1.1, 0> angle 60 }
light_source { <-3, 8, -6> color rgb 1 }
light_source { <5, 3, -8> color rgb 0.4 shadowless }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.3 } }
plane { z, 3
  pigment { image_map { png "uvgrid.png" } scale <4, 3, 1> translate <-2, 0, 0> }
  finish { ambient 0.3 diffuse 0.6 }
}
sphere { <-2.3, 1, 0>, 0.9
  pigment { image_map { tga "uvgrid.tga" map_type 1 interpolate 4 } rotate y*40 translate <-2.3, 1, 0> }
}
cylinder { <0, 0, 0>, <0, 1, 0>, 1
  pigment { image_map { ppm "uvgrid.ppm" map_type 2 interpolate 2 once } rotate y*-60 }
  scale <0.7, 2.4, 0.7> translate <0, 0, 0.8>
}
torus { 1, 0.35
  pigment { image_map { jpeg "uvgrid.jpg" map_type 5 interpolate 2 } }
  rotate x*-55 translate <2.3, 1.2, 0>
}
box { <0, 0, 0>, <1, 1, 0.1>
  pigment { image_map { png "uvgrid_alpha.png" interpolate 2 filter all 0.3 transmit all 0.1 } }
  scale <1.6, 1.2, 1> translate <-0.8, 0.3, -2>
}
