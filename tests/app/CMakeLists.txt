# End-to-end tests of the `poecal` executable: each case runs the binary in a
# fresh temporary folder and checks exit code, messages and written files.
poecal_add_test(app_cli_tests
  SOURCES test_cli.cpp
  LIBS poecal::calib nlohmann_json::nlohmann_json)
target_compile_definitions(app_cli_tests PRIVATE POECAL_EXE="$<TARGET_FILE:poecal>")
add_dependencies(app_cli_tests poecal)

poecal_add_test(app_cli_urdf_tests
  SOURCES test_cli_urdf.cpp
  LIBS fmt::fmt nlohmann_json::nlohmann_json GTest::gmock)
target_compile_definitions(app_cli_urdf_tests PRIVATE POECAL_EXE="$<TARGET_FILE:poecal>")
add_dependencies(app_cli_urdf_tests poecal)
