poecal_add_test(calib_tests
  SOURCES
    test_lie.cpp
    test_minimal_model.cpp
    test_identification.cpp
    test_simulation.cpp
    test_measurement_csv.cpp
    test_model_file.cpp
    test_numbers.cpp
    test_joint_limits.cpp
  LIBS poecal::calib GTest::gmock)
