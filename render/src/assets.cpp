#include "poecal/render/assets.hpp"

#include "poecal/core/visual.hpp"

#include <cstdlib>

namespace poecal::render {

std::filesystem::path assets_dir() {
  if (const char* dir = std::getenv("POECAL_ASSETS_DIR"); dir && *dir) return dir;
  return POECAL_DEFAULT_ASSETS_DIR;
}

std::filesystem::path resolve_asset_path(std::string_view path) {
  if (path.starts_with(kAssetsScheme)) return assets_dir() / path.substr(kAssetsScheme.size());
  return std::filesystem::path(path);
}

}  // namespace poecal::render
