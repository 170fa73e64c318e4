# poecal::estimate: identification (TIM, MIM, ML, robust, the baselines) and its
# solver, identifiability, registration, statistics, the statistical floor,
# simulation, inverse kinematics, pose planning and the method study.
add_library(poecal_estimate
  src/baseline_identification.cpp
  src/baseline_models.cpp
  src/calibration.cpp
  src/calibration_report.cpp
  src/compliance.cpp
  src/cross_validation.cpp
  src/data_check.cpp
  src/group_solve.cpp
  src/identifiability_hint.cpp
  src/identification.cpp
  src/identifier.cpp
  src/identifier_identifiability.cpp
  src/identifier_robust.cpp
  src/inverse_kinematics.cpp
  src/iteration_control.cpp
  src/least_squares.cpp
  src/method.cpp
  src/method_study.cpp
  src/method_study_report.cpp
  src/method_study_summary.cpp
  src/observability.cpp
  src/outliers.cpp
  src/options_validation.cpp
  src/pose_plan.cpp
  src/registered_calibration.cpp
  src/registration.cpp
  src/residual_rows.cpp
  src/robust_weights.cpp
  src/simulation.cpp
  src/statistical_floor.cpp
  src/statistics.cpp
)
poecal_library(poecal_estimate estimate)
target_include_directories(poecal_estimate PRIVATE src)
target_link_libraries(poecal_estimate PUBLIC poecal::core)
