// Internal: a JSON document read with the file and the JSON path of every
// value, so that each error can say where it is ("robot.json: joints[2].axis:
// expected an array of 3 numbers, found the number 1"), and syntax errors
// with line and column.
#pragma once

#include "poecal/core/error.hpp"
#include "poecal/core/lie.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace poecal::detail {

using json = nlohmann::json;

/// Parses `text`; a syntax error is an InputError naming `source`, line and column.
json parse_json(std::string_view text, const std::string& source);

/// What a value is, for "expected X, found Y".
std::string describe(const json& v);

/// level), so that every error can say where it is.
class Node {
 public:
  Node(const json& value, std::string path, const std::string& source)
      : value_(&value), path_(std::move(path)), source_(&source) {}

  const json& value() const { return *value_; }

  template <typename... Args>
  [[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) const {
    const std::string where = path_.empty() ? "" : path_ + ": ";
    throw_input_error(*source_, 0, "", "{}{}", where, fmt::format(format, std::forward<Args>(args)...));
  }

  [[noreturn]] void fail_expected(std::string_view expected) const {
    fail("expected {}, found {}", expected, describe(*value_));
  }

  void expect_object() const {
    if (!value_->is_object()) fail_expected("an object");
  }

  /// A typo in an optional key ("ofset") would otherwise silently give the default.
  void expect_only_keys(std::initializer_list<std::string_view> allowed) const {
    for (const auto& item : value_->items()) {
      if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end())
        fail("unknown key '{}' (expected {})", item.key(), fmt::join(allowed, ", "));
    }
  }

  std::optional<Node> find(std::string_view key) const {
    const auto it = value_->find(std::string(key));
    if (it == value_->end()) return std::nullopt;
    return Node(*it, path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key), *source_);
  }

  Node at(std::string_view key) const {
    if (auto child = find(key)) return *child;
    fail("missing key '{}'", key);
  }

  Node element(std::size_t i) const { return Node((*value_)[i], fmt::format("{}[{}]", path_, i), *source_); }

 private:
  const json* value_;
  std::string path_;
  const std::string* source_;
};

// json::parse rejects numbers that overflow to infinity (see parse_json), so
// every number read here is finite.
double read_number(const Node& node);

template <std::size_t N>
std::array<double, N> read_numbers(const Node& node) {
  if (!node.value().is_array() || node.value().size() != N)
    node.fail_expected(fmt::format("an array of {} numbers", N));
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = read_number(node.element(i));
  return out;
}

Vec3 read_vec3(const Node& node);
std::string read_string(const Node& node);

}  // namespace poecal::detail
