// Internal: the reading visitor of the records' describe() functions. It
// fills a record from a parsed document and throws RecordFormatError naming
// the key's path when a key is missing or has the wrong type. Keys it does
// not know are ignored, as by every reader of these files so far.
#pragma once

#include "json_traits.hpp"
#include "json_where.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace poecal::record::detail {

/// Reads `j` into `value`; every value type of the records has an overload.
template <class T>
void read_value(const Json& j, T& value, const Where& at);

class JsonReader {
 public:
  JsonReader(const Json& object, Where where) : object_(object), where_(std::move(where)) {}

  /// Throws `SOURCE: expected schema "EXPECTED", found "FOUND"` unless the
  /// document is an object whose "schema" is `expected`.
  void schema(std::string_view expected) const;

  /// Required: a missing key is an error.
  template <class T>
  void field(std::string_view key, T& value) const {
    read_value(require(key), value, where_.key(key));
  }

  /// Absent <-> nullopt.
  template <class T>
  void optional(std::string_view key, std::optional<T>& value) const {
    if (const Json* j = find(key)) read_present(*j, key, value);
    else value.reset();
  }

  /// Null or absent -> nullopt.
  template <class T>
  void nullable(std::string_view key, std::optional<T>& value) const {
    if (const Json* j = find(key); j != nullptr && !j->is_null()) read_present(*j, key, value);
    else value.reset();
  }

  /// Written always, but older files may lack it: then `fallback`.
  template <class T>
  void defaulted(std::string_view key, T& value, const std::type_identity_t<T>& fallback = {}) const {
    if (const Json* j = find(key)) read_value(*j, value, where_.key(key));
    else value = fallback;
  }

  /// A list written only when not empty: absent reads as empty.
  template <class T>
  void unless_empty(std::string_view key, T& value) const {
    defaulted(key, value);
  }

  /// A nested object whose keys `members(io)` lists.
  template <class F>
  void object(std::string_view key, F&& members) const {
    const Json& j = require(key);
    const Where at = where_.key(key);
    if (!j.is_object()) at.expected("an object", j);
    JsonReader nested(j, at);
    members(nested);
  }

  /// What a reader derives from what it read (the writer skips it).
  template <class F>
  void on_read(F&& derive) const {
    derive();
  }

 private:
  const Json* find(std::string_view key) const;
  const Json& require(std::string_view key) const;

  template <class T>
  void read_present(const Json& j, std::string_view key, std::optional<T>& value) const {
    T v{};
    read_value(j, v, where_.key(key));
    value = std::move(v);
  }

  const Json& object_;
  Where where_;
};

/// The integer `j` holds, if it holds one (3.0 will do: a value written by
/// hand or by another tool may have a decimal point).
inline std::optional<std::int64_t> signed_value(const Json& j) {
  if (j.is_number_integer() && !j.is_number_unsigned()) return j.get<std::int64_t>();
  if (!j.is_number_float()) return std::nullopt;
  const double d = j.get<double>();
  constexpr double kExact = 9007199254740992.0;  // 2^53: every integer up to it is a double
  if (std::trunc(d) != d || std::abs(d) > kExact) return std::nullopt;
  return static_cast<std::int64_t>(d);
}

template <class T>
void read_integer(const Json& j, T& value, const Where& at) {
  if (!j.is_number()) at.expected("an integer", j);
  if (j.is_number_unsigned()) {
    if (const auto u = j.get<std::uint64_t>(); std::in_range<T>(u)) {
      value = static_cast<T>(u);
      return;
    }
  } else if (const std::optional<std::int64_t> i = signed_value(j); i && std::in_range<T>(*i)) {
    value = static_cast<T>(*i);
    return;
  }
  at.fail(fmt::format("expected an integer from {} to {}, found {}", std::numeric_limits<T>::min(),
                      std::numeric_limits<T>::max(), j.dump()));
}

template <class T>
void read_scalar(const Json& j, T& value, const Where& at) {
  if constexpr (std::is_same_v<T, bool>) {
    if (!j.is_boolean()) at.expected("true or false", j);
    value = j.get<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    read_integer(j, value, at);
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!j.is_number()) at.expected("a number", j);
    value = j.get<T>();
  } else {
    if (!j.is_string()) at.expected("a string", j);
    value = j.get<std::string>();
  }
}

template <class T>
void read_value(const Json& j, T& value, const Where& at) {
  if constexpr (is_scalar<T>) {
    read_scalar(j, value, at);
  } else if constexpr (is_optional<T>) {
    if (j.is_null()) {
      value.reset();
    } else {
      typename T::value_type v{};
      read_value(j, v, at);
      value = std::move(v);
    }
  } else if constexpr (is_named_values<T>) {
    if (!j.is_object()) at.expected("an object", j);
    value.clear();
    for (const auto& item : j.items()) {
      auto& [name, v] = value.emplace_back(item.key(), typename T::value_type::second_type{});
      read_value(item.value(), v, at.key(name));
    }
  } else if constexpr (is_vector<T>) {
    if (!j.is_array()) at.expected("an array", j);
    value.clear();
    for (std::size_t i = 0; i < j.size(); ++i) {
      typename T::value_type item{};  // not value.emplace_back(): std::vector<bool> has no references
      read_value(j[i], item, at.index(i));
      value.push_back(std::move(item));
    }
  } else if constexpr (is_fixed_array<T>) {
    if (!j.is_array()) at.expected("an array", j);
    if (j.size() != value.size()) at.fail(fmt::format("expected {} elements, found {}", value.size(), j.size()));
    for (std::size_t i = 0; i < value.size(); ++i) read_value(j[i], value[i], at.index(i));
  } else {
    if (!j.is_object()) at.expected("an object", j);
    JsonReader reader(j, at);
    describe(reader, value);  // found by argument-dependent lookup in poecal::record
  }
}

}  // namespace poecal::record::detail
