# hamilton's test build, as data: every test program is one call of hamilton_add_test, each
# variant build of it (fast-math, -march=native, AVX2, streaming stores) one word in its
# VARIANTS list. docs/testing.md says what each variant is for.
find_package(Catch2 2.13 REQUIRED)
find_package(Boost 1.65 REQUIRED)
find_package(Ceres QUIET)   # test_jet (Ceres' Jet autodiff against the Jacobians)
find_package(fmt 9 QUIET)   # test_fmt (<hamilton/fmt.hpp>)
# GeographicLib (Debian's libgeographiclib-dev): the reference of test_geodesy and
# test_transverse_mercator.
find_library(HAMILTON_GEOGRAPHICLIB_LIBRARY NAMES Geographic GeographicLib)
find_path(HAMILTON_GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/Geocentric.hpp)
include(Catch)
include(CheckCXXCompilerFlag)
include(CheckCXXSourceRuns)

# Which variants this compiler and machine can build and run.
set(hamilton_gnu_like OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(hamilton_gnu_like ON)
endif()
check_cxx_compiler_flag(-march=native HAMILTON_HAVE_MARCH_NATIVE)
set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                      HAMILTON_CAN_RUN_AVX2)
unset(CMAKE_REQUIRED_FLAGS)

# The flags of one variant token: plain (none); fast_math (-ffast-math, compiled and linked,
# so that the start-up code sets flush-to-zero as in a user's fast-math program; with
# HAMILTON_TEST_FAST_MATH); native (-march=native: the machine that builds is the one that
# runs) and avx2 (AVX2 + FMA without AVX-512), both with HAMILTON_TEST_NATIVE; streaming
# (every batch output large enough for non-temporal stores). A variant may join tokens with
# '+' (native+streaming). Sets <prefix>_compile, _link, _definitions and
# <prefix>_ok (whether this build can make it).
function(hamilton_test_variant variant prefix)
  set(compile "")
  set(link "")
  set(definitions "")
  set(ok ON)
  string(REPLACE "+" ";" tokens "${variant}")
  foreach(token IN LISTS tokens)
    if(token STREQUAL "plain")
    elseif(token STREQUAL "fast_math")
      if(NOT hamilton_gnu_like OR NOT HAMILTON_TEST_FAST_MATH)
        set(ok OFF)
      endif()
      list(APPEND compile -ffast-math)
      list(APPEND link -ffast-math)
    elseif(token STREQUAL "native")
      if(NOT HAMILTON_HAVE_MARCH_NATIVE OR NOT HAMILTON_TEST_NATIVE)
        set(ok OFF)
      endif()
      list(APPEND compile -march=native)
      list(APPEND definitions HAMILTON_TEST_MARCH_BUILD)
    elseif(token STREQUAL "avx2")
      if(NOT HAMILTON_CAN_RUN_AVX2 OR NOT HAMILTON_TEST_NATIVE)
        set(ok OFF)
      endif()
      list(APPEND compile -mavx2 -mfma -mno-avx512f)
      list(APPEND definitions HAMILTON_TEST_MARCH_BUILD)
    elseif(token STREQUAL "streaming")
      list(APPEND definitions HAMILTON_BATCH_STREAMING_BYTES=0)
    else()
      message(FATAL_ERROR "hamilton_add_test: unknown variant '${token}'")
    endif()
  endforeach()
  set(${prefix}_compile "${compile}" PARENT_SCOPE)
  set(${prefix}_link "${link}" PARENT_SCOPE)
  set(${prefix}_definitions "${definitions}" PARENT_SCOPE)
  set(${prefix}_ok ${ok} PARENT_SCOPE)
endfunction()

