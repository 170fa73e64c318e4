#include "poecal/render/figures.hpp"

#include "poecal/core/error.hpp"
#include "poecal/render/magnify.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <future>
#include <optional>

namespace poecal::render {

namespace {

// See-through enough that the other robots show through the nominal, opaque
// enough that each colour stays recognisable where two overlap.
constexpr double kNominalOpacity = 0.45;
constexpr double kComparedOpacity = 0.62;

std::string_view color_name(Role role) {
  switch (role) {
    case Role::nominal: return "grey";
    case Role::actual: return "vermilion";
    case Role::calibrated: return "blue";
    case Role::measured: return "orange";
  }
  return "";
}

std::string format_factor(double k) {
  return std::abs(k - std::round(k)) < 1e-9 ? fmt::format("{}", std::llround(k)) : fmt::format("{:g}", k);
}

RobotInstance instance(Model model, const Model& nominal, const Eigen::Ref<const Eigen::VectorXd>& q, Role role,
                       double opacity) {
  if (model.visuals.empty()) model.visuals = nominal.visuals;
  RobotInstance r;
  r.model = std::move(model);
  r.joints = q;
  r.color = role_color(role);
  r.opacity = opacity;
  return r;
}

void check_compatible(const Model& nominal, const Model* other, std::string_view what) {
  if (!other) return;
  if (other->dof() != nominal.dof())
    throw InputError(fmt::format("the {} model '{}' has {} joints, the nominal '{}' {}", what, other->name,
                                 other->dof(), nominal.name, nominal.dof()));
  for (std::size_t i = 0; i < nominal.joints.size(); ++i)
    if (other->joints[i].type != nominal.joints[i].type)
      throw InputError(fmt::format("joint {} of the {} model '{}' is not of the nominal's type", i + 1, what,
                                   other->name));
}

}  // namespace

Scene comparison_scene(const Model& nominal, const Comparison& c, const Eigen::Ref<const Eigen::VectorXd>& q,
                       double k) {
  if (q.size() != nominal.dof())
    throw InputError(fmt::format("robot '{}' has {} joints, but {} joint values were given", nominal.name,
                                 nominal.dof(), q.size()));
  if (nominal.visuals.empty())
    throw InputError(fmt::format("robot '{}' has no link meshes to draw: give them as \"visuals\" in its model file",
                                 nominal.name));
  check_compatible(nominal, c.actual, "actual");
  check_compatible(nominal, c.calibrated, "calibrated");
  Scene scene;
  const bool alone = !c.actual && !c.calibrated && !c.measured_position;
  RobotInstance base = instance(nominal, nominal, q, Role::nominal, alone ? 1.0 : kNominalOpacity);
  if (alone) base.color.reset();  // the meshes' own colours
  scene.robots.push_back(std::move(base));
  if (c.actual)
    scene.robots.push_back(instance(magnified_model(nominal, *c.actual, k), nominal, q, Role::actual, kComparedOpacity));
  if (c.calibrated) {
    Model m = c.calibrated_eta ? magnified_minimal_model(nominal, *c.calibrated_eta, k)
                               : magnified_model(nominal, *c.calibrated, k);
    scene.robots.push_back(instance(std::move(m), nominal, q, Role::calibrated, kComparedOpacity));
  }
  if (c.measured_position) {
    const SE3 f_nom = forward_kinematics(nominal, q);
    const SE3 measured{c.measured_orientation.value_or(f_nom.R), *c.measured_position};
    const SE3 shown = magnified_pose(f_nom, measured, k);
    Marker m;
    m.position = shown.p;
    if (c.measured_orientation) m.orientation = shown.R;
    m.color = role_color(Role::measured);
    scene.markers.push_back(m);
  }
  return scene;
}

std::vector<Role> comparison_roles(const Comparison& c) {
  std::vector<Role> roles{Role::nominal};
  if (c.actual) roles.push_back(Role::actual);
  if (c.calibrated) roles.push_back(Role::calibrated);
  if (c.measured_position) roles.push_back(Role::measured);
  return roles;
}

std::string comparison_caption(const Model& nominal, const Comparison& c, const Eigen::Ref<const Eigen::VectorXd>& q,
                               double k) {
  const std::vector<Role> roles = comparison_roles(c);
  std::string who;
  for (std::size_t i = 0; i < roles.size(); ++i) {
    if (i > 0) who += i + 1 == roles.size() ? " and " : ", ";
    who += roles[i] == Role::measured ? fmt::format("the measured tool frame ({})", color_name(roles[i]))
                                      : fmt::format("{} ({})", role_name(roles[i]), color_name(roles[i]));
  }
  std::string joints;
  for (Eigen::Index i = 0; i < q.size(); ++i) joints += fmt::format("{}{:.3f}", i ? ", " : "", q[i]);
  std::string text = fmt::format("{}: {} at q = ({}); tool frames as RGB (x, y, z) axes.", nominal.name, who, joints);
  if (roles.size() > 1)
    text += fmt::format(" Deviations from the nominal drawn {} times larger (magnification {}x).", format_factor(k),
                        format_factor(k));
  if (c.actual && c.calibrated)
    text += " Where the calibrated robot coincides with the actual one, it is drawn in front.";
  return text;
}

void prepare_calibration_figures(Renderer& renderer, const Model& nominal, const FigureOptions& options) {
  // the nominal, see-through, and a measured marker: every mesh, the triads,
  // the sphere and the overlay's state
  Comparison c;
  c.measured_position = forward_kinematics(nominal, Eigen::VectorXd::Zero(nominal.dof())).p;
  c.measured_orientation = Mat3::Identity();
  RenderOptions ro;
  ro.width = options.width;
  ro.height = options.height;
  ro.background = options.background;
  constexpr int kOverlayFrames = 2;  // iso and tool; side-by-side panels are narrower
  renderer.prepare(comparison_scene(nominal, c, Eigen::VectorXd::Zero(nominal.dof()), 1), ro, kOverlayFrames);
}

std::vector<RenderedFigure> render_calibration_figures(const Model& nominal, const Model* actual,
                                                       const Model& calibrated, const Eigen::VectorXd& q,
                                                       double magnify, const FigureOptions& options) {
  Comparison c;
  c.actual = actual;
  c.calibrated = &calibrated;
  c.calibrated_eta = options.calibrated_eta;
  c.measured_position = options.measured_position;
  c.measured_orientation = options.measured_orientation;
  const std::array<const Model*, 2> compared{actual, &calibrated};
  const double k = magnify > 0 ? magnify : suggested_magnification(nominal, compared, q);
  const Scene scene = comparison_scene(nominal, c, q, k);
  const std::string caption = comparison_caption(nominal, c, q, k);

  struct Spec {
    const char* name;
    const char* title;
    View view;
    Layout layout;
  };
  const std::array<Spec, 3> specs{{{"robot_overlay_iso", "Nominal, actual and calibrated robot", View::iso, Layout::overlay},
                                   {"robot_overlay_tool", "Tool close-up", View::tool, Layout::overlay},
                                   {"robot_side_by_side", "Side by side", View::iso, Layout::side_by_side}}};
  std::optional<Renderer> own;
  Renderer& renderer = options.renderer ? *options.renderer : own.emplace();
  std::vector<RenderedFigure> figures;
  figures.reserve(specs.size());  // the encoding threads hold references to the images
  // each frame is encoded on another thread while the next one is drawn
  std::vector<std::future<std::string>> pngs;
  for (const Spec& s : specs) {
    if (s.layout == Layout::side_by_side && !options.side_by_side) continue;
    RenderOptions ro;
    ro.width = options.width;
    ro.height = options.height;
    ro.view = s.view;
    ro.layout = s.layout;
    ro.background = options.background;
    RenderedFigure f;
    f.name = s.name;
    f.title = actual ? s.title : std::string(s.title) == "Nominal, actual and calibrated robot"
                                     ? "Nominal and calibrated robot"
                                     : s.title;
    f.caption = caption;
    f.magnification = k;
    f.legend = comparison_roles(c);
    f.width = ro.width;
    f.height = ro.height;
    f.image = renderer.render(scene, ro);
    const Image& image = figures.emplace_back(std::move(f)).image;
    pngs.push_back(std::async(std::launch::async, [&image] { return encode_png(image); }));
  }
  for (std::size_t i = 0; i < figures.size(); ++i) figures[i].png = pngs[i].get();
  return figures;
}

}  // namespace poecal::render
