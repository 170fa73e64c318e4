#include "poecal/estimate/compliance.hpp"

#include "poecal/core/error.hpp"
#include "poecal/core/kinematics.hpp"
#include "poecal/estimate/calibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string_view>

namespace poecal {

namespace {

Model rigid(Model m) {
  m.compliance.reset();
  return m;
}

double standard_deviation(const std::vector<double>& x) {
  if (x.size() < 2) return 0;
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double sum = 0;
  for (double v : x) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / static_cast<double>(x.size() - 1));
}

double correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const auto n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < x.size(); ++k) mx += x[k], my += y[k];
  mx /= n, my /= n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxy += (x[k] - mx) * (y[k] - my);
    sxx += (x[k] - mx) * (x[k] - mx);
    syy += (y[k] - my) * (y[k] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

/// The joint angle (or travel) that best explains the tool position error of
/// each pose: the error along the joint's motion of the tool point.
std::vector<double> error_along_joint(const Model& model, const MeasurementSet& data, int joint) {
  std::vector<double> along;
  for (std::size_t k = 0; k < data.size(); ++k) {
    const Eigen::VectorXd q = data.joints.col(static_cast<Eigen::Index>(k));
    const std::vector<SE3> P = link_placements(model, q);
    const SE3 f = forward_kinematics(model, q);
    const Vec6 s = Ad_apply(P[static_cast<std::size_t>(joint)], model.joints[static_cast<std::size_t>(joint)].twist);
    const Vec3 u = s.tail<3>() + s.head<3>().cross(f.p);
    const double u2 = u.squaredNorm();
    along.push_back(u2 > 0 ? (data.poses[k].p - f.p).dot(u) / u2 : 0.0);
  }
  return along;
}

std::vector<std::vector<double>> loads(const Model& model, const MeasurementSet& data, const Loading& loading) {
  std::vector<std::vector<double>> tau(static_cast<std::size_t>(model.dof()));
  for (std::size_t k = 0; k < data.size(); ++k) {
    const JointVector t = gravity_torques(model, data.joints.col(static_cast<Eigen::Index>(k)), loading);
    for (int j = 0; j < model.dof(); ++j) tau[static_cast<std::size_t>(j)].push_back(t[j]);
  }
  return tau;
}

/// sqrt((G - 1) / G sum (k_g - mean)^2) of the identifications without each block.
std::vector<double> jackknife(const MinimalModel& model, const MeasurementSet& calibration,
                              const IdentificationOptions& options, int blocks, const std::vector<int>& entries) {
  std::vector<std::vector<double>> estimates(entries.size());
  const std::size_t m = calibration.size();
  for (int g = 0; g < blocks; ++g) {
    std::vector<std::size_t> kept;
    for (std::size_t k = 0; k < m; ++k)
      if (static_cast<int>(k * static_cast<std::size_t>(blocks) / m) != g) kept.push_back(k);
    try {
      const IdentificationResult r = identify(model, pose_subset(calibration, kept), options);
      for (std::size_t e = 0; e < entries.size(); ++e) estimates[e].push_back(r.eta[entries[e]]);
    } catch (const NotIdentifiableError&) {
      // a block the rest cannot do without: the jackknife then uses the others
    }
  }
  std::vector<double> deviation;
  for (const std::vector<double>& x : estimates) {
    const auto G = static_cast<double>(x.size());
    deviation.push_back(x.size() < 2 ? 0.0 : standard_deviation(x) * (G - 1) / std::sqrt(G));
  }
  return deviation;
}

/// |value| above twice the larger of its two deviations.
bool is_significant(double value, double standard_deviation, double jackknife_deviation) {
  return std::abs(value) > 2 * std::max(standard_deviation, jackknife_deviation);
}

/// A warning for an estimate that is negative and significant (no physical
/// quantity is: `negative` says which) or not significant; none otherwise.
void warn_of_estimate(std::vector<std::string>& warnings, const std::string& estimate, double value, bool significant,
                      std::string_view negative) {
  if (value < 0 && significant)
    warnings.push_back(fmt::format("{} is negative{}: it absorbs an error of another kind", estimate, negative));
  else if (!significant) warnings.push_back(estimate + " is not significant (below twice its deviation)");
}

}  // namespace

ComplianceChoice choose_compliant_joints(const Model& nominal, const MeasurementSet& data, const Loading& loading,
                                         const std::vector<int>& asked) {
  if (nominal.masses.empty())
    throw InputError(fmt::format("robot '{}' has no masses: compliance needs the links' masses and centres of mass "
                                 "(a URDF's <inertial>, a model file's \"masses\")",
                                 nominal.name));
  check_compliance(nominal, Compliance{std::vector<double>(static_cast<std::size_t>(nominal.dof()), 0.0), loading});
  ComplianceChoice choice;
  std::vector<double> peak;  // per joint, the largest |load|
  for (const std::vector<double>& tau : loads(rigid(nominal), data, loading)) {
    choice.load_spread.push_back(standard_deviation(tau));
    peak.push_back(0);
    for (double t : tau) peak.back() = std::max(peak.back(), std::abs(t));
  }
  for (int j = 0; j < nominal.dof(); ++j) {
    const auto uj = static_cast<std::size_t>(j);
    if (!asked.empty()) {
      if (std::find(asked.begin(), asked.end(), j) != asked.end()) choice.joints.push_back(j);
      continue;
    }
    const double spread = choice.load_spread[uj];
    const bool varies = spread > kLoadSpreadFloor && spread > kLoadSpreadFraction * peak[uj];
    (varies ? choice.joints : choice.left_out).push_back(j);
  }
  return choice;
}

