// A comparison of robot models at one configuration as a scene to render:
// the nominal robot, the actual and calibrated models with their deviations
// from it magnified, and the measured tool; and the caption that says what
// the figure shows.
#pragma once

#include "poecal/core/lie.hpp"
#include "poecal/core/model.hpp"
#include "poecal/record/result_record.hpp"
#include "poecal/render/colors.hpp"
#include "poecal/render/scene.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace poecal::pipeline {

/// What to compare with the nominal robot.
struct Comparison {
  const Model* actual = nullptr;      // the simulated truth, when known
  const Model* calibrated = nullptr;  // the identified model
  /// The calibrated model's minimal parameters: with them the magnified model
  /// is MinimalModel(nominal).actual_model(k eta) (poecal/core/magnify.hpp).
  const Eigen::VectorXd* calibrated_eta = nullptr;
  /// For measured data without a true model: the tool as measured at these
  /// joint values, a sphere (and a triad when the orientation was measured).
  std::optional<Vec3> measured_position;
  std::optional<Mat3> measured_orientation;
};

/// The robots of `comparison` at q, each in its role's colour (colors.hpp),
/// deviations from the nominal magnified k times, all drawn with the
/// nominal's meshes. The nominal alone is drawn opaque in its meshes' own
/// colours; with others every robot is see-through. InputError when q or a
/// model does not fit the nominal, or the nominal has no meshes.
render::Scene comparison_scene(const Model& nominal, const Comparison& comparison,
                               const Eigen::Ref<const Eigen::VectorXd>& q, double k);

/// The roles shown in a comparison scene, in the order of its robots and
/// markers: the legend of its figure.
std::vector<render::Role> comparison_roles(const Comparison& comparison);

/// The legend as result.json records it: [{"nominal", "#999999"}, ...].
std::vector<record::ColorKey> color_keys(const std::vector<render::Role>& roles);

/// "nominal (grey), actual (vermilion) and calibrated (blue) ...; deviations
/// from the nominal drawn 200 times larger".
std::string comparison_caption(const Model& nominal, const Comparison& comparison,
                               const Eigen::Ref<const Eigen::VectorXd>& q, double k);

}  // namespace poecal::pipeline
