# The API reference (Doxygen, when installed): `cmake --build build --target docs` writes
# build/docs/html and fails on any Doxygen warning, an undocumented public entity included;
# the tests "docs: ..." (tests/CMakeLists.txt) check the same under ctest.
find_program(HAMILTON_DOXYGEN NAMES doxygen)

# hamilton_configure_doxyfile(<doxyfile> <include dir> <output dir> <log>): a Doxyfile for the
# headers under <include dir>/hamilton.
function(hamilton_configure_doxyfile doxyfile include_dir output_dir log)
  set(HAMILTON_DOXYGEN_INPUT "${include_dir}/hamilton ${PROJECT_SOURCE_DIR}/docs/doxygen")
  set(HAMILTON_DOXYGEN_EXCLUDE "${include_dir}/hamilton/detail")
  set(HAMILTON_DOXYGEN_STRIP "${include_dir}/..")
  set(HAMILTON_DOXYGEN_OUTPUT "${output_dir}")
  set(HAMILTON_DOXYGEN_LOG "${log}")
  configure_file(${PROJECT_SOURCE_DIR}/docs/doxygen/Doxyfile.in ${doxyfile} @ONLY)
endfunction()

if(HAMILTON_DOXYGEN)
  hamilton_configure_doxyfile(${PROJECT_BINARY_DIR}/docs/Doxyfile ${PROJECT_SOURCE_DIR}/include
                              ${PROJECT_BINARY_DIR}/docs ${PROJECT_BINARY_DIR}/docs/doxygen_warnings.txt)
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${HAMILTON_DOXYGEN} -DDOXYFILE=${PROJECT_BINARY_DIR}/docs/Doxyfile
            -DLOG=${PROJECT_BINARY_DIR}/docs/doxygen_warnings.txt
            -P ${PROJECT_SOURCE_DIR}/cmake/run_doxygen.cmake
    COMMENT "hamilton: API reference in ${PROJECT_BINARY_DIR}/docs/html"
    VERBATIM)
endif()
