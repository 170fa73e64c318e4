poecal_add_test(calib_tests
  SOURCES
    test_lie.cpp
    test_minimal_model.cpp
    test_identification.cpp
    test_baselines.cpp
    test_damping.cpp
    test_robust.cpp
    test_floor.cpp
    test_observability.cpp
    test_inverse_kinematics.cpp
    test_pose_plan.cpp
    test_model_export.cpp
    test_simulation.cpp
    test_measurement_csv.cpp
    test_model_file.cpp
    test_numbers.cpp
    test_joint_limits.cpp
    test_urdf_model.cpp
    test_urdf_export.cpp
    test_urdf_paths.cpp
    test_urdf_tree.cpp
    test_registration.cpp
    test_method_study.cpp
    test_rigid_body.cpp
    test_reference.cpp
    test_tiago_points.cpp
  LIBS poecal::calib GTest::gmock nlohmann_json::nlohmann_json)
# The baselines' models are internal to the library; their tests read them directly.
target_include_directories(calib_tests PRIVATE ${PROJECT_SOURCE_DIR}/calib/src)
target_link_libraries(calib_tests PRIVATE nlohmann_json::nlohmann_json)
