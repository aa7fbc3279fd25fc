// Arrays: 1-D and multi-dimensional, dimensions and dimension_size, arrays of vectors and
// strings, initialised and filled in loops, assigned element by element.
// One case a line: "label = result". Recorded from POV-Ray 3.7 with tests/lang/record.sh;
// compared by tests/lang_suite.rs. Lines stay under 80 columns; the output ends with "\n".

#debug "-- filled in a loop\n"
#declare Sq = array[5];
#for (I, 0, 4)
  #declare Sq[I] = I * I;
#end
#for (I, 0, 4)
  #debug concat("Sq[", str(I, 0, 0), "] = ", str(Sq[I], 0, 0), "\n")
#end
#debug concat("dimensions(Sq) = ", str(dimensions(Sq), 0, 0), "\n")
#debug concat("dimension_size(Sq, 1) = ", str(dimension_size(Sq, 1), 0, 0), "\n")
#debug concat("Sq[1] + Sq[2] * 2 = ", str(Sq[1] + Sq[2] * 2, 0, 0), "\n")
#debug concat("Sq[mod(7, 5)] = ", str(Sq[mod(7, 5)], 0, 0), "\n")
#debug concat("Sq[3.9] = ", str(Sq[3.9], 0, 0), "\n")
#debug concat("Sq[0.2] = ", str(Sq[0.2], 0, 0), "\n")
#declare Sq[2] = Sq[2] + 100;
#debug concat("Sq[2] after += 100 = ", str(Sq[2], 0, 0), "\n")
#declare Sum = 0;
#declare I = 0;
#while (I < dimension_size(Sq, 1))
  #declare Sum = Sum + Sq[I];
  #declare I = I + 1;
#end
#debug concat("sum of Sq = ", str(Sum, 0, 0), "\n")

#debug "-- initialised\n"
#declare Init = array[4] {10, 20, 30, 40}
#debug concat("Init[0] = ", str(Init[0], 0, 0), "\n")
#debug concat("Init[3] = ", str(Init[3], 0, 0), "\n")
#declare Expr = array[3] {1 + 1, sqrt(16), -Init[1]}
#debug concat("Expr = ", str(Expr[0], 0, 0), " ", str(Expr[1], 0, 0), " ",
  str(Expr[2], 0, 0), "\n")
#declare One = array[1] {7}
#debug concat("One[0] = ", str(One[0], 0, 0), "\n")
#debug concat("dimension_size(One, 1) = ", str(dimension_size(One, 1), 0, 0), "\n")

#debug "-- defined elements\n"
#declare Sparse = array[4];
#declare Sparse[2] = 1;
#for (I, 0, 3)
  #ifdef (Sparse[I])
    #debug concat("Sparse[", str(I, 0, 0), "] set\n")
  #else
    #debug concat("Sparse[", str(I, 0, 0), "] not set\n")
  #end
#end
#ifndef (Sparse[0]) #debug "ifndef (Sparse[0]) = taken\n" #end
#debug concat("defined(Sparse) = ", str(defined(Sparse), 0, 0), "\n")

#debug "-- two dimensions\n"
#declare M = array[2][3] {{1, 2, 3}, {4, 5, 6}}
#debug concat("dimensions(M) = ", str(dimensions(M), 0, 0), "\n")
#debug concat("dimension_size(M, 1) = ", str(dimension_size(M, 1), 0, 0), "\n")
#debug concat("dimension_size(M, 2) = ", str(dimension_size(M, 2), 0, 0), "\n")
#for (R, 0, 1)
  #for (C, 0, 2)
    #debug concat("M[", str(R, 0, 0), "][", str(C, 0, 0), "] = ", str(M[R][C], 0, 0), "\n")
  #end
#end
#debug concat("M[1.7][0.2] = ", str(M[1.7][0.2], 0, 0), "\n")
#declare M[0][1] = -2;
#debug concat("M[0][1] after assignment = ", str(M[0][1], 0, 0), "\n")
#declare T = array[3][3];
#for (R, 0, 2)
  #for (C, 0, 2)
    #declare T[R][C] = R * 10 + C;
  #end
#end
#debug concat("T[2][1] = ", str(T[2][1], 0, 0), "\n")
#debug concat("T[1][2] = ", str(T[1][2], 0, 0), "\n")
#debug concat("T[T[0][2]][1] = ", str(T[T[0][2]][1], 0, 0), "\n")

