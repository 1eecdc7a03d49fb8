find_package(Catch2 2.13 REQUIRED)
find_package(Boost 1.65 REQUIRED)
include(Catch)

# One executable per public header's concept; ctest lists every TEST_CASE.
set(HAMILTON_TEST_SOURCES
  test_quaternion.cpp
  test_product_matrices.cpp
  test_generic_scalars.cpp
  test_rotation.cpp
  test_rotation_matrix.cpp
  test_slerp.cpp
  test_trajectory.cpp
  test_attitude_spline.cpp
  test_pose_trajectory.cpp
  test_sorted_queries.cpp
  test_navigation_frames.cpp
  test_georeference.cpp
  test_tangent.cpp
  test_jacobians.cpp
  test_mean.cpp
  test_alignment.cpp
  test_random.cpp
  test_conventions.cpp
  test_euler.cpp
  test_batch.cpp
  test_fast_trig.cpp
  test_edge_cases.cpp
  test_input_policy.cpp
)

foreach(src IN LISTS HAMILTON_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE hamilton::hamilton Catch2::Catch2WithMain Boost::headers)
  target_compile_definitions(${name} PRIVATE HAMILTON_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  hamilton_set_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endforeach()

# Ceres' automatic differentiation (ceres::Jet) through hamilton's functions, against the
# closed-form Jacobians: built where Ceres is installed (Debian's libceres-dev; CI installs it).
find_package(Ceres QUIET)
if(Ceres_FOUND)
  add_executable(test_jet test_jet.cpp)
  target_include_directories(test_jet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_jet PRIVATE hamilton::hamilton Catch2::Catch2WithMain Ceres::ceres)
  hamilton_set_warnings(test_jet)
  catch_discover_tests(test_jet TEST_PREFIX "test_jet: ")
else()
  message(STATUS "hamilton: Ceres not found, test_jet (Jet autodiff against the Jacobians) not built")
endif()

# <hamilton/fmt.hpp>, the optional {fmt} formatters: built where {fmt} is installed (Debian's
# libfmt-dev; CI installs it).
find_package(fmt 9 QUIET)
if(fmt_FOUND)
  add_executable(test_fmt test_fmt.cpp)
  target_include_directories(test_fmt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_fmt PRIVATE hamilton::hamilton Catch2::Catch2WithMain fmt::fmt)
  hamilton_set_warnings(test_fmt)
  catch_discover_tests(test_fmt TEST_PREFIX "test_fmt: ")
else()
  message(STATUS "hamilton: {fmt} not found, test_fmt (<hamilton/fmt.hpp>) not built")
endif()

# The whole suite again built with -ffast-math (compiled and linked with it, so the start-up
# code sets flush-to-zero as in a user's fast-math program). The tests hold under it with
# the tolerances tests/support/build_flags.hpp names (docs/input_policy.md, "-ffast-math").
if(HAMILTON_TEST_FAST_MATH AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  foreach(src IN LISTS HAMILTON_TEST_SOURCES)
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name}_fast_math ${src})
    target_include_directories(${name}_fast_math PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name}_fast_math PRIVATE hamilton::hamilton Catch2::Catch2WithMain Boost::headers)
    target_compile_options(${name}_fast_math PRIVATE -ffast-math)
    target_compile_definitions(${name}_fast_math PRIVATE HAMILTON_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
    target_link_options(${name}_fast_math PRIVATE -ffast-math)
    hamilton_set_warnings(${name}_fast_math)
    catch_discover_tests(${name}_fast_math TEST_PREFIX "${name}_fast_math: ")
  endforeach()
endif()

# The batch tests again, with every output large enough for non-temporal stores.
add_executable(test_batch_streaming test_batch.cpp)
target_include_directories(test_batch_streaming PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_batch_streaming PRIVATE hamilton::hamilton Catch2::Catch2WithMain Boost::headers)
target_compile_definitions(test_batch_streaming PRIVATE HAMILTON_BATCH_STREAMING_BYTES=0)
hamilton_set_warnings(test_batch_streaming)
catch_discover_tests(test_batch_streaming TEST_PREFIX "test_batch_streaming: ")

# And once more for this machine's widest vectors (-march=native: the AVX-512 kernels and
# streaming stores where the CPU has them), the machine that builds being the one that runs:
# the batch tests (streaming on) and the rotation-matrix tests (accuracy and adversarial
# inputs for the branch-free R -> q kernel), the trig kernels (FMA contraction), and the
# georeference tests (the fused loop's AVX-512 kernel compiled for the build's own target).
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native HAMILTON_HAVE_MARCH_NATIVE)
if(HAMILTON_HAVE_MARCH_NATIVE)
  foreach(name IN ITEMS test_batch test_rotation_matrix test_edge_cases test_fast_trig test_georeference)
    add_executable(${name}_native ${name}.cpp)
    target_include_directories(${name}_native PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name}_native PRIVATE hamilton::hamilton Catch2::Catch2WithMain Boost::headers)
    target_compile_options(${name}_native PRIVATE -march=native)
    hamilton_set_warnings(${name}_native)
    catch_discover_tests(${name}_native TEST_PREFIX "${name}_native: ")
  endforeach()
  target_compile_definitions(test_batch_native PRIVATE HAMILTON_BATCH_STREAMING_BYTES=0)
