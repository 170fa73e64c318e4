// Writing the report files (report.pdf, figures/*) into an output folder.
#pragma once

#include "output.hpp"

#include "poecal/reports/report.hpp"

#include <string_view>
#include <vector>

namespace poecal::app {

/// Draws the report of a result's record (the record written beside it as
/// result.json, so the report shows the file's values) and stages its files
/// in `dir`. Returns the number of files written.
std::size_t write_report(OutputDir& dir, const record::ResultRecord& result, const std::vector<reports::ReportImage>& images,
                         const reports::ReportOptions& options = {});

}  // namespace poecal::app
