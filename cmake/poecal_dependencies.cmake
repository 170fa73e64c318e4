# What poecal's libraries link, found the same way by the build and by an
# installed package (poecalConfig.cmake). The includer defines
# poecal_find_package: find_package(... REQUIRED) in the build,
# find_dependency in the package.
poecal_find_package(Eigen3 3.4 NO_MODULE)
poecal_find_package(fmt)
poecal_find_package(nlohmann_json 3.10)
poecal_find_package(urdfdom)
poecal_find_package(assimp)
poecal_find_package(PkgConfig)
# poecal::image inflates the PDF writer's own streams with zlib.
poecal_find_package(ZLIB)
# The URDF joint-graph check reads the XML with tinyxml, as urdfdom does.
pkg_check_modules(POECAL_TINYXML REQUIRED IMPORTED_TARGET tinyxml)
pkg_check_modules(POECAL_LIBPNG REQUIRED IMPORTED_TARGET libpng)
# GLOBAL: the plotting tests include the reports' internal headers and need cairo too.
pkg_check_modules(POECAL_CAIRO REQUIRED IMPORTED_TARGET GLOBAL pangocairo cairo)
