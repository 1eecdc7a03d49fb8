# The function-length check must be able to fail: a header with a 101-line function body in
# a namespace and a 101-line member function must both be reported.
file(REMOVE_RECURSE ${COPY})
set(body "")
foreach(i RANGE 1 99)
  string(APPEND body "  x += ${i};  // a { in a comment, \"}\" in a string\n")
endforeach()
file(WRITE ${COPY}/long.hpp
     "namespace hamilton {\ninline int long_function(int x) {\n${body}}\n"
     "template <typename T = int>\nstruct Holder {\n  int member(int x) {\n${body}  }\n};\n}  // namespace hamilton\n")
execute_process(COMMAND ${CHECK} ${COPY} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(result EQUAL 0)
  message(FATAL_ERROR "the planted long functions were not caught:\n${out}${err}")
endif()
foreach(expected IN ITEMS "long.hpp:2: a function body of 101 lines" "long.hpp:105: a function body of 101 lines")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the check's report lacks '${expected}':\n${out}${err}")
  endif()
endforeach()
