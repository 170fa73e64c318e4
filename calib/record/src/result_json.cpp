#include "poecal/record/result_json.hpp"

#include "describe_result.hpp"
#include "json_document.hpp"

#include <fmt/format.h>

namespace poecal::record {

void derive_missing_parameters(Parameters& p) {
  for (std::size_t k = p.names.size(); k < p.eta.size(); ++k) p.names.push_back(fmt::format("eta {}", k + 1));
  // Also cuts a longer list, as the report has always read it: one flag per entry of eta.
  p.identified.resize(p.eta.size(), true);
}

std::string to_json(const ResultRecord& result) { return detail::write_document(result); }

ResultRecord parse_result(std::string_view text, std::string_view source) {
  return detail::read_document<ResultRecord>(text, source);
}

std::string with_references(std::string_view text, const std::vector<Reference>& references, std::string_view source) {
  ResultRecord result = parse_result(text, source);
  result.references = references;
  return to_json(result);
}

}  // namespace poecal::record
