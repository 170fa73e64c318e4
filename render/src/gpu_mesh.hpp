// A mesh uploaded to GL, with its vertices kept for framing.
#pragma once

#include "gl_objects.hpp"
#include "poecal/render/mesh.hpp"

#include <cstdint>
#include <vector>

namespace poecal::render {

struct GpuMesh {
  GlVertexArray vao;
  GlBuffer vertices, indices;
  GLsizei index_count = 0;
  std::vector<Eigen::Vector3f> positions;
  std::vector<std::uint32_t> triangles;  // kept for the floor's contact shadow
  Eigen::Vector3d lo, hi;                // bounding box
  Eigen::Vector4d center;                // of the bounding box, homogeneous
  bool has_colors = false;
  /// Every triangle's winding agrees with its normals, so back faces can be
  /// culled; other meshes are drawn two-sided.
  bool closed_outward = false;

  explicit GpuMesh(const TriangleMesh& mesh);
  void draw() const;
};

}  // namespace poecal::render
