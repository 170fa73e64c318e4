// A calibration result as the record result.json holds: the estimation's
// numbers in the file's units, the joint axes of both models, and what the
// run added beside them (its renders and the published figures it is
// compared with). The record is what the report draws from.
#pragma once

#include "poecal/estimate/calibration.hpp"
#include "poecal/record/result_record.hpp"

#include <vector>

namespace poecal::pipeline {

record::ResultRecord result_record(const CalibrationResult& result,
                                   const std::vector<record::RenderRecord>& renders = {},
                                   const std::vector<record::Reference>& references = {});

/// result.json's text of result_record(result, renders, references).
std::string result_json(const CalibrationResult& result, const std::vector<record::RenderRecord>& renders = {},
                        const std::vector<record::Reference>& references = {});

}  // namespace poecal::pipeline
