// Macros: recursion, parameters passed by reference, #local against #declare, dynamic scope.
// (Macros whose expansion is read as tokens inside an expression are in 06_macro_tokens.)
// POV-Ray 3.7 has no `optional` parameters: `#macro M(A, optional B)` declares three
// parameters named A, optional and B, so this suite has no case for them.
// One case a line: "label = result". Recorded from POV-Ray 3.7 with tests/lang/record.sh;
// compared by tests/lang_suite.rs. Lines stay under 80 columns; the output ends with "\n".

#macro Show(Label, V)
  #debug concat(Label, " = ", str(V, 0, 6), "\n")
#end

#debug "-- recursion\n"
#macro Fact(N)
  #if (N <= 1)
    #local R = 1;
  #else
    #local R = N * Fact(N - 1);
  #end
  R
#end
Show("Fact(0)", Fact(0))
Show("Fact(1)", Fact(1))
Show("Fact(5)", Fact(5))
Show("Fact(10)", Fact(10))
Show("Fact(20)", Fact(20))

#macro Fib(N)
  #if (N < 2)
    #local R = N;
  #else
    #local R = Fib(N - 1) + Fib(N - 2);
  #end
  R
#end
#for (I, 0, 12)
  Show(concat("Fib(", str(I, 0, 0), ")"), Fib(I))
#end

// Recursion into a variable passed by reference.
#macro FactInto(N, Out)
  #if (N <= 1)
    #declare Out = 1;
  #else
    FactInto(N - 1, Out)
    #declare Out = Out * N;
  #end
#end
#declare Result = 0;
FactInto(6, Result)
Show("FactInto(6, Result)", Result)

// Mutual recursion.
#macro IsEven(N)
  #if (N = 0) #local R = 1; #else #local R = IsOdd(N - 1); #end
  R
#end
#macro IsOdd(N)
  #if (N = 0) #local R = 0; #else #local R = IsEven(N - 1); #end
  R
#end
#declare E7 = IsEven(7);
#declare E8 = IsEven(8);
Show("IsEven(7)", E7)
Show("IsEven(8)", E8)

// Recursion that prints on the way down and on the way up.
#macro Countdown(N)
  #debug concat("down ", str(N, 0, 0), "\n")
  #if (N > 0) Countdown(N - 1) #end
  #debug concat("up ", str(N, 0, 0), "\n")
#end
Countdown(3)

#debug "-- parameters by reference\n"
#macro SetTo(P, V)
  #declare P = V;
#end
// Each case starts from Q = 1.
#declare Q = 1;
SetTo(Q, 5)
Show("Q after SetTo(Q, 5)", Q)
#declare Q = 1;
SetTo(Q + 0, 6)
Show("Q after SetTo(Q + 0, 6)", Q)
#declare Q = 1;
SetTo((Q), 7)
Show("Q after SetTo((Q), 7)", Q)
#declare Q = 1;
SetTo(-Q, 8)
Show("Q after SetTo(-Q, 8)", Q)
#declare Q = 1;
SetTo(Q * 1, 9)
Show("Q after SetTo(Q * 1, 9)", Q)

#macro LocalTo(P, V)
  #local P = V;
#end
#declare L = 1;
LocalTo(L, 9)
Show("L after LocalTo(L, 9)", L)

#macro Inc(N)
  #declare N = N + 1;
#end
#declare Counter = 10;
Inc(Counter)
Inc(Counter)
Show("Counter after Inc twice", Counter)

#macro Swap(A, B)
  #local Tmp = A;
  #declare A = B;
  #declare B = Tmp;
#end
#declare SA = 1;
#declare SB = 2;
Swap(SA, SB)
Show("SA after Swap", SA)
Show("SB after Swap", SB)

#declare Vec = <1, 2, 3>;
#macro Scale2(V)
  #declare V = V * 2;
#end
Scale2(Vec)
#debug concat("Vec after Scale2 = <", vstr(3, Vec, ", ", 0, 1), ">\n")

#declare Str = "ab";
#macro Append(S, T)
  #declare S = concat(S, T);
#end
Append(Str, "cd")
Append(Str, "ef")
#debug concat("Str after Append twice = ", Str, "\n")

