poecal_add_test(image_tests
  SOURCES test_png.cpp test_colormap.cpp test_large_allocation.cpp
  LIBS poecal::image GTest::gmock)
