# `cpack -G DEB` in the build folder: poecal_<version>_<arch>.deb, the program
# with its meshes, demo data, docs and man page, and poecal-dev_<version>_<arch>.deb,
# the static libraries, headers and CMake package.
set(CPACK_PACKAGE_NAME poecal)
set(CPACK_PACKAGE_VENDOR "poecal")
set(CPACK_PACKAGE_CONTACT "poecal developers <poecal@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "kinematic calibration of serial robots (product of exponentials)")
set(CPACK_PACKAGE_DESCRIPTION
  "poecal calibrates serial robots from measurement files with the minimal product-of-exponentials model and writes the calibrated model, result.json, offscreen renders and a PDF report.")
set(CPACK_PACKAGE_INSTALL_DIRECTORY poecal)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME poecal)
# Depends: the shared libraries the program links (dpkg-shlibdeps), and what
# it opens at run time: libOSMesa (dlopen) and the DejaVu fonts (fontconfig).
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "libosmesa6, fonts-dejavu-core")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME poecal-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
  "poecal (= ${PROJECT_VERSION}), cmake, pkg-config, libeigen3-dev, libfmt-dev, nlohmann-json3-dev, liburdfdom-dev, libtinyxml-dev, libassimp-dev, libosmesa6-dev, libcairo2-dev, libpango1.0-dev, libpng-dev, zlib1g-dev")
include(CPack)
