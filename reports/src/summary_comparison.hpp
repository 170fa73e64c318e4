// The summary page's comparison: the verification position RMS poecal
// achieved beside the registration-only figure and published references
// (calibrate --reference), with difference and ratio.
#pragma once

#include "table.hpp"

#include "record_types.hpp"

#include <optional>
#include <string>

namespace poecal::reports {

/// "poecal 3.31 mm, FIGAROH joint offsets 4.23 mm: 22% lower".
std::string comparison_sentence(double poecal_rms_m, const std::string& label, double other_rms_m);

/// A row per figure compared with (registration only or nominal, then each
/// reference); nullopt when there is neither a registration nor a reference.
std::optional<Table> comparison_table(const ResultRecord& r);

/// "verification" or "calibration": the set whose after-RMS is compared.
std::string compared_set_name(const ResultRecord& r);

/// Summary rows for the bad poses of smr3 and points data ("none", or their lines).
std::optional<std::string> bad_pose_summary(const ResultRecord& r);

}  // namespace poecal::reports
