// Where the built-in robots' meshes are: the assets folder.
#pragma once

#include <filesystem>
#include <string>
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

/// A built-in robot's generated mesh, or the same link of the real robot's
/// freely licensed mesh set when it is installed: the built-in ur5's
/// "assets://meshes/ur5/link3.ply" -> "assets://meshes/ur5_ros/link3.ply"
/// (ROS-Industrial's UR5 meshes, written in the same link frames). Every
/// other path is returned as given.
std::string real_look(std::string_view path);

}  // namespace poecal::render