# The test-support target of one compile-flag set: the tests' include directory, Catch2's
# main, Boost, the data directory, and the precompiled header (Catch2 and Eigen: what every
# test parses; hamilton itself is not in it, so that a test's own definitions still reach
# hamilton's headers). A test reuses the header of the support target of its flags.
function(hamilton_test_support_target variant out)
  hamilton_test_variant(${variant} v)
  string(MAKE_C_IDENTIFIER "${v_compile}" key)
  set(target hamilton_test_support${key})
  if(NOT TARGET ${target})
    add_library(${target} STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp)
    target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${target} PUBLIC hamilton::hamilton Catch2::Catch2WithMain Boost::headers)
    target_compile_definitions(${target} PUBLIC HAMILTON_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
    target_compile_options(${target} PUBLIC ${v_compile})
    target_link_options(${target} PUBLIC ${v_link})
    target_precompile_headers(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/precompiled.hpp)
    hamilton_set_warnings(${target})
  endif()
  set(${out} ${target} PARENT_SCOPE)
endfunction()

# hamilton_add_test(<name> [SOURCE <file>] [VARIANTS <variant>...] [LIBRARIES <lib>...]
#                   [OPTIONS <flag>...] [PROGRAM])
# Builds <name> from <file> (default <name>.cpp) once per variant (default: plain), the
# variant's targets named <name>_<variant> ('+' → '_'; plain keeps <name>), under the
# project's warnings. A Catch2 test lists every TEST_CASE in ctest as "<target>: <case>". With
# PROGRAM the source has its own main and is neither linked with Catch2 nor registered: the
# caller adds the tests that run it.
function(hamilton_add_test name)
  cmake_parse_arguments(arg "PROGRAM" "SOURCE" "VARIANTS;LIBRARIES;OPTIONS" ${ARGN})
  if(NOT arg_SOURCE)
    set(arg_SOURCE ${name}.cpp)
  endif()
  if(NOT arg_VARIANTS)
    set(arg_VARIANTS plain)
  endif()
  foreach(variant IN LISTS arg_VARIANTS)
    hamilton_test_variant(${variant} v)
    if(NOT v_ok)
      continue()
    endif()
    if(variant STREQUAL "plain")
      set(target ${name})
    else()
      string(REPLACE "+" "_" suffix "${variant}")
      set(target ${name}_${suffix})
    endif()
    add_executable(${target} ${arg_SOURCE})
    if(arg_PROGRAM)
      target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(${target} PRIVATE hamilton::hamilton)
      target_compile_options(${target} PRIVATE ${v_compile})
      target_link_options(${target} PRIVATE ${v_link})
    else()
      hamilton_test_support_target(${variant} support)
      target_link_libraries(${target} PRIVATE ${support})
      target_precompile_headers(${target} REUSE_FROM ${support})
    endif()
    target_link_libraries(${target} PRIVATE ${arg_LIBRARIES})
    target_compile_definitions(${target} PRIVATE ${v_definitions})
    target_compile_options(${target} PRIVATE ${arg_OPTIONS})
    hamilton_set_warnings(${target})
    if(NOT arg_PROGRAM)
      # --warn NoTests: a name that ctest cannot pass to Catch whole (CMake splits lists at ';')
      # then matches no test and fails, instead of passing with nothing run.
      catch_discover_tests(${target} TEST_PREFIX "${target}: " EXTRA_ARGS --warn NoTests)
    endif()
  endforeach()
endfunction()

# One test program per public header's concept, each also under -ffast-math; the batch,
# kernel and georeferencing tests also for this machine's widest vectors, and the
# rotation-matrix tests for AVX2 without AVX-512 (the AVX2 R -> q kernel).
set(hamilton_unit_tests
  test_quaternion test_product_matrices test_generic_scalars test_rotation test_trajectory
  test_attitude_spline test_pose_trajectory test_sorted_queries test_navigation_frames
  test_tangent test_jacobians test_mean test_alignment test_random test_conventions
  test_euler test_input_policy test_sbet test_gps_time test_geodetic_trajectory test_las
  test_sensor_returns test_optech_csd test_uncertainty)
hamilton_add_test(test_tolerance)
foreach(name IN LISTS hamilton_unit_tests)
  hamilton_add_test(${name} VARIANTS plain fast_math)
endforeach()
hamilton_add_test(test_slerp VARIANTS plain fast_math native)
hamilton_add_test(test_edge_cases VARIANTS plain fast_math native)
hamilton_add_test(test_fast_trig VARIANTS plain fast_math native)
hamilton_add_test(test_georeference VARIANTS plain fast_math native)
hamilton_add_test(test_rotation_matrix VARIANTS plain fast_math native avx2)
hamilton_add_test(test_batch VARIANTS plain fast_math streaming native+streaming)
hamilton_add_test(test_parallel VARIANTS plain native)
if(Ceres_FOUND)
  hamilton_add_test(test_jet LIBRARIES Ceres::ceres)
else()
  message(STATUS "hamilton: Ceres not found, test_jet (Jet autodiff against the Jacobians) not built")
endif()
if(HAMILTON_GEOGRAPHICLIB_LIBRARY AND HAMILTON_GEOGRAPHICLIB_INCLUDE_DIR)
  add_library(hamilton_geographiclib INTERFACE IMPORTED)
  target_link_libraries(hamilton_geographiclib INTERFACE ${HAMILTON_GEOGRAPHICLIB_LIBRARY})
  target_include_directories(hamilton_geographiclib SYSTEM INTERFACE ${HAMILTON_GEOGRAPHICLIB_INCLUDE_DIR})
  hamilton_add_test(test_geodesy VARIANTS plain fast_math LIBRARIES hamilton_geographiclib)
  hamilton_add_test(test_transverse_mercator VARIANTS plain fast_math LIBRARIES hamilton_geographiclib)
else()
  message(STATUS "hamilton: GeographicLib not found, test_geodesy and test_transverse_mercator not built")
endif()
# The program hamilton-georeference, run as a user runs it (with HAMILTON_BUILD_PROGRAMS).
if(TARGET hamilton-georeference)
  hamilton_add_test(test_georeference_program)
  target_compile_definitions(test_georeference_program PRIVATE
    HAMILTON_GEOREFERENCE_PROGRAM="$<TARGET_FILE:hamilton-georeference>")
  add_dependencies(test_georeference_program hamilton-georeference)
endif()
if(fmt_FOUND)
  hamilton_add_test(test_fmt LIBRARIES fmt::fmt)
else()
  message(STATUS "hamilton: {fmt} not found, test_fmt (<hamilton/fmt.hpp>) not built")
endif()

# hamilton's and Eigen's worst errors on the tests' inputs, as docs/accuracy.md's tables, for
# the build's target and for this machine's kernels; ctest holds the document to them (every
# row there, every figure within its bound, and in the build the document gives the figures
# of, every figure as printed), and shows that the check catches a figure above its bound.
hamilton_add_test(accuracy_report PROGRAM VARIANTS plain native)
foreach(target IN ITEMS accuracy_report accuracy_report_native)
  if(TARGET ${target})
    add_test(NAME "accuracy: docs/accuracy.md holds for ${target}"
             COMMAND ${target} --check ${PROJECT_SOURCE_DIR}/docs/accuracy.md --cases ${HAMILTON_TEST_ACCURACY_CASES})
  endif()
endforeach()
add_test(NAME "accuracy: a documented bound below the measured figure is caught"
         COMMAND ${CMAKE_COMMAND} -DREPORT=$<TARGET_FILE:accuracy_report> -DDOC=${PROJECT_SOURCE_DIR}/docs/accuracy.md
                 -DCOPY=${CMAKE_CURRENT_BINARY_DIR}/accuracy_planted.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/accuracy_planted.cmake)

# Preconditions checked by assert: each case must stop with its assert's message, so the
# program is built with asserts on in every build type.
hamilton_add_test(precondition_checks PROGRAM SOURCE preconditions/precondition_checks.cpp OPTIONS -UNDEBUG)
foreach(case_and_message IN ITEMS
    "angular_distance|hamilton::angular_distance: a and b must be unit quaternions"
    "is_same_rotation|hamilton::angular_distance: a and b must be unit quaternions"
    "rotate|hamilton::rotate: q must be a unit quaternion"
    "to_rotation_matrix|hamilton::to_rotation_matrix: q must be a unit quaternion"
    "normalized|the zero quaternion has no direction"
    "inverse|the zero quaternion has no inverse"
    "from_axis_angle|the axis must not be the zero vector"
    "to_rotation_matrix_nonunit|q must not be zero"
    "normalized_nan|the zero quaternion has no direction"
    "pow|hamilton::pow: q must be a unit quaternion")
  string(REPLACE "|" ";" parts "${case_and_message}")
  list(GET parts 0 case)
  list(GET parts 1 message)
  add_test(NAME "precondition: ${case}"
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:precondition_checks> -DCASE=${case}
                   "-DMESSAGE=${message}" -P ${CMAKE_CURRENT_SOURCE_DIR}/preconditions/expect_assert.cmake)
endforeach()

# The include rule of the headers (core < kernels < impl and public; no cycle,
# tests/structure/check_layers.cpp), and a planted violation of it that must be caught.
hamilton_add_test(check_layers PROGRAM SOURCE structure/check_layers.cpp)
add_test(NAME "structure: no include runs up a layer, no include cycle"
         COMMAND check_layers ${PROJECT_SOURCE_DIR}/include/hamilton)
add_test(NAME "structure: a planted upward include and cycle are caught"
         COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:check_layers> -DSOURCE=${PROJECT_SOURCE_DIR}/include/hamilton
                 -DCOPY=${CMAKE_CURRENT_BINARY_DIR}/layering_planted/hamilton
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/structure/planted_layers.cmake)
# No function body in the headers over 100 lines (tests/structure/check_function_length.cpp).
hamilton_add_test(check_function_length PROGRAM SOURCE structure/check_function_length.cpp)
add_test(NAME "structure: no function body in include/ over 100 lines"
         COMMAND check_function_length ${PROJECT_SOURCE_DIR}/include/hamilton 100)
add_test(NAME "structure: a planted 101-line function is caught"
         COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:check_function_length>
                 -DCOPY=${CMAKE_CURRENT_BINARY_DIR}/function_length_planted
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/structure/planted_function_length.cmake)


add_subdirectory(packaging)
add_subdirectory(fuzz)

# The guides' code: every C++ block of docs/*.md is built and run.
if(HAMILTON_TEST_DOCS)
  include(docs/DocSnippets.cmake)
endif()

# Tolerances mean what they say: the tests use tests/support/tolerance.hpp and no Approx (whose
# margin without .epsilon(...) would still accept 1.2e-5 relative), and the check is shown to
# catch one.
add_test(NAME "structure: no Approx in tests/, so no margin without its epsilon"
         COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/structure/check_approx.cmake)
add_test(NAME "structure: a planted Approx, with and without its epsilon, is caught"
         COMMAND ${CMAKE_COMMAND} -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/structure/check_approx.cmake
                 -DCOPY=${CMAKE_CURRENT_BINARY_DIR}/approx_planted
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/structure/planted_approx.cmake)

# Every row of docs/input_policy.md has its TEST_CASE in test_input_policy.cpp, and the check
# is shown to catch a row without one.
add_test(NAME "docs: every input-policy row has its test"
         COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/input_policy.md
                 -DTEST=${CMAKE_CURRENT_SOURCE_DIR}/test_input_policy.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_policy_rows.cmake)
add_test(NAME "docs: an input-policy row without its test is caught"
         COMMAND ${CMAKE_COMMAND} -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/docs/check_policy_rows.cmake
                 -DDOC=${PROJECT_SOURCE_DIR}/docs/input_policy.md -DTEST=${CMAKE_CURRENT_SOURCE_DIR}/test_input_policy.cpp
                 -DCOPY=${CMAKE_CURRENT_BINARY_DIR}/policy_planted.cpp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_policy_rows_planted.cmake)

# The documents speak of the library only (no development history) and cite only documents
# that exist; the check is shown to catch both on a planted tree.
add_test(NAME "docs: no development history, every cited document exists"
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.cmake)
add_test(NAME "docs: a planted issue number and missing document are caught"
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_BINARY_DIR}/docs_planted
                 -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs_planted.cmake)

