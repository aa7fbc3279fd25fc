// poly, cubic and quartic: a quartic torus cut out of a box (solid geometry with the
// polynomial's inside), a quartic cylinder x^4 + z^4 = 1, unbounded along y, seen only along
// rays through its bounded_by box (POV-Ray's bound: the surface shows beyond the box where those
// rays meet it), a cubic monkey saddle clipped by a sphere, an order-6 rounded cube
// x^6 + y^6 + z^6 = 1 with sturm, shadows on a floor. The coefficients are written out here (the
// scene needs no include files).
camera { location <0.3, 3.2, -6.5> look_at <0.1, 0.3, 0.2> angle 60 }
light_source { <-6, 12, -8> rgb 1 }
light_source { <7, 5, -6> rgb 0.35 }
background { rgb <0.2, 0.25, 0.35> }
plane { y, -1 pigment { checker rgb 0.85 rgb 0.55 } }

// The torus: (x² + y² + z² + R² - r²)² - 4R²(x² + z²), R = 1, r = 0.35.
#declare Torus = quartic {
  <1, 0, 0, 0, 2, 0, 0, 2, 0, -2.245,
   0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   1, 0, 0, 2, 0, 1.755, 0, 0, 0, 0,
   1, 0, -2.245, 0, 0.77000625>
}
difference {
  box { <-1.5, -1, -0.25>, <1.5, 0.2, 1> }
  object { Torus rotate x*90 translate <0, 0.2, 0.3> }
  pigment { rgb <0.8, 0.35, 0.3> } finish { phong 0.4 }
  translate <-2.6, 0, 1.5>
}
object { Torus pigment { rgb <0.9, 0.75, 0.3> } finish { phong 0.8 } rotate z*20
  translate <-2.6, 0.3, -1.2> }

// The quartic cylinder, bounded by a box shorter than it and narrower in z.
quartic {
  <1, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   1, 0, 0, 0, -1>
  bounded_by { box { <-1.1, -1, -0.7>, <1.1, 1.5, 0.7> } }
  pigment { rgb <0.35, 0.7, 0.9> } finish { phong 0.6 }
  scale 0.6 rotate y*30 translate <0.3, 0, 1.6>
}

// The monkey saddle y = x³ - 3xz², clipped by a sphere.
cubic {
  <1, 0, 0, 0, 0, 0, 0, -3, 0, 0,
   0, 0, 0, 0, 0, -1, 0, 0, 0, 0>
  clipped_by { sphere { 0, 1 } }
  pigment { rgb <0.5, 0.85, 0.45> } finish { phong 0.5 }
  scale 0.9 translate <0.1, 0.4, -1.6>
}

// The rounded cube, order 6.
poly { 6,
  <1, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 0, 0, 1, 0, 0, 0,
   0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 0, 0, 0, 1, 0, 0,
   0, 0, 0, -1>
  sturm
  bounded_by { sphere { 0, 1.3 } }
  pigment { rgb <0.7, 0.5, 0.9> } finish { phong 0.7 }
  rotate <20, 35, 0> scale 0.8 translate <2.8, 0, -0.4>
}
