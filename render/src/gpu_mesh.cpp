#include "gpu_mesh.hpp"

#include <Eigen/Geometry>

#include <cstdint>

namespace poecal::render {

namespace {

constexpr int kFloatsPerVertex = 10;  // position, normal, RGBA

bool winding_agrees_with_normals(const TriangleMesh& m) {
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const auto i0 = m.indices[t], i1 = m.indices[t + 1], i2 = m.indices[t + 2];
    const Eigen::Vector3f face = (m.positions[i1] - m.positions[i0]).cross(m.positions[i2] - m.positions[i0]);
    if (face.dot(m.normals[i0] + m.normals[i1] + m.normals[i2]) <= 0) return false;
  }
  return true;
}

Eigen::Vector3d corner(const TriangleMesh& m, bool upper) {
  Eigen::Vector3f c = m.positions.front();
  for (const auto& p : m.positions) {
    if (upper) c = c.cwiseMax(p);
    else c = c.cwiseMin(p);
  }
  return c.cast<double>();
}

}  // namespace

GpuMesh::GpuMesh(const TriangleMesh& mesh)
    : vao(GlVertexArray::make()),
      vertices(GlBuffer::make()),
      indices(GlBuffer::make()),
      index_count(static_cast<GLsizei>(mesh.indices.size())),
      positions(mesh.positions),
      triangles(mesh.indices),
      lo(corner(mesh, false)),
      hi(corner(mesh, true)),
      center((0.5 * (lo + hi)).homogeneous()),
      has_colors(mesh.has_colors),
      closed_outward(winding_agrees_with_normals(mesh)) {
  std::vector<float> data;
  data.reserve(mesh.positions.size() * kFloatsPerVertex);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    data.insert(data.end(), mesh.positions[i].data(), mesh.positions[i].data() + 3);
    data.insert(data.end(), mesh.normals[i].data(), mesh.normals[i].data() + 3);
    data.insert(data.end(), mesh.colors[i].data(), mesh.colors[i].data() + 4);
  }
  glBindVertexArray(vao.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  constexpr GLsizei stride = kFloatsPerVertex * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(6 * sizeof(float)));
  glBindVertexArray(0);
}

void GpuMesh::draw() const {
  glBindVertexArray(vao.get());
  glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, nullptr);
}

}  // namespace poecal::render
