// blob: three components in the old syntax, crossed cylinders with a negative sphere cutting
// them (objects/blob1a.pov's), a glass blob of a stretched and turned sphere, a sphere and a
// moved cylinder, a blob cut out of a box. Tests: fields, thresholds, half-sphere ends,
// component transforms, normals from the field's gradient, CSG, refraction, self-shadowing.
camera { location <0, 5, -10> look_at <0, 1, 0> angle 50 }
light_source { <10, 20, -10> rgb 1 }
light_source { <-10, 5, -3> rgb 0.5 }
background { rgb 0.2 }
plane { y, -0.01 pigment { checker rgb 0.9, rgb 0.6 } }
blob { threshold 0.6
  component 1.0, 1.0, <0.75, 0, 0>
  component 1.0, 1.0, <-0.375, 0.64952, 0>
  component 1.0, 1.0, <-0.375, -0.64952, 0>
  pigment { rgb <0.9, 0.2, 0.1> } finish { phong 1 } rotate 30*y translate <-3, 1.2, 0> }
blob { threshold 0.5
  cylinder { <-7, 0, 0>, <7, 0, 0>, 4, 2 }
  cylinder { <0, 0, -7>, <0, 0, 7>, 4, 2 }
  sphere { <0, 3, 0>, 2.5, -4 }
  pigment { rgb <0.2, 0.8, 0.3> } rotate <-30, 0, 0> scale 0.2 translate <0, 1, 0> }
blob { threshold 0.4
  sphere { <0, 0, 0>, 1, strength 1 scale <2, 1, 1> rotate 30*z }
  sphere { <0.8, 0.8, 0>, 0.8, 1 }
  cylinder { <0, -1, 0>, <0, 1, 1>, 0.5, 1.5 translate x }
  pigment { rgbf <0.5, 0.6, 1, 0.7> } interior { ior 1.4 } translate <3, 1, 0> }
difference {
  box { <-1, 0, -1>, <1, 1, 1> }
  blob { threshold 0.3 sphere { <0, 1, 0>, 1, 1 } sphere { <0.7, 0.5, 0>, 0.6, 1 } }
  pigment { rgb 0.8 } translate <0, 0, 3>
}
