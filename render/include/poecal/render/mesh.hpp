// Triangle meshes as the renderer draws them, loaded from any format assimp
// reads (STL, OBJ, COLLADA, glTF 2.0, PLY, ...).
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace poecal::render {

/// Indexed triangles in metres, in the mesh's own frame (z up), with a normal
/// and an sRGB + alpha colour per vertex.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector4f> colors;
  std::vector<std::uint32_t> indices;
  /// True when the file gave vertex or material colours; false gives the
  /// renderer's default grey, so that an untextured mesh is still visible.
  bool has_colors = false;

  std::size_t triangle_count() const { return indices.size() / 3; }
};

/// Reads every triangle of the file's scene, with node transforms applied.
/// COLLADA units are honoured; COLLADA and glTF files, which declare an up
/// axis (glTF: always +y), are turned so that it becomes +z, poecal's up. STL,
/// OBJ and PLY carry no units and are read as metres in the robot's frame.
/// Normals are generated (smoothed below 60 degrees) when the file has none.
/// A missing, unreadable or empty file is an InputError naming it.
TriangleMesh load_mesh(const std::filesystem::path& path);

}  // namespace poecal::render
