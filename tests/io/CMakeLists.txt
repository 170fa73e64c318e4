poecal_add_test(io_tests
  SOURCES
    test_measurement_columns.cpp
    test_measurement_csv.cpp
    test_model_export.cpp
    test_model_file.cpp
    test_model_masses.cpp
    test_numbers.cpp
    test_urdf_export.cpp
    test_urdf_model.cpp
    test_urdf_paths.cpp
    test_urdf_tree.cpp
    test_urdf_update.cpp
    test_urdf_visuals.cpp
    test_ur_kinematics.cpp
  LIBS poecal::pipeline GTest::gmock nlohmann_json::nlohmann_json)
