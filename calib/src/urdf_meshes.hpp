// Where a URDF's mesh references point: package://, file:// and relative paths.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace poecal {

/// Resolves URDF mesh file names against a package search path and the URDF's
/// own folder (UrdfOptions::package_path).
class MeshSearch {
 public:
  MeshSearch(std::string source, const std::vector<std::string>& package_path);

  /// The mesh file, or nullopt with `why` saying what was looked for.
  std::optional<std::string> resolve(const std::string& uri, std::string& why) const;
  const std::string& source() const { return source_; }

 private:
  std::optional<std::filesystem::path> find_package(const std::string& name) const;

  std::string source_;
  std::filesystem::path urdf_dir_;
  std::vector<std::filesystem::path> roots_;  // the package path, then the URDF folder and its parents
  mutable std::map<std::string, std::optional<std::filesystem::path>> packages_;
};

}  // namespace poecal
