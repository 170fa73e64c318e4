// poecal: robot kinematic calibration with the POE minimal-parameter model.
// main parses the command line and maps failures to exit codes: 0 ok,
// 2 usage, 3 bad input data, 4 not identifiable / diverged, 1 internal.
#include "commands.hpp"

#include "poecal/core/error.hpp"
#include "poecal/pipeline/version.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>

namespace {

constexpr int kUsage = 2;
constexpr int kBadInput = 3;
constexpr int kNotIdentifiable = 4;
constexpr int kInternal = 1;

std::vector<poecal::cli::Command> add_commands(CLI::App& app) {
  using namespace poecal::cli;
  return {add_calibrate_command(app), add_simulate_command(app), add_fk_command(app),         add_demo_command(app),
          add_render_command(app),    add_report_command(app),   add_compensate_command(app), add_plan_command(app),
          add_export_command(app),    add_compare_command(app)};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"poecal: kinematic calibration of serial robots (product of exponentials, minimal parameters)"};
  app.require_subcommand(1);
  app.set_version_flag(
      "--version",
      [] {
        std::string text = poecal::pipeline::version_text();
        text.pop_back();  // CLI11 ends the line
        return text;
      },
      "Print poecal's version and commit, the versions of the libraries it uses and where its meshes are, and exit");
  const std::vector<poecal::cli::Command> commands = add_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kUsage;
  }
  try {
    for (const poecal::cli::Command& c : commands)
      if (app.got_subcommand(c.app)) return c.run();
    return kInternal;
  } catch (const poecal::UsageError& e) {
    fmt::print(stderr, "poecal: error: {}\n", e.what());
    return kUsage;
  } catch (const poecal::InputError& e) {
    fmt::print(stderr, "poecal: error: {}\n", e.what());
    return kBadInput;
  } catch (const poecal::NotIdentifiableError& e) {
    fmt::print(stderr, "poecal: error: {}\n", e.what());
    return kNotIdentifiable;
  } catch (const std::exception& e) {
    fmt::print(stderr, "poecal: internal error: {}\n", e.what());
    return kInternal;
  }
}
