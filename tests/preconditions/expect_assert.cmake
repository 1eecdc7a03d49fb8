# Runs PROGRAM with CASE and passes only if it stopped abnormally with MESSAGE on stderr:
# the assert under test fired (a crash or a clean exit fails the test).
execute_process(COMMAND ${PROGRAM} ${CASE} RESULT_VARIABLE result ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(result EQUAL 0)
  message(FATAL_ERROR "no assert fired for '${CASE}': ${out}")
endif()
string(FIND "${err}" "${MESSAGE}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "'${CASE}' stopped (${result}) without the expected assert '${MESSAGE}':\n${err}")
endif()
