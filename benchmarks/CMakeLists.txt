# Microbenchmarks (Google Benchmark): hamilton beside Eigen, and GLM when installed,
# in the same binary. Built -O3 -march=native -fno-math-errno -fno-trapping-math (the last two let GCC vectorise
# loops with square roots, divisions and selects; they change no result, and every library
# in the comparison gets the same flags)
# unless HAMILTON_BENCH_NATIVE is OFF.
option(HAMILTON_BENCH_NATIVE "Build the benchmarks with -march=native" ON)
find_package(glm QUIET)

set(HAMILTON_BENCHMARKS
  bench_core
  bench_slerp
)
foreach(name IN LISTS HAMILTON_BENCHMARKS)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE hamilton::hamilton benchmark::benchmark)
  target_compile_options(${name} PRIVATE -O3)
  if(HAMILTON_BENCH_NATIVE)
    target_compile_options(${name} PRIVATE -march=native -fno-math-errno -fno-trapping-math)
  endif()
  if(glm_FOUND)
    target_link_libraries(${name} PRIVATE glm::glm)
    target_compile_definitions(${name} PRIVATE HAMILTON_BENCH_HAVE_GLM)
  endif()
  hamilton_set_warnings(${name})
endforeach()