# The API reference: no Doxygen warning on the headers, and the check can fail (a copy of the
# headers with one doc comment removed must be reported).
if(HAMILTON_DOXYGEN)
  set(doc_dir ${CMAKE_CURRENT_BINARY_DIR}/doxygen)
  hamilton_configure_doxyfile(${doc_dir}/Doxyfile ${PROJECT_SOURCE_DIR}/include ${doc_dir}/out ${doc_dir}/warnings.txt)
  add_test(NAME "docs: reference builds without a Doxygen warning"
           COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${HAMILTON_DOXYGEN} -DDOXYFILE=${doc_dir}/Doxyfile
                   -DLOG=${doc_dir}/warnings.txt -P ${PROJECT_SOURCE_DIR}/cmake/run_doxygen.cmake)
  set(mutant_dir ${CMAKE_CURRENT_BINARY_DIR}/doxygen_mutant)
  hamilton_configure_doxyfile(${mutant_dir}/Doxyfile ${mutant_dir}/include ${mutant_dir}/out ${mutant_dir}/warnings.txt)
  add_test(NAME "docs: an undocumented public function is caught"
           COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${HAMILTON_DOXYGEN} -DDOXYFILE=${mutant_dir}/Doxyfile
                   -DLOG=${mutant_dir}/warnings.txt -DSOURCE=${PROJECT_SOURCE_DIR}/include
                   -DCOPY=${mutant_dir}/include -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_undocumented_caught.cmake)
