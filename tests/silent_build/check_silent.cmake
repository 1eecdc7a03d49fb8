# Compiles SOURCE with COMPILER and FLAGS (a ;-list) and fails if the compiler prints
# anything at all: a note, a warning, an error. Run by ctest ("silent build: ...").
execute_process(COMMAND ${COMPILER} ${FLAGS} -c ${SOURCE} -o ${OUTPUT}
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(printed "${out}${err}")
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the consumer does not compile with ${COMPILER} ${FLAGS}:\n${printed}")
endif()
if(NOT printed STREQUAL "")
  message(FATAL_ERROR "${COMPILER} ${FLAGS} printed diagnostics for a consumer of hamilton:\n${printed}")
endif()
