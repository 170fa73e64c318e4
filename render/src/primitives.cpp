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

/// A disc at height z facing -z, or +z when `up`.
void add_disc(TriangleMesh& m, float z, float r, bool up = false, int segments = kSegments) {
  const Eigen::Vector3f n(0, 0, up ? 1.0f : -1.0f);
  const auto c = add_vertex(m, Eigen::Vector3f(0, 0, z), n);
  for (int k = 0; k < segments; ++k) {
    const float a0 = 2 * static_cast<float>(M_PI) * static_cast<float>(k) / static_cast<float>(segments);
    const float a1 = 2 * static_cast<float>(M_PI) * static_cast<float>(k + 1) / static_cast<float>(segments);
    const auto v0 = add_vertex(m, Eigen::Vector3f(r * std::cos(a0), r * std::sin(a0), z), n);
    const auto v1 = add_vertex(m, Eigen::Vector3f(r * std::cos(a1), r * std::sin(a1), z), n);
    if (up) m.indices.insert(m.indices.end(), {c, v0, v1});
    else m.indices.insert(m.indices.end(), {c, v1, v0});
  }
}

void add_bottom_disc(TriangleMesh& m, float z, float r) { add_disc(m, z, r); }

/// A side band of a cylinder with `segments` facets, normals radial.
void add_side(TriangleMesh& m, float z0, float z1, float r, int segments) {
  for (int k = 0; k < segments; ++k) {
    const float a0 = 2 * static_cast<float>(M_PI) * static_cast<float>(k) / static_cast<float>(segments);
    const float a1 = 2 * static_cast<float>(M_PI) * static_cast<float>(k + 1) / static_cast<float>(segments);
    const Eigen::Vector3f e0(std::cos(a0), std::sin(a0), 0), e1(std::cos(a1), std::sin(a1), 0);
    const auto v00 = add_vertex(m, r * e0 + Eigen::Vector3f(0, 0, z0), e0);
    const auto v01 = add_vertex(m, r * e1 + Eigen::Vector3f(0, 0, z0), e1);
    const auto v10 = add_vertex(m, r * e0 + Eigen::Vector3f(0, 0, z1), e0);
    const auto v11 = add_vertex(m, r * e1 + Eigen::Vector3f(0, 0, z1), e1);
    m.indices.insert(m.indices.end(), {v00, v01, v11, v00, v11, v10});
  }
}

// URDF primitives are often a robot's largest parts (a TIAGo's torso): finer
// than the markers, so that their outline stays round at full-page size.
constexpr int kPrimitiveSegments = 64;
constexpr int kPrimitiveRings = 32;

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

TriangleMesh shaft_mesh() {
  TriangleMesh m;
  add_side(m, 0, 1, 1, kSegments);
  add_disc(m, 0, 1);
  add_disc(m, 1, 1, true);
  return m;
}

TriangleMesh cone_mesh() {
  TriangleMesh m;
  add_disc(m, 0, 1);
  add_band(m, 0, 1, 1, 0);
  return m;
}

namespace {

TriangleMesh uv_sphere(float radius, int rings, int segments) {
  TriangleMesh m;
  for (int i = 0; i <= rings; ++i) {
    const float t = static_cast<float>(M_PI) * static_cast<float>(i) / static_cast<float>(rings);
    for (int k = 0; k <= segments; ++k) {
      const float a = 2 * static_cast<float>(M_PI) * static_cast<float>(k) / static_cast<float>(segments);
      const Eigen::Vector3f p(std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t));
      add_vertex(m, radius * p, p);
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < segments; ++k) {
      const auto a = static_cast<std::uint32_t>(i * (segments + 1) + k);
      const auto b = a + static_cast<std::uint32_t>(segments) + 1;
      // no zero-area triangles at the poles: the winding check (gpu_mesh.cpp) then lets GL cull back faces
      if (i > 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
      if (i + 1 < rings) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
    }
  return m;
}

}  // namespace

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

TriangleMesh box_mesh(const Eigen::Vector3f& size) {
  TriangleMesh m;
  const Eigen::Vector3f h = size / 2;
  for (int axis = 0; axis < 3; ++axis)
    for (const float side : {-1.0f, 1.0f}) {
      // u, v span the face so that u x v points out along side * axis
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      Eigen::Vector3f n = Eigen::Vector3f::Zero(), u = Eigen::Vector3f::Zero(), v = Eigen::Vector3f::Zero();
      n[axis] = side;
      u[a1] = side * h[a1];
      v[a2] = h[a2];
      const Eigen::Vector3f c = side * h[axis] * Eigen::Vector3f::Unit(axis);
      const auto p0 = add_vertex(m, c - u - v, n), p1 = add_vertex(m, c + u - v, n);
      const auto p2 = add_vertex(m, c + u + v, n), p3 = add_vertex(m, c - u + v, n);
      m.indices.insert(m.indices.end(), {p0, p1, p2, p0, p2, p3});
    }
  return m;
}

TriangleMesh cylinder_mesh(float radius, float length) {
  TriangleMesh m;
  add_side(m, -length / 2, length / 2, radius, kPrimitiveSegments);
  add_disc(m, -length / 2, radius, false, kPrimitiveSegments);
  add_disc(m, length / 2, radius, true, kPrimitiveSegments);
  return m;
}

TriangleMesh sphere_mesh(float radius) { return uv_sphere(radius, kPrimitiveRings, kPrimitiveSegments); }

}  // namespace poecal::render
