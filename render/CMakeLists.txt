# poecal::render: offscreen OSMesa rendering of scenes (robots as link
# placements with their meshes, tool triads, markers) through assimp meshes,
# into images of poecal::image.
add_subdirectory(image)

pkg_check_modules(OSMESA REQUIRED osmesa)

add_library(poecal_render
  src/assets.cpp
  src/camera.cpp
  src/dependency_versions.cpp
  src/draw_list.cpp
  src/floor.cpp
  src/floor_pass.cpp
  src/gl_functions.cpp
  src/gpu_mesh.cpp
  src/mesh_loader.cpp
  src/osmesa_context.cpp
  src/primitives.cpp
  src/composite.cpp
  src/outline.cpp
  src/renderer.cpp
  src/screen_rectangle.cpp
  src/shaders.cpp
)
poecal_library(poecal_render render)
# Renderer::Impl holds types of the file's anonymous namespace, which GCC warns
# about (-Wsubobject-linkage) in any file but the one compiled.
set_source_files_properties(src/renderer.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(poecal_render PRIVATE src)
target_include_directories(poecal_render PRIVATE ${OSMESA_INCLUDE_DIRS})
# Built-in robots name their meshes "assets://..." (src/assets.cpp says where they are looked for).
target_compile_definitions(poecal_render PRIVATE
  POECAL_INSTALL_DATADIR="${POECAL_INSTALL_DATADIR}"
  POECAL_FULL_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/poecal"
  POECAL_SOURCE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
# libOSMesa is opened with dlopen when the first renderer is made (src/gl.hpp):
# only its headers are needed at build time.
target_link_libraries(poecal_render
  PUBLIC poecal::core poecal::image
  PRIVATE assimp::assimp ${CMAKE_DL_LIBS} fmt::fmt)
