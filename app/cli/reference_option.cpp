#include "reference_option.hpp"

#include "poecal/pipeline/option_values.hpp"

namespace poecal::app {

void add_reference_option(CLI::App& command, std::vector<std::string>& specs) {
  command
      .add_option("--reference", specs,
                  "LABEL=RMS_MM: a published verification position RMS (mm) on the same data, shown beside poecal's "
                  "on the report's summary (repeatable)")
      ->check(CLI::Validator(
          [](std::string& s) {
            try {
              pipeline::parse_reference(s, "");
              return std::string();
            } catch (const std::exception& e) {
              return std::string(e.what());
            }
          },
          "LABEL=RMS_MM"));
}

std::vector<record::Reference> parse_references(const std::vector<std::string>& specs) {
  std::vector<record::Reference> out;
  for (const std::string& s : specs) out.push_back(pipeline::parse_reference(s));
  return out;
}

}  // namespace poecal::app
