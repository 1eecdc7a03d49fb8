# The documentation check must be able to fail: a tree at ROOT with one header that names an
# issue and cites a document that does not exist must be refused, with both named.
file(REMOVE_RECURSE ${ROOT})
file(WRITE ${ROOT}/include/hamilton/planted.hpp
     "// Since issue 7 this cites docs/nothing.md and links nowhere.\n")
file(WRITE ${ROOT}/docs/guide.md "See [the missing page](missing.md).\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${ROOT} -P ${CHECK}
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(result EQUAL 0)
  message(FATAL_ERROR "the planted history and missing documents were not caught:\n${out}${err}")
endif()
foreach(expected IN ITEMS "issue 7" "docs/nothing.md" "missing.md")
  string(FIND "${out}${err}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the check's report lacks '${expected}':\n${out}${err}")
  endif()
endforeach()
