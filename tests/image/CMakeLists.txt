poecal_add_test(image_tests
  SOURCES test_png.cpp test_colormap.cpp
  LIBS poecal::image GTest::gmock)
