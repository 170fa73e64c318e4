// What poecal writes: output folders that appear complete or not at all, and
// single files replaced whole. A run stages the new folder beside the target
// and swaps it in with one rename, so a failed or killed run leaves the old
// output or the new one, never half of either.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace poecal {

/// The file that marks a folder as poecal's and lists the files it wrote.
inline constexpr std::string_view kManifestName = ".poecal-output";

/// Files are written into a staging folder beside the target, which commit()
/// swaps in whole. An uncommitted staging folder is removed. An existing
/// folder poecal did not write (no manifest) is refused unless `force`; its
/// other files are kept. Errors are InputErrors naming `--out`.
class OutputDir {
 public:
  explicit OutputDir(std::filesystem::path target, bool force = false);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// `name` may have folders ("figures/convergence.png").
  void write(const std::string& name, std::string_view content);
  void commit();
  const std::filesystem::path& target() const { return target_; }

 private:
  std::filesystem::path target_, staging_;
  std::vector<std::string> files_;
  bool committed_ = false;
};

/// Writes one file through a temporary name beside it and a rename.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace poecal
