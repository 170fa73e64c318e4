poecal_add_test(estimate_tests
  SOURCES
    test_baselines.cpp
    test_damping.cpp
    test_compliance_calibration.cpp
    test_cross_validation.cpp
    test_data_check.cpp
    test_floor.cpp
    test_identification.cpp
    test_inverse_kinematics.cpp
    test_method_study.cpp
    test_observability.cpp
    test_outliers.cpp
    test_pose_plan.cpp
    test_registration.cpp
    test_rigid_body.cpp
    test_robust.cpp
    test_simulation.cpp
    test_statistics.cpp
    test_tiago_points.cpp
  LIBS poecal::pipeline GTest::gmock)
# The baselines' models and the robust weights are internal to the library;
# their tests read them directly.
target_include_directories(estimate_tests PRIVATE ${PROJECT_SOURCE_DIR}/calib/estimate/src)
