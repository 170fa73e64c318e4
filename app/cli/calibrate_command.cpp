#include "calibrate_command.hpp"
#include "calibration_figures.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "output_folder.hpp"
#include "reference_option.hpp"
#include "report_output.hpp"
#include "sigma_option.hpp"

#include "poecal/core/error.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/pipeline/result_record.hpp"
#include "poecal/record/result_json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace poecal::app {

void add_calibrate_command(CLI::App& app, CalibrateOptions& o) {
  CLI::App* c = app.add_subcommand("calibrate", "Identify the robot's minimal parameters from measurements; "
                                                "write result.json and calibrated.json");
  c->add_option("--robot", o.robot, "Built-in robot (ur5, kr500, scara), model file (JSON) or URDF")->required();
  add_urdf_options(*c, o.urdf);
  c->add_option("--calibration", o.calibration, "Measurement CSV to identify from (pose, smr3, point or points)")->required();
  c->add_option("--verification", o.verification, "Measurement CSV to verify the result on");
  std::vector<std::string> methods;
  for (Method m : all_methods()) methods.emplace_back(method_name(m));
  c->add_option("--method", o.method,
                "ml (maximum likelihood), mim (the paper's modified method), tim, robust (ML with Huber weights), or a "
                "baseline: cm2 (adjoint error model), cm3 / cm4 (local POE with / without redundancy), dh (DH with Hayati's beta)")
      ->check(CLI::IsMember(methods))
      ->capture_default_str();
  c->add_option("--sigma", o.sigma, "SP,SR: noise sigmas (m, rad) that fix ML's weights instead of estimating them")
      ->check(sigma_validator());
  c->add_option("--max-iterations", o.max_iterations, "Most updates of the parameters")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  c->add_option("--actual", o.actual, "The true robot as a model file (simulated data), drawn in the renders");
  c->add_flag("--no-report", o.no_report, "Do not write report.pdf and figures/*.png");
  c->add_flag("--no-render", o.no_render, "Do not render the robots (figures/robot_*.png)");
  c->add_option("--out", o.out, "Output folder")->capture_default_str();
  c->add_flag("--force", o.force, std::string(kForceHelp));
  c->add_flag("--register", o.register_frames,
              "Register the measurement frame and the tool frame before calibrating (automatic when the nominal "
              "model is more than 10 mm or 10 mrad RMS from the data)");
  c->add_flag("--no-register", o.no_register, "Never register the measurement and tool frames")->excludes("--register");
  add_reference_option(*c, o.references);
}

IdentificationOptions identification_options(const CalibrateOptions& o) {
  IdentificationOptions io;
  io.method = *parse_method(o.method);
  io.max_iterations = o.max_iterations;
  if (!o.sigma.empty()) io.sigma = parse_sigma(o.sigma);
  return io;
}

namespace {

std::string hex_color(render::Role role) {
  const render::Rgb c = render::role_color(role);
  const auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(c.r), byte(c.g), byte(c.b));
}

/// Renders into `dir` and into `records`; returns them for the report.
/// A render that fails costs the figures, not the calibration.
std::vector<reports::ReportImage> write_renders(OutputDir& dir, const CalibrationResult& result,
                                                std::vector<record::RenderRecord>& records,
                                                const MeasurementSet& calibration, const MeasurementSet* verification,
                                                const Model* actual,
                                                std::future<std::unique_ptr<render::Renderer>>& prepared) {
  std::vector<reports::ReportImage> images;
  try {
    const MeasurementSet& shown = verification ? *verification : calibration;
    const SetReport& errors = verification ? *result.verification : result.calibration;
    const std::unique_ptr<render::Renderer> renderer = prepared.get();
    for (render::RenderedFigure& f : render_result_figures(result, shown, errors, actual, renderer.get())) {
      const std::string file = "figures/" + f.name + ".png";
      dir.write(file, f.png);
      std::vector<record::ColorKey> legend;
      for (const render::Role role : f.legend) legend.push_back({std::string(render::role_name(role)), hex_color(role)});
      records.push_back({file, f.title, f.caption, f.magnification, legend});
      reports::ReportImage& image = images.emplace_back();
      image.title = f.title;
      image.caption = f.caption;
      image.png.assign(f.png.begin(), f.png.end());
      image.legend = legend;
      image.argb = std::move(f.image.pixels);  // the report draws these instead of decoding the PNG
      image.width = f.image.width;
      image.height = f.image.height;
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "poecal: warning: no renders: {}\n", e.what());
    records.clear();
    images.clear();
  }
  return images;
}

