#include "poecal/estimate/data_check.hpp"

#include "poecal/core/error.hpp"
#include "poecal/estimate/registration.hpp"

#include <Eigen/Geometry>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace poecal {

namespace {

/// The rotation the file meant: with `scalar_last` the values read as
/// (w,x,y,z) were (x,y,z,w); without, those read as (x,y,z,w) were (w,x,y,z).
Mat3 requaternion(const Mat3& R, bool scalar_last) {
  const Eigen::Quaterniond q(R);
  const Eigen::Quaterniond meant = scalar_last ? Eigen::Quaterniond(q.z(), q.w(), q.x(), q.y())
                                               : Eigen::Quaterniond(q.x(), q.y(), q.z(), q.w());
  return meant.normalized().toRotationMatrix();
}

void scale_positions(MeasurementSet& data, double s) {
  for (SE3& T : data.poses) T.p *= s;
  for (SmrPoints& t : data.smr)
    for (Vec3& p : t) p *= s;
  for (Vec3& p : data.points) p *= s;
}

void scale_joints(MeasurementSet& data, const Model& nominal, JointType type, double s) {
  for (int i = 0; i < data.dof(); ++i)
    if (nominal.joints[static_cast<std::size_t>(i)].type == type) data.joints.row(i) *= s;
}

ReadingFit fit_at(const Model& nominal, const MeasurementSet& data, const Registration& r) {
  ReadingFit f;
  f.rms = std::sqrt(registration_cost(nominal, data, r) / static_cast<double>(std::max<std::size_t>(1, data.size())));
  f.registered = std::isfinite(f.rms);
  if (f.registered) f.errors = summarize(pose_errors(registered_model(nominal, r), data));
  return f;
}

/// At the closed-form start, and with `refine` at Gauss-Newton's optimum when
/// it converges (a misread file often keeps it from converging).
ReadingFit fit(const Model& nominal, const MeasurementSet& data, bool refine) {
  ReadingFit f;
  try {
    const Registration start = registration_start(nominal, data);
    f = fit_at(nominal, data, start);
    if (refine && f.registered) {
      try {
        f = fit_at(nominal, data, register_frames(nominal, data));
      } catch (const NotIdentifiableError&) {
        f.converged = false;
      }
    }
  } catch (const NotIdentifiableError&) {
    f.registered = false;  // the reading is no explanation
  }
  return f;
}

/// The RMS distance of the measured positions from their mean.
double position_spread(const MeasurementSet& data) {
  Vec3 mean = Vec3::Zero();
  for (const SE3& T : data.poses) mean += T.p;
  mean /= static_cast<double>(std::max<std::size_t>(1, data.size()));
  double sum = 0;
  for (const SE3& T : data.poses) sum += (T.p - mean).squaredNorm();
  return std::sqrt(sum / static_cast<double>(std::max<std::size_t>(1, data.size())));
}

void rank(std::vector<ReadingFit>& fits) {
  std::stable_sort(fits.begin(), fits.end(), [](const ReadingFit& a, const ReadingFit& b) { return a.rms < b.rms; });
}

std::string joint_name(int i) { return fmt::format("q{}", i + 1); }

/// Three significant digits, without an exponent: 0.00312, 5.98, 1790.
std::string figure(double v) { return v >= 100 ? fmt::format("{:.0f}", v) : fmt::format("{:.3g}", v); }

std::string residuals(const ReadingFit& f) {
  std::string s = figure(f.errors.position.rms * 1e3) + " mm";
  if (f.errors.orientation) s += " and " + figure(f.errors.orientation->rms * 1e3) + " mrad";
  return s + " RMS";
}

}  // namespace

double DataCheck::ratio() const {
  if (readings.empty() || !readings.front().registered) return 0;
  const double best = readings.front().rms;
  if (!given.registered) return best < kPlausibleSpread * spread ? std::numeric_limits<double>::infinity() : 0;
  if (best == 0) return given.rms == 0 ? 1 : std::numeric_limits<double>::infinity();
  return given.rms / best;
}

std::vector<Reading> candidate_readings(const Model& nominal, const MeasurementSet& data) {
  std::vector<Reading> r;
  if (data.kind == MeasurementKind::pose)
    r.insert(r.end(),
             {{Misreading::quaternion_scalar_last}, {Misreading::quaternion_scalar_first}, {Misreading::inverted}});
  if (std::any_of(nominal.joints.begin(), nominal.joints.end(),
                  [](const Joint& j) { return j.type == JointType::revolute; }))
    r.push_back({Misreading::degrees});
  r.push_back({Misreading::millimetres});
  const int n = data.dof();
  for (int i = 0; i < n; ++i) r.push_back({Misreading::joint_sign, i});
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) r.push_back({Misreading::joints_swapped, i, j});
  if (n > 2) r.push_back({Misreading::joints_reversed});
  return r;
}

