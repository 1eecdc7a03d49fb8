set(HAMILTON_EXAMPLES
  algebra
  lidar_attitude
  gimbal_lock
  rotations
  georeference
  uncertainty
)
foreach(name IN LISTS HAMILTON_EXAMPLES)
  add_executable(example_${name} ${name}.cpp)
  target_link_libraries(example_${name} PRIVATE hamilton::hamilton)
  hamilton_set_warnings(example_${name})
  # Lets GCC and Clang vectorise hamilton's loops with square roots and divisions
  # (benchmarks/README.md); changes no result.
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(example_${name} PRIVATE -fno-math-errno -fno-trapping-math)
  endif()
endforeach()
