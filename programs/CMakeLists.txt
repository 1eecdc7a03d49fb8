# hamilton's command-line programs: hamilton-georeference (docs/command_line.md). They need
# nothing beyond hamilton's own dependencies (Eigen, threads).
add_executable(hamilton-georeference
  hamilton-georeference/main.cpp
  hamilton-georeference/usage.cpp)
target_link_libraries(hamilton-georeference PRIVATE hamilton::hamilton)
hamilton_set_warnings(hamilton-georeference)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # Lets the compiler vectorise hamilton's loops with square roots and divisions (changes no result).
  target_compile_options(hamilton-georeference PRIVATE -fno-math-errno -fno-trapping-math)
endif()
if(HAMILTON_INSTALL)
  install(TARGETS hamilton-georeference RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
