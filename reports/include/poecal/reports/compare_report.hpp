// The method comparison report of `poecal compare`: compare.pdf (a summary
// with the table, then one figure per page) and figures/*.png, drawn from the
// records of compare.json and of the run log with the run times.
#pragma once

#include "poecal/record/compare_record.hpp"
#include "poecal/reports/report.hpp"

#include <vector>

namespace poecal::reports {

/// The same records give the same bytes.
std::vector<ReportFile> make_compare_report(const record::CompareRecord& compare, const record::RunLog& run_log,
                                            const ReportOptions& options = {});

}  // namespace poecal::reports
