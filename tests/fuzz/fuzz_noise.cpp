// Fuzz target: the `simulate --noise` specification.
#include "fuzz_support.hpp"

#include "poecal/core/error.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/pipeline/option_values.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using poecal::fuzz::require;
  try {
    const poecal::NoiseModel noise = poecal::pipeline::parse_noise(poecal::fuzz::as_text(data, size));
    require(std::isfinite(noise.position) && noise.position >= 0, "bad position sigma accepted");
    require(std::isfinite(noise.orientation) && noise.orientation >= 0, "bad orientation sigma accepted");
  } catch (const poecal::InputError&) {
  }
  return 0;
}
