// The files the checks read: paths relative to the source root, '/'-separated,
// with their text. Made from the disk for the real tree, in memory for the
// checker's self-tests.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace poecal::architecture {

struct SourceFile {
  std::string path;
  std::string text;
};

class SourceTree {
 public:
  explicit SourceTree(std::vector<SourceFile> files);

  const std::vector<SourceFile>& files() const { return files_; }
  bool contains(std::string_view path) const;
  bool has_files_under(std::string_view folder) const;

 private:
  std::vector<SourceFile> files_;
  std::set<std::string, std::less<>> paths_;
};

// Every regular file under root/folder for each folder (a missing folder has
// none), sorted by path.
SourceTree load_tree(const std::filesystem::path& root, const std::vector<std::string>& folders);

// .cpp, .hpp, .h and kin, and a template of one (demo_data.cpp.in).
bool is_cpp_source(std::string_view path);

}  // namespace poecal::architecture
