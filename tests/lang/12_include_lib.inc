// Included by 12_include.pov: macros, #declare'd values, #local values that stay in this
// file, and a nested include.
#debug "lib: start of 12_include_lib.inc\n"
#declare LibCount = LibCount + 1;
#local LibPrivate = 42;
#declare LibPublic = LibPrivate + 1;
#local Shared = "lib's own";
#debug concat("lib: Shared inside the include = ", Shared, "\n")
#debug concat("lib: CallerValue seen from the include = ", str(CallerValue, 0, 0), "\n")

#macro LibDouble(X) (2 * X) #end
#macro LibGreet(Name) concat("hello, ", Name) #end
#macro LibSet(Var, V) #declare Var = V; #end

#ifndef (LibOnce)
  #declare LibOnce = 1;
  #include "12_include_nested.inc"
#end
#debug concat("lib: NestedValue after the nested include = ", str(NestedValue, 0, 0), "\n")
#debug "lib: end\n"
