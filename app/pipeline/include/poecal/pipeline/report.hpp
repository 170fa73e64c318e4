// The report of a calibration: report.pdf and figures/*.png (and .svg), drawn
// from the result's record and written into an output folder; and `poecal
// report`, which re-draws them from a result.json alone.
#pragma once

#include "poecal/io/output_folder.hpp"
#include "poecal/pipeline/log.hpp"
#include "poecal/record/result_record.hpp"
#include "poecal/reports/report.hpp"

#include <string>
#include <vector>

namespace poecal::pipeline {

/// Draws the report of `result` (the record written beside it as result.json,
/// so the report shows the file's values) and stages its files in `dir`.
/// Returns the number of files written.
std::size_t write_report(OutputDir& dir, const record::ResultRecord& result,
                         const std::vector<reports::ReportImage>& images, const reports::ReportOptions& options = {});

struct ReportCommandOptions {
  std::string result;  // path of a result.json
  std::string out;
  reports::ReportOptions report;
  bool force = false;
  /// Replace result.json's published figures; the amended result.json is
  /// written beside the report, so that the report's numbers are a file's.
  std::optional<std::vector<record::Reference>> references;
};

struct ReportRun {
  std::filesystem::path folder;
  std::size_t files = 0;  // report.pdf and the figure files
};

/// The renders result.json lists are read from beside it and copied into the
/// new folder (a missing one is a warning); a bad result.json is an InputError.
ReportRun run_report(const ReportCommandOptions& options, const Log& log = {});

}  // namespace poecal::pipeline
