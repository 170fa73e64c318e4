// Where the built-in robots' meshes are: the assets folder.
#pragma once

#include <filesystem>
#include <string_view>

namespace poecal::render {

/// $POECAL_ASSETS_DIR when set, else the source tree's assets/ folder
/// compiled in (an installed poecal sets the variable).
std::filesystem::path assets_dir();

/// "assets://meshes/ur5/link1.ply" -> <assets_dir()>/meshes/ur5/link1.ply;
/// every other path is returned as given.
std::filesystem::path resolve_asset_path(std::string_view path);

}  // namespace poecal::render
