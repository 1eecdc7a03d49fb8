set(HAMILTON_EXAMPLES
  algebra
  lidar_attitude
  gimbal_lock
)
foreach(name IN LISTS HAMILTON_EXAMPLES)
  add_executable(example_${name} ${name}.cpp)
  target_link_libraries(example_${name} PRIVATE hamilton::hamilton)
  hamilton_set_warnings(example_${name})
endforeach()
