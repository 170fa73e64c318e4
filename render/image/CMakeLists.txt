# poecal::image: images in cairo's ARGB32 layout, their PNG files (libpng, the
# same bytes for the same pixels) and their comparison. No cairo, no GL: the
# renderer, the reports and the tests all use it.

add_library(poecal_image
  src/colormap.cpp
  src/image.cpp
  src/image_compare.cpp
  src/large_allocation.cpp
  src/png_data.cpp
  src/png_decode.cpp
  src/png_encode.cpp
)
poecal_library(poecal_image image)
target_link_libraries(poecal_image PRIVATE PkgConfig::POECAL_LIBPNG fmt::fmt ZLIB::ZLIB)
