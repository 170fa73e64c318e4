#include "poecal/core/kinematics.hpp"

#include "poecal/core/error.hpp"

#include <fmt/format.h>

namespace poecal {

std::vector<SE3> link_placements(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (q.size() != model.dof())
    throw InputError(fmt::format("robot '{}' has {} joints, but {} joint values were given", model.name, model.dof(),
                                 q.size()));
  std::vector<SE3> placements{SE3::identity()};
  for (int i = 0; i < model.dof(); ++i)
    placements.push_back(placements.back() * joint_exp(model.joints[static_cast<std::size_t>(i)], q[i]));
  return placements;
}

}  // namespace poecal
