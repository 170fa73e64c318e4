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

#include <cstdint>
#include <cstdio>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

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

}  // namespace

int main(int argc, char** argv) {
  if (argc != 17) {
    std::cerr << "usage: mesh_to_ply IN OUT ax ay az aw ai aj ak bx by bz bw bi bj bk\n";
    return 2;
  }
  const poecal::render::TriangleMesh m = poecal::render::load_mesh(argv[1]);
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
