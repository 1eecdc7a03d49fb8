# Fuzz harnesses, one per public concept (tests/fuzz/fuzz_*.cpp).
#  - Always: each harness linked with replay_main.cpp and run by ctest over its committed
#    corpus (tests/fuzz/corpus/<name>: the reproducers of past findings and seeds), so every
#    build, sanitizer builds included, replays them.
#  - With HAMILTON_BUILD_FUZZERS (Clang): libFuzzer binaries fuzz_<name> under AddressSanitizer
#    and UndefinedBehaviorSanitizer, and fuzz_<name>_native built -march=native as well (the
#    AVX kernels). tests/fuzz/run_fuzzers.sh runs each for a bounded time from the corpus.
set(HAMILTON_FUZZ_HARNESSES quaternion rotation_matrix euler slerp trajectory batch georeference estimation geodesy las sbet csv csd)

foreach(name IN LISTS HAMILTON_FUZZ_HARNESSES)
  add_executable(fuzz_${name}_replay fuzz_${name}.cpp fuzz_main.cpp replay_main.cpp)
  target_link_libraries(fuzz_${name}_replay PRIVATE hamilton::hamilton)
  hamilton_set_warnings(fuzz_${name}_replay)
  add_test(NAME "fuzz corpus: ${name}"
           COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
endforeach()

if(HAMILTON_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HAMILTON_BUILD_FUZZERS needs Clang (libFuzzer); the compiler is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_custom_target(hamilton_fuzzers)
  foreach(name IN LISTS HAMILTON_FUZZ_HARNESSES)
    foreach(variant IN ITEMS "" "_native")
      set(target fuzz_${name}${variant})
      add_executable(${target} fuzz_${name}.cpp fuzz_main.cpp)
      target_link_libraries(${target} PRIVATE hamilton::hamilton)
      target_compile_options(${target} PRIVATE -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                                               -UNDEBUG)
      target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
      if(variant STREQUAL "_native")
        target_compile_options(${target} PRIVATE -march=native)
      endif()
      hamilton_set_warnings(${target})
      add_dependencies(hamilton_fuzzers ${target})
    endforeach()
  endforeach()
endif()
