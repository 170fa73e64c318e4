// What every fuzz target shares: the input as text, and a check that aborts
// (so libFuzzer reports a crash) when a reader accepted something it must not.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace poecal::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A reader returned a value that breaks its contract (NaN in a result, sizes
/// that disagree): as much a bug as a crash.
inline void require(bool condition, const char* what) {
  if (condition) return;
  std::fprintf(stderr, "fuzz invariant violated: %s\n", what);
  std::abort();
}

}  // namespace poecal::fuzz
