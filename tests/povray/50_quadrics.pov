// Quadrics: an ellipsoid, a cylinder and a cone clipped by
// boxes, a paraboloid and a hyperboloid of one sheet cut by intersections, a tilted quadric
// with mixed terms, one inverted in a difference.
// Tests: the quadric's crossings (both roots, the single root where the ray runs along a
// plane of it), its gradient normal, its inside (to POV-Ray's 1e-6), transforms of an
// unbounded shape.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Ellipsoid = quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1 }
#declare Cylinder_Y = quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -1 }
#declare QCone_Y = quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, 0 }
#declare Paraboloid_Y = quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0 }
#declare Hyperboloid_Y = quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -1 }
camera { location <0, 4, -11> look_at <0, 0.5, 0> angle 60 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <8, 5, -4> color rgb 0.4 }
plane { y, -1.5 pigment { checker rgb 0.8 rgb 0.5 } }
object { Ellipsoid scale <1.2, 0.8, 0.8> translate <-4, 0, 0> pigment { rgb <1, 0.4, 0.2> } finish { phong 0.7 } }
object { Cylinder_Y scale 0.7 clipped_by { box { <-1, -1.2, -1>, <1, 1.2, 1> } } translate <-1.5, 0, 0> pigment { rgb <0.3, 0.6, 1> } }
object { QCone_Y scale <0.6, 1, 0.6> clipped_by { box { <-2, -1.3, -2>, <2, 1.3, 2> } } translate <1, 0, 0> pigment { rgb <0.2, 0.9, 0.3> } finish { phong 0.5 } }
intersection { object { Paraboloid_Y scale <0.8, 1, 0.8> } plane { y, 1.5 } translate <3.5, -1.2, 0> pigment { rgb <1, 0.9, 0.3> } }
intersection { object { Hyperboloid_Y scale <0.5, 1, 0.5> } box { <-2, -1.2, -2>, <2, 1.2, 2> } translate <-2.5, 0.2, 3> pigment { rgb <0.8, 0.4, 1> } }
difference {
  box { <-1, -1, -1>, <1, 1, 1> }
  quadric { <1, 1, 0.2>, <0.6, 0, 0.3>, <0, 0, 0>, -0.6 }
  rotate y*25 translate <1.5, 0, 3> pigment { rgb <0.9, 0.9, 0.9> } finish { phong 0.4 }
}
