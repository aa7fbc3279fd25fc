// Text in POV-Ray's four fonts (they come with POV-Ray, so tests/text.rs renders this scene
// only where they are installed): kerned pairs, an offset between characters, glyphs cut out
// of a box (solid geometry with the text's inside), a text turned edge-on to the light, the
// symbol font, shadows, a reflecting floor.
camera { location <2.5, 2.2, -7> look_at <2.5, 1.0, 0> angle 55 }
light_source { <-6, 10, -8> rgb 1 }
light_source { <8, 6, -4> rgb 0.4 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.6 scale 0.5 } finish { reflection 0.15 } }
text { ttf "timrom.ttf" "AVATAR, Te Wa" 0.3, 0
  pigment { rgb <0.9, 0.7, 0.2> } finish { phong 0.6 } translate <-1.0, 1.9, 0.8> }
text { ttf "cyrvetic.ttf" "Prism 3.7" 0.5, <0.05, 0, 0>
  pigment { rgb <0.2, 0.6, 0.9> } rotate y*-20 translate <-0.2, 0.6, -0.6> }
difference {
  box { <-0.1, -0.15, 0>, <2.2, 0.9, 0.2> }
  text { ttf "crystal.ttf" "o8%&" 0.4, 0 translate <0.1, 0, -0.1> }
  pigment { rgb <0.8, 0.3, 0.3> } rotate y*-15 translate <2.7, 0.17, -2> }
text { ttf "povlogo.ttf" "P" 0.2, 0 scale 1.3 pigment { rgb <0.3, 0.9, 0.4> }
  rotate y*30 translate <4.4, 0.25, 0.6> }
text { ttf "timrom.ttf" "edge" 0.05, 0 scale 0.8 pigment { rgb 1 } rotate y*88
  translate <0.3, 0.05, -2.2> }
