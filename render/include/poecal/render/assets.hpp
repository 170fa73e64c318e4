// Where the built-in robots' meshes are: the assets folder.
#pragma once

#include <filesystem>
#include <string_view>

namespace poecal::render {

/// The first of: $POECAL_ASSETS_DIR; <folder of the executable>/../share/poecal
/// (an installed poecal, wherever its prefix was moved); the source
/// tree's assets/ folder; the configured install prefix's share/poecal (a
/// program linked against an installed poecal).
std::filesystem::path assets_dir();

/// "assets://meshes/ur5/link1.ply" -> <assets_dir()>/meshes/ur5/link1.ply;
/// every other path is returned as given.
std::filesystem::path resolve_asset_path(std::string_view path);

}  // namespace poecal::render
