// `poecal calibrate` and what `calibrate` and `demo` print after a run.
#include "commands.hpp"

#include "poecal/pipeline/calibrate.hpp"

#include "poecal/pipeline/option_values.hpp"

#include <fmt/format.h>

namespace poecal::cli {

namespace {

struct CalibrateArgs {
  RobotArgs robot;
  pipeline::CalibrateOptions options;
  bool no_report = false, no_render = false;
  bool register_frames = false, no_register = false;
};

std::vector<std::pair<std::string, Method>> method_values() {
  std::vector<std::pair<std::string, Method>> values;
  for (Method m : all_methods()) values.emplace_back(std::string(method_name(m)), m);
  return values;
}

/// "cross-validation (5 folds, seed 1): held-out 2.9000 mm / 3.1000 mrad RMS (ml)", a line per variant.
void print_cross_validation(const record::CrossValidationInfo& cv) {
  for (const record::CrossValidationInfo::Variant& v : cv.variants) {
    fmt::print("cross-validation ({} folds, seed {}): held-out {:.4f} mm", cv.folds, cv.seed, v.position_rms_m * 1e3);
    if (v.orientation_rms_rad) fmt::print(" / {:.4f} mrad", *v.orientation_rms_rad * 1e3);
    fmt::print(" RMS ({}){}\n", v.label, v.failed_folds ? fmt::format(", {} folds failed", v.failed_folds) : "");
  }
}

/// --cross-validate K and --cv-seed S (docs/cross-validation.md).
void add_cross_validation_options(CLI::App& c, pipeline::CrossValidationRequest& r) {
  c.add_option("--cross-validate", r.folds,
               "K: also score the run's options on K folds of the calibration poses, each held out in turn and "
               "predicted by a calibration on the others (2 to the number of poses; into result.json and the "
               "summary)")
      ->type_name("K")
      ->check(CLI::Validator(
          [](std::string& value) {
            int k = 0;
            if (CLI::detail::lexical_cast(value, k) && k >= 2) return std::string();
            return "the number of folds must be from 2 to the calibration set's poses, got " + value;
          },
          ""));
  c.add_option("--cv-seed", r.seed, "Seed of the folds of --cross-validate (recorded in result.json)")
      ->needs("--cross-validate")
      ->capture_default_str();
}

int run(CalibrateArgs& a) {
  pipeline::CalibrateOptions& o = a.options;
  o.robot = robot_source(a.robot);
  o.output.report = !a.no_report;
  o.output.render = !a.no_render;
  o.registration = a.register_frames ? RegistrationMode::always
                   : a.no_register   ? RegistrationMode::never
                                     : RegistrationMode::automatic;
  print_calibration_run(pipeline::run_calibration(o, console_log("fold calibrations")));
  return 0;
}

}  // namespace

CLI::Option* add_error_arrows_option(CLI::App& command, std::optional<double>& target) {
  return add_parsed_option(command, "--error-arrows", target, pipeline::parse_magnify,
                           "Draw each pose's position error vector (measured minus model position) in the error "
                           "field (figures/error_field.png; render: with --error-field) as an arrow from its marker, "
                           "FACTOR times as long, in both panels; 'auto': the largest 1, 2 or 5 x 10^n that keeps the "
                           "longest before calibration within a tenth of the figure")
      ->type_name("auto|FACTOR");
}

CLI::Option* add_reference_option(CLI::App& command, std::vector<record::Reference>& target) {
  return command
      .add_option_function<std::vector<std::string>>(
          "--reference",
          [&target](const std::vector<std::string>& specs) {
            target.clear();
            for (const std::string& s : specs) {
              try {
                target.push_back(pipeline::parse_reference(s, ""));
              } catch (const std::exception& e) {
                throw CLI::ValidationError("--reference", e.what());
              }
            }
          },
          "LABEL=RMS_MM: a published verification position RMS (mm) on the same data, shown beside poecal's on the "
          "report's summary (repeatable)")
      ->type_name("LABEL=RMS_MM");
}

Command add_calibrate_command(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CalibrateArgs& a = *args;
  pipeline::CalibrateOptions& o = a.options;
  CLI::App* c = app.add_subcommand("calibrate", "Identify the robot's minimal parameters from measurements; "
                                                "write result.json and calibrated.json");
  add_robot_options(*c, a.robot, "Built-in robot (ur5, kr500, scara), model file (JSON) or URDF")->required();
  c->add_option("--calibration", o.calibration, "Measurement CSV to identify from (pose, smr3, point or points)")
      ->required();
  c->add_option("--verification", o.verification, "Measurement CSV to verify the result on");
  add_read_options(*c, o.read, true);
  add_named_option(
      *c, "--method", o.identification.method, method_values(),
      "ml (maximum likelihood), mim (the paper's modified method), tim, robust (ML with Huber weights), or "
      "a baseline: cm2 (adjoint error model), cm3 / cm4 (local POE with / without redundancy), dh (DH with "
      "Hayati's beta)")
      ->default_str("ml");
  add_parsed_option(*c, "--sigma", o.identification.sigma, pipeline::parse_sigma,
                    "SP,SR: noise sigmas (m, rad) that fix ML's weights instead of estimating them")
      ->type_name("SP,SR");
  c->add_option("--max-iterations", o.identification.max_iterations, "Most updates of the parameters")
      ->check(CLI::Range(1, IdentificationOptions::kMaxIterations))
      ->capture_default_str();
  c->add_flag("--compliance", o.compliance.enabled,
              "Identify a compliance per joint beside the geometry: joint i stands at q_i + k_i tau_i(q) under "
              "gravity (the joints whose load varies over the data; needs the robot's masses)");
  c->add_option("--compliance-joints", o.compliance.joints,
                "NAMES: the compliant joints (URDF names or numbers from 1, comma-separated) instead of those chosen")
      ->delimiter(',')
      ->type_name("NAMES");
  add_parsed_option(*c, "--gravity", o.compliance.loading.gravity, pipeline::parse_vector3,
                    "X,Y,Z: gravity in the robot's base frame, m/s^2 (default 0,0,-9.81: floor-mounted)")
      ->type_name("X,Y,Z");
  add_parsed_option(*c, "--payload", o.compliance.loading.payload, pipeline::parse_payload,
                    "MASS[,X,Y,Z]: a payload at the tool, kg, its centre in the tool frame (m)")
      ->type_name("MASS[,X,Y,Z]");
  c->add_flag("--estimate-payload", o.compliance.estimate_payload_mass,
              "With --compliance: identify the payload's mass too, through the joints' deflections (its centre "
              "from --payload, else the tool's origin; a mass given there is where the iteration starts)");
  c->add_option("--actual", o.actual, "The true robot as a model file (simulated data), drawn in the renders");
  c->add_flag("--no-report", a.no_report, "Do not write report.pdf and figures/*.png");
  c->add_flag("--no-render", a.no_render,
              "Do not render the robots and the error field (figures/robot_*.png, figures/error_field.png)");
  c->add_option("--out", o.out, "Output folder")->capture_default_str();
  c->add_flag("--force", o.output.force, std::string(kForceHelp));
  c->add_flag("--register", a.register_frames,
              "Register the measurement frame and the tool frame before calibrating (automatic when the nominal "
              "model is more than 10 mm or 10 mrad RMS from the data)");
  c->add_flag("--no-register", a.no_register, "Never register the measurement and tool frames")->excludes("--register");
  add_error_arrows_option(*c, o.output.error_arrows)->excludes("--no-render");  // nothing to draw them in
  add_reference_option(*c, o.output.references);
  add_cross_validation_options(*c, o.output.cross_validation);
  return {c, [args] { return run(*args); }};
}

void print_calibration_run(const pipeline::CalibrationRun& run) {
  fmt::print("{}", run.result.full_report());
  if (run.record.cross_validation) print_cross_validation(*run.record.cross_validation);
  const std::string d = run.folder.string();
  fmt::print("wrote {}/result.json and {}/calibrated.json\n", d, d);
  if (!run.record.renders.empty()) fmt::print("wrote {} renders into {}/figures/\n", run.record.renders.size(), d);
  if (run.report) fmt::print("wrote {}/report.pdf and {}/figures/\n", d, d);
}

}  // namespace poecal::cli
