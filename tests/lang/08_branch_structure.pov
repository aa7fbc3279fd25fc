// Directive structure read as POV-Ray reads it, token by token. Branches not taken are
// skipped unread: POV-Ray only scans their tokens for the directives that nest and end them,
// so they may hold text that would not parse (but not an unclosed string: the scan still
// reads strings). A #switch's #else may stand before a #case: it is taken when no case has
// matched yet, and falls through into the cases after it. See also 07_conditionals.
// One case a line: "label = result". Recorded from POV-Ray 3.7 with tests/lang/record.sh;
// compared by tests/lang_suite.rs. Lines stay under 80 columns; the output ends with "\n".

#debug "-- untaken branches are skipped unparsed\n"
#declare A = 1;
#if (0) this is ) not { valid #end
#debug "after #if (0) this is ) not { valid #end = reached\n"
#if (1)
  #debug "taken branch before bad #else = reached\n"
#else
  ] also > not valid
#end
#if (0)
  sphere { <0, 0, 0> oops
  #if (1) nested } junk #else more ) junk #end
#elseif (1)
  #debug "#elseif after junk = taken\n"
#end
#ifdef (NoSuchName) junk ( #else #debug "#ifdef junk skipped = else taken\n" #end

#while (0) ( ( ( #end
#debug "#while (0) with junk = skipped\n"
#switch (2)
  #case (1) } } not this
  #case (2) #debug "#switch: junk in an earlier #case = skipped\n" #break
  #case (3) ) neither
#end
#macro NeverCalled() this ) macro { is never < called #end
#debug "macro body with junk, never called = fine\n"
#if (A) #debug "A = 1\n" #else #declare = = = #end
#debug "-- #else before a #case\n"
#macro SwElse(V)
  #debug concat("else first (", str(V, 0, 0), ") =")
  #switch (V)
    #case (1)
      #debug " case1"
    #else
      #debug " else"
    #case (7)
      #debug " case7"
  #end
  #debug "\n"
#end
SwElse(1)
SwElse(7)
SwElse(9)

#debug "-- end\n"
