// What POV-Ray 3.7 reads that a stricter grammar would refuse, and string comparisons:
// relational operators on strings (as C's strcmp orders them) in parenthesised expressions,
// a comma before a vector's ">", "#" before a word that is no directive, POV-Ray 2's
// directives without "#", and colour keyword groups without "color".
// One case a line: "label = result". Recorded from POV-Ray 3.7 with tests/lang/record.sh;
// compared by tests/lang_suite.rs. Lines stay under 80 columns; the output ends with "\n".

#macro Show(Label, V)
  #debug concat(Label, " = ", str(V, 0, 3), "\n")
#end
#macro ShowV(Label, V)
  #debug concat(Label, " = <", vstr(5, V, ", ", 0, 3), ">\n")
#end

#debug "-- string comparisons\n"
Show("('abc' = 'abc')", ("abc" = "abc"))
Show("('abc' = 'abd')", ("abc" = "abd"))
Show("('abc' != 'abd')", ("abc" != "abd"))
Show("('a' < 'b')", ("a" < "b"))
Show("('b' < 'a')", ("b" < "a"))
Show("('B' > 'a')", ("B" > "a"))
Show("('ab' >= 'a')", ("ab" >= "a"))
Show("('a' <= 'a')", ("a" <= "a"))
Show("('' = '')", ("" = ""))
#declare S = "x";
#if (S != "") #debug "S != '' = taken\n" #end
Show("(('a' = 'a') & 1)", (("a" = "a") & 1))

#debug "-- vectors with a comma before >\n"
ShowV("<1, 2, 3,>", <1, 2, 3,>)
ShowV("<1, 2,>", <1, 2,>)

#debug "-- # before a word that is no directive\n"
#declare Obj = sphere { 0, 1 }
object { #Obj }
#debug "object { #Obj } = read as object { Obj }\n"
#debug "a lone # before a line break = read on\n"
#
declare D2 = 7;
Show("declare without #", D2)

#debug "-- colours\n"
#declare C1 = color red 0.25 green 0.5 blue 0.75;
ShowV("color red 0.25 green 0.5 blue 0.75", C1)
#declare W = rgb 1;
#declare C2 = color W filter 0.25;
ShowV("color W filter 0.25", C2)
#declare C3 = color W transmit 0.5 red 0;
ShowV("color W transmit 0.5 red 0", C3)

#debug "-- macro calls\n"
#macro Two(A, B) (A * 10 + B) #end
Show("Two(1 2), no comma", Two(1 2))
#macro Apply(F, X) F(X) #end
Show("Apply(function (x) { x * x }, 3)", Apply(function (x) { x * x }, 3))
#macro Make() sphere { 0, 1 } #end
#macro Ext(O, V) #local M = max_extent(O); (M.x + V) #end
Show("Ext(Make() 1), an object from a macro", Ext(Make() 1))

#debug "-- a still image's animation values\n"
Show("frame_number", frame_number)
Show("initial_frame", initial_frame)
Show("final_frame", final_frame)
Show("initial_clock", initial_clock)
Show("final_clock", final_clock)
Show("clock_delta", clock_delta)
Show("clock_on", clock_on)
#debug "-- end\n"
