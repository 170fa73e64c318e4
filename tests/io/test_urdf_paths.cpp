// Which files a URDF's meshes may name: the package path, the URDF's folder and
// ROS packages above it, unless allow_any_path. "../", absolute paths,
// file:// URIs, symbolic links and package:// references that lead elsewhere
// are refused with a warning naming the URDF, the link and the file.
#include "poecal/io/urdf_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace poecal {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// One revolute joint; the base link carries the meshes under test.
std::string urdf_with_meshes(const std::vector<std::string>& meshes) {
  std::string visuals;
  for (const std::string& m : meshes) visuals += "<visual><geometry><mesh filename=\"" + m + "\"/></geometry></visual>";
  return "<robot name=\"r\"><link name=\"base\">" + visuals +
         "</link><link name=\"l1\"/><joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child "
         "link=\"l1\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
         "velocity=\"1\"/></joint></robot>";
}

/// root/pkgs/alpha (the package path), root/ws/desc (a ROS package holding
/// the URDF in urdf/), root/ws/bare (a folder above the URDF, no package.xml),
/// root/outside; urdf/escape -> outside, urdf/inside -> pkgs/alpha.
class UrdfPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("poecal_urdf_paths_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    for (const char* f : {"pkgs/alpha/meshes/a.stl", "ws/desc/meshes/d.stl", "ws/desc/urdf/u.stl", "ws/bare/x.stl",
                          "outside/secret.stl"})
      touch(root_ / f, "solid x\nendsolid x\n");
    touch(root_ / "ws/desc/package.xml", "<package><name>desc</name></package>");
    fs::create_directory_symlink(root_ / "outside", urdf_dir() / "escape");
    fs::create_directory_symlink(root_ / "pkgs/alpha", urdf_dir() / "inside");
  }
  void TearDown() override { fs::remove_all(root_); }

  static void touch(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
  }
  fs::path urdf_dir() const { return root_ / "ws/desc/urdf"; }
  std::string secret() const { return (root_ / "outside/secret.stl").string(); }

  UrdfModel load(const std::vector<std::string>& meshes, bool allow_any_path) const {
    const fs::path urdf = urdf_dir() / "r.urdf";
    std::ofstream(urdf) << urdf_with_meshes(meshes);
    return load_urdf(urdf.string(), {"", "", {(root_ / "pkgs").string()}, allow_any_path});
  }

  std::vector<std::string> escapes() const {
    return {"../../../outside/secret.stl",               // "../"
            secret(),                                    // absolute
            "escape/secret.stl",                         // a symbolic link in the URDF's folder
            "file://" + secret(),                        // file://
            "file://../../../outside/secret.stl",        // relative file://
            "package://alpha/../../outside/secret.stl",  // out of a package
            "package://bare/x.stl",                      // a folder above the URDF, no ROS package
            "package://desc/../bare/x.stl"};             // out of the URDF's own package
  }

  fs::path root_;
};

TEST_F(UrdfPaths, EscapesAreRefusedWithTheUrdfLinkAndFile) {
  const UrdfModel m = load(escapes(), false);
  EXPECT_TRUE(m.model.visuals.empty());
  ASSERT_EQ(m.warnings.size(), escapes().size());
  const std::string urdf = (urdf_dir() / "r.urdf").string();
  for (std::size_t i = 0; i < escapes().size(); ++i) {
    const std::string file = i + 2 < escapes().size() ? secret() : (root_ / "ws/bare/x.stl").string();
    EXPECT_EQ(m.warnings[i], urdf + ": link 'base': mesh '" + escapes()[i] + "' is refused: " + file +
                                 " is outside the package path and the URDF's folder (--allow-any-path reads it); "
                                 "the link is drawn without it");
  }
}

TEST_F(UrdfPaths, AllowAnyPathReadsTheSameFiles) {
  const UrdfModel m = load(escapes(), true);
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
  ASSERT_EQ(m.model.visuals.size(), escapes().size());
  for (const LinkVisual& v : m.model.visuals) {
    const bool secret_file = fs::equivalent(v.mesh, secret()), bare = fs::equivalent(v.mesh, root_ / "ws/bare/x.stl");
    EXPECT_TRUE(secret_file || bare) << v.mesh;
  }
}

TEST_F(UrdfPaths, PackagePathUrdfFolderAndOwnPackageAreRead) {
  const std::vector<std::string> inside = {"package://alpha/meshes/a.stl",  // the package path
                                           "package://desc/meshes/d.stl",   // the URDF's ROS package, above it
                                           "u.stl",
                                           "file://u.stl",
                                           "./../urdf/u.stl",
                                           "inside/meshes/a.stl",  // a link into the package path
                                           "file://" + (root_ / "pkgs/alpha/meshes/a.stl").string()};
  const UrdfModel m = load(inside, false);
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
  ASSERT_EQ(m.model.visuals.size(), inside.size());
  EXPECT_EQ(m.model.visuals[0].mesh, (root_ / "pkgs/alpha/meshes/a.stl").string());
  EXPECT_EQ(m.model.visuals[1].mesh, (root_ / "ws/desc/meshes/d.stl").string());
  EXPECT_EQ(m.model.visuals[4].mesh, (urdf_dir() / "u.stl").string());
}

TEST_F(UrdfPaths, PackageNamesThatAreNoNamesAreNotFound) {
  const UrdfModel m = load({"package:///secret.stl", "package://../outside/secret.stl", "package://./u.stl"}, true);
  ASSERT_EQ(m.warnings.size(), 3u);
  EXPECT_THAT(m.warnings[0], HasSubstr("mesh 'package:///secret.stl' not found: '' is not a package name"));
  EXPECT_THAT(m.warnings[1], HasSubstr("'..' is not a package name"));
  EXPECT_THAT(m.warnings[2], HasSubstr("'.' is not a package name"));
}

TEST_F(UrdfPaths, ThePackagePathItselfMayBeALink) {
  fs::create_directory_symlink(root_ / "pkgs", root_ / "pkgs_link");
  const fs::path urdf = urdf_dir() / "r.urdf";
  std::ofstream(urdf) << urdf_with_meshes({"package://alpha/meshes/a.stl", "../../../outside/secret.stl"});
  const UrdfModel m = load_urdf(urdf.string(), {"", "", {(root_ / "pkgs_link").string()}});
  ASSERT_EQ(m.model.visuals.size(), 1u);
  EXPECT_EQ(m.model.visuals[0].mesh, (root_ / "pkgs_link/alpha/meshes/a.stl").string());
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_THAT(m.warnings[0], HasSubstr("is refused"));
}

}  // namespace
}  // namespace poecal
