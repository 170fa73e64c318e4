// Internal: the keys of a model file's visuals, spelled once for the reader
// (model_file.cpp) and the writer (model_file_write.cpp); docs/model-files.md
// describes them.
#pragma once

#include <array>
#include <string_view>

namespace poecal::detail::visual_key {

inline constexpr std::string_view link = "link";
inline constexpr std::string_view mesh = "mesh";
inline constexpr std::string_view box = "box";            // [x, y, z]
inline constexpr std::string_view cylinder = "cylinder";  // {"radius", "length"}
inline constexpr std::string_view sphere = "sphere";      // {"radius"}
inline constexpr std::string_view radius = "radius";
inline constexpr std::string_view length = "length";
inline constexpr std::string_view origin = "origin";
inline constexpr std::string_view scale = "scale";
inline constexpr std::string_view color = "color";
inline constexpr std::string_view uri = "uri";

/// A visual has exactly one of these.
inline constexpr std::array<std::string_view, 4> shapes{mesh, box, cylinder, sphere};

}  // namespace poecal::detail::visual_key

// The masses and the compliance of an elastic robot (docs/compliance.md).
namespace poecal::detail::load_key {

inline constexpr std::string_view masses = "masses";  // [{"link", "mass", "centre"}]
inline constexpr std::string_view link = "link";
inline constexpr std::string_view mass = "mass";  // kg
inline constexpr std::string_view centre = "centre";
inline constexpr std::string_view compliance = "compliance";  // {"k", "gravity", "payload"}
inline constexpr std::string_view k = "k";
inline constexpr std::string_view gravity = "gravity";
inline constexpr std::string_view payload = "payload";  // {"mass", "centre"}

}  // namespace poecal::detail::load_key
