// Writing the report files (report.pdf, figures/*) into an output folder.
#pragma once

#include "output.hpp"

#include "poecal/reports/report.hpp"

#include <string_view>
#include <vector>

namespace poecal::app {

/// Draws the report from result.json's text (the very text written beside it,
/// so the report shows the file's values) and stages its files in `dir`.
/// Returns the number of files written; `source` names result.json in errors.
std::size_t write_report(OutputDir& dir, std::string_view result_json, const std::vector<reports::ReportImage>& images,
                         const reports::ReportOptions& options = {}, std::string_view source = "result.json");

}  // namespace poecal::app