bool JointCompliance::significant() const { return is_significant(k, standard_deviation, jackknife_deviation); }

bool PayloadMassEstimate::significant() const { return is_significant(mass, standard_deviation, jackknife_deviation); }

ComplianceReport compliance_report(const CalibrationResult& result, const MeasurementSet& calibration,
                                   const IdentificationOptions& options, const std::vector<int>& left_out) {
  ComplianceReport report;
  report.loading = result.calibrated.compliance->loading;
  report.left_out = left_out;
  report.jackknife_blocks = static_cast<int>(std::min<std::size_t>(kJackknifeBlocks, calibration.size()));
  const MinimalModel model(rigid(result.nominal), ComplianceSpec{options.compliance->joints, report.loading,
                                                                 options.compliance->estimate_payload_mass});
  std::vector<int> entries;
  for (int j : options.compliance->joints) entries.push_back(model.compliance_parameter(j));
  if (model.payload_mass_parameter() >= 0) entries.push_back(model.payload_mass_parameter());
  const std::vector<double> jack = jackknife(model, calibration, options, report.jackknife_blocks, entries);
  const std::vector<std::vector<double>> tau = loads(rigid(result.calibrated), calibration, report.loading);
  // The geometric model on the same data and frames: what the compliances are to explain.
  IdentificationOptions geometric_options = options;
  geometric_options.compliance.reset();
  const MinimalModel geometric_model(rigid(result.nominal));
  const Model geometric = geometric_model.actual_model(identify(geometric_model, calibration, geometric_options).eta,
                                                       result.nominal.name + "-geometric");
  const std::vector<int>& identified = result.identification.identified;
  const auto formal_deviation = [&](int entry) {
    const auto at = std::find(identified.begin(), identified.end(), entry);
    return at == identified.end() ? 0.0
                                  : result.identification.identifiability.standard_deviations[at - identified.begin()];
  };
  for (std::size_t e = 0; e < options.compliance->joints.size(); ++e) {
    JointCompliance c;
    c.joint = options.compliance->joints[e];
    c.k = result.identification.eta[entries[e]];
    c.standard_deviation = formal_deviation(entries[e]);
    c.jackknife_deviation = jack[e];
    const std::vector<double>& t = tau[static_cast<std::size_t>(c.joint)];
    c.load_min = *std::min_element(t.begin(), t.end());
    c.load_max = *std::max_element(t.begin(), t.end());
    c.deflection_min = std::min(c.k * c.load_min, c.k * c.load_max);
    c.deflection_max = std::max(c.k * c.load_min, c.k * c.load_max);
    c.correlation_before = correlation(t, error_along_joint(geometric, calibration, c.joint));
    c.correlation_after = correlation(t, error_along_joint(result.calibrated, calibration, c.joint));
    report.joints.push_back(c);
  }
  if (const int entry = model.payload_mass_parameter(); entry >= 0)
    report.payload_mass = {result.identification.eta[entry], formal_deviation(entry), jack.back()};
  return report;
}

std::vector<std::string> compliance_warnings(const ComplianceReport& report, const Model& model) {
  std::vector<std::string> warnings;
  for (int j : report.left_out)
    warnings.push_back(fmt::format("{}: its gravity load hardly varies over the data; its compliance is left out",
                                   joint_label(model, j)));
  for (const JointCompliance& c : report.joints) {
    const bool revolute = model.joints[static_cast<std::size_t>(c.joint)].type == JointType::revolute;
    const double unit = revolute ? 1e3 : 1e6;  // mrad/Nm, um/N
    const std::string value = fmt::format("k = {:.4g} +- {:.2g} (jackknife {:.2g}) {}", c.k * unit,
                                          c.standard_deviation * unit, c.jackknife_deviation * unit,
                                          revolute ? "mrad/Nm" : "um/N");
    warn_of_estimate(warnings, fmt::format("{}: {}", joint_label(model, c.joint), value), c.k, c.significant(),
                     ", which no spring is");
  }
  if (const std::optional<PayloadMassEstimate>& p = report.payload_mass)
    warn_of_estimate(warnings,
                     fmt::format("payload mass {:.4g} +- {:.2g} (jackknife {:.2g}) kg", p->mass, p->standard_deviation,
                                 p->jackknife_deviation),
                     p->mass, p->significant(), "");
  return warnings;
}

}  // namespace poecal
