#include "poecal/render/scene.hpp"

namespace poecal::render {

std::vector<SE3> link_motions(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  std::vector<SE3> motions{SE3::identity()};
  for (int i = 0; i < model.dof(); ++i)
    motions.push_back(motions.back() * joint_exp(model.joints[static_cast<std::size_t>(i)], q[i]));
  return motions;
}

}  // namespace poecal::render
