poecal_add_test(core_tests
  SOURCES
    test_compliance.cpp
    test_jacobian_check.cpp
    test_joint_limits.cpp
    test_kinematics.cpp
    test_lie.cpp
    test_minimal_model.cpp
  LIBS poecal::io GTest::gmock)
