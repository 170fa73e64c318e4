// The table a method study reports of itself (`poecal compare` prints it).
#include "poecal/estimate/method_study.hpp"

#include <fmt/format.h>

#include <iterator>

namespace poecal {

std::string MethodStudy::full_report() const {
  fmt::memory_buffer out;
  const auto to = std::back_inserter(out);
  const StudySettings& s = settings;
  fmt::format_to(to,
                 "{}: {} trials, {} data, {} calibration + {} verification poses; verification errors, median "
                 "[quartiles] over the trials\n",
                 robot, s.trials, kind_name(s.kind), s.calibration_poses, s.verification_poses);
  fmt::format_to(to, "{:<8} {:>28} {:>28} {:>8} {:>6} {:>7}\n", "method", "position RMS (mm)", "orientation RMS (mrad)",
                 "/floor", "iter", "failed");
  const auto cell = [](const Spread& v) {
    return fmt::format("{:.4f} [{:.4f}, {:.4f}]", v.median * 1e3, v.q1 * 1e3, v.q3 * 1e3);
  };
  for (std::size_t i = 0; i < methods.size(); ++i) {
    const MethodSummary m = summarize_method(*this, i);
    fmt::format_to(to, "{:<8} {:>28} {:>28} {:>8} {:>6.1f} {:>7}\n", method_name(m.method), cell(m.position_rms),
                   m.orientation_rms ? cell(*m.orientation_rms) : "-",
                   m.floor_ratio ? fmt::format("{:.2f}", m.floor_ratio->median) : "-", m.iterations.median, m.failed);
  }
  std::vector<double> floor;
  for (const TrialResult& t : trials)
    if (t.floor) floor.push_back(t.floor->position_rms);
  if (!floor.empty())
    fmt::format_to(to, "statistical floor (position RMS, median): {:.4f} mm\n", spread(floor).median * 1e3);
  for (const SkippedMethod& k : skipped) fmt::format_to(to, "skipped {}: {}\n", method_name(k.method), k.reason);
  return fmt::to_string(out);
}

}  // namespace poecal
