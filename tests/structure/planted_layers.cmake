# The layering check must be able to fail: copies include/hamilton (SOURCE) to COPY, plants
# in it one include that runs up a layer (a kernel including a public header) and one cycle
# among public headers, runs CHECK on the copy, and passes only if it exits non-zero naming
# both.
file(REMOVE_RECURSE ${COPY})
file(COPY ${SOURCE}/ DESTINATION ${COPY})
file(APPEND ${COPY}/kernels/slerp_chord.hpp "\n#include <hamilton/quaternion.hpp>\n")
file(APPEND ${COPY}/quaternion.hpp "\n#include <hamilton/slerp.hpp>\n")
execute_process(COMMAND ${CHECK} ${COPY} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(result EQUAL 0)
  message(FATAL_ERROR "the planted includes were not caught:\n${out}${err}")
endif()
foreach(expected IN ITEMS "kernels/slerp_chord.hpp:" "a layer above its own" "include cycle:")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the check's report lacks '${expected}':\n${out}${err}")
  endif()
endforeach()
