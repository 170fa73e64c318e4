#include "primitives.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace poecal::render {

namespace {

constexpr int kSegments = 24;
constexpr float kShaftRadius = 0.035f;
constexpr float kHeadRadius = 0.085f;
constexpr float kHeadLength = 0.26f;

std::uint32_t add_vertex(TriangleMesh& m, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  m.positions.push_back(p);
  m.normals.push_back(n.normalized());
  m.colors.emplace_back(1, 1, 1, 1);
  return static_cast<std::uint32_t>(m.positions.size() - 1);
}

/// A ring strip between (z0, r0) and (z1, r1) about z, normals by the slope.
void add_band(TriangleMesh& m, float z0, float r0, float z1, float r1) {
  const float slope = (r0 - r1) / (z1 - z0);
  for (int k = 0; k < kSegments; ++k) {
    const float a0 = 2 * static_cast<float>(M_PI) * static_cast<float>(k) / kSegments;
    const float a1 = 2 * static_cast<float>(M_PI) * static_cast<float>(k + 1) / kSegments;
    const Eigen::Vector3f e0(std::cos(a0), std::sin(a0), 0), e1(std::cos(a1), std::sin(a1), 0);
    const Eigen::Vector3f n0 = e0 + Eigen::Vector3f(0, 0, slope), n1 = e1 + Eigen::Vector3f(0, 0, slope);
    const auto v00 = add_vertex(m, r0 * e0 + Eigen::Vector3f(0, 0, z0), n0);
    const auto v01 = add_vertex(m, r0 * e1 + Eigen::Vector3f(0, 0, z0), n1);
    const auto v10 = add_vertex(m, r1 * e0 + Eigen::Vector3f(0, 0, z1), n0);
    const auto v11 = add_vertex(m, r1 * e1 + Eigen::Vector3f(0, 0, z1), n1);
    m.indices.insert(m.indices.end(), {v00, v01, v11, v00, v11, v10});
  }
}

/// A disc at height z facing -z.
void add_bottom_disc(TriangleMesh& m, float z, float r) {
  const Eigen::Vector3f down(0, 0, -1);
  const auto c = add_vertex(m, Eigen::Vector3f(0, 0, z), down);
  for (int k = 0; k < kSegments; ++k) {
    const float a0 = 2 * static_cast<float>(M_PI) * static_cast<float>(k) / kSegments;
    const float a1 = 2 * static_cast<float>(M_PI) * static_cast<float>(k + 1) / kSegments;
    const auto v0 = add_vertex(m, Eigen::Vector3f(r * std::cos(a0), r * std::sin(a0), z), down);
    const auto v1 = add_vertex(m, Eigen::Vector3f(r * std::cos(a1), r * std::sin(a1), z), down);
    m.indices.insert(m.indices.end(), {c, v1, v0});
  }
}

}  // namespace

TriangleMesh arrow_mesh() {
  TriangleMesh m;
  const float shaft_end = 1 - kHeadLength;
  add_bottom_disc(m, 0, kShaftRadius);
  add_band(m, 0, kShaftRadius, shaft_end, kShaftRadius);
  add_bottom_disc(m, shaft_end, kHeadRadius);
  add_band(m, shaft_end, kHeadRadius, 1, 0);
  return m;
}

TriangleMesh sphere_mesh() {
  TriangleMesh m;
  constexpr int kRings = 16;
  for (int i = 0; i <= kRings; ++i) {
    const float t = static_cast<float>(M_PI) * static_cast<float>(i) / kRings;
    for (int k = 0; k <= kSegments; ++k) {
      const float a = 2 * static_cast<float>(M_PI) * static_cast<float>(k) / kSegments;
      const Eigen::Vector3f p(std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t));
      add_vertex(m, p, p);
    }
  }
  for (int i = 0; i < kRings; ++i)
    for (int k = 0; k < kSegments; ++k) {
      const auto a = static_cast<std::uint32_t>(i * (kSegments + 1) + k);
      const auto b = a + kSegments + 1;
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return m;
}

}  // namespace poecal::render
