# accuracy_report --check must be able to fail: in a copy of docs/accuracy.md whose first row
# (q → R in double, measured 1.4 eps) claims a bound of 1 eps, the check must fail and name
# the row. Run on 2000 rotations (the figure stays above 1 eps), so that it costs little.
file(READ ${DOC} text)
string(REGEX REPLACE "(\\| q → R, max abs entry error \\(double\\) \\| [0-9.]+ \\| [0-9.]+ \\| )3 \\|" "\\11 |" planted "${text}")
if(planted STREQUAL text)
  message(FATAL_ERROR "the row to plant the bound in is not in ${DOC}")
endif()
file(WRITE ${COPY} "${planted}")
execute_process(COMMAND ${REPORT} --check ${COPY} --cases 2000 RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(result EQUAL 0)
  message(FATAL_ERROR "a bound below the measured figure was not caught:\n${out}${err}")
endif()
string(FIND "${out}" "FAILED: q → R, max abs entry error (double): measured" at)
string(FIND "${out}" "exceeds the documented bound 1" at2)
if(at EQUAL -1 OR at2 EQUAL -1)
  message(FATAL_ERROR "the check does not name the planted row:\n${out}${err}")
endif()
