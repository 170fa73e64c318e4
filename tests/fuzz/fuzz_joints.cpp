// Fuzz target: the `render --joints` list.
#include "fuzz_support.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/numbers.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using poecal::fuzz::require;
  try {
    for (double q : poecal::parse_joint_list(poecal::fuzz::as_text(data, size)))
      require(std::isfinite(q), "non-finite joint value accepted");
  } catch (const poecal::InputError&) {
  }
  return 0;
}
