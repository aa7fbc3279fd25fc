// prism: a Bézier curve with rounded corners, turned; a conic sweep turned upside down and
// scaled; an open cubic seen inside; a prism cut out of a box; a glass quadratic prism over
// the floor. Tests: walls and caps, the even-odd rule, normals for CSG and refraction, shadows.
camera { location <0, 6, -9> look_at <0, 0.5, 0> angle 55 }
light_source { <10, 20, -10> rgb 1 }
light_source { <-10, 5, -3> rgb 0.5 }
background { rgb 0.2 }
plane { y, -0.01 pigment { checker rgb 0.9, rgb 0.6 } }
// Bezier: a rounded square with a hole
prism { bezier_spline -0.5, 0.5, 16,
  <0,-1>, <1,-1>, <1,-1>, <1,0>,  <1,0>, <1,1>, <1,1>, <0,1>,
  <0,1>, <-1,1>, <-1,1>, <-1,0>,  <-1,0>, <-1,-1>, <-1,-1>, <0,-1>
  pigment { rgb <1, 0.6, 0.1> } rotate 20*y translate <-3, 0.5, 0> }
// conic sweep: a pyramid-like, upside down
prism { conic_sweep linear_spline 0.3, 1, 5, <-1,-1>, <1,-1>, <1,1>, <-1,1>, <-1,-1>
  rotate 180*x translate <0, 1, 0> scale <1.5, 1.5, 1.5>
  pigment { rgb <0.3, 0.8, 1> } }
// open cubic, seen inside
prism { cubic_spline 0, 1.2, 8, <1,0>, <0,1>, <-1,0>, <0,-1>, <1,0>, <0,1>, <-1,0>, <0,-1> open
  pigment { rgb <0.9, 0.2, 0.5> } translate <3, 0, 0> }
// CSG: a prism cut out of a box, and glass
difference {
  box { <-1, 0, -1>, <1, 0.5, 1> }
  prism { linear_spline -1, 1, 4, <0,-0.7>, <0.7,0.5>, <-0.7,0.5>, <0,-0.7> }
  pigment { rgb 0.8 } translate <0, 0, 3>
}
prism { quadratic_spline 0, 0.6, 7, <0,-1>, <1,0>, <0,1>, <-1,0>, <0,-1>, <1,0>, <0,1>
  pigment { rgbf <1,1,1,0.9> } finish { phong 0.8 } interior { ior 1.5 } translate <0, 0, -2.5> }