void print_registration(std::FILE* out, const CalibrationResult& r) {
  if (!r.registration) return;
  const RegistrationReport& g = *r.registration;
  const auto pose = [](const SE3& x) {
    const Vec4 q = quaternion_from_rotation(x.R);
    return fmt::format("p = ({:.6f}, {:.6f}, {:.6f}) m, q = ({:.6f}, {:.6f}, {:.6f}, {:.6f})", x.p.x(), x.p.y(), x.p.z(),
                       q[0], q[1], q[2], q[3]);
  };
  fmt::print(out, "registration ({}, {} Gauss-Newton iterations):\n", g.requested ? "--register" : "automatic",
             g.transforms.iterations);
  fmt::print(out, "  {{S}} in the measurement frame: {}\n", pose(g.transforms.base));
  if (r.calibration.kind == MeasurementKind::point)
    fmt::print(out, "  measured point in {{T}}: ({:.6f}, {:.6f}, {:.6f}) m\n", g.transforms.tool.p.x(),
               g.transforms.tool.p.y(), g.transforms.tool.p.z());
  else
    fmt::print(out, "  measured frame in {{T}}: {}\n", pose(g.transforms.tool));
  fmt::print(out, "  position RMS without registration: calibration {:.3f} mm", 1e3 * g.calibration_unregistered.position.rms);
  if (g.verification_unregistered) fmt::print(out, ", verification {:.3f} mm", 1e3 * g.verification_unregistered->position.rms);
  fmt::print(out, "; 'before' below is with registration only\n");
}

}  // namespace

int calibrate_and_write(const Model& nominal, const MeasurementSet& calibration, const MeasurementSet* verification,
                        const IdentificationOptions& options, const std::string& out, const OutputOptions& output,
                        RegistrationMode registration) {
  print_joint_limit_warnings(stderr, calibration, nominal);
  if (verification) print_joint_limit_warnings(stderr, *verification, nominal);
  // the renderer gets ready on the other core while the calibration runs
  std::future<std::unique_ptr<render::Renderer>> renderer;
  if (output.render) renderer = prepare_renderer(nominal);
  const CalibrationResult result = calibrate_registered(nominal, calibration, verification, options, registration);
  OutputDir dir(out, output.force);
  std::vector<reports::ReportImage> images;
  std::vector<record::RenderRecord> renders;
  if (output.render) images = write_renders(dir, result, renders, calibration, verification, output.actual, renderer);
  const record::ResultRecord record = pipeline::result_record(result, renders, output.references);
  dir.write("result.json", record::to_json(record));
  dir.write("calibrated.json", model_to_json(result.calibrated));
  // calibrated.json is in the measurement frame; this one in the robot's own base frame
  if (result.registration)
    dir.write("calibrated_base_frame.json",
              model_to_json(registered_model(result.calibrated, {result.registration->transforms.base.inverse(), {}})));
  if (output.report) write_report(dir, record, images);
  dir.commit();
  print_warnings(stderr, result);
  print_registration(stdout, result);
  print_calibration_summary(stdout, result);
  const std::string d = dir.target().string();
  fmt::print("wrote {}/result.json and {}/calibrated.json\n", d, d);
  if (!renders.empty()) fmt::print("wrote {} renders into {}/figures/\n", renders.size(), d);
  if (output.report) fmt::print("wrote {}/report.pdf and {}/figures/\n", d, d);
  return 0;
}

int run_calibrate(const CalibrateOptions& o) {
  const Model nominal = load_robot(o.robot, o.urdf);
  const MeasurementSet calibration = read_measurements(o.calibration);
  std::optional<MeasurementSet> verification;
  if (!o.verification.empty()) verification = read_measurements(o.verification);
  std::optional<Model> actual;
  if (!o.actual.empty()) actual = load_model_file(o.actual);
  return calibrate_and_write(nominal, calibration, verification ? &*verification : nullptr, identification_options(o),
                             o.out,
                             {!o.no_report, !o.no_render, actual ? &*actual : nullptr, o.force, parse_references(o.references)},
                             o.register_frames ? RegistrationMode::always
                             : o.no_register   ? RegistrationMode::never
                                               : RegistrationMode::automatic);
}

}  // namespace poecal::app
