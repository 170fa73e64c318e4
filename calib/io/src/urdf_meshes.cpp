#include "urdf_meshes.hpp"

#include <fmt/format.h>

#include <fstream>
#include <regex>
#include <sstream>

namespace poecal {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kPackageScheme = "package://";
constexpr std::string_view kFileScheme = "file://";

/// The <name> of a ROS package.xml, or "" when there is none.
std::string package_xml_name(const fs::path& dir) {
  std::ifstream in(dir / "package.xml");
  if (!in) return {};
  std::ostringstream text;
  text << in.rdbuf();
  static const std::regex name(R"(<name>\s*([^<\s]+)\s*</name>)");
  std::smatch m;
  const std::string s = text.str();
  return std::regex_search(s, m, name) ? m[1].str() : std::string();
}

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

/// The folder or file with links, "." and ".." resolved as far as it exists.
fs::path real_path(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return ec ? fs::absolute(p, ec).lexically_normal() : c;
}

/// True when `file` is `dir` or below it, both canonical.
bool is_within(const fs::path& file, const fs::path& dir) {
  auto f = file.begin();
  for (auto d = dir.begin(); d != dir.end(); ++d, ++f) {
    if (d->empty() && std::next(d) == dir.end()) break;  // "a/b/": the trailing empty name
    if (f == file.end() || *f != *d) return false;
  }
  return true;
}

}  // namespace

MeshSearch::MeshSearch(std::string source, const std::vector<std::string>& package_path, bool allow_any_path)
    : source_(std::move(source)), urdf_dir_(fs::path(source_).parent_path()), allow_any_path_(allow_any_path) {
  for (const std::string& dir : package_path) {
    roots_.emplace_back(dir);
    allowed_.push_back(real_path(dir));
  }
  allowed_.push_back(real_path(urdf_dir_.empty() ? fs::path(".") : urdf_dir_));
  std::error_code ec;
  fs::path dir = fs::absolute(urdf_dir_.empty() ? fs::path(".") : urdf_dir_, ec).lexically_normal();
  for (; !ec && !dir.empty(); dir = dir.parent_path()) {
    roots_.push_back(dir);
    if (dir == dir.root_path()) break;
  }
}

std::optional<MeshSearch::Package> MeshSearch::find_package(const std::string& name) const {
  if (auto it = packages_.find(name); it != packages_.end()) return it->second;
  std::optional<Package> found;
  for (const fs::path& root : roots_) {
    if (is_dir(root / name)) found = Package{root / name};
    else if (package_xml_name(root) == name) found = Package{root};
    if (found) break;
  }
  if (found) found->trusted = package_xml_name(found->dir) == name;
  packages_[name] = found;
  return found;
}

bool MeshSearch::allowed(const fs::path& file, const Package* package) const {
  if (allow_any_path_) return true;
  const fs::path real = real_path(file);
  for (const fs::path& dir : allowed_)
    if (is_within(real, dir)) return true;
  return package && package->trusted && is_within(real, real_path(package->dir));
}

std::optional<std::string> MeshSearch::resolve(const std::string& uri, std::string& why) const {
  fs::path file;
  std::optional<Package> package;
  if (uri.starts_with(kPackageScheme)) {
    const std::string rest = uri.substr(kPackageScheme.size());
    const std::size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    if (name.empty() || name == "." || name == "..") {
      why = fmt::format("not found: '{}' is not a package name", name);
      return std::nullopt;
    }
    package = find_package(name);
    if (!package) {
      why = fmt::format("not found: no package '{}' in the package path (--package-path) or above the URDF", name);
      return std::nullopt;
    }
    file = package->dir / (slash == std::string::npos ? std::string() : rest.substr(slash + 1));
  } else if (uri.starts_with(kFileScheme)) {
    file = uri.substr(kFileScheme.size());
    if (file.is_relative()) file = urdf_dir_ / file;
  } else if (uri.find("://") != std::string::npos) {
    why = "has an unsupported scheme (package://, file:// or a path are read)";
    return std::nullopt;
  } else {
    file = fs::path(uri).is_absolute() ? fs::path(uri) : urdf_dir_ / uri;
  }
  file = file.lexically_normal();
  if (!is_file(file)) {
    why = fmt::format("not found: no file {}", file.string());
    return std::nullopt;
  }
  if (!allowed(file, package ? &*package : nullptr)) {
    why = fmt::format("is refused: {} is outside the package path and the URDF's folder (--allow-any-path reads it)",
                      real_path(file).string());
    return std::nullopt;
  }
  return file.string();
}

}  // namespace poecal
