// The error field's data: written into result.json by calibrate, read back
// from it by `render --result`. A file older than the keys is an input error
// that names the missing key (the error vectors only when arrows are drawn).
#include "poecal/core/error.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/pipeline/error_field.hpp"
#include "poecal/pipeline/result_record.hpp"
#include "poecal/record/result_json.hpp"

#include <fmt/format.h>

#include <tuple>

namespace poecal::pipeline {

namespace {

ErrorFieldData::Set field_set_data(const record::SetResult& s, std::string_view name) {
  const std::size_t n = s.per_pose_before.position_m.size();
  if (s.measured_position_m.empty() && n > 0)
    throw InputError(fmt::format("result.json has no '{}.per_pose.{}' (written since the error-field figure): "
                                 "calibrate again to draw it",
                                 name, record::kMeasuredPositionKey));
  if (s.measured_position_m.size() != n || s.per_pose_after.position_m.size() != n)
    throw InputError(fmt::format("result.json: '{}.per_pose' has {} measured positions for {} errors before and {} "
                                 "after calibration",
                                 name, s.measured_position_m.size(), n, s.per_pose_after.position_m.size()));
  ErrorFieldData::Set out;
  out.positions.reserve(n);
  for (const auto& p : s.measured_position_m) out.positions.emplace_back(p[0], p[1], p[2]);
  out.before = s.per_pose_before.position_m;
  out.after = s.per_pose_after.position_m;
  for (const auto& [errors, vectors, when] : {std::tuple{&s.per_pose_before, &out.before_vector, "before"},
                                              std::tuple{&s.per_pose_after, &out.after_vector, "after"}}) {
    if (!errors->position_vector_m.empty() && errors->position_vector_m.size() != n)
      throw InputError(fmt::format("result.json: '{}.per_pose.{}' has {} error vectors for {} errors", name, when,
                                   errors->position_vector_m.size(), n));
    for (const auto& v : errors->position_vector_m) vectors->emplace_back(v[0], v[1], v[2]);
  }
  return out;
}

std::optional<record::RepresentativePose> field_representative(const MeasurementSet& set,
                                                               const std::vector<double>& errors_before) {
  if (set.size() == 0) return std::nullopt;
  const std::size_t k = median_error_pose(errors_before);
  const Eigen::VectorXd q = set.joints.col(static_cast<Eigen::Index>(k));
  return record::RepresentativePose{static_cast<int>(k) + 1, {q.begin(), q.end()}};
}

void add_field_set(record::SetResult& s, const MeasurementSet& set) {
  s.measured_position_m.clear();
  for (const SE3& pose : set.poses) s.measured_position_m.push_back({pose.p.x(), pose.p.y(), pose.p.z()});
  s.representative_pose = field_representative(set, s.per_pose_before.position_m);
}

}  // namespace

void add_error_field_data(record::ResultRecord& record, const MeasurementSet& calibration,
                          const MeasurementSet* verification) {
  add_field_set(record.calibration, calibration);
  if (record.verification && verification) add_field_set(*record.verification, *verification);
}

ErrorFieldData error_field_data(const record::ResultRecord& record, Model calibrated) {
  ErrorFieldData data;
  data.calibration = field_set_data(record.calibration, "calibration");
  if (record.verification) data.verification = field_set_data(*record.verification, "verification");
  const record::SetResult& shown = record.verification ? *record.verification : record.calibration;
  const std::string_view name = record.verification ? "verification" : "calibration";
  if (!shown.representative_pose)
    throw InputError(fmt::format("result.json has no '{}.{}' (written since the error-field figure): calibrate "
                                 "again to draw it",
                                 name, record::kRepresentativePoseKey));
  const std::vector<double>& q = shown.representative_pose->joints;
  if (static_cast<int>(q.size()) != calibrated.dof())
    throw InputError(fmt::format("result.json: '{}.{}' has {} joint values, but the calibrated model '{}' has {} "
                                 "joints",
                                 name, record::kRepresentativePoseKey, q.size(), calibrated.name, calibrated.dof()));
  data.q = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
  data.robot = std::move(calibrated);
  return data;
}

ErrorFieldData error_field_data(const CalibrationResult& result, const MeasurementSet& calibration,
                                const MeasurementSet* verification) {
  record::ResultRecord record = result_record(result);
  add_error_field_data(record, calibration, verification);
  return error_field_data(record, parse_model_json(model_to_json(result.calibrated), "calibrated.json"));
}

}  // namespace poecal::pipeline
