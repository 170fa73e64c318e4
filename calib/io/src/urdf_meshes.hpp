// Where a URDF's mesh references point: package://, file:// and relative paths,
// and which folders they may point into.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace poecal {

/// Resolves URDF mesh file names against a package search path and the URDF's
/// own folder (UrdfOptions::package_path). Unless `allow_any_path`, a resolved
/// file (symbolic links followed) must lie in a package-path folder, the URDF's
/// folder, or, for `package://NAME/`, the package NAME found above the URDF when
/// its package.xml names it (a ROS package; a mere folder NAME is not enough).
class MeshSearch {
 public:
  MeshSearch(std::string source, const std::vector<std::string>& package_path, bool allow_any_path);

  /// The mesh file, or nullopt with `why` saying what was looked for or why
  /// the file is refused.
  std::optional<std::string> resolve(const std::string& uri, std::string& why) const;
  const std::string& source() const { return source_; }

 private:
  struct Package {
    std::filesystem::path dir;
    bool trusted = false;  // a ROS package above the URDF: its files may be read
  };
  std::optional<Package> find_package(const std::string& name) const;
  bool allowed(const std::filesystem::path& file, const Package* package) const;

  std::string source_;
  std::filesystem::path urdf_dir_;
  bool allow_any_path_;
  std::vector<std::filesystem::path> roots_;    // the package path, then the URDF folder and its parents
  std::vector<std::filesystem::path> allowed_;  // canonical: the package path and the URDF folder
  mutable std::map<std::string, std::optional<Package>> packages_;
};

}  // namespace poecal
