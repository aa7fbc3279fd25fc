// Included by 12_include_lib.inc, once.
#debug "nested: in 12_include_nested.inc\n"
#local NestedLocal = 5;
#declare NestedValue = NestedLocal * 2;
#macro NestedMacro() "from the nested include" #end
#debug concat("nested: LibPublic seen from the nested include = ", str(LibPublic, 0, 0), "\n")
