// poecal: robot kinematic calibration with the POE minimal-parameter model.
// main parses the command line and maps failures to exit codes (DESIGN.md):
// 0 ok, 2 usage, 3 bad input data, 4 not identifiable / diverged, 1 internal.
#include "commands.hpp"
#include "compare_command.hpp"
#include "compensate_command.hpp"
#include "export_command.hpp"
#include "plan_command.hpp"
#include "render_command.hpp"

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

}  // namespace

int main(int argc, char** argv) {
  using namespace poecal::app;
  CLI::App app{"poecal: kinematic calibration of serial robots (product of exponentials, minimal parameters)"};
  app.require_subcommand(1);
  CalibrateOptions calibrate;
  SimulateOptions simulate;
  DemoOptions demo;
  ReportCommandOptions report;
  add_calibrate_command(app, calibrate);
  add_simulate_command(app, simulate);
  add_demo_command(app, demo);
  RenderCommandOptions render;
  add_render_command(app, render);
  add_report_command(app, report);
  CompensateOptions compensate;
  add_compensate_command(app, compensate);
  PlanCommandOptions plan;
  add_plan_command(app, plan);
  ExportCommandOptions export_options;
  add_export_command(app, export_options);
  CompareOptions compare;
  add_compare_command(app, compare);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kUsage;
  }
  try {
    if (app.got_subcommand("calibrate")) return run_calibrate(calibrate);
    if (app.got_subcommand("simulate")) return run_simulate(simulate);
    if (app.got_subcommand("demo")) return run_demo(demo);
    if (app.got_subcommand("render")) return run_render(render);
    if (app.got_subcommand("report")) return run_report(report);
    if (app.got_subcommand("compensate")) return run_compensate(compensate);
    if (app.got_subcommand("plan")) return run_plan(plan);
    if (app.got_subcommand("export")) return run_export(export_options);
    if (app.got_subcommand("compare")) return run_compare(compare);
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
  return kInternal;
}
