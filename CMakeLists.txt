cmake_minimum_required(VERSION 3.19)

project(hamilton
  VERSION 0.1.0
  DESCRIPTION "Header-only C++17 quaternions and 3D rotations on Eigen"
  LANGUAGES CXX)

include(GNUInstallDirs)

# PROJECT_IS_TOP_LEVEL arrives in CMake 3.21; compute it for older versions.
if(NOT DEFINED PROJECT_IS_TOP_LEVEL)
  if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
    set(PROJECT_IS_TOP_LEVEL ON)
  else()
    set(PROJECT_IS_TOP_LEVEL OFF)
  endif()
endif()

# A top-level build with no build type (and no CMAKE_BUILD_TYPE in the environment)
# is an optimised one: the accuracy tests and examples are meant to run at speed.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every option's default may come from an environment variable of the same name
# (HAMILTON_TEST_FAST_MATH=OFF cmake -S . -B build): a CI that builds the tree several ways
# keeps one configure command and varies only the environment (.ci/run).
macro(hamilton_option name help default)
  if(DEFINED ENV{${name}})
    option(${name} "${help}" "$ENV{${name}}")
  else()
    option(${name} "${help}" ${default})
  endif()
endmacro()

hamilton_option(HAMILTON_BUILD_TESTS "Build hamilton's tests" ${PROJECT_IS_TOP_LEVEL})
hamilton_option(HAMILTON_BUILD_EXAMPLES "Build hamilton's examples" ${PROJECT_IS_TOP_LEVEL})
hamilton_option(HAMILTON_BUILD_BENCHMARKS "Build hamilton's benchmarks (needs Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
hamilton_option(HAMILTON_BUILD_PROGRAMS "Build (and install) the command-line program hamilton-georeference" ${PROJECT_IS_TOP_LEVEL})
hamilton_option(HAMILTON_BUILD_FUZZERS "Build the libFuzzer harnesses of tests/fuzz (needs Clang)" OFF)
hamilton_option(HAMILTON_TEST_FAST_MATH "Build and run the test suite a second time with -ffast-math" ${PROJECT_IS_TOP_LEVEL})
hamilton_option(HAMILTON_TEST_NATIVE "Build the tests' -march=native and AVX2 variants too (where the machine runs them)" ${PROJECT_IS_TOP_LEVEL})
hamilton_option(HAMILTON_TEST_DOCS "Build and run every C++ block of docs/*.md" ${PROJECT_IS_TOP_LEVEL})
hamilton_option(HAMILTON_TEST_COMPILE_CHECKS "Test that each header compiles alone, that a consumer's build prints nothing (GCC and Clang, six flag sets) and that renamed names are deprecated" ${PROJECT_IS_TOP_LEVEL})
# How many random rotations and SLERP pairs ctest's accuracy_report --check draws (10^5 by
# default; a sanitizer build at -O0, where they are slow and the figures are not the page's,
# may take fewer: every figure must still be within its bound).
if(DEFINED ENV{HAMILTON_TEST_ACCURACY_CASES})
  set(HAMILTON_TEST_ACCURACY_CASES "$ENV{HAMILTON_TEST_ACCURACY_CASES}" CACHE STRING "Cases for ctest's accuracy_report --check")
else()
  set(HAMILTON_TEST_ACCURACY_CASES "100000" CACHE STRING "Cases for ctest's accuracy_report --check")
endif()
hamilton_option(HAMILTON_WARNINGS_AS_ERRORS "Treat warnings as errors in hamilton's own targets" OFF)
hamilton_option(HAMILTON_INSTALL "Generate hamilton's install rules" ${PROJECT_IS_TOP_LEVEL})

# Eigen 3.3 up to 5. No version is passed to find_package: Eigen 3.4's version file
# (SameMajorVersion) rejects the range 3.3...5, and Eigen 5's rejects a plain 3.3.
# The lower bound is checked here instead.
find_package(Eigen3 REQUIRED NO_MODULE)
if(Eigen3_VERSION VERSION_LESS 3.3)
  message(FATAL_ERROR "hamilton needs Eigen 3.3 or newer; found ${Eigen3_VERSION}")
endif()

add_library(hamilton INTERFACE)
add_library(hamilton::hamilton ALIAS hamilton)
target_compile_features(hamilton INTERFACE cxx_std_17)
target_include_directories(hamilton INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# std::thread for the Threads forms of the batch operations (core/parallel.hpp).
find_package(Threads REQUIRED)
target_link_libraries(hamilton INTERFACE Eigen3::Eigen Threads::Threads)

include(cmake/HamiltonWarnings.cmake)

if(HAMILTON_INSTALL)
  include(cmake/HamiltonInstall.cmake)
endif()

if(PROJECT_IS_TOP_LEVEL)
  include(cmake/HamiltonDocs.cmake)
endif()

if(HAMILTON_BUILD_PROGRAMS)
  add_subdirectory(programs)
endif()

if(HAMILTON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(HAMILTON_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(HAMILTON_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(benchmarks)
  else()
    message(STATUS "hamilton: Google Benchmark not found, benchmarks are not built")
  endif()
endif()
