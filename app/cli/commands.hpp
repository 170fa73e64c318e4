// The subcommands of `poecal`: each adds itself and its options to the
// command line, parsed into the pipeline's typed options, and returns how to
// run it: call the pipeline, print what the run did, return the exit code.
#pragma once

#include "cli_options.hpp"

#include "poecal/record/result_record.hpp"

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>  // each command keeps its arguments in a shared_ptr its run() holds
#include <optional>
#include <string>
#include <vector>

namespace poecal {
struct NoiseModel;
}

namespace poecal::pipeline {
struct CalibrationRun;
}

namespace poecal::cli {

struct Command {
  CLI::App* app = nullptr;   // got_subcommand(app): this one was asked for
  std::function<int()> run;  // after the parse
};

Command add_calibrate_command(CLI::App& app);
Command add_demo_command(CLI::App& app);
Command add_simulate_command(CLI::App& app);
Command add_fk_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_report_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_compensate_command(CLI::App& app);
Command add_plan_command(CLI::App& app);
Command add_export_command(CLI::App& app);

/// Adds --noise SPEC, parsed into `target`, with the text as given in `text`
/// (whose value is the default shown).
CLI::Option* add_noise_option(CLI::App& command, NoiseModel& target, std::string& text);

/// Adds --reference (repeatable) storing the parsed figures into `target`.
CLI::Option* add_reference_option(CLI::App& command, std::vector<record::Reference>& target);

/// Adds --error-arrows auto|FACTOR (calibrate, demo, render --error-field):
/// none when not given, 0 for auto, else the factor; a bad value is a usage error.
CLI::Option* add_error_arrows_option(CLI::App& command, std::optional<double>& target);

/// What `calibrate` and `demo` print after a run: the full report, the files.
void print_calibration_run(const pipeline::CalibrationRun& run);

}  // namespace poecal::cli
