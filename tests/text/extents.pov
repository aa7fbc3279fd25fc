// Text layout and the text solid, measured through min_extent, max_extent and inside(): one
// case a line ("label = value"), recorded from POV-Ray 3.7 by `tests/text/record.sh` and
// compared by tests/text.rs. Needs POV-Ray's fonts (povray-includes). Lines stay under 80
// columns; the output ends with "\n".

#macro Box(Label, T)
  #local A = min_extent(T);
  #local B = max_extent(T);
  #debug concat(Label, " = ", vstr(3, A, ",", 0, 4), " / ", vstr(3, B, ",", 0, 4), "\n")
#end

#macro Line(Label, Font, S, Depth, Offset)
  Box(Label, text { ttf Font S Depth, Offset })
#end

#debug "-- one glyph: its ink starts at x = 0\n"
Line("tim o 1", "timrom.ttf", "o", 1, 0)
Line("cry o 1", "crystal.ttf", "o", 1, 0)
Line("cyr o 1", "cyrvetic.ttf", "o", 1, 0)
Line("tim H 0.5", "timrom.ttf", "H", 0.5, 0)
Line("tim g 0.5", "timrom.ttf", "g", 0.5, 0)

#debug "-- advances, kerning (timrom and cyrvetic have kern tables)\n"
Line("tim Hello 1", "timrom.ttf", "Hello", 1, 0)
Line("tim AV 1", "timrom.ttf", "AV", 1, 0)
Line("tim VA 1", "timrom.ttf", "VA", 1, 0)
Line("tim Te 1", "timrom.ttf", "Te", 1, 0)
Line("tim Testing 123 0.1", "timrom.ttf", "Testing 123", 0.1, 0)
Line("cyr AV 1", "cyrvetic.ttf", "AV", 1, 0)
Line("cyr Prism 0.2", "cyrvetic.ttf", "Prism", 0.2, 0)
Line("cry AV 0.5 <0.1,0,0>", "crystal.ttf", "AV", 0.5, <0.1, 0, 0>)
Line("cry 0123456789 0.25", "crystal.ttf", "0123456789", 0.25, 0)

#debug "-- the offset after every character; its z plays no part\n"
Line("tim HH 1 <0.1,0.2,0.3>", "timrom.ttf", "HH", 1, <0.1, 0.2, 0.3>)
Line("tim HHH 1 <-0.2,-0.1,0>", "timrom.ttf", "HHH", 1, <-0.2, -0.1, 0>)
Line("tim H 1 <0.5,0.5,0>", "timrom.ttf", "H", 1, <0.5, 0.5, 0>)

#debug "-- spaces, missing characters, the symbol font\n"
Line("tim (o, space) 1", "timrom.ttf", "o ", 1, 0)
Line("tim (space, o) 1", "timrom.ttf", " o", 1, 0)
Line("tim (a, 2 spaces, b) 1", "timrom.ttf", "a  b", 1, 0)
Line("tim o^Ao 1", "timrom.ttf", concat("o", chr(1), "o"), 1, 0)
Line("tim (space) 1", "timrom.ttf", " ", 1, 0)
Line("pov P 1", "povlogo.ttf", "P", 1, 0)
Line("pov A 1", "povlogo.ttf", "A", 1, 0)
Box("cyr without .ttf", text { ttf "cyrvetic" "ok" 1, 0 })

#debug "-- depth\n"
Line("tim I 2.5", "timrom.ttf", "I", 2.5, 0)
Line("tim I 0.01", "timrom.ttf", "I", 0.01, 0)

#debug "-- inside: in the outline (even-odd) and between the caps\n"
#declare O = text { ttf "timrom.ttf" "o" 1, 0 }
#declare C = (min_extent(O) + max_extent(O)) / 2;
#macro In(Label, P)
  #debug concat(Label, " = ", str(inside(O, P), 0, 0), "\n")
#end
In("o: the counter", <C.x, C.y, 0.5>)
In("o: the left stroke", <0.05, C.y, 0.5>)
In("o: left stroke, before the front cap", <0.05, C.y, -0.01>)
In("o: left stroke, behind the back cap", <0.05, C.y, 1.01>)
In("o: right of the ink", <0.5, C.y, 0.5>)
#declare H = text { ttf "timrom.ttf" "H" 1, 0 }
In("H: the crossbar", <0.35, 0.35, 0.5>)
In("H: above the crossbar", <0.35, 0.55, 0.5>)
