// Internal: where a reader is in a document (the file's name and the key's
// path, "calibration.per_pose.before.position_m[3]"), and the messages that
// name it.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace poecal::record::detail {

using Json = nlohmann::ordered_json;

class Where {
 public:
  explicit Where(std::string_view source, std::string path = {}) : source_(source), path_(std::move(path)) {}

  Where key(std::string_view key) const;
  Where index(std::size_t index) const;

  /// Throws RecordFormatError "SOURCE: PATH: message" ("SOURCE: message" at the root).
  [[noreturn]] void fail(std::string_view message) const;
  /// "expected WHAT, found TYPE".
  [[noreturn]] void expected(std::string_view what, const Json& found) const;
  [[noreturn]] void missing(std::string_view key) const;

  std::string_view source() const { return source_; }

 private:
  std::string_view source_;
  std::string path_;
};

}  // namespace poecal::record::detail
