// Internal: which JSON shape a member type has, for the reader and the writer.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace poecal::record::detail {

template <class T>
inline constexpr bool is_vector = false;
template <class T, class A>
inline constexpr bool is_vector<std::vector<T, A>> = true;

template <class T>
inline constexpr bool is_fixed_array = false;
template <class T, std::size_t N>
inline constexpr bool is_fixed_array<std::array<T, N>> = true;

/// An object used as a map, e.g. standard deviations by parameter name: a
/// vector, not a std::map, because the file's key order is kept.
template <class T>
inline constexpr bool is_named_values = false;
template <class V>
inline constexpr bool is_named_values<std::vector<std::pair<std::string, V>>> = true;

/// A list element that may be missing, written as null (a fold that failed).
template <class T>
inline constexpr bool is_optional = false;
template <class T>
inline constexpr bool is_optional<std::optional<T>> = true;

/// Written as a JSON number, string or boolean.
template <class T>
inline constexpr bool is_scalar = std::is_arithmetic_v<T> || std::is_same_v<T, std::string>;

}  // namespace poecal::record::detail
