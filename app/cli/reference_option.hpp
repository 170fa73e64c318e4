// The repeatable --reference "LABEL=RMS_MM" option of calibrate and report.
#pragma once

#include "poecal/record/result_record.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace poecal::app {

void add_reference_option(CLI::App& command, std::vector<std::string>& specs);

/// The parsed specs, in the order given (parse_reference).
std::vector<record::Reference> parse_references(const std::vector<std::string>& specs);

}  // namespace poecal::app