endif()

# The rotation-matrix tests built for AVX2 + FMA without AVX-512 (the AVX2 R -> q kernel),
# when the compiler takes the flags and the machine that builds runs AVX2 and FMA.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                      HAMILTON_CAN_RUN_AVX2)
unset(CMAKE_REQUIRED_FLAGS)
if(HAMILTON_CAN_RUN_AVX2)
  add_executable(test_rotation_matrix_avx2 test_rotation_matrix.cpp)
  target_include_directories(test_rotation_matrix_avx2 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_rotation_matrix_avx2 PRIVATE hamilton::hamilton Catch2::Catch2WithMain Boost::headers)
  target_compile_options(test_rotation_matrix_avx2 PRIVATE -mavx2 -mfma -mno-avx512f)
  hamilton_set_warnings(test_rotation_matrix_avx2)
  catch_discover_tests(test_rotation_matrix_avx2 TEST_PREFIX "test_rotation_matrix_avx2: ")
endif()

# Not a test: prints hamilton's and Eigen's worst errors on the tests' inputs (docs/accuracy.md's table).
add_executable(accuracy_report accuracy_report.cpp)
target_include_directories(accuracy_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accuracy_report PRIVATE hamilton::hamilton)
hamilton_set_warnings(accuracy_report)
if(HAMILTON_HAVE_MARCH_NATIVE)
  # The same table for this machine's kernels (the AVX-512 R -> q where the CPU has it).
  add_executable(accuracy_report_native accuracy_report.cpp)
  target_include_directories(accuracy_report_native PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(accuracy_report_native PRIVATE hamilton::hamilton)
  target_compile_options(accuracy_report_native PRIVATE -march=native)
  hamilton_set_warnings(accuracy_report_native)
endif()

# Every public header compiles on its own, under the project's warnings.
file(GLOB HAMILTON_PUBLIC_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/include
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

add_subdirectory(packaging)
add_subdirectory(fuzz)

# The guides' code (issue 16): every C++ block of docs/*.md is built and run.
include(docs/DocSnippets.cmake)

# The API reference (issue 16): no Doxygen warning on the headers, and the check can fail (a
# copy of the headers with one doc comment removed must be reported).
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

# A silent build: a user's translation unit using all of <hamilton/hamilton.hpp>, compiled by
# GCC and Clang (whichever are installed, the build's own compiler first) at -Wall -Wextra
# -Wpedantic -Wshadow -Wconversion and the flag sets users build with, must print nothing:
# not a warning, not a note. Eigen comes in as a system header, as CMake's imported target
# gives it to users; hamilton's headers do not.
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
  endforeach()
endforeach()

# Preconditions checked by assert: each case must stop with its assert's message, so the
# program is built with asserts on in every build type.
add_executable(precondition_checks preconditions/precondition_checks.cpp)
target_link_libraries(precondition_checks PRIVATE hamilton::hamilton)
target_compile_options(precondition_checks PRIVATE -UNDEBUG)
hamilton_set_warnings(precondition_checks)
foreach(case_and_message IN ITEMS
    "angular_distance|hamilton::angular_distance: a and b must be unit quaternions"
    "is_same_rotation|hamilton::angular_distance: a and b must be unit quaternions"
    "rotate|hamilton::rotate: q must be a unit quaternion"
    "to_rotation_matrix|hamilton::to_rotation_matrix: q must be a unit quaternion"
    "normalized|the zero quaternion has no direction"
    "inverse|the zero quaternion has no inverse"
    "from_axis_angle|the axis must not be the zero vector"
    "to_rotation_matrix_nonunit|q must not be zero")
  string(REPLACE "|" ";" parts "${case_and_message}")
  list(GET parts 0 case)
  list(GET parts 1 message)
  add_test(NAME "precondition: ${case}"
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:precondition_checks> -DCASE=${case}
                   "-DMESSAGE=${message}" -P ${CMAKE_CURRENT_SOURCE_DIR}/preconditions/expect_assert.cmake)
endforeach()
