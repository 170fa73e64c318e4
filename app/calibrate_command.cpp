#include "calibrate_command.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "report_output.hpp"

#include "poecal/calib/error.hpp"
#include "poecal/calib/model_file.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

namespace poecal::app {

namespace {

/// "SP,SR" with both positive and finite, or nullopt.
std::optional<NoiseSigma> parse_sigma(std::string_view text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos) return std::nullopt;
  double v[2];
  const std::string_view parts[2] = {text.substr(0, comma), text.substr(comma + 1)};
  for (int i = 0; i < 2; ++i) {
    const auto [end, ec] = std::from_chars(parts[i].data(), parts[i].data() + parts[i].size(), v[i]);
    if (parts[i].empty() || ec != std::errc() || end != parts[i].data() + parts[i].size() || !std::isfinite(v[i]) ||
        v[i] <= 0)
      return std::nullopt;
  }
  return NoiseSigma{v[0], v[1]};
}

}  // namespace

void add_calibrate_command(CLI::App& app, CalibrateOptions& o) {
  CLI::App* c = app.add_subcommand("calibrate", "Identify the robot's minimal parameters from measurements; "
                                                "write result.json and calibrated.json");
  c->add_option("--robot", o.robot, "Built-in robot (ur5, kr500, scara) or model file (JSON)")->required();
  c->add_option("--calibration", o.calibration, "Measurement CSV to identify from (pose, smr3 or point)")->required();
  c->add_option("--verification", o.verification, "Measurement CSV to verify the result on");
  c->add_option("--method", o.method, "ml (maximum likelihood), mim (the paper's modified method) or tim")
      ->check(CLI::IsMember({"ml", "mim", "tim"}))
      ->capture_default_str();
  c->add_option("--sigma", o.sigma, "SP,SR: noise sigmas (m, rad) that fix ML's weights instead of estimating them")
      ->check(CLI::Validator(
          [](std::string& s) { return parse_sigma(s) ? std::string() : "expected SP,SR: two positive numbers (m, rad)"; },
          "SP,SR"));
  c->add_option("--max-iterations", o.max_iterations, "Most updates of the parameters")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  c->add_flag("--no-report", o.no_report, "Do not write report.pdf and figures/*.png");
  c->add_option("--out", o.out, "Output folder")->capture_default_str();
}

IdentificationOptions identification_options(const CalibrateOptions& o) {
  IdentificationOptions io;
  io.method = *parse_method(o.method);
  io.max_iterations = o.max_iterations;
  if (!o.sigma.empty()) io.sigma = parse_sigma(o.sigma);
  return io;
}

int calibrate_and_write(const Model& nominal, const MeasurementSet& calibration, const MeasurementSet* verification,
                        const IdentificationOptions& options, const std::string& out, bool report) {
  const CalibrationResult result = calibrate(nominal, calibration, verification, options);
  OutputDir dir(out);
  const std::string result_json = result_to_json(result);
  dir.write("result.json", result_json);
  dir.write("calibrated.json", model_to_json(result.calibrated));
  if (report) write_report(dir, result_json, {});
  dir.commit();
  print_warnings(stderr, result);
  print_calibration_summary(stdout, result);
  fmt::print("wrote {}/result.json and {}/calibrated.json\n", dir.target().string(), dir.target().string());
  if (report) fmt::print("wrote {}/report.pdf and {}/figures/\n", dir.target().string(), dir.target().string());
  return 0;
}

int run_calibrate(const CalibrateOptions& o) {
  const Model nominal = load_robot(o.robot);
  const MeasurementSet calibration = read_measurements(o.calibration);
  std::optional<MeasurementSet> verification;
  if (!o.verification.empty()) verification = read_measurements(o.verification);
  return calibrate_and_write(nominal, calibration, verification ? &*verification : nullptr,
                             identification_options(o), o.out, !o.no_report);
}

}  // namespace poecal::app
