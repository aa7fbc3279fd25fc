// superellipsoid: a rounded box, a rounded cylinder, a star (e, n above 2), a glass one
// squashed, one cut out of a box. Tests: the equation's surface for small and large exponents,
// normals from its gradient, CSG, refraction, shadows.
camera { location <0, 5, -10> look_at <0, 1, 0> angle 50 }
light_source { <10, 20, -10> rgb 1 }
light_source { <-10, 5, -3> rgb 0.5 }
background { rgb 0.2 }
plane { y, -0.01 pigment { checker rgb 0.9, rgb 0.6 } }
superellipsoid { <0.2, 0.2> pigment { rgb <1, 0.3, 0.2> } rotate <-15, 30, 0> translate <-3.5, 1, 0> }
superellipsoid { <1, 0.3> pigment { rgb <0.2, 0.8, 0.3> } finish { phong 0.8 } rotate <-15, 30, 0> translate <-1.2, 1, 0> }
superellipsoid { <2.5, 2.5> pigment { rgb <0.3, 0.4, 1> } scale 1.3 rotate <20, 40, 0> translate <1.2, 1.3, 0> }
superellipsoid { <0.5, 1.5> pigment { rgbf <1, 0.9, 0.6, 0.8> } interior { ior 1.4 } scale <1, 0.7, 1> translate <3.6, 0.7, 0> }
difference {
  box { <-1, 0, -1>, <1, 1, 1> }
  superellipsoid { <0.4, 0.6> scale 0.8 translate <0, 1, 0> }
  pigment { rgb 0.8 } translate <0, 0, 3>
}
