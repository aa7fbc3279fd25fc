// Conditionals: #if/#elseif/#else, #ifdef/#ifndef, #switch/#case/#range/#break (with
// fall-through between cases), #undef and #version. (Branches holding text that does not
// parse, and a #switch's #else before a #case, are in 08_branch_structure.)
// One case a line: "label = result". Recorded from POV-Ray 3.7 with tests/lang/record.sh;
// compared by tests/lang_suite.rs. Lines stay under 80 columns; the output ends with "\n".

#macro Pick(V)
  #if (V < 0)
    "negative"
  #elseif (V = 0)
    "zero"
  #elseif (V < 10)
    "small"
  #else
    "large"
  #end
#end

#debug "-- #if, #elseif, #else\n"
#if (1) #debug "#if (1) = taken\n" #end
#if (0) #debug "#if (0) = taken\n" #else #debug "#if (0) = else taken\n" #end
#if (-1) #debug "#if (-1) = taken\n" #end
#if (0.5) #debug "#if (0.5) = taken\n" #end
#if (1e-20) #debug "#if (1e-20) = taken\n" #else #debug "#if (1e-20) = else taken\n" #end
#if (2 > 1 & 3 > 2) #debug "#if (2 > 1 & 3 > 2) = taken\n" #end
#if (!0) #debug "#if (!0) = taken\n" #end
#debug concat("Pick(-5) = ", Pick(-5), "\n")
#debug concat("Pick(0) = ", Pick(0), "\n")
#debug concat("Pick(3) = ", Pick(3), "\n")
#debug concat("Pick(30) = ", Pick(30), "\n")
#declare N = 2;
#if (N = 1)
  #debug "chain = one\n"
#elseif (N = 2)
  #debug "chain = two\n"
#elseif (N = 2)
  #debug "chain = two again (not reached)\n"
#else
  #debug "chain = other\n"
#end
#if (N = 1)
  #debug "no else = one\n"
#elseif (N = 3)
  #debug "no else = three\n"
#end
#debug "no else = (nothing taken)\n"
#if (1)
  #if (0)
    #debug "nested = inner taken\n"
  #else
    #if (1) #debug "nested = inner else, innermost if\n" #end
  #end
#else
  #debug "nested = outer else\n"
#end

#debug "-- #ifdef, #ifndef, #undef\n"
#declare Def = 1;
#ifdef (Def) #debug "ifdef (Def) = taken\n" #end
#ifdef (Undef) #debug "ifdef (Undef) = taken\n" #else #debug "ifdef (Undef) = else\n" #end
#ifndef (Undef) #debug "ifndef (Undef) = taken\n" #end
#ifndef (Def) #debug "ifndef (Def) = taken\n" #else #debug "ifndef (Def) = else\n" #end
#undef Def
#ifdef (Def) #debug "ifdef after undef = taken\n" #else #debug "ifdef after undef = else\n" #end
#declare Def = "again";
#ifdef (Def) #debug concat("ifdef redeclared = ", Def, "\n") #end
#macro AMacro() 1 #end
#ifdef (AMacro) #debug "ifdef (AMacro) = taken\n" #end
#declare AVector = <1, 2, 3>;
#ifdef (AVector) #debug "ifdef (AVector) = taken\n" #end
#macro LocalIfdef()
  #local Here = 1;
  #ifdef (Here) #debug "ifdef of a #local in a macro = taken\n" #end
#end
LocalIfdef()
#ifdef (Here) #debug "ifdef of it after = taken\n" #else #debug "ifdef of it after = else\n" #end

#debug "-- #switch\n"
#macro Sw(Label, V)
  #debug concat("switch (", Label, ") =")
  #switch (V)
    #case (1)
      #debug " case1"
    #case (2)
      #debug " case2"
    #break
    #case (3)
      #debug " case3"
    #range (3, 5)
      #debug " range3-5"
    #break
    #range (5, 7)
      #debug " range5-7"
    #case (6)
      #debug " case6"
    #break
    #case (2)
      #debug " case2-again"
    #break
    #else
      #debug " else"
  #end
  #debug "\n"
#end
Sw("1", 1)
Sw("2", 2)
Sw("3", 3)
Sw("4", 4)
Sw("5", 5)
Sw("6", 6)
Sw("7", 7)
Sw("8", 8)
Sw("2.5", 2.5)
Sw("1 + 1e-11", 1 + 1e-11)
Sw("-1", -1)

#macro SwNoBreak(V)
  #debug concat("no break (", str(V, 0, 0), ") =")
  #switch (V)
    #case (1) #debug " a"
    #case (2) #debug " b"
    #case (3) #debug " c"
  #end
  #debug "\n"
#end
SwNoBreak(1)
SwNoBreak(2)
SwNoBreak(3)
SwNoBreak(4)

#macro SwNested(A, B)
  #debug concat("nested (", str(A, 0, 0), ", ", str(B, 0, 0), ") =")
  #switch (A)
    #case (1)
      #switch (B)
        #case (1) #debug " 1-1" #break
        #else #debug " 1-other"
      #end
      #debug " after-inner"
    #break
    #case (2)
      #if (B = 1) #debug " 2-1" #break #end
      #debug " 2-other"
    #break
  #end
  #debug "\n"
#end
SwNested(1, 1)
SwNested(1, 2)
SwNested(2, 1)
SwNested(2, 2)
#switch (5) #case (1) #debug "unmatched switch = case 1\n" #end
#debug "unmatched switch, no else = nothing\n"
#switch (3)
  #range (1, 2) #debug "range ends = 1-2\n" #break
  #range (3, 3) #debug "range ends = 3-3\n" #break
#end

#debug "-- #version\n"
#debug concat("version at start = ", str(version, 0, 2), "\n")
#declare Saved = version;
#version 3.5;
#debug concat("version after #version 3.5 = ", str(version, 0, 2), "\n")
#version 3.1;
#debug concat("version after #version 3.1 = ", str(version, 0, 2), "\n")
#version Saved;
#debug concat("version after #version Saved = ", str(version, 0, 2), "\n")
#version 3.7;
#debug concat("version after #version 3.7 = ", str(version, 0, 2), "\n")
#if (version >= 3.7) #debug "#if (version >= 3.7) = taken\n" #end
#debug "-- end\n"
