add_library(poecal_calib
  src/auxiliary_frames.cpp
  src/baseline_identification.cpp
  src/baseline_models.cpp
  src/builtin_robots.cpp
  src/calibration.cpp
  src/identification.cpp
  src/iteration_control.cpp
  src/identifiability_hint.cpp
  src/inverse_kinematics.cpp
  src/joint_limits.cpp
  src/least_squares.cpp
  src/measurement_csv.cpp
  src/method_study.cpp
  src/method_study_json.cpp
  src/method_study_summary.cpp
  src/minimal_model.cpp
  src/model.cpp
  src/model_export.cpp
  src/model_file.cpp
  src/observability.cpp
  src/pose_plan.cpp
  src/numbers.cpp
  src/registered_calibration.cpp
  src/registration.cpp
  src/reference.cpp
  src/residual_rows.cpp
  src/rigid_body.cpp
  src/robust_weights.cpp
  src/statistical_floor.cpp
  src/result_json.cpp
  src/simulation.cpp
  src/statistics.cpp
  src/urdf_export.cpp
  src/urdf_joint_graph.cpp
  src/urdf_meshes.cpp
  src/urdf_model.cpp
)
add_library(poecal::calib ALIAS poecal_calib)
target_include_directories(poecal_calib PUBLIC include)
target_link_libraries(poecal_calib
  PUBLIC Eigen3::Eigen fmt::fmt
  PRIVATE nlohmann_json::nlohmann_json urdfdom::urdfdom_model poecal_warnings)