// A parameter passed on by reference through two macros.
#macro Outer(P) Inner(P) #end
#macro Inner(P) #declare P = P * 10; #end
#declare Deep = 3;
Outer(Deep)
Show("Deep after Outer(Deep)", Deep)

// The parameter's value before the assignment, seen by the caller after.
#macro Peek(P)
  #declare Before = P;
  #declare P = P + 100;
#end
#declare Pk = 1;
Peek(Pk)
Show("Before", Before)
Show("Pk after Peek", Pk)

#debug "-- #local and #declare in macros\n"
#macro Define()
  #local OnlyLocal = 1;
  #declare MadeGlobal = 2;
#end
Define()
Show("defined(OnlyLocal)", defined(OnlyLocal))
Show("defined(MadeGlobal)", defined(MadeGlobal))
Show("MadeGlobal", MadeGlobal)

#declare Shadowed = 1;
#macro Shadow()
  #local Shadowed = 99;
  Show("Shadowed inside", Shadowed)
#end
Shadow()
Show("Shadowed after", Shadowed)

#declare G = 1;
#macro DeclareOverLocal()
  #local G = 5;
  #declare G = 6;
  Show("G inside, after #local 5 and #declare 6", G)
#end
DeclareOverLocal()
Show("G after", G)

#macro ChangeGlobal()
  #declare G = G + 10;
#end
ChangeGlobal()
Show("G after ChangeGlobal", G)

#macro LocalCounter()
  #local K = 0;
  #while (K < 3)
    #local K = K + 1;
  #end
  K
#end
Show("LocalCounter()", LocalCounter())
Show("defined(K)", defined(K))

#debug "-- dynamic scope\n"
#macro ShowLoc(Who)
  Show(concat("Loc seen from ShowLoc, called by ", Who), Loc)
#end
#macro Caller(Who)
  #local Loc = 42;
  ShowLoc(Who)
#end
#macro OtherCaller()
  #local Loc = 7;
  ShowLoc("OtherCaller")
#end
Caller("Caller")
OtherCaller()
#declare Loc = 1;
ShowLoc("the scene")
Caller("Caller, with a global Loc")
Show("Loc after the callers", Loc)

#macro SetLoc()
  #declare Loc = 1000;
#end
#macro HasLoc()
  #local Loc = 5;
  SetLoc()
  Show("Loc in HasLoc after SetLoc", Loc)
#end
HasLoc()
Show("global Loc after HasLoc", Loc)

#macro UsesParam()
  Show("P seen from UsesParam", P)
#end
#macro Takes(P)
  UsesParam()
#end
Takes(77)

#debug "-- values\n"
#macro Mid(A, B) ((A + B) / 2) #end
Show("Mid(2, 8)", Mid(2, 8))
Show("Mid(1, 2) * 4", Mid(1, 2) * 4)
#macro Pair(A, B) <A, B, A + B> #end
#debug concat("Pair(1, 2) = <", vstr(3, Pair(1, 2), ", ", 0, 1), ">\n")
#macro Greet(Name) concat("hello ", Name) #end
#debug concat("Greet('you') = ", Greet("you"), "\n")
#macro NoArgs() 12 #end
Show("NoArgs()", NoArgs())
Show("NoArgs() + NoArgs()", NoArgs() + NoArgs())
#macro Sq(X) (X * X) #end
Show("Sq(1 + 2)", Sq(1 + 2))
Show("Sq(Sq(2))", Sq(Sq(2)))
#macro Redefined() 1 #end
Show("Redefined() before", Redefined())
#macro Redefined() 2 #end
Show("Redefined() after", Redefined())
#macro ArgOrder(A, B, C) (A * 100 + B * 10 + C) #end
Show("ArgOrder(1, 2, 3)", ArgOrder(1, 2, 3))
#macro Vlen(V) vlength(V) #end
Show("Vlen(<3, 4, 0>)", Vlen(<3, 4, 0>))
#macro ElementArg(P) #declare P = 5; #end
#declare Arr = array[2] {1, 2}
ElementArg(Arr[1])
Show("Arr[1] after ElementArg(Arr[1])", Arr[1])
#debug "-- end\n"
