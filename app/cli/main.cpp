// poecal: robot kinematic calibration with the POE minimal-parameter model.
// main parses the command line and maps failures to exit codes: 0 ok,
// 2 usage, 3 bad input data, 4 not identifiable / diverged, 1 internal.
#include "commands.hpp"

#include "poecal/core/error.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>

namespace {

constexpr int kUsage = 2;
constexpr int kBadInput = 3;
constexpr int kNotIdentifiable = 4;
constexpr int kInternal = 1;

/// Every subcommand's options, filled by the parse.
struct Commands {
  poecal::cli::CalibrateArgs calibrate;
  poecal::cli::SimulateArgs simulate;
  poecal::cli::DemoArgs demo;
  poecal::cli::RenderArgs render;
  poecal::cli::ReportArgs report;
  poecal::cli::CompensateArgs compensate;
  poecal::cli::PlanArgs plan;
  poecal::cli::ExportArgs export_model;
  poecal::cli::CompareArgs compare;
};

void add_commands(CLI::App& app, Commands& c) {
  using namespace poecal::cli;
  add_calibrate_command(app, c.calibrate);
  add_simulate_command(app, c.simulate);
  add_demo_command(app, c.demo);
  add_render_command(app, c.render);
  add_report_command(app, c.report);
  add_compensate_command(app, c.compensate);
  add_plan_command(app, c.plan);
  add_export_command(app, c.export_model);
  add_compare_command(app, c.compare);
}

int run(const CLI::App& app, Commands& c) {
  using namespace poecal::cli;
  if (app.got_subcommand("calibrate")) return run_calibrate(c.calibrate);
  if (app.got_subcommand("simulate")) return run_simulate(c.simulate);
  if (app.got_subcommand("demo")) return run_demo(c.demo);
  if (app.got_subcommand("render")) return run_render(c.render);
  if (app.got_subcommand("report")) return run_report(c.report);
  if (app.got_subcommand("compensate")) return run_compensate(c.compensate);
  if (app.got_subcommand("plan")) return run_plan(c.plan);
  if (app.got_subcommand("export")) return run_export(c.export_model);
  if (app.got_subcommand("compare")) return run_compare(c.compare);
  return kInternal;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"poecal: kinematic calibration of serial robots (product of exponentials, minimal parameters)"};
  app.require_subcommand(1);
  Commands commands;
  add_commands(app, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kUsage;
  }
  try {
    return run(app, commands);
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
