// Meshes through assimp: one flat list of triangles per file, colours from
// the vertices or the materials, z up.
#include "poecal/render/mesh.hpp"

#include "poecal/core/error.hpp"

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <system_error>

namespace poecal::render {

namespace {

// Facets of CAD meshes meet at 90 degrees and more; curved surfaces
// tessellated for display step by less than 60.
constexpr float kSmoothingAngleDegrees = 60;
constexpr float kMinNormalLength = 1e-6f;

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// glTF is +y up by definition. COLLADA's <up_axis> is ignored, as RViz and
/// MoveIt do: URDF meshes are drawn there, and many say Y_UP in link frames.
bool is_y_up_format(const std::string& ext) { return ext == ".gltf" || ext == ".glb"; }

/// glTF colours are linear (glTF 2.0, 3.9.2); poecal's are sRGB like every
/// other format's.
bool has_linear_colors(const std::string& ext) { return ext == ".gltf" || ext == ".glb"; }

float linear_to_srgb(float c) { return std::pow(std::clamp(c, 0.0f, 1.0f), 1.0f / 2.2f); }

/// The material's colour, unless assimp made the material up for a format
/// without any (its "DefaultMaterial").
bool material_color(const aiMaterial* material, Eigen::Vector4f& rgba) {
  aiString name;
  if (material->Get(AI_MATKEY_NAME, name) == AI_SUCCESS && std::string(name.C_Str()) == AI_DEFAULT_MATERIAL_NAME)
    return false;
  aiColor4D c;
  if (aiGetMaterialColor(material, AI_MATKEY_BASE_COLOR, &c) != AI_SUCCESS &&
      aiGetMaterialColor(material, AI_MATKEY_COLOR_DIFFUSE, &c) != AI_SUCCESS)
    return false;
  float opacity = 1;
  if (aiGetMaterialFloat(material, AI_MATKEY_OPACITY, &opacity) != AI_SUCCESS) opacity = 1;
  rgba = {c.r, c.g, c.b, std::clamp(c.a * opacity, 0.0f, 1.0f)};
  return true;
}

/// Some STL writers leave the facet normals zero: take the triangle's own.
void repair_normals(TriangleMesh& mesh) {
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    const Eigen::Vector3f face =
        (mesh.positions[i1] - mesh.positions[i0]).cross(mesh.positions[i2] - mesh.positions[i0]);
    for (const std::uint32_t i : {i0, i1, i2}) {
      Eigen::Vector3f& n = mesh.normals[i];
      if (!n.allFinite() || n.norm() < kMinNormalLength)
        n = face.norm() > 0 ? face.normalized() : Eigen::Vector3f::UnitZ();
    }
  }
}

/// Appends one assimp mesh's triangles, turned z up and with sRGB colours.
void append_mesh(TriangleMesh& out, const aiScene& scene, const aiMesh& mesh, bool y_up, bool linear) {
  Eigen::Vector4f material_rgba(1, 1, 1, 1);
  const bool has_material = mesh.mMaterialIndex < scene.mNumMaterials &&
                            material_color(scene.mMaterials[mesh.mMaterialIndex], material_rgba);
  const bool has_vertex_colors = mesh.HasVertexColors(0);
  out.has_colors = out.has_colors || has_material || has_vertex_colors;
  const auto base = static_cast<std::uint32_t>(out.positions.size());
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    const aiVector3D& p = mesh.mVertices[v];
    const aiVector3D n = mesh.HasNormals() ? mesh.mNormals[v] : aiVector3D(0, 0, 0);
    // y up -> z up: (x, y, z) -> (x, -z, y), a quarter turn about x
    out.positions.push_back(y_up ? Eigen::Vector3f(p.x, -p.z, p.y) : Eigen::Vector3f(p.x, p.y, p.z));
    out.normals.push_back(y_up ? Eigen::Vector3f(n.x, -n.z, n.y) : Eigen::Vector3f(n.x, n.y, n.z));
    Eigen::Vector4f c = material_rgba;
    if (has_vertex_colors) {
      const aiColor4D& vc = mesh.mColors[0][v];
      c = {vc.r, vc.g, vc.b, vc.a};
    } else if (!has_material) {
      c = {0.7f, 0.7f, 0.7f, 1.0f};
    }
    if (linear) c.head<3>() = c.head<3>().unaryExpr([](float x) { return linear_to_srgb(x); });
    out.colors.push_back(c);
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;
    for (unsigned k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
  }
}

}  // namespace

TriangleMesh load_mesh(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw_input_error(path.string(), 0, "", "no such mesh file");
  if (std::filesystem::is_directory(path, ec))
    throw_input_error(path.string(), 0, "", "is a directory, expected a mesh file");

  // One importer per thread: making one registers every format's reader and
  // every post-processing step, which cost more than reading a robot's meshes.
  static thread_local Assimp::Importer importer;
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, kSmoothingAngleDegrees);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  struct FreeScene {
    Assimp::Importer& importer;
    ~FreeScene() { importer.FreeScene(); }
  } free_scene{importer};
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                              aiProcess_GenSmoothNormals |
                                                              aiProcess_PreTransformVertices | aiProcess_SortByPType |
                                                              aiProcess_FindDegenerates);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw_input_error(path.string(), 0, "", "cannot read the mesh: {}", importer.GetErrorString());

  const std::string ext = lower_extension(path);
  const bool y_up = is_y_up_format(ext);
  const bool linear = has_linear_colors(ext);
  TriangleMesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) append_mesh(out, *scene, *mesh, y_up, linear);
  }
  if (out.indices.empty()) throw_input_error(path.string(), 0, "", "the mesh has no triangles");
  repair_normals(out);
  return out;
}

}  // namespace poecal::render
