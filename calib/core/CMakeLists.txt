# poecal::core: Lie group, robot models (POE, DH/MDH, built-in robots),
# auxiliary frames, the minimal model and its identification Jacobian,
# Jacobian checks by central differences,
# measurement data, rigid bodies, joint limits, seeded random numbers.
add_library(poecal_core
  src/auxiliary_frames.cpp
  src/builtin_robots.cpp
  src/compliance.cpp
  src/dependency_versions.cpp
  src/jacobian_check.cpp
  src/joint_limits.cpp
  src/kinematics.cpp
  src/magnify.cpp
  src/measurement.cpp
  src/minimal_model.cpp
  src/minimal_model_compliance.cpp
  src/model.cpp
  src/rigid_body.cpp
)
poecal_library(poecal_core core)
target_link_libraries(poecal_core PUBLIC Eigen3::Eigen fmt::fmt)
