// Objects scattered with seed() and rand(), as POV-Ray's sample scenes scatter them: the image
// matches only if every rand() gives POV-Ray's number. Two streams (places and colours), a stream
// passed to a macro, and a copy of a stream drawn from in between.
// Tests: seed, rand, streams shared by #declare copies and macro parameters.
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -9> look_at <0, 0.5, 0> angle 50 }
light_source { <-4, 10, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
#declare Place = seed(1234);
#declare Hue = seed(-77);
#declare Also = Place;
#macro Stone(S, C)
  #local Size = 0.1 + 0.25 * rand(S);
  sphere {
    <-5 + 10 * rand(S), Size, -3 + 7 * rand(S)>, Size
    pigment { color rgb C }
    finish { phong 0.5 }
  }
#end
#for (I, 1, 60)
  Stone(Place, <rand(Hue), rand(Hue), rand(Hue)>)
  #if (mod(I, 7) = 0)
    box { <-0.15, 0, -0.15>, <0.15, 0.3 + rand(Also), 0.15>
      rotate y * 360 * rand(Hue)
      translate <-5 + 10 * rand(Also), 0, -3 + 7 * rand(Also)>
      pigment { color rgb <1, 0.8, 0.3> } }
  #end
#end
