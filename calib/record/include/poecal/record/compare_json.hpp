// compare.json's and run_log.json's text from their records and back, with
// the bytes `poecal compare` has always written; the readers accept files
// without the keys the report does not need, and name the key's path
// when a document is not one they can use.
#pragma once

#include "poecal/record/compare_record.hpp"
#include "poecal/record/record_error.hpp"

#include <string>
#include <string_view>

namespace poecal::record {

inline constexpr std::string_view kCompareSchema = "poecal.compare/1";
inline constexpr std::string_view kRunLogSchema = "poecal.compare-run/1";

std::string to_json(const CompareRecord& compare);
std::string to_json(const RunLog& run_log);

/// Throw RecordFormatError; `source` names the file in messages.
CompareRecord parse_compare(std::string_view text, std::string_view source = "compare.json");
RunLog parse_run_log(std::string_view text, std::string_view source = "run_log.json");

}  // namespace poecal::record
