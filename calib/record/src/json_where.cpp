#include "json_where.hpp"

#include "poecal/record/record_error.hpp"

#include <fmt/format.h>

namespace poecal::record::detail {

Where Where::key(std::string_view key) const {
  return Where(source_, path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key));
}

Where Where::index(std::size_t index) const { return Where(source_, fmt::format("{}[{}]", path_, index)); }

void Where::fail(std::string_view message) const {
  if (path_.empty()) throw RecordFormatError(fmt::format("{}: {}", source_, message));
  throw RecordFormatError(fmt::format("{}: {}: {}", source_, path_, message));
}

void Where::expected(std::string_view what, const Json& found) const {
  fail(fmt::format("expected {}, found {}", what, found.type_name()));
}

void Where::missing(std::string_view key) const { fail(fmt::format("missing key '{}'", key)); }

}  // namespace poecal::record::detail
