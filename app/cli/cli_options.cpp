#include "cli_options.hpp"

#include "progress.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/numbers.hpp"
#include "poecal/io/urdf_model.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <memory>

namespace poecal::cli {

CLI::Option* add_robot_options(CLI::App& command, RobotArgs& a, const std::string& robot_help,
                               const std::string& robot_names) {
  CLI::Option* robot = command.add_option(robot_names, a.robot, robot_help);
  command.add_option("--base-link", a.base_link, "URDF robots: the link of {S} (default: the root link)");
  command.add_option("--tip-link", a.tip_link, "URDF robots: the link of {T} (default: the end of the longest chain)");
  command.add_option("--package-path", a.package_path,
                     "URDF robots: DIR[:DIR...] searched for package:// meshes (a folder NAME, or one whose "
                     "package.xml names it), before the URDF's own folder and its parents");
  command.add_flag("--allow-any-path", a.allow_any_path,
                   "URDF robots: read meshes from anywhere; otherwise only from the package path, the URDF's folder "
                   "and ROS packages above it (a package.xml naming them)");
  command
      .add_option_function<std::vector<std::string>>(
          "--joint",
          [&a](const std::vector<std::string>& specs) {
            a.joint_values.clear();
            for (const std::string& s : specs) {
              try {
                const auto [name, value] = parse_joint_value(s);
                if (!a.joint_values.emplace(name, value).second)
                  throw InputError(fmt::format("joint '{}' is given twice", name));
              } catch (const InputError& e) {
                throw CLI::ValidationError("--joint", e.what());
              }
            }
          },
          "URDF robots: NAME=VALUE, a movable joint off the chain (a head, a finger) at VALUE (rad, m for prismatic "
          "joints) instead of 0; mimic joints follow their leader (repeatable)")
      ->type_name("NAME=VALUE")
      ->allow_extra_args(false);
  add_named_option(command, "--geometry", a.geometry,
                   {{"visual", UrdfGeometry::visual}, {"collision", UrdfGeometry::collision}},
                   "URDF robots: draw the links' <visual> elements or their <collision> shapes")
      ->default_str("visual");
  return robot;
}

std::pair<std::string, double> parse_joint_value(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw InputError(fmt::format("expected NAME=VALUE (a joint name and its value), got '{}'", text));
  const std::string_view value = text.substr(eq + 1);
  const ParsedNumber q = parse_number(value);
  if (!q) throw InputError(fmt::format("joint '{}': {}", text.substr(0, eq), number_error_text(q.error, value)));
  return {std::string(text.substr(0, eq)), q.value};
}

pipeline::RobotSource robot_source(const RobotArgs& a) {
  pipeline::RobotSource s{a.robot, {a.base_link, a.tip_link, {}, a.allow_any_path, a.joint_values, a.geometry}};
  // With a robot that is not a URDF, the loader names the options it cannot use.
  if (is_urdf_path(a.robot)) s.urdf.package_path = split_package_path(a.package_path);
  else if (!a.package_path.empty()) s.urdf.package_path = {a.package_path};
  return s;
}

pipeline::Log console_log(std::string what) {
  auto progress = std::make_shared<ProgressReport>(stderr, std::move(what));
  return {[](std::string_view message) { fmt::print(stderr, "poecal: warning: {}\n", message); },
          [progress](int done, int total) { progress->update(done, total); }};
}

void add_read_options(CLI::App& command, ReadOptions& options, bool strict_columns) {
  std::vector<std::pair<std::string, LengthUnit>> lengths;
  for (const LengthUnit u : {LengthUnit::m, LengthUnit::mm, LengthUnit::um, LengthUnit::in})
    lengths.emplace_back(unit_name(u), u);
  std::vector<std::pair<std::string, AngleUnit>> angles;
  for (const AngleUnit u : {AngleUnit::rad, AngleUnit::deg}) angles.emplace_back(unit_name(u), u);
  add_named_option(command, "--length-unit", options.length_unit, lengths,
                   "m, mm, um or in: the unit of the files' positions and prismatic joints, where a column's "
                   "header names none (as in 'x[mm]')")
      ->default_str("m");
  add_named_option(command, "--angle-unit", options.angle_unit, angles,
                   "rad or deg: the unit of the files' revolute joints, where a column's header names none "
                   "(as in 'q1[deg]')")
      ->default_str("rad");
  if (strict_columns)
    command.add_flag("--strict-columns", options.strict_columns,
                     "A measurement file's columns other than q1..qn and the data's are an error, not a warning");
}

std::vector<std::pair<std::string, MeasurementKind>> kind_values(bool with_points) {
  std::vector<std::pair<std::string, MeasurementKind>> values;
  for (MeasurementKind kind : {MeasurementKind::pose, MeasurementKind::smr3, MeasurementKind::point})
    values.emplace_back(kind_name(kind), kind);
  if (with_points) values.emplace_back(kind_name(MeasurementKind::points), MeasurementKind::points);
  return values;
}

}  // namespace poecal::cli
