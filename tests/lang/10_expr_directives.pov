// Directives inside expressions: POV-Ray reads directives wherever they stand in the token
// stream, so #if, #switch, #for, #declare and #debug may sit inside a value.
// At the top level of a #declare, POV-Ray 3.7 ends a float's value before a directive that
// follows it ("#declare F = (1 + #if (A) 2 #else 3 #end);" asks for the semicolon), so such
// values stand in parentheses here.
// One case a line: "label = result". Recorded from POV-Ray 3.7 with tests/lang/record.sh;
// compared by tests/lang_suite.rs. Lines stay under 80 columns; the output ends with "\n".

#macro ShowV(Label, V)
  #debug concat(Label, " = <", vstr(3, V, ", ", 0, 1), ">\n")
#end
#macro Show(Label, V)
  #debug concat(Label, " = ", str(V, 0, 3), "\n")
#end

#declare A = 1;
#declare B = 0;
#declare V = <1, #if (A) 2 #else 3 #end, 4>;
ShowV("<1, #if (A) 2 #else 3 #end, 4>", V)
#declare V = <1, #if (B) 2 #else 3 #end, 4>;
ShowV("<1, #if (B) 2 #else 3 #end, 4>", V)
#declare V = <#if (A) 5, 6 #else 7, 8 #end, 9>;
ShowV("<#if (A) 5, 6 #else 7, 8 #end, 9>", V)
#declare V = <1, 2 #if (B) , 3 #end>;
ShowV("<1, 2 #if (B) , 3 #end>", V)
#declare F = (1 + #if (A) 2 #else 3 #end);
Show("(1 + #if (A) 2 #else 3 #end)", F)
#declare F = (10 #if (B) + 1 #else - 1 #end);
Show("(10 #if (B) + 1 #else - 1 #end)", F)
#declare F = (#if (A) 2 #end * 3);
Show("(#if (A) 2 #end * 3)", F)
#declare F = max(1, #if (B) 5 #else 2 #end);
Show("max(1, #if (B) 5 #else 2 #end)", F)
#declare F = (#if (A) #if (B) 1 #else 2 #end #else 3 #end);
Show("nested #if in a value", F)
#declare F = (2 * #ifdef (A) 4 #else 5 #end);
Show("(2 * #ifdef (A) 4 #else 5 #end)", F)
#declare F = (2 * #ifndef (A) 4 #else 5 #end);
Show("(2 * #ifndef (A) 4 #else 5 #end)", F)
#declare S = concat("a", #ifdef (NoSuch) "x" #else "y" #end, "b");
#debug concat("concat with #ifdef = ", S, "\n")
#declare F = (#switch (2) #case (1) 10 #break #case (2) 20 #break #else 30 #end);
Show("#switch (2) in a value", F)
#declare F = (1 #switch (3) #case (3) + 3 #case (4) + 4 #break #end);
Show("(1 #switch (3) falling through)", F)
#declare F = (0 #for (I, 1, 4) + I #end);
Show("(0 #for (I, 1, 4) + I #end)", F)
#declare V = <0 #for (I, 1, 2) , I * 10 #end>;
ShowV("<0 #for (I, 1, 2) , I * 10 #end>", V)
#declare K = 0;
#declare F = (1 #while (K < 3) * 2 #declare K = K + 1; #end);
Show("(1 #while (K < 3) * 2 ... #end)", F)
#declare F = 5 + #declare Inner = 7; Inner;
Show("5 + #declare Inner = 7; Inner", F)
#declare F = 3 * #debug "(printed in the middle of a value)\n" 4;
Show("3 * #debug .. 4", F)
#declare F = 2 + #local L = 40; L;
Show("2 + #local L = 40; L", F)
// (Not in an array's initialiser: there POV-Ray 3.7 stops with "Attempted to redefine float
// identifier as object identifier".)
#debug concat("str(#if (A) 1.5 #else 2 #end, 0, 1) = ",
  str(#if (A) 1.5 #else 2 #end, 0, 1), "\n")
#debug concat(#if (B) "no" #else "yes" #end, " = a #debug's string from #if\n")
#declare U = union {
  sphere { 0, 1 }
  #if (A) sphere { 3 * x, 1 } #end
}
ShowV("max_extent of a union with an #if inside", max_extent(U))
#declare Sph = sphere { <0, #if (A) 5 #else 0 #end, 0>, #if (B) 1 #else 2 #end }
ShowV("max_extent of sphere { <0, #if ..>, #if .. }", max_extent(Sph))
#debug "-- end\n"
