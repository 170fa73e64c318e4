poecal_add_test(render_tests
  SOURCES
    render_test_support.cpp
    test_mesh_loading.cpp
    test_builtin_meshes.cpp
    test_images.cpp
    test_composite.cpp
    test_screen_rectangle.cpp
    test_primitives.cpp
    test_markers.cpp
    test_outline.cpp
    test_floor.cpp
    test_label.cpp
    test_ur5_look.cpp
  LIBS poecal::render poecal::pipeline GTest::gmock)
# the compositor is private to the library, tested without a GL context
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/render/src)

if(POECAL_BUILD_BENCHMARKS)
  # Not a test: prints milliseconds per frame (README, Renders).
  add_executable(render_bench bench_render.cpp)
  target_link_libraries(render_bench PRIVATE poecal::pipeline poecal_warnings)
  # Not a test: how assets/meshes/ur5_ros's PLY files were made (their README).
  add_executable(mesh_to_ply mesh_to_ply.cpp)
  target_link_libraries(mesh_to_ply PRIVATE poecal::render poecal_warnings)
endif()
