// What the subcommands share on the command line: options parsed once into
// typed values (a bad value is a usage error "--name: why", exit code 2), the
// robot options, and the console the workflow's messages go to.
#pragma once

#include "poecal/core/measurement.hpp"
#include "poecal/io/measurement_units.hpp"
#include "poecal/io/urdf_model.hpp"
#include "poecal/pipeline/log.hpp"
#include "poecal/pipeline/robot_source.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace poecal::cli {

/// "--force" help text, one for every command that writes a folder.
inline constexpr std::string_view kForceHelp =
    "Write into --out even when it is a folder poecal did not write (its other files are kept)";

/// An option whose text `parse` turns into `target` when the option is given
/// (the struct's value stays otherwise). A parse that throws is a usage error
/// with CLI11's own form, "--name: message".
template <class T, class Parse>
CLI::Option* add_parsed_option(CLI::App& command, const std::string& name, T& target, Parse parse,
                               const std::string& help) {
  const std::string option = name.substr(0, name.find(','));
  return command.add_option_function<std::string>(
      name,
      [&target, parse, option](const std::string& text) {
        try {
          target = parse(text);
        } catch (const CLI::Error&) {
          throw;
        } catch (const std::exception& e) {
          throw CLI::ValidationError(option, e.what());
        }
      },
      help);
}

/// An option of named values ("iso", "front", ...): the names checked as
/// CLI11's IsMember checks them, the value stored in `target` (and the name
/// in `as_given`, for messages).
template <class T>
CLI::Option* add_named_option(CLI::App& command, const std::string& name, T& target,
                              const std::vector<std::pair<std::string, T>>& values, const std::string& help,
                              std::string* as_given = nullptr) {
  std::vector<std::string> names;
  for (const auto& [n, v] : values) names.push_back(n);
  return command
      .add_option_function<std::string>(
          name,
          [&target, values, as_given](const std::string& text) {
            for (const auto& [n, v] : values)
              if (n == text) target = v;
            if (as_given) *as_given = text;
          },
          help)
      ->check(CLI::IsMember(names));
}

/// --kind's values, named as core's kind_name() spells them: pose, smr3,
/// point and, if `with_points`, points.
std::vector<std::pair<std::string, MeasurementKind>> kind_values(bool with_points);

/// --length-unit and --angle-unit of the files a command reads, and, when
/// `strict_columns`, --strict-columns (measurement and target files only).
void add_read_options(CLI::App& command, ReadOptions& options, bool strict_columns);

/// --robot and the URDF chain options, as given; robot_source() reads them.
struct RobotArgs {
  std::string robot;
  std::string base_link, tip_link;
  std::string package_path;  // DIR[:DIR...]
  bool allow_any_path = false;
  std::map<std::string, double> joint_values{};  // --joint NAME=VALUE, each given once
  UrdfGeometry geometry = UrdfGeometry::visual;
};

/// --robot (or `robot_names`), --base-link, --tip-link, --package-path,
/// --allow-any-path, --joint and --geometry; returns the --robot option (to make it required).
CLI::Option* add_robot_options(CLI::App& command, RobotArgs& args, const std::string& robot_help,
                               const std::string& robot_names = "--robot");

/// "NAME=VALUE" of --joint; InputError when it is not.
std::pair<std::string, double> parse_joint_value(std::string_view text);

/// The robot to load; a --package-path entry that is no folder is an
/// InputError (exit code 3), as the URDF options with a robot that is not a URDF are.
pipeline::RobotSource robot_source(const RobotArgs& args);

/// Warnings to stderr as "poecal: warning: ...", progress as progress.hpp draws it,
/// counting `what`.
pipeline::Log console_log(std::string what = "trials");

}  // namespace poecal::cli
