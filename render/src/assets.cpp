#include "poecal/render/assets.hpp"

#include "poecal/core/visual.hpp"

#include <cstdlib>

namespace poecal::render {

namespace fs = std::filesystem;

namespace {

bool has_meshes(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "meshes", ec);
}

}  // namespace

fs::path assets_dir() {
  if (const char* dir = std::getenv("POECAL_ASSETS_DIR"); dir && *dir) return dir;
  std::error_code ec;
  if (const fs::path exe = fs::read_symlink("/proc/self/exe", ec); !ec) {
    const fs::path installed = exe.parent_path().parent_path() / POECAL_INSTALL_DATADIR;
    if (has_meshes(installed)) return installed;
  }
  if (has_meshes(POECAL_SOURCE_ASSETS_DIR)) return POECAL_SOURCE_ASSETS_DIR;
  if (has_meshes(POECAL_FULL_INSTALL_DATADIR)) return POECAL_FULL_INSTALL_DATADIR;
  return POECAL_SOURCE_ASSETS_DIR;  // the error names where the meshes were expected
}

std::string real_look(std::string_view path) {
  static constexpr std::string_view kGenerated = "assets://meshes/ur5/", kReal = "assets://meshes/ur5_ros/";
  if (!path.starts_with(kGenerated)) return std::string(path);
  std::string real = std::string(kReal) + std::string(path.substr(kGenerated.size()));
  std::error_code ec;
  return fs::exists(resolve_asset_path(real), ec) ? real : std::string(path);
}

fs::path resolve_asset_path(std::string_view path) {
  if (path.starts_with(kAssetsScheme)) return assets_dir() / path.substr(kAssetsScheme.size());
  return fs::path(path);
}

}  // namespace poecal::render
