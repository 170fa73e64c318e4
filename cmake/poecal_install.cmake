# `cmake --install`: the program, its data, docs and man page (component
# runtime), and the libraries as a CMake package (component development).
include(CMakePackageConfigHelpers)

install(TARGETS poecal RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# The UR5's .dae originals (7 MB) stay in the source tree: the renderer draws
# the PLY files made from them.
install(DIRECTORY assets/meshes assets/demo DESTINATION ${POECAL_INSTALL_DATADIR} COMPONENT runtime
  PATTERN generate.py EXCLUDE PATTERN convert.py EXCLUDE PATTERN ur_description EXCLUDE)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
# docs/ beside README.md, as in the repository, so that the README's links hold.
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime
  PATTERN make_figures.sh EXCLUDE PATTERN man EXCLUDE)
install(DIRECTORY examples DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT development USE_SOURCE_PERMISSIONS)

set(POECAL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/poecal)
install(EXPORT poecalTargets NAMESPACE poecal:: DESTINATION ${POECAL_CMAKE_DIR} COMPONENT development)
configure_package_config_file(cmake/poecalConfig.cmake.in ${PROJECT_BINARY_DIR}/poecalConfig.cmake
  INSTALL_DESTINATION ${POECAL_CMAKE_DIR} PATH_VARS POECAL_INSTALL_DATADIR)
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/poecalConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/poecalConfig.cmake ${PROJECT_BINARY_DIR}/poecalConfigVersion.cmake
  cmake/poecal_dependencies.cmake DESTINATION ${POECAL_CMAKE_DIR} COMPONENT development)

# Debian installs man pages gzipped; -n keeps the time stamp out: the same bytes every build.
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/poecal.1.gz
  COMMAND gzip -9n -c ${PROJECT_SOURCE_DIR}/docs/man/poecal.1 > ${PROJECT_BINARY_DIR}/poecal.1.gz
  DEPENDS ${PROJECT_SOURCE_DIR}/docs/man/poecal.1)
add_custom_target(poecal_man_page ALL DEPENDS ${PROJECT_BINARY_DIR}/poecal.1.gz)
install(FILES ${PROJECT_BINARY_DIR}/poecal.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
