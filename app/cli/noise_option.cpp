#include "noise_option.hpp"

#include "poecal/estimate/simulation.hpp"
#include "poecal/pipeline/option_values.hpp"

#include <exception>
#include <string>

namespace poecal::app {

CLI::Validator noise_validator() {
  return CLI::Validator(
      [](std::string& s) {
        try {
          pipeline::parse_noise(s, "");
          return std::string();
        } catch (const std::exception& e) {
          return std::string(e.what());
        }
      },
      "SPEC");
}

}  // namespace poecal::app
