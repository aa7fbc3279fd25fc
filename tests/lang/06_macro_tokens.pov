// Macros expand as tokens: a call's body is read in place of the call, so it can be part of
// an expression, an operator, a bracket or one side of a block. Parameters are values: an
// argument is evaluated once, before the body is read.
// One case a line: "label = result". Recorded from POV-Ray 3.7 with tests/lang/record.sh;
// compared by tests/lang_suite.rs. Lines stay under 80 columns; the output ends with "\n".

#macro Show(Label, V)
  #debug concat(Label, " = ", str(V, 0, 6), "\n")
#end
#macro ShowV(Label, V)
  #debug concat(Label, " = <", vstr(3, V, ", ", 0, 3), ">\n")
#end

#debug "-- a body that is part of an expression\n"
#macro Twice(A) A + A #end
#declare R = Twice(2);
Show("Twice(2)", R)
#declare R = 3 * Twice(2);
Show("3 * Twice(2)", R)
#declare R = Twice(2) * 3;
Show("Twice(2) * 3", R)
#declare R = -Twice(2);
Show("-Twice(2)", R)
#declare R = 10 - Twice(3);
Show("10 - Twice(3)", R)
#declare R = Twice(1) + Twice(1);
Show("Twice(1) + Twice(1)", R)
#declare R = Twice(1 + 1) * 2;
Show("Twice(1 + 1) * 2", R)
#declare R = (Twice(2)) * 3;
Show("(Twice(2)) * 3", R)
Show("Twice(4) as a macro argument", Twice(4))
#declare R = Twice(Twice(1));
Show("Twice(Twice(1))", R)
#declare R = 2 * Twice(Twice(1));
Show("2 * Twice(Twice(1))", R)

#debug "-- operators and brackets\n"
// A call where an operator is expected expands inside parentheses and function arguments;
// at the top level of a #declare, POV-Ray 3.7 stops the value before it
// ("#declare R = 5 AddOne();" is an error that asks for the semicolon).
#macro Plus() + #end
#macro AddOne() + 1 #end
#macro PlusTwo() 2 + #end
#macro Neg() - #end
#macro Open() ( #end
#macro Close() ) #end
#declare R = (5 Plus() 3);
Show("(5 Plus() 3)", R)
#declare R = (5 AddOne());
Show("(5 AddOne())", R)
#declare R = (5 AddOne() AddOne());
Show("(5 AddOne() AddOne())", R)
#declare R = max(5 AddOne(), 0);
Show("max(5 AddOne(), 0)", R)
#declare R = PlusTwo() 3;
Show("PlusTwo() 3", R)
#declare R = Neg() 3;
Show("Neg() 3", R)
#declare R = 10 * Neg() 3;
Show("10 * Neg() 3", R)
#declare R = 2 * Open() 3 + 4 );
Show("2 * Open() 3 + 4 )", R)
#declare R = 2 * Open() 3 + 4 Close();
Show("2 * Open() 3 + 4 Close()", R)
#macro Op(Add) #if (Add) + #else - #end #end
#declare R = (10 Op(1) 3);
Show("(10 Op(1) 3)", R)
#declare R = (10 Op(0) 3);
Show("(10 Op(0) 3)", R)

#debug "-- lists\n"
#macro XY() 1, 2 #end
#declare V = <XY(), 3>;
ShowV("<XY(), 3>", V)
#declare R = max(XY());
Show("max(XY())", R)
#declare R = atan2(XY());
Show("atan2(XY())", R)
#macro Lt() < #end
#macro Gt() > #end
#declare V = Lt() 4, 5, 6 Gt();
ShowV("Lt() 4, 5, 6 Gt()", V)
#macro Parts() "a", "b" #end
#debug concat("concat(Parts(), 'c') = ", concat(Parts(), "c"), "\n")

#debug "-- blocks opened and closed by different macros\n"
// (Not in an array's initialiser: POV-Ray 3.7 does not expand macros there.)
#macro Begin() union { #end
#macro Finish() } #end
#declare U = Begin() sphere { 0, 1 } sphere { 2 * x, 1 } Finish()
ShowV("min_extent(U)", min_extent(U))
ShowV("max_extent(U)", max_extent(U))
#declare U2 = Begin() sphere { 0, 1 } }
ShowV("max_extent(Begin() sphere { 0, 1 } })", max_extent(U2))
#declare U3 = union { sphere { 0, 1 } sphere { -y, 2 } Finish()
ShowV("min_extent(union { .. Finish())", min_extent(U3))
#macro BeginBox() box { -1, 1 #end
#macro EndBox() scale 2 } #end
#declare B = BeginBox() scale 2 }
ShowV("max_extent(BeginBox() scale 2 })", max_extent(B))
#declare B = box { -1, 1 EndBox()
ShowV("max_extent(box { -1, 1 EndBox())", max_extent(B))
#declare B = BeginBox() EndBox()
ShowV("max_extent(BeginBox() EndBox())", max_extent(B))

#debug "-- recursion as expansion\n"
// In parentheses: at the top level of a #declare, POV-Ray 3.7 does not read on through the
// #else and #end that follow the value in the body ("#declare R = Fact(1);" is an error).
#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end
#declare R = (Fact(5));
Show("(Fact(5))", R)
#declare R = (Fact(4) + 1);
Show("(Fact(4) + 1)", R)
#macro SumTo(N) #if (N <= 0) 0 #else N + SumTo(N - 1) #end #end
#declare R = (SumTo(4));
Show("(SumTo(4))", R)
#declare R = (2 * SumTo(3));
Show("(2 * SumTo(3))", R)
#macro Chain(N) #if (N > 0) 1 + Chain(N - 1) #else 0 #end #end
#declare R = (10 * Chain(3));
Show("(10 * Chain(3))", R)

#debug "-- loops\n"
#declare C = 0;
#for (I, 0, Twice(1))
  #declare C = C + 1;
#end
Show("iterations of #for (I, 0, Twice(1))", C)
#debug "-- end\n"
