// What a clipped object shows is bounded as POV-Ray bounds it: an infinite quadric cylinder
// clipped by a height field stops at the field's lowest point (its box fitted inside the
// field's), a finite cylinder clipped by the same field keeps its own smaller box and shows
// below the field (whose inside goes down without end), a quadric ellipsoid gets its own box.
camera { location <0, 5, -9> look_at <0, -0.5, 0> angle 55 }
light_source { <30, 40, -60> rgb 1 }
light_source { <-20, 10, -10> rgb 0.3 }
sphere { 0, 1000 hollow pigment { rgb 0.12 } finish { ambient 1 diffuse 0 } }
#declare F = height_field { png "heights/gray16.png" translate <-0.5, 0, -0.5> scale <4, 1.5, 4> }
quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -1
  clipped_by { object { F } }
  pigment { rgb <1, 0.6, 0.3> } translate <-2.6, 0, 0> }
cylinder { <0, -4, 0>, <0, 4, 0>, 1
  clipped_by { object { F } }
  pigment { rgb <0.4, 0.8, 0.5> } translate <2.6, 0, 0> }
quadric { <1, 2, 1>, <0, 0, 0>, <0, 0, 0>, -1
  clipped_by { box { <-2, -0.2, -2>, <2, 2, 2> } }
  pigment { rgb <0.5, 0.6, 1> } translate <0, -2, -1.5> }
