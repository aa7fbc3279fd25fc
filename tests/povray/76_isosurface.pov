// isosurface: a sphere in a box container (its hits one accuracy step past the surface), a
// field cut by its box (the container's faces show where they cut the material), the same
// field `open`, a sphere container with a threshold, one scaled unevenly and turned (the
// accuracy is a world length, the gradient an object one), `max_trace 2` in an intersection
// that keeps the far lobe, a glass one; shadows on and from them.
camera { location <0, 4, -9> look_at <0, 0.3, 0> angle 50 }
light_source { <20, 30, -20> rgb 1 }
light_source { <-15, 8, -5> rgb 0.3 }
background { rgb <0.2, 0.25, 0.3> }
plane { y, -1 pigment { checker rgb 0.9 rgb 0.6 } }
isosurface { function { x*x + y*y + z*z - 1 } contained_by { box { -2, 2 } } max_gradient 8
  pigment { rgb <1, 0.6, 0.3> } finish { phong 0.6 } translate <-3, 0, 1> }
isosurface { function { sin(5*x) + y } contained_by { box { <-1, -1, -1>, <1, 1, 1> } }
  max_gradient 6 pigment { rgb <0.3, 0.9, 0.4> } translate <0, 0, 1.5> }
isosurface { function { sin(5*x) + y } contained_by { box { <-1, -1, -1>, <1, 1, 1> } } open
  max_gradient 6 pigment { rgb <0.4, 0.7, 1> } rotate -30*y translate <3, 0, 1.5> }
isosurface { function { sqrt(x*x + y*y + z*z) + 0.2*sin(8*y) } threshold 0.7
  contained_by { sphere { 0, 0.95 } } max_gradient 3
  pigment { rgb <1, 0.9, 0.3> } translate <-2.8, 0, -2> }
isosurface { function { abs(x) + abs(y) + abs(z) - 1 } contained_by { box { -1.1, 1.1 } }
  max_gradient 2 pigment { rgb <0.9, 0.4, 0.8> } scale <0.6, 1, 0.9> rotate <20, 30, 0>
  translate <0, 0.2, -2.2> }
intersection {
  isosurface { function { min(x*x + y*y + (z-1)*(z-1), x*x + y*y + (z+1)*(z+1)) - 0.25 }
    contained_by { box { <-1, -1, -2>, <1, 1, 2> } } max_gradient 6 max_trace 2 }
  box { <-5, -5, 0>, <5, 5, 5> }
  pigment { rgb <0.5, 1, 0.9> } scale 0.8 rotate -60*y translate <2.6, -0.2, -2>
}
isosurface { function { x*x + y*y + z*z - 1 } contained_by { box { -1.2, 1.2 } } max_gradient 4
  pigment { rgbf <1, 1, 1, 0.9> } finish { reflection 0.1 } interior { ior 1.5 }
  scale 0.6 translate <0.9, 1.6, 3> }