else()
  message(STATUS "hamilton: doxygen not found, the API reference and its tests are skipped")
endif()

# The compile checks. Every header, public or internal, compiles on its own under the
# project's warnings. A silent build: a user's translation unit using all of
# <hamilton/hamilton.hpp>, compiled by GCC and Clang (whichever are installed, the build's own compiler first) at -Wall -Wextra
# -Wpedantic -Wshadow -Wconversion and the flag sets users build with, must print nothing:
# not a warning, not a note. Eigen comes in as a system header, as CMake's imported target
# gives it to users; hamilton's headers do not. These compiles (and the deprecated-names
# check with them) do not depend on the build's own compiler flags, so a CI that builds the
# tree several times runs them once (HAMILTON_TEST_COMPILE_CHECKS=OFF in the environment of
# the other builds).
if(HAMILTON_TEST_COMPILE_CHECKS)
  file(GLOB_RECURSE HAMILTON_PUBLIC_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/include
    CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/hamilton/*.hpp)
  if(NOT fmt_FOUND)
    list(REMOVE_ITEM HAMILTON_PUBLIC_HEADERS hamilton/fmt.hpp)  # (needs {fmt})
  endif()
  set(header_check_sources "")
  foreach(header IN LISTS HAMILTON_PUBLIC_HEADERS)
    string(REPLACE "/" "_" stem ${header})
    string(REPLACE "." "_" stem ${stem})
    set(file ${CMAKE_CURRENT_BINARY_DIR}/header_check/${stem}.cpp)
    file(CONFIGURE OUTPUT ${file} CONTENT "#include <${header}>\n#include <${header}>  // include guard\n")
    list(APPEND header_check_sources ${file})
  endforeach()
  add_library(hamilton_header_check OBJECT ${header_check_sources})
  target_link_libraries(hamilton_header_check PRIVATE hamilton::hamilton)
  if(fmt_FOUND)
    target_link_libraries(hamilton_header_check PRIVATE fmt::fmt)
  endif()
  hamilton_set_warnings(hamilton_header_check)

  get_target_property(eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  set(silent_compilers ${CMAKE_CXX_COMPILER})
  find_program(HAMILTON_GXX NAMES g++ g++-12)
  find_program(HAMILTON_CLANGXX NAMES clang++ clang++-14)
  foreach(other IN ITEMS ${HAMILTON_GXX} ${HAMILTON_CLANGXX})
    get_filename_component(a ${other} REALPATH)
    get_filename_component(b ${CMAKE_CXX_COMPILER} REALPATH)
    if(NOT a STREQUAL b)
      list(APPEND silent_compilers ${other})
    endif()
  endforeach()
  set(silent_common -std=c++17 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -I${PROJECT_SOURCE_DIR}/include)
  foreach(dir IN LISTS eigen_includes)
    list(APPEND silent_common -isystem ${dir})
  endforeach()
  foreach(compiler IN LISTS silent_compilers)
    get_filename_component(compiler_name ${compiler} NAME)
    foreach(flags IN ITEMS "-O2" "-O3" "-O3;-DNDEBUG" "-O2;-g" "-O3;-march=native" "-O0")
      string(REPLACE ";" " " flags_name "${flags}")
      string(MAKE_C_IDENTIFIER "${compiler_name}${flags_name}" stem)
      add_test(NAME "silent build: ${compiler_name} ${flags_name}"
               COMMAND ${CMAKE_COMMAND} -DCOMPILER=${compiler} "-DFLAGS=${silent_common};${flags}"
                       -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/silent_build/consumer.cpp
                       -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/silent_build_${stem}.o
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/silent_build/check_silent.cmake)
      # (Ten seconds or more each: started first, so that ctest -j fills its slots.)
      set_tests_properties("silent build: ${compiler_name} ${flags_name}" PROPERTIES COST 1000)
    endforeach()
    # Renamed public names: the old ones deprecated (an error under
    # -Werror=deprecated-declarations), the new ones silent.
    set(work ${CMAKE_CURRENT_BINARY_DIR}/deprecated_${compiler_name})
    file(MAKE_DIRECTORY ${work})
    add_test(NAME "deprecated names: ${compiler_name} refuses each old name, takes each new one"
             COMMAND ${CMAKE_COMMAND} -DCOMPILER=${compiler} "-DFLAGS=${silent_common}" -DWORK=${work}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/deprecated/check_deprecated.cmake)
  endforeach()
endif()

# A reader hamilton did not write (tests/independent/README.md): @loaders.gl/las, run by Node,
# reads LasWriter's output and compares it with the values the writer was given. Skipped
# (exit 77) where the npm packages are not installed (`npm ci` in tests/independent).
add_executable(write_las_for_independent_reader independent/write_las.cpp)
target_link_libraries(write_las_for_independent_reader PRIVATE hamilton::hamilton)
hamilton_set_warnings(write_las_for_independent_reader)
find_program(HAMILTON_NODE node)
if(HAMILTON_NODE)
  add_test(NAME "independent: LasWriter writes a LAS 1.4 file"
           COMMAND write_las_for_independent_reader ${CMAKE_CURRENT_BINARY_DIR}/independent.las
                   ${CMAKE_CURRENT_BINARY_DIR}/independent.csv)
  set_tests_properties("independent: LasWriter writes a LAS 1.4 file" PROPERTIES FIXTURES_SETUP independent_las)
  add_test(NAME "independent: @loaders.gl/las reads LasWriter's file as written"
           COMMAND ${HAMILTON_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/independent/read_las.mjs
                   ${CMAKE_CURRENT_BINARY_DIR}/independent.las ${CMAKE_CURRENT_BINARY_DIR}/independent.csv)
  set_tests_properties("independent: @loaders.gl/las reads LasWriter's file as written" PROPERTIES
                       FIXTURES_REQUIRED independent_las SKIP_RETURN_CODE 77)
  add_test(NAME "independent: LasWriter writes a LAS 1.4 file of format 7 (colour)"
           COMMAND write_las_for_independent_reader ${CMAKE_CURRENT_BINARY_DIR}/independent7.las
                   ${CMAKE_CURRENT_BINARY_DIR}/independent7.csv 7)
  set_tests_properties("independent: LasWriter writes a LAS 1.4 file of format 7 (colour)" PROPERTIES
                       FIXTURES_SETUP independent_las7)
  add_test(NAME "independent: @loaders.gl/las reads LasWriter's format 7 file, colour included, as written"
           COMMAND ${HAMILTON_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/independent/read_las.mjs
                   ${CMAKE_CURRENT_BINARY_DIR}/independent7.las ${CMAKE_CURRENT_BINARY_DIR}/independent7.csv)
  set_tests_properties("independent: @loaders.gl/las reads LasWriter's format 7 file, colour included, as written"
                       PROPERTIES FIXTURES_REQUIRED independent_las7 SKIP_RETURN_CODE 77)
endif()

