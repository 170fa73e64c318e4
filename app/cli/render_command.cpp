#include "render_command.hpp"

#include "input_guard.hpp"
#include "output.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/numbers.hpp"
#include "poecal/render/figures.hpp"
#include "poecal/render/magnify.hpp"
#include "poecal/render/renderer.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace poecal::app {

namespace {

/// Locale-independent: "0.5" is a half under every locale.
std::optional<double> parse_number(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  const ParsedNumber n = poecal::parse_number(text);
  return n ? std::optional<double>(n.value) : std::nullopt;
}

std::pair<int, int> parse_size(std::string_view text) {
  const std::size_t x = text.find('x');
  int w = 0, h = 0;
  const auto a = std::from_chars(text.data(), text.data() + (x == text.npos ? text.size() : x), w);
  if (x != text.npos) {
    const auto b = std::from_chars(text.data() + x + 1, text.data() + text.size(), h);
    if (a.ec == std::errc() && a.ptr == text.data() + x && b.ec == std::errc() && b.ptr == text.data() + text.size() &&
        w > 0 && h > 0)
      return {w, h};
  }
  throw std::invalid_argument(fmt::format("'{}' is not a size WIDTHxHEIGHT in pixels, e.g. 1280x960", text));
}

/// A CLI11 validator from a parser that throws invalid_argument.
template <typename Parse>
CLI::Validator parses_as(Parse parse, std::string name) {
  return CLI::Validator(
      [parse](std::string& s) {
        try {
          parse(s);
          return std::string();
        } catch (const std::invalid_argument& e) {
          return std::string(e.what());
        } catch (const InputError& e) {
          return std::string(e.what());
        }
      },
      std::move(name));
}

double parse_magnify(std::string_view text) {
  if (text == "auto") return 0;
  const auto k = parse_number(text);
  if (!k || *k <= 0) throw std::invalid_argument(fmt::format("'{}' is not a positive factor or 'auto'", text));
  return *k;
}

}  // namespace

void add_render_command(CLI::App& app, RenderCommandOptions& o) {
  CLI::App* c = app.add_subcommand("render", "Draw the nominal robot, and the actual and calibrated models given, into a PNG");
  c->add_option("--robot", o.robot, "Built-in robot (ur5, kr500, scara), model file (JSON) or URDF: the nominal robot")->required();
  add_urdf_options(*c, o.urdf);
  c->add_option("--actual", o.actual, "Model file of the actual robot (e.g. simulate --write-actual)");
  c->add_option("--calibrated", o.calibrated, "Model file of the calibrated robot (calibrate writes calibrated.json)");
  c->add_option("--joints", o.joints, "Joint values q1,...,qn (rad, m for prismatic joints); default all zero")
      ->check(parses_as(parse_joint_list, "Q1,...,QN"));
  c->add_option("--view", o.view, "iso, front, side, top or tool (close-up of the tool)")
      ->check(CLI::IsMember({"iso", "front", "side", "top", "tool"}))
      ->capture_default_str();
  c->add_option("--magnify", o.magnify,
                "Draw each model's deviation from the nominal K times larger; 'auto' makes the largest about 4% of the robot")
      ->check(parses_as(parse_magnify, "K"))
      ->capture_default_str();
  c->add_option("--size", o.size, "Image size in pixels")->check(parses_as(parse_size, "WxH"))->capture_default_str();
  c->add_option("--background", o.background, "white or transparent")
      ->check(CLI::IsMember({"white", "transparent"}))
      ->capture_default_str();
  c->add_option("--layout", o.layout, "overlay (see-through robots in one view) or side-by-side")
      ->check(CLI::IsMember({"overlay", "side-by-side"}))
      ->capture_default_str();
  c->add_option("--out", o.out, "PNG file to write")->required();
}

int run_render(const RenderCommandOptions& o) {
  refuse_overwriting_inputs({"--out", o.out}, {{"--robot", o.robot}, {"--actual", o.actual}, {"--calibrated", o.calibrated}});
  const Model nominal = load_robot(o.robot, o.urdf);
  std::optional<Model> actual, calibrated;
  if (!o.actual.empty()) actual = load_model_file(o.actual);
  if (!o.calibrated.empty()) calibrated = load_model_file(o.calibrated);

  Eigen::VectorXd q = Eigen::VectorXd::Zero(nominal.dof());
  if (!o.joints.empty()) {
    const std::vector<double> values = parse_joint_list(o.joints);
    if (static_cast<int>(values.size()) != nominal.dof())
      throw InputError(fmt::format("--joints: robot '{}' has {} joints, but {} values were given", nominal.name,
                                   nominal.dof(), values.size()));
    q = Eigen::Map<const Eigen::VectorXd>(values.data(), nominal.dof());
  }

  render::Comparison comparison;
  comparison.actual = actual ? &*actual : nullptr;
  comparison.calibrated = calibrated ? &*calibrated : nullptr;
  double k = parse_magnify(o.magnify);
  if (k == 0) {
    const std::array<const Model*, 2> compared{comparison.actual, comparison.calibrated};
    k = render::suggested_magnification(nominal, compared, q);
  }
  const render::Scene scene = render::comparison_scene(nominal, comparison, q, k);

  render::RenderOptions options;
  std::tie(options.width, options.height) = parse_size(o.size);
  options.view = *render::parse_view(o.view);
  options.background = o.background == "white" ? render::Background::white : render::Background::transparent;
  options.layout = o.layout == "overlay" ? render::Layout::overlay : render::Layout::side_by_side;

  render::Renderer renderer;
  write_file_atomically(o.out, render::encode_png(renderer.render(scene, options)));
  fmt::print("wrote {} ({}, {} view): {}\n", o.out, o.size, o.view,
             render::comparison_caption(nominal, comparison, q, k));
  return 0;
}

}  // namespace poecal::app
