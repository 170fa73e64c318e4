// Fuzz target: the data rows of one measurement kind under a fixed, valid
// header (POECAL_FUZZ_HEADER), so the fuzzer spends its time on the numbers,
// field counts and geometry checks of that kind rather than on headers.
#include "fuzz_support.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/measurement.hpp"
#include "poecal/io/measurement_csv.hpp"

#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using poecal::fuzz::require;
  std::string text = POECAL_FUZZ_HEADER "\n";
  text += poecal::fuzz::as_text(data, size);
  std::istringstream in(text);
  try {
    const poecal::MeasurementSet set = poecal::parse_measurements(in, "fuzz.csv");
    require(set.joints.allFinite(), "non-finite joint value");
    for (const poecal::SE3& g : set.poses) require(g.p.allFinite() && g.R.allFinite(), "non-finite pose");
  } catch (const poecal::InputError&) {
  }
  return 0;
}