#debug "-- three dimensions\n"
#declare Cube = array[2][3][4];
#for (A, 0, 1) #for (B, 0, 2) #for (C, 0, 3)
  #declare Cube[A][B][C] = A * 100 + B * 10 + C;
#end #end #end
#debug concat("dimensions(Cube) = ", str(dimensions(Cube), 0, 0), "\n")
#debug concat("sizes(Cube) = ", str(dimension_size(Cube, 1), 0, 0), " ",
  str(dimension_size(Cube, 2), 0, 0), " ", str(dimension_size(Cube, 3), 0, 0), "\n")
#debug concat("Cube[1][2][3] = ", str(Cube[1][2][3], 0, 0), "\n")
#debug concat("Cube[0][1][2] = ", str(Cube[0][1][2], 0, 0), "\n")
#declare Init3 = array[2][2][2] {{{1, 2}, {3, 4}}, {{5, 6}, {7, 8}}}
#debug concat("Init3[1][0][1] = ", str(Init3[1][0][1], 0, 0), "\n")

#debug "-- vectors\n"
#declare Vs = array[3] {<1, 2, 3>, x, -z * 2}
#for (I, 0, 2)
  #debug concat("Vs[", str(I, 0, 0), "] = <", vstr(3, Vs[I], ", ", 0, 1), ">\n")
#end
#debug concat("Vs[0].y = ", str(Vs[0].y, 0, 1), "\n")
#debug concat("Vs[0] + Vs[1] = <", vstr(3, Vs[0] + Vs[1], ", ", 0, 1), ">\n")
#debug concat("vlength(Vs[2]) = ", str(vlength(Vs[2]), 0, 1), "\n")
#declare Vs[1] = Vs[1] * 5 + y;
#debug concat("Vs[1] after assignment = <", vstr(3, Vs[1], ", ", 0, 1), ">\n")
#declare Grid = array[2][2];
#for (I, 0, 1) #for (J, 0, 1)
  #declare Grid[I][J] = <I, J, I + J>;
#end #end
#debug concat("Grid[1][1] = <", vstr(3, Grid[1][1], ", ", 0, 1), ">\n")
#debug concat("Grid[1][0].z = ", str(Grid[1][0].z, 0, 1), "\n")

#debug "-- strings\n"
#declare Names = array[3] {"alpha", "beta", "gamma"}
#for (I, 0, 2)
  #debug concat("Names[", str(I, 0, 0), "] = ", Names[I], "\n")
#end
#debug concat("strlen(Names[1]) = ", str(strlen(Names[1]), 0, 0), "\n")
#debug concat("strupr(Names[2]) = ", strupr(Names[2]), "\n")
#declare Joined = "";
#for (I, 0, 2)
  #declare Joined = concat(Joined, Names[I], "/");
#end
#debug concat("Joined = ", Joined, "\n")
#declare Built = array[4];
#for (I, 0, 3)
  #declare Built[I] = concat("item", str(I + 1, 0, 0));
#end
#debug concat("Built[3] = ", Built[3], "\n")
#declare Names[0] = "ALPHA";
#debug concat("Names[0] after assignment = ", Names[0], "\n")

#debug "-- copies\n"
#declare Orig = array[2] {1, 2}
#declare Copy = Orig;
#declare Copy[0] = 99;
#debug concat("Orig[0] after changing Copy = ", str(Orig[0], 0, 0), "\n")
#debug concat("Copy[0] = ", str(Copy[0], 0, 0), "\n")
#macro SetFirst(Arr, V)
  #declare Arr[0] = V;
#end
SetFirst(Orig, 42)
#debug concat("Orig[0] after SetFirst(Orig, 42) = ", str(Orig[0], 0, 0), "\n")
#macro ArraySum(Arr)
  #local S = 0;
  #for (K, 0, dimension_size(Arr, 1) - 1)
    #local S = S + Arr[K];
  #end
  S
#end
#debug concat("ArraySum(Init) = ", str(ArraySum(Init), 0, 0), "\n")
#declare Fresh = array[3];
#debug concat("dimension_size(Fresh, 1) = ", str(dimension_size(Fresh, 1), 0, 0), "\n")
#debug "-- end\n"
