// Not a test: turns a mesh file assimp reads into poecal's binary PLY, moved
// from one frame into another, as assets/meshes/ur5_ros was made (its
// README): the ROS-Industrial UR5's COLLADA meshes, placed by the URDF's
// visual origins, re-expressed in the built-in ur5's link frames, so that the
// built-in model draws them with its own visual origins. PLY loads in a
// fraction of COLLADA's time.
//
//   mesh_to_ply IN OUT  ax ay az aw ai aj ak  bx by bz bw bi bj bk
//
// a: the mesh's pose in {S} at q = 0 (position, quaternion w x y z), b: the
// pose of the frame to write it in; each vertex v becomes b^-1 a v.
#include "poecal/render/mesh.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

Eigen::Isometry3d pose(char** v) {
  const Eigen::Vector3d p(std::atof(v[0]), std::atof(v[1]), std::atof(v[2]));
  const Eigen::Quaterniond q(std::atof(v[3]), std::atof(v[4]), std::atof(v[5]), std::atof(v[6]));
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() = p;
  return t;
}

template <class T>
void put(std::ofstream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof value);  // little-endian on the machines that make assets
}

/// Vertex clustering (Rossignac and Borrel, 1993): the vertices in one cube
/// of the grid whose normals point the same way (within one of 5^3 direction
/// cells, so creases stay) become their mean; triangles that collapse go.
/// Figures show a robot a thousand pixels tall: a cell of about a pixel keeps
/// its look at a fraction of the triangles.
poecal::render::TriangleMesh clustered(const poecal::render::TriangleMesh& m, double cell) {
  std::map<std::array<long, 6>, std::uint32_t> index;
  poecal::render::TriangleMesh out;
  out.has_colors = m.has_colors;
  std::vector<std::uint32_t> to(m.positions.size());
  std::vector<int> members;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Eigen::Vector3f& p = m.positions[i];
    const Eigen::Vector3f n = m.normals[i].normalized();
    const std::array<long, 6> key{std::lround(std::floor(p.x() / cell)),
                                  std::lround(std::floor(p.y() / cell)),
                                  std::lround(std::floor(p.z() / cell)),
                                  std::lround(2 * n.x()),
                                  std::lround(2 * n.y()),
                                  std::lround(2 * n.z())};
    const auto [it, added] = index.emplace(key, static_cast<std::uint32_t>(out.positions.size()));
    if (added) {
      out.positions.emplace_back(Eigen::Vector3f::Zero());
      out.normals.emplace_back(Eigen::Vector3f::Zero());
      out.colors.emplace_back(Eigen::Vector4f::Zero());
      members.push_back(0);
    }
    to[i] = it->second;
    out.positions[it->second] += p;
    out.normals[it->second] += n;
    out.colors[it->second] += m.colors[i];
    ++members[it->second];
  }
  for (std::size_t v = 0; v < out.positions.size(); ++v) {
    out.positions[v] /= static_cast<float>(members[v]);
    out.normals[v].normalize();
    out.colors[v] /= static_cast<float>(members[v]);
  }
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const std::uint32_t a = to[m.indices[t]], b = to[m.indices[t + 1]], c = to[m.indices[t + 2]];
    if (a == b || b == c || a == c) continue;
    const Eigen::Vector3f face = (out.positions[b] - out.positions[a]).cross(out.positions[c] - out.positions[a]);
    if (face.dot(out.normals[a] + out.normals[b] + out.normals[c]) <= 0) continue;  // folded over: dropped
    out.indices.insert(out.indices.end(), {a, b, c});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 17 && argc != 18) {
    std::cerr << "usage: mesh_to_ply IN OUT ax ay az aw ai aj ak bx by bz bw bi bj bk [CELL_M]\n";
    return 2;
  }
  poecal::render::TriangleMesh m = poecal::render::load_mesh(argv[1]);
  // Each triangle wound as its normals face, degenerate ones dropped: the
  // renderer then culls back faces (GpuMesh::closed_outward), half the work.
  std::vector<std::uint32_t> kept;
  std::size_t flipped = 0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const Eigen::Vector3f face = (m.positions[b] - m.positions[a]).cross(m.positions[c] - m.positions[a]);
    const float along = face.dot(m.normals[a] + m.normals[b] + m.normals[c]);
    if (along == 0) continue;
    if (along < 0) {
      std::swap(b, c);
      ++flipped;
    }
    kept.insert(kept.end(), {a, b, c});
  }
  std::cout << argv[1] << ": " << flipped << " triangles turned, " << (m.indices.size() - kept.size()) / 3
            << " degenerate ones dropped\n";
  m.indices = std::move(kept);
  if (argc == 18) m = clustered(m, std::atof(argv[17]));
  const Eigen::Isometry3d t = pose(argv + 10).inverse() * pose(argv + 3);
  std::ofstream out(argv[2], std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << m.positions.size()
      << "\nproperty float x\nproperty float y\nproperty float z\n"
         "property float nx\nproperty float ny\nproperty float nz\n";
  if (m.has_colors) out << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  out << "element face " << m.triangle_count() << "\nproperty list uchar uint vertex_indices\nend_header\n";
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Eigen::Vector3d p = t * m.positions[i].cast<double>();
    const Eigen::Vector3d n = t.linear() * m.normals[i].cast<double>();
    for (int k = 0; k < 3; ++k) put(out, static_cast<float>(p[k]));
    for (int k = 0; k < 3; ++k) put(out, static_cast<float>(n[k]));
    if (m.has_colors)
      for (int k = 0; k < 4; ++k)
        put(out, static_cast<std::uint8_t>(std::lround(std::clamp(m.colors[i][k], 0.0f, 1.0f) * 255)));
  }
  for (std::size_t f = 0; f < m.triangle_count(); ++f) {
    put(out, static_cast<std::uint8_t>(3));
    for (int k = 0; k < 3; ++k) put(out, m.indices[3 * f + static_cast<std::size_t>(k)]);
  }
  std::cout << argv[2] << ": " << m.positions.size() << " vertices, " << m.triangle_count() << " triangles\n";
  return out ? 0 : 1;
}
