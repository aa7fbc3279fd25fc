// Loops: #while and #for, with negative and fractional steps; the #for variable is printed
// to 17 decimals to show how it is stepped (by adding the step, not by multiplying).
// One case a line: "label = result". Recorded from POV-Ray 3.7 with tests/lang/record.sh;
// compared by tests/lang_suite.rs. Lines stay under 80 columns; the output ends with "\n".

#macro Loop(Label, From, To, Step)
  #local Seen = "";
  #local Count = 0;
  #for (I, From, To, Step)
    #local Seen = concat(Seen, " ", str(I, 0, 2));
    #local Count = Count + 1;
  #end
  #debug concat(Label, " =", Seen, " (", str(Count, 0, 0), ")\n")
#end

#debug "-- #while\n"
#declare I = 0;
#declare S = "";
#while (I < 5)
  #declare S = concat(S, str(I, 0, 0));
  #declare I = I + 1;
#end
#debug concat("while (I < 5) = ", S, "\n")
#debug concat("I after = ", str(I, 0, 0), "\n")
#declare I = 10;
#while (I < 5)
  #debug "never = reached\n"
#end
#debug "while false at once = no iterations\n"
#declare I = 1;
#while (I < 1000)
  #declare I = I * 3;
#end
#debug concat("while (I < 1000) I *= 3 = ", str(I, 0, 0), "\n")
#declare A = 0;
#declare T = "";
#while (A < 3)
  #declare B = 0;
  #while (B < 2)
    #declare T = concat(T, str(A, 0, 0), str(B, 0, 0), " ");
    #declare B = B + 1;
  #end
  #declare A = A + 1;
#end
#debug concat("nested while = ", T, "\n")
#declare I = 0;
#while (1)
  #declare I = I + 1;
  #if (I >= 4) #break #end
#end
#debug concat("while (1) with #break = ", str(I, 0, 0), "\n")
#declare X = 1;
#while (X)
  #declare X = X - 0.25;
#end
#debug concat("while (X) X -= 0.25 = ", str(X, 0, 2), "\n")

#debug "-- #for\n"
Loop("for (I, 1, 5)", 1, 5, 1)
Loop("for (I, 5, 1, -1)", 5, 1, -1)
Loop("for (I, 0, 1, 0.25)", 0, 1, 0.25)
Loop("for (I, 0, -1, -0.5)", 0, -1, -0.5)
Loop("for (I, 1, 0)", 1, 0, 1)
Loop("for (I, 0, 1, -1)", 0, 1, -1)
Loop("for (I, 0.5, 3)", 0.5, 3, 1)
Loop("for (I, 0, 2.9)", 0, 2.9, 1)
Loop("for (I, 0, 3, 1.5)", 0, 3, 1.5)
Loop("for (I, 3, 3)", 3, 3, 1)
Loop("for (I, 1, 10, 4)", 1, 10, 4)
Loop("for (I, -2, 2, 2)", -2, 2, 2)
Loop("for (I, 2, -2, -3)", 2, -2, -3)
Loop("for (I, 0, 1, 0.3)", 0, 1, 0.3)
Loop("for (I, 1, 1.5, 1e-1)", 1, 1.5, 1e-1)
#for (J, 0, 1, 0.1)
  #debug concat("for (J, 0, 1, 0.1) J = ", str(J, 0, 17), "\n")
#end
#debug concat("J after the loop = ", str(J, 0, 17), "\n")
#for (J, 1, 0, -0.1)
  #debug concat("for (J, 1, 0, -0.1) J = ", str(J, 0, 17), "\n")
#end
#for (J, 0, 0.3, 0.1)
  #debug concat("for (J, 0, 0.3, 0.1) J = ", str(J, 0, 17), "\n")
#end
#for (J, 0, 1, 1/3)
  #debug concat("for (J, 0, 1, 1/3) J = ", str(J, 0, 17), "\n")
#end
#declare S = "";
#for (J, 1, 3)
  #declare S = concat(S, " ", str(J, 0, 1));
  #declare J = J + 0.5;
#end
#debug concat("for (J, 1, 3) with J += 0.5 inside =", S, "\n")
#declare S = "";
#for (J, 1, 5)
  #if (J = 3) #break #end
  #declare S = concat(S, " ", str(J, 0, 0));
#end
#debug concat("for (J, 1, 5) with #break at 3 =", S, "\n")
#declare S = "";
#for (P, 1, 3)
  #for (Q, P, 3)
    #declare S = concat(S, " ", str(P, 0, 0), str(Q, 0, 0));
  #end
#end
#debug concat("nested for =", S, "\n")
#declare Limit = 3;
#declare S = "";
#for (J, 0, Limit)
  #declare Limit = 1;
  #declare S = concat(S, " ", str(J, 0, 0));
#end
#debug concat("for (J, 0, Limit) changing Limit inside =", S, "\n")
#declare Total = 0;
#for (J, 1, 100)
  #declare Total = Total + J;
#end
#debug concat("sum 1..100 = ", str(Total, 0, 0), "\n")
#declare Fl = 0;
#for (J, 1, 4)
  #for (K, 1, J)
    #declare Fl = Fl + 1;
  #end
#end
#debug concat("triangle count 1..4 = ", str(Fl, 0, 0), "\n")
#debug "-- end\n"
