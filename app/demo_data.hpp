// The bundled demo data set (assets/demo/), compiled into the executable.
#pragma once

#include <string_view>

namespace poecal::app {

inline constexpr std::string_view kDemoCalibrationName = "assets/demo/ur5_calibration.csv";
inline constexpr std::string_view kDemoVerificationName = "assets/demo/ur5_verification.csv";

std::string_view demo_calibration_csv();
std::string_view demo_verification_csv();

}  // namespace poecal::app
