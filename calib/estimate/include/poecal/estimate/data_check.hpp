// The data check (docs/measurement-files.md, The data check): the classic
// mistakes of a measurement file tried on its data, each reading ranked by how
// well the registered nominal model explains it.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/core/model.hpp"
#include "poecal/estimate/statistics.hpp"

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace poecal {

/// How a file may have been misread: what its columns really hold.
enum class Misreading {
  quaternion_scalar_last,   // the columns read as qw,qx,qy,qz hold qx,qy,qz,qw
  quaternion_scalar_first,  // the columns read as qx,qy,qz,qw hold qw,qx,qy,qz
  degrees,                  // revolute joint values in degrees, read as radians
  millimetres,              // positions (and prismatic joints) in mm, read as m
  inverted,                 // each pose is the measurement frame in the tool's
  joint_sign,               // one joint's values negated
  joints_swapped,           // two joint columns hold each other's joint
  joints_reversed,          // the joint columns in reverse order
};

struct Reading {
  Misreading misreading = Misreading::degrees;
  int joint = 0, other = 0;  // 0-based: joint_sign's joint, joints_swapped's pair
};

/// How well the nominal model, registered to the data (register_frames),
/// explains one reading of them.
struct ReadingFit {
  std::optional<Reading> reading;  // empty: the file as it was read
  bool registered = false;         // false: the registration failed
  bool converged = true;           // false: at the closed-form start, Gauss-Newton did not converge
  /// sqrt(registration cost / poses): position residuals with the rotations
  /// weighed by kRegistrationLever (m); infinite when not registered.
  double rms = std::numeric_limits<double>::infinity();
  SetStatistics errors;  // of the registered nominal model
};

/// When the file as given cannot be registered at all, a reading explains it
/// only with residuals below this fraction of the measured positions' spread.
inline constexpr double kPlausibleSpread = 0.05;

struct DataCheck {
  ReadingFit given;
  std::vector<ReadingFit> readings;  // every other reading tried, best first
  double spread = 0;                 // RMS distance of the measured positions from their mean (m)
  /// given.rms over the best reading's: 0 without a registered reading;
  /// infinite when only the readings register (and plausibly, kPlausibleSpread).
  double ratio() const;
};

/// A reading that explains the data this many times better than the file as
/// given is taken for the file's mistake: the run stops (InputError).
inline constexpr double kMisreadingRatio = 10;
/// A reading this much better at registration is tried again after
/// identification, where the kinematic errors no longer hide it. Clean data,
/// real or simulated, rank every reading at least 4 times worse than the file
/// (tests/estimate/test_data_check.cpp).
inline constexpr double kSuspectRatio = 1.5;

/// The readings that apply to the data's kind and the model's joints.
std::vector<Reading> candidate_readings(const Model& nominal, const MeasurementSet& data);

/// The data as `reading` says the file should have been read; they have one
/// joint column per joint of the model (check_joint_count).
MeasurementSet reread(const Model& nominal, const MeasurementSet& data, const Reading& reading);

/// The file as given and every candidate reading, registered and ranked.
DataCheck check_data(const Model& nominal, const MeasurementSet& data);

/// "read with the quaternion's scalar last (the columns hold qx,qy,qz,qw)".
std::string describe(const Reading& reading);
/// What the user changes: "give --angle-unit deg (or a header q1[deg], ...)".
std::string remedy(const Reading& reading);

/// "<stage>, the residuals are 5.98 mm and 1790 mrad RMS", or why there are none.
std::string as_read(const ReadingFit& given, const std::string& stage);

/// The InputError that names the mistake: `file: <as_read>; <reading> they
/// would be 3.96 mm and 3.1 mrad RMS: <remedy>`.
[[noreturn]] void throw_misreading(const MeasurementSet& data, const std::string& as_read, const ReadingFit& better);

/// Throws throw_misreading when the best reading beats the file as given by
/// kMisreadingRatio.
void stop_on_misreading(const MeasurementSet& data, const DataCheck& check);

}  // namespace poecal
