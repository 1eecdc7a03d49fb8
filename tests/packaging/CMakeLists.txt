# Packaging tests: hamilton consumed the two ways a user takes it.
#  1. installed into a temporary prefix, then found by find_package(hamilton);
#  2. pulled in with add_subdirectory().
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/install-prefix)

add_test(NAME packaging.install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
set_tests_properties(packaging.install PROPERTIES FIXTURES_SETUP hamilton_installed)

add_test(NAME packaging.find_package
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/find_package_consumer
                     ${CMAKE_CURRENT_BINARY_DIR}/find_package_consumer
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    --test-command consumer)
set_tests_properties(packaging.find_package PROPERTIES
  FIXTURES_REQUIRED hamilton_installed
  PASS_REGULAR_EXPRESSION "consumer: ok")

add_test(NAME packaging.add_subdirectory
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/subdirectory_consumer
                     ${CMAKE_CURRENT_BINARY_DIR}/subdirectory_consumer
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DHAMILTON_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    --test-command consumer)
set_tests_properties(packaging.add_subdirectory PROPERTIES PASS_REGULAR_EXPRESSION "consumer: ok")

# The program is installed with the headers, and runs from the prefix.
if(TARGET hamilton-georeference)
  add_test(NAME packaging.program_installed
    COMMAND ${prefix}/${CMAKE_INSTALL_BINDIR}/hamilton-georeference --help)
  set_tests_properties(packaging.program_installed PROPERTIES
    FIXTURES_REQUIRED hamilton_installed
    PASS_REGULAR_EXPRESSION "SYNOPSIS")
endif()
