#include "json_document.hpp"

#include <fmt/format.h>

namespace poecal::record::detail {

Json parse_document(std::string_view text, std::string_view source) {
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    throw RecordFormatError(fmt::format("{}: not valid JSON ({})", source, e.what()));
  }
}

std::string dump_document(const Json& document) { return document.dump(2) + "\n"; }

void rethrow_as_format_error(const nlohmann::json::exception& e, std::string_view source) {
  throw RecordFormatError(fmt::format("{}: {}", source, e.what()));
}

}  // namespace poecal::record::detail
