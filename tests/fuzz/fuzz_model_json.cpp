// Fuzz target: JSON model files (dh, mdh, poe). Bad input must be an
// InputError; an accepted model must be finite and survive model_to_json and
// parse_model_json unchanged up to rounding (rotation -> quaternion -> rotation
// moves the last digit).
#include "fuzz_support.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/model_file.hpp"

#include <string>

namespace {
/// A few ulps of unit-sized numbers: the quaternion text round-trips to ~1e-16.
constexpr double kRounding = 1e-12;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using poecal::fuzz::require;
  poecal::Model model;
  try {
    model = poecal::parse_model_json(poecal::fuzz::as_text(data, size), "fuzz.json");
  } catch (const poecal::InputError&) {
    return 0;
  }
  require(model.home.R.allFinite() && model.home.p.allFinite(), "non-finite home pose");
  for (const poecal::Joint& j : model.joints) require(j.twist.allFinite(), "non-finite joint twist");
  const std::string text = poecal::model_to_json(model);
  const poecal::Model again = poecal::parse_model_json(text, "round-trip.json");  // must not throw
  require(again.dof() == model.dof(), "round trip changed the joint count");
  for (int i = 0; i < model.dof(); ++i)
    require((again.joints[i].twist - model.joints[i].twist).cwiseAbs().maxCoeff() <=
                kRounding * (1 + model.joints[i].twist.norm()),
            "round trip changed a joint twist");
  require((again.home.R - model.home.R).cwiseAbs().maxCoeff() <= kRounding &&
              (again.home.p - model.home.p).cwiseAbs().maxCoeff() <= kRounding * (1 + model.home.p.norm()),
          "round trip changed the home pose");
  return 0;
}
