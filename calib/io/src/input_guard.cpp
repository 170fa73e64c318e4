#include "poecal/io/input_guard.hpp"

#include "poecal/core/error.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <system_error>

namespace poecal {

namespace fs = std::filesystem;

namespace {

/// Same file: both exist and are one (hard or symbolic links count), or,
/// when neither exists yet, the same path once "..", "." and links are resolved.
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  const bool a_exists = fs::exists(a, ec), b_exists = fs::exists(b, ec);
  if (a_exists && b_exists) return fs::equivalent(a, b, ec) && !ec;
  if (a_exists || b_exists) return false;
  const fs::path ca = fs::weakly_canonical(a, ec);
  if (ec) return false;
  const fs::path cb = fs::weakly_canonical(b, ec);
  return !ec && ca == cb;
}

}  // namespace

void refuse_overwriting_inputs(NamedFile out, std::initializer_list<NamedFile> inputs) {
  if (out.path.empty()) return;
  for (const NamedFile& in : inputs)
    if (!in.path.empty() && same_file(out.path, in.path))
      throw UsageError(fmt::format("{} '{}' is the file of {} '{}': poecal does not overwrite what it reads or writes "
                                   "in the same run; give {} another file",
                                   out.option, out.path, in.option, in.path, out.option));
}

}  // namespace poecal