MeasurementSet reread(const Model& nominal, const MeasurementSet& data, const Reading& reading) {
  MeasurementSet d = data;
  switch (reading.misreading) {
    case Misreading::quaternion_scalar_last:
    case Misreading::quaternion_scalar_first:
      for (SE3& T : d.poses) T.R = requaternion(T.R, reading.misreading == Misreading::quaternion_scalar_last);
      break;
    case Misreading::degrees: scale_joints(d, nominal, JointType::revolute, std::numbers::pi / 180); break;
    case Misreading::millimetres:
      scale_positions(d, 1e-3);
      scale_joints(d, nominal, JointType::prismatic, 1e-3);
      break;
    case Misreading::inverted:
      for (SE3& T : d.poses) T = T.inverse();
      break;
    case Misreading::joint_sign: d.joints.row(reading.joint) *= -1; break;
    case Misreading::joints_swapped: d.joints.row(reading.joint).swap(d.joints.row(reading.other)); break;
    case Misreading::joints_reversed: d.joints = data.joints.colwise().reverse(); break;
  }
  return d;
}

DataCheck check_data(const Model& nominal, const MeasurementSet& data) {
  // The closed-form start ranks every reading in a few linear solves; Gauss-
  // Newton, which a wrong reading can keep busy for all its iterations, refines
  // the file as given and the leading readings only.
  constexpr std::size_t kRefined = 3;
  check_joint_count(data, nominal);
  DataCheck check;
  check.spread = position_spread(data);
  check.given = fit(nominal, data, true);
  for (const Reading& r : candidate_readings(nominal, data)) {
    check.readings.push_back(fit(nominal, reread(nominal, data, r), false));
    check.readings.back().reading = r;
  }
  rank(check.readings);
  for (std::size_t k = 0; k < std::min(kRefined, check.readings.size()) && check.readings[k].registered; ++k) {
    const Reading r = *check.readings[k].reading;
    check.readings[k] = fit(nominal, reread(nominal, data, r), true);
    check.readings[k].reading = r;
  }
  rank(check.readings);
  return check;
}

std::string describe(const Reading& r) {
  switch (r.misreading) {
    case Misreading::quaternion_scalar_last:
      return "read with the quaternion's scalar last (the columns named qw,qx,qy,qz holding qx,qy,qz,qw)";
    case Misreading::quaternion_scalar_first:
      return "read with the quaternion's scalar first (the columns named qx,qy,qz,qw holding qw,qx,qy,qz)";
    case Misreading::degrees: return "read with the revolute joints in degrees";
    case Misreading::millimetres: return "read in millimetres";
    case Misreading::inverted: return "read as the inverse transforms (the measurement frame in the tool's)";
    case Misreading::joint_sign: return fmt::format("read with {} negated", joint_name(r.joint));
    case Misreading::joints_swapped:
      return fmt::format("read with columns {} and {} swapped", joint_name(r.joint), joint_name(r.other));
    case Misreading::joints_reversed: return "read with the joint columns in reverse order";
  }
  return {};
}

std::string remedy(const Reading& r) {
  switch (r.misreading) {
    case Misreading::quaternion_scalar_last:
    case Misreading::quaternion_scalar_first:
      return "rename the header's quaternion columns to the order the values are in, or reorder the columns";
    case Misreading::degrees: return "give --angle-unit deg, or write the joint headers as q1[deg], ...";
    case Misreading::millimetres: return "give --length-unit mm, or write the position headers as x[mm], ...";
    case Misreading::inverted: return "invert each row's transform, so that it is the tool in the measurement frame";
    case Misreading::joint_sign:
      return fmt::format("negate column {}, or reverse joint {}'s axis in the model", joint_name(r.joint), r.joint + 1);
    case Misreading::joints_swapped:
      return fmt::format("swap the header names {} and {}", joint_name(r.joint), joint_name(r.other));
    case Misreading::joints_reversed: return "rename the joint columns q1..qn in the order the values are in";
  }
  return {};
}

std::string as_read(const ReadingFit& given, const std::string& stage) {
  if (!given.registered) return "the nominal model cannot be registered to the data as read";
  if (!given.converged)
    return fmt::format("registration does not converge on the data as read ({} from its closed-form start)",
                       residuals(given));
  return fmt::format("{}, the residuals are {}", stage, residuals(given));
}

void throw_misreading(const MeasurementSet& data, const std::string& as_read, const ReadingFit& better) {
  throw InputError(fmt::format("{}: {}; {} they would be {}: {}", data.source, as_read, describe(*better.reading),
                               residuals(better), remedy(*better.reading)));
}

void stop_on_misreading(const MeasurementSet& data, const DataCheck& check) {
  if (check.ratio() >= kMisreadingRatio)
    throw_misreading(data, as_read(check.given, "with the nominal model registered to the data"),
                     check.readings.front());
}

}  // namespace poecal
