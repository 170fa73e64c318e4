// Internal: the bundled demo data set (assets/demo/), compiled into the library.
#pragma once

#include <string_view>

namespace poecal::pipeline {

inline constexpr std::string_view kDemoCalibrationName = "assets/demo/ur5_calibration.csv";
inline constexpr std::string_view kDemoVerificationName = "assets/demo/ur5_verification.csv";
inline constexpr std::string_view kDemoActualName = "assets/demo/ur5_actual.json";

std::string_view demo_calibration_csv();
std::string_view demo_verification_csv();
std::string_view demo_actual_json();  // the simulated truth the data was made with

}  // namespace poecal::pipeline
