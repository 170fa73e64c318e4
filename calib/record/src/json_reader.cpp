#include "json_reader.hpp"

#include <fmt/format.h>

namespace poecal::record::detail {

void JsonReader::schema(std::string_view expected) const {
  // What the readers have always printed: "" for a document that is no object or has no schema.
  std::string found;
  if (const Json* j = object_.is_object() ? find("schema") : nullptr)
    found = j->is_string() ? j->get<std::string>() : j->dump();
  if (found != expected) where_.fail(fmt::format("expected schema \"{}\", found \"{}\"", expected, found));
}

const Json* JsonReader::find(std::string_view key) const {
  // std::string: nlohmann_json 3.10 looks up objects by their own key type only.
  const auto it = object_.find(std::string(key));
  return it == object_.end() ? nullptr : &*it;
}

const Json& JsonReader::require(std::string_view key) const {
  const Json* j = find(key);
  if (j == nullptr) where_.missing(key);
  return *j;
}

}  // namespace poecal::record::detail
