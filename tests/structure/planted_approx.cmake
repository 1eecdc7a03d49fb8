# The Approx check must be able to fail: a test with a margin and no epsilon is reported as
# such, one with its epsilon as an Approx, and the vocabulary's matchers not at all.
file(REMOVE_RECURSE ${COPY})
file(WRITE ${COPY}/test_planted.cpp
     "TEST_CASE(\"planted\") {\n  CHECK(1.0 == Approx(1.0).margin(1e-15).epsilon(0));\n"
     "  CHECK(1.0 == Approx(1.0 + 1e-9).margin(1e-15));\n"
     "  CHECK_THAT(1.0, within_abs(1.0, 1e-15));\n}\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DDIR=${COPY} -P ${CHECK}
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(result EQUAL 0)
  message(FATAL_ERROR "the planted Approx was not caught:\n${out}${err}")
endif()
string(FIND "${out}${err}" "test_planted.cpp: Approx(1.0 + 1e-9).margin(1e-15))  <- a margin without its epsilon" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the check's report does not name the margin without epsilon:\n${out}${err}")
endif()
string(FIND "${out}${err}" "test_planted.cpp: Approx(1.0).margin(1e-15).epsilon(0))  <- Approx: use" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the check's report does not name the Approx with its epsilon:\n${out}${err}")
endif()
string(FIND "${out}${err}" "within_abs(1.0" at)
if(NOT at EQUAL -1)
  message(FATAL_ERROR "the check reports a matcher of the vocabulary:\n${out}${err}")
endif()
