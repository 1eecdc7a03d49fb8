include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/hamilton
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")

install(TARGETS hamilton EXPORT hamiltonTargets)

set(HAMILTON_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/hamilton)

install(EXPORT hamiltonTargets
  NAMESPACE hamilton::
  DESTINATION ${HAMILTON_CMAKE_DIR})

configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/hamiltonConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hamiltonConfig.cmake
  INSTALL_DESTINATION ${HAMILTON_CMAKE_DIR})

write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/hamiltonConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMajorVersion
  ARCH_INDEPENDENT)

install(FILES
  ${PROJECT_BINARY_DIR}/hamiltonConfig.cmake
  ${PROJECT_BINARY_DIR}/hamiltonConfigVersion.cmake
  DESTINATION ${HAMILTON_CMAKE_DIR})

configure_file(${PROJECT_SOURCE_DIR}/cmake/hamilton.pc.in
  ${PROJECT_BINARY_DIR}/hamilton.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/hamilton.pc
  DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)
