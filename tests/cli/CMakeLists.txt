# End-to-end tests of the `poecal` executable: each case runs the binary in a
# fresh temporary folder and checks exit code, messages and written files.
# test_man_page.cpp checks docs/man/poecal.1 against the binary's --help.
poecal_add_test(cli_tests
  SOURCES test_cli.cpp test_cli_columns.cpp test_cli_data_check.cpp test_cli_fk.cpp test_cli_inputs.cpp
    test_version.cpp test_man_page.cpp test_cli_error_field.cpp test_cli_cross_validation.cpp cli_support.cpp
  LIBS poecal::io fmt::fmt nlohmann_json::nlohmann_json GTest::gmock)
find_program(POECAL_PDFTOTEXT pdftotext REQUIRED)
target_compile_definitions(cli_tests PRIVATE POECAL_EXE="$<TARGET_FILE:poecal>" POECAL_PDFTOTEXT="${POECAL_PDFTOTEXT}")
add_dependencies(cli_tests poecal)

# Crash-safe output (SIGKILL during demo), --force, locale, and byte-identical reruns.
poecal_add_test(cli_reliability_tests
  SOURCES test_output_safety.cpp test_reproducibility.cpp test_numerical_guards.cpp cli_support.cpp
  LIBS poecal::io nlohmann_json::nlohmann_json)
target_compile_definitions(cli_reliability_tests PRIVATE POECAL_EXE="$<TARGET_FILE:poecal>")
add_dependencies(cli_reliability_tests poecal)

poecal_add_test(cli_urdf_tests
  SOURCES test_cli_urdf.cpp test_cli_urdf_paths.cpp test_cli_export.cpp test_cli_compliance.cpp cli_support.cpp
  LIBS fmt::fmt nlohmann_json::nlohmann_json GTest::gmock)
target_compile_definitions(cli_urdf_tests PRIVATE POECAL_EXE="$<TARGET_FILE:poecal>")
add_dependencies(cli_urdf_tests poecal)

# `poecal compare`: files, agreement with simulate + calibrate, reruns, bad input.
poecal_add_test(cli_compare_tests
  SOURCES test_compare.cpp cli_support.cpp
  LIBS fmt::fmt nlohmann_json::nlohmann_json GTest::gmock)
target_compile_definitions(cli_compare_tests PRIVATE POECAL_EXE="$<TARGET_FILE:poecal>")
add_dependencies(cli_compare_tests poecal)
