#include "poecal/record/compare_json.hpp"

#include "describe_compare.hpp"
#include "json_document.hpp"

namespace poecal::record {

std::string to_json(const CompareRecord& compare) { return detail::write_document(compare); }

std::string to_json(const RunLog& run_log) { return detail::write_document(run_log); }

CompareRecord parse_compare(std::string_view text, std::string_view source) {
  return detail::read_document<CompareRecord>(text, source);
}

RunLog parse_run_log(std::string_view text, std::string_view source) {
  return detail::read_document<RunLog>(text, source);
}

}  // namespace poecal::record
