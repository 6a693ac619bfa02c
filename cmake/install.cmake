# `cmake --install build --prefix P`: the executable, the static libraries, the public tier's
# headers (include/campelo/*.h, which include no internal header; the layers' own headers are
# not installed), and a CMake package so that `find_package(campelo CONFIG)` gives
# `campelo::campelo`.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CAMPELO_LIBRARIES campelo_core campelo_render campelo_calibrate campelo_evaluate
  campelo_survey campelo_notebooks_export)
install(TARGETS campelo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The loadable modules (core/module_loader.h), found by the executable at ../lib/campelo/.
install(TARGETS campelo_image_io campelo_window LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/campelo)
# campelo_warnings is linked privately (link-only, no flags reach a consumer), but a static
# library's private links must be in the export set.
install(TARGETS ${CAMPELO_LIBRARIES} campelo_api campelo_warnings EXPORT campelo-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/campelo/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/campelo
  FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/generated/campelo/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/campelo)

set(CAMPELO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/campelo)
install(EXPORT campelo-targets NAMESPACE campelo:: DESTINATION ${CAMPELO_CMAKE_DIR})
configure_package_config_file(cmake/campelo-config.cmake.in
  ${PROJECT_BINARY_DIR}/campelo-config.cmake INSTALL_DESTINATION ${CAMPELO_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/campelo-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/campelo-config.cmake
  ${PROJECT_BINARY_DIR}/campelo-config-version.cmake DESTINATION ${CAMPELO_CMAKE_DIR})
