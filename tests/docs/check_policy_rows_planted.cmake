# The row check must be able to fail: in a copy of the tests with the slerp row's TEST_CASE
# renamed, it must fail and name the row. CHECK is check_policy_rows.cmake; DOC, TEST, COPY.
file(READ ${TEST} tests)
string(REPLACE "TEST_CASE(\"policy: slerp" "TEST_CASE(\"policy: renamed" tests "${tests}")
file(WRITE ${COPY} "${tests}")
execute_process(COMMAND ${CMAKE_COMMAND} -DDOC=${DOC} -DTEST=${COPY} -P ${CHECK}
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(result EQUAL 0)
  message(FATAL_ERROR "a row without its test was not caught:\n${out}${err}")
endif()
if(NOT "${out}${err}" MATCHES "\n[ ]+slerp\n")
  message(FATAL_ERROR "the check does not name the row:\n${out}${err}")
endif()
