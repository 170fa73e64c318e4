// The method comparison report of `poecal compare`: compare.pdf (a summary
// with the table, then one figure per page) and figures/*.png, drawn from the
// text of compare.json and of the run log with the run times.
#pragma once

#include "poecal/reports/report.hpp"

#include <string_view>
#include <vector>

namespace poecal::reports {

/// Throws ResultFormatError when a file is not valid JSON or lacks a key; the
/// same inputs give the same bytes.
std::vector<ReportFile> make_compare_report(std::string_view compare_json, std::string_view run_log_json,
                                            const ReportOptions& options = {});

}  // namespace poecal::reports
