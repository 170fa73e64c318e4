// Internal: the writing visitor of the records' describe() functions. It
// builds an ordered_json whose keys follow describe()'s order, so that the
// dump has the bytes the files have always had: a double is written as a
// double ("1.0"), an integer member as an integer ("1").
#pragma once

#include "json_traits.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace poecal::record::detail {

using Json = nlohmann::ordered_json;

template <class T>
Json write_value(const T& value);

class JsonWriter {
 public:
  /// Fills `object` (made an object) with the keys that describe() lists.
  explicit JsonWriter(Json& object) : object_(object) { object_ = Json::object(); }

  void schema(std::string_view name) { object_["schema"] = std::string(name); }

  template <class T>
  void field(std::string_view key, const T& value) {
    object_[std::string(key)] = write_value(value);
  }

  template <class T>
  void optional(std::string_view key, const std::optional<T>& value) {
    if (value) field(key, *value);
  }

  /// JSON has no infinity or NaN: a non-finite number is written as null too.
  template <class T>
  void nullable(std::string_view key, const std::optional<T>& value) {
    bool present = value.has_value();
    if constexpr (std::is_floating_point_v<T>) present = present && std::isfinite(*value);
    object_[std::string(key)] = present ? write_value(*value) : Json(nullptr);
  }

  template <class T>
  void defaulted(std::string_view key, const T& value, const std::type_identity_t<T>& = {}) {
    field(key, value);
  }

  template <class T>
  void unless_empty(std::string_view key, const T& value) {
    if (!value.empty()) field(key, value);
  }

  template <class F>
  void object(std::string_view key, F&& members) {
    JsonWriter nested(object_[std::string(key)]);
    members(nested);
  }

  template <class F>
  void on_read(F&&) {}

 private:
  Json& object_;
};

template <class T>
Json write_value(const T& value) {
  if constexpr (is_scalar<T>) {
    return Json(value);
  } else if constexpr (is_optional<T>) {
    return value ? write_value(*value) : Json(nullptr);
  } else if constexpr (is_named_values<T>) {
    Json j = Json::object();
    for (const auto& [name, v] : value) j[name] = write_value(v);
    return j;
  } else if constexpr (is_vector<T> || is_fixed_array<T>) {
    Json j = Json::array();
    for (const auto& v : value) j.push_back(write_value(v));
    return j;
  } else {
    Json j;
    JsonWriter writer(j);
    // describe() takes the record non-const so that one function serves the
    // reader too; the writer only reads through it.
    describe(writer, const_cast<T&>(value));
    return j;
  }
}

}  // namespace poecal::record::detail
