// `poecal render`: the nominal robot and the models given, at given joint values, into a PNG.
#include "commands.hpp"

#include "poecal/pipeline/render_robots.hpp"

#include "poecal/io/numbers.hpp"
#include "poecal/pipeline/option_values.hpp"

#include <fmt/format.h>

namespace poecal::cli {

namespace {

struct RenderArgs {
  RobotArgs robot;
  pipeline::RenderCommandOptions options;
  std::pair<int, int> size{1280, 960};  // --size, in options.render when run
};

const std::vector<std::pair<std::string, render::View>> kViews{{"iso", render::View::iso},
                                                               {"front", render::View::front},
                                                               {"side", render::View::side},
                                                               {"top", render::View::top},
                                                               {"tool", render::View::tool}};
const std::vector<std::pair<std::string, render::Background>> kBackgrounds{
    {"white", render::Background::white}, {"transparent", render::Background::transparent}};
const std::vector<std::pair<std::string, render::Layout>> kLayouts{{"overlay", render::Layout::overlay},
                                                                   {"side-by-side", render::Layout::side_by_side}};

int run(RenderArgs& a) {
  pipeline::RenderCommandOptions& o = a.options;
  o.robot = robot_source(a.robot);
  std::tie(o.render.width, o.render.height) = a.size;
  const pipeline::RenderRun run = pipeline::run_render(o, console_log());
  if (o.error_field) {
    fmt::print("wrote {} (error field of {}): {}\n", o.out, o.result, run.caption);
    return 0;
  }
  fmt::print("wrote {} ({}x{}, {} view): {}\n", o.out, o.render.width, o.render.height,
             render::view_name(o.render.view), run.caption);
  return 0;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  RenderArgs& a = *args;
  pipeline::RenderCommandOptions& o = a.options;
  render::RenderOptions& r = o.render;
  CLI::App* c =
      app.add_subcommand("render", "Draw the nominal robot, and the actual and calibrated models given, into a PNG");
  add_robot_options(*c, a.robot,
                    "Built-in robot (ur5, kr500, scara), model file (JSON) or URDF: the nominal robot (required "
                    "unless --error-field)");
  c->add_option("--actual", o.actual, "Model file of the actual robot (e.g. simulate --write-actual)");
  c->add_option("--calibrated", o.calibrated, "Model file of the calibrated robot (calibrate writes calibrated.json)");
  add_parsed_option(*c, "--joints", o.joints, parse_joint_list,
                    "Joint values q1,...,qn (rad, m for prismatic joints); default all zero")
      ->type_name("Q1,...,QN");
  add_named_option(*c, "--view", r.view, kViews, "iso, front, side, top or tool (close-up of the tool)")
      ->default_str("iso");
  add_parsed_option(*c, "--magnify", o.magnify, pipeline::parse_magnify,
                    "Draw each model's deviation from the nominal K times larger; 'auto' makes the largest about 4% of "
                    "the robot")
      ->type_name("K")
      ->default_str("auto");
  add_parsed_option(*c, "--size", a.size, pipeline::parse_size, "Image size in pixels")
      ->type_name("WxH")
      ->default_str("1280x960");
  add_named_option(*c, "--background", r.background, kBackgrounds, "white or transparent")->default_str("white");
  add_named_option(*c, "--layout", r.layout, kLayouts, "overlay (see-through robots in one view) or side-by-side")
      ->default_str("overlay");
  c->add_flag("--error-field", o.error_field,
              "Draw the error-field figure of --result instead: measured positions coloured by position error, "
              "before and after calibration (what calibrate writes as figures/error_field.png)");
  c->add_option("--result", o.result,
                "With --error-field: the result.json of a calibration (calibrated.json beside it gives the robot)")
      ->type_name("FILE");
  add_error_arrows_option(*c, o.error_arrows);
  c->add_flag("--label", o.label,
              "Burn a title, the magnification and a scale bar (a round length at the robot's depth) into the "
              "image, in bands at its top and bottom: for images seen without a caption (CI artifacts)");
  c->add_option("--out", o.out, "PNG file to write")->required();
  return {c, [args] { return run(*args); }};
}

}  // namespace poecal::cli
