// Reading the source tree from the disk.
#include "source_tree.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>

namespace poecal::architecture {

SourceTree::SourceTree(std::vector<SourceFile> files) : files_(std::move(files)) {
  for (const SourceFile& file : files_) paths_.insert(file.path);
}

bool SourceTree::contains(std::string_view path) const { return paths_.find(path) != paths_.end(); }

bool SourceTree::has_files_under(std::string_view folder) const {
  const std::string prefix = std::string(folder) + "/";
  const auto first = paths_.lower_bound(prefix);
  return first != paths_.end() && first->compare(0, prefix.size(), prefix) == 0;
}

SourceTree load_tree(const std::filesystem::path& root, const std::vector<std::string>& folders) {
  std::vector<SourceFile> files;
  for (const std::string& folder : folders) {
    if (!std::filesystem::is_directory(root / folder)) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root / folder)) {
      if (!entry.is_regular_file()) continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      files.push_back({entry.path().lexically_relative(root).generic_string(), text.str()});
    }
  }
  std::sort(files.begin(), files.end(), [](const SourceFile& a, const SourceFile& b) { return a.path < b.path; });
  return SourceTree(std::move(files));
}

bool is_cpp_source(std::string_view path) {
  static constexpr std::array<std::string_view, 10> kExtensions{".cpp", ".hpp", ".h",   ".cc",  ".hh",
                                                                ".cxx", ".hxx", ".ipp", ".inl", ".tpp"};
  if (path.size() > 3 && path.substr(path.size() - 3) == ".in") path.remove_suffix(3);
  const std::size_t dot = path.rfind('.');
  if (dot == std::string_view::npos || path.find('/', dot) != std::string_view::npos) return false;
  return std::find(kExtensions.begin(), kExtensions.end(), path.substr(dot)) != kExtensions.end();
}

}  // namespace poecal::architecture
