#include "poecal/record/compare_record.hpp"

namespace poecal::record {

std::vector<SpreadData> MethodData::convergence_position() const {
  std::vector<SpreadData> out;
  for (const ConvergenceStep& c : convergence) out.push_back(c.position_rms_m);
  return out;
}

std::vector<SpreadData> MethodData::convergence_orientation() const {
  std::vector<SpreadData> out;
  for (const ConvergenceStep& c : convergence)
    if (c.orientation_rms_rad) out.push_back(*c.orientation_rms_rad);
  return out;
}

std::optional<SpreadData> RunLog::seconds_of(std::string_view method) const {
  for (const MethodSeconds& m : methods)
    if (m.method == method) return m.seconds;
  return std::nullopt;
}

}  // namespace poecal::record
