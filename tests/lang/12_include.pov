// #include of files that define macros, #declare'd values and #local values (the #local ones
// stay in the file that made them), included twice and from inside a macro.
// One case a line: "label = result". Recorded from POV-Ray 3.7 with tests/lang/record.sh;
// compared by tests/lang_suite.rs. Lines stay under 80 columns; the output ends with "\n".

#macro Show(Label, V)
  #debug concat(Label, " = ", str(V, 0, 0), "\n")
#end

#declare LibCount = 0;
#declare CallerValue = 7;
#declare Shared = "the scene's";
#include "12_include_lib.inc"
#debug "-- after the first include\n"
Show("LibCount", LibCount)
Show("LibPublic", LibPublic)
Show("defined(LibPrivate)", defined(LibPrivate))
#debug concat("Shared = ", Shared, "\n")
Show("NestedValue", NestedValue)
Show("defined(NestedLocal)", defined(NestedLocal))
Show("LibDouble(21)", LibDouble(21))
#debug concat("LibGreet('you') = ", LibGreet("you"), "\n")
#debug concat("NestedMacro() = ", NestedMacro(), "\n")
#declare Target = 0;
LibSet(Target, 99)
Show("Target after LibSet(Target, 99)", Target)

#debug "-- the second include\n"
#declare CallerValue = 8;
#include concat("12_include", "_lib.inc")
Show("LibCount after including twice", LibCount)

#debug "-- an include inside a macro\n"
#macro IncludeHere()
  #local CallerValue = 9;
  #include "12_include_lib.inc"
  Show("LibPublic inside the macro", LibPublic)
#end
IncludeHere()
Show("LibCount after the macro's include", LibCount)
Show("file_exists('12_include_lib.inc')", file_exists("12_include_lib.inc"))
Show("file_exists('no_such_file.inc')", file_exists("no_such_file.inc"))
#debug "-- end\n"
