# Microbenchmarks (Google Benchmark): hamilton beside Eigen, and GLM when installed, in the
# same binary. Each benchmark is built once per flag set users build with, every library in
# a binary getting the same flags:
#   <name>              -O3: CMake's Release on baseline x86-64 (hamilton's batch loops and
#                       trajectory sampling dispatch to AVX2 / AVX-512 at run time)
#   <name>_o2           -O2: RelWithDebInfo, and most distribution packages
#   <name>_native       -O3 -march=native
#   <name>_native_fast  -O3 -march=native -fno-math-errno -fno-trapping-math (let GCC
#                       vectorise every library's square roots, divisions and selects; they
#                       change no result)
# HAMILTON_BENCH_VARIANTS lists the variants to build: release alone by default (so that the
# test build stays short); -DHAMILTON_BENCH_VARIANTS="release;o2;native;native_fast" builds
# all four for benchmarks/compare.py's side-by-side tables.
set(HAMILTON_BENCH_VARIANTS "release" CACHE STRING
    "Flag sets to build the benchmarks at: any of release, o2, native, native_fast")
find_package(glm QUIET)
# GeographicLib beside hamilton's geodesy (bench_geodesy), where installed (libgeographiclib-dev).
find_library(HAMILTON_BENCH_GEOGRAPHICLIB NAMES Geographic GeographicLib)
find_path(HAMILTON_BENCH_GEOGRAPHICLIB_INCLUDE GeographicLib/UTMUPS.hpp)

set(HAMILTON_BENCHMARKS
  bench_core
  bench_slerp
  bench_spline
  bench_georeference
  bench_tangent
  bench_estimation
  bench_parallel
  bench_sbet
  bench_geodesy
  bench_uncertainty
)
foreach(name IN LISTS HAMILTON_BENCHMARKS)
  foreach(variant IN LISTS HAMILTON_BENCH_VARIANTS)
    if(variant STREQUAL "release")
      set(target ${name})
      set(flags -O3)
    elseif(variant STREQUAL "o2")
      set(target ${name}_o2)
      set(flags -O2)
    elseif(variant STREQUAL "native")
      set(target ${name}_native)
      set(flags -O3 -march=native)
    elseif(variant STREQUAL "native_fast")
      set(target ${name}_native_fast)
      set(flags -O3 -march=native -fno-math-errno -fno-trapping-math)
    else()
      message(FATAL_ERROR "HAMILTON_BENCH_VARIANTS: unknown variant '${variant}'")
    endif()
    add_executable(${target} ${name}.cpp)
    target_link_libraries(${target} PRIVATE hamilton::hamilton benchmark::benchmark)
    # After the build type's own flags, so that these win (-O2 over Release's -O3).
    target_compile_options(${target} PRIVATE ${flags})
    if(HAMILTON_BENCH_GEOGRAPHICLIB AND HAMILTON_BENCH_GEOGRAPHICLIB_INCLUDE)
      target_link_libraries(${target} PRIVATE ${HAMILTON_BENCH_GEOGRAPHICLIB})
      target_include_directories(${target} SYSTEM PRIVATE ${HAMILTON_BENCH_GEOGRAPHICLIB_INCLUDE})
      target_compile_definitions(${target} PRIVATE HAMILTON_BENCH_HAVE_GEOGRAPHICLIB)
    endif()
    if(glm_FOUND)
      target_link_libraries(${target} PRIVATE glm::glm)
      target_compile_definitions(${target} PRIVATE HAMILTON_BENCH_HAVE_GLM)
    endif()
    hamilton_set_warnings(${target})
  endforeach()
endforeach()

# The program end to end (with HAMILTON_BUILD_PROGRAMS): it times whole runs of
# hamilton-georeference, so it is built once, at the project's flags.
if(TARGET hamilton-georeference)
  add_executable(bench_program bench_program.cpp)
  target_link_libraries(bench_program PRIVATE hamilton::hamilton benchmark::benchmark)
  target_compile_definitions(bench_program PRIVATE HAMILTON_GEOREFERENCE_PROGRAM="$<TARGET_FILE:hamilton-georeference>")
  add_dependencies(bench_program hamilton-georeference)
  hamilton_set_warnings(bench_program)
endif()
