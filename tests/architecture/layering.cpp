// The include rules: whose header each include names, and whether the
// including library may use it.
#include "checks.hpp"
#include "source_text.hpp"

#include <filesystem>
#include <optional>

namespace poecal::architecture {
namespace {

// The project file an include names, if it names one.
struct Target {
  const Library* library;  // null: a file of the tree outside every library
  bool is_private;
  std::string description;  // "a header of io", "calib/estimate/src/x.hpp"
};

// One include of one file, and the violations it adds to.
struct IncludeSite {
  const Architecture& arch;
  const SourceTree& tree;
  const SourceFile& file;
  const Library& library;
  const Include& include;
  std::vector<Violation>& out;

  void report(Rule rule, const std::string& about, const std::string& rule_text) const {
    std::string what = include.angled ? "#include <" + include.spelling + ">" : "#include \"" + include.spelling + "\"";
    if (!about.empty()) what += " (" + about + ")";
    out.push_back({rule, file.path, include.line, what, rule_text});
  }
};

// A quoted include of a file of the tree: beside the including file, or in its
// library's src/ (which every library has on its private include path).
std::optional<Target> tree_file(const IncludeSite& site) {
  if (site.include.angled) return std::nullopt;
  const std::filesystem::path folder = std::filesystem::path(site.file.path).parent_path();
  const std::string candidates[] = {(folder / site.include.spelling).lexically_normal().generic_string(),
                                    site.library.folder + "/src/" + site.include.spelling};
  for (const std::string& path : candidates) {
    if (!site.tree.contains(path)) continue;
    const Library* library = library_of(site.arch, path);
    return Target{library, !library || !is_public_file(*library, path), path};
  }
  return std::nullopt;
}

bool contains(const std::vector<std::string>& names, std::string_view name) {
  for (const std::string& each : names)
    if (each == name) return true;
  return false;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// An include that is no file of the tree: a third-party or system header.
void check_third_party(const IncludeSite& site) {
  bool known = false;
  for (const ThirdParty& party : site.arch.third_party) {
    bool matches = false;
    for (const std::string& prefix : party.prefixes) matches = matches || site.include.spelling.starts_with(prefix);
    if (!matches) continue;
    known = true;
    const bool only = party.confinement == Confinement::only_in;
    if (only == contains(party.libraries, site.library.name)) continue;
    const std::string names = joined(party.libraries);
    site.report(Rule::third_party, party.name,
                only ? "only " + names + " may include " + party.name : names + " may not include " + party.name);
  }
  // A quoted include that names no file may reach one through an include path
  // the checker does not know, another library's src/ say: it must be placed.
  if (!known && !site.include.angled)
    site.report(Rule::unresolved_include, "no such file beside it or in " + site.library.folder + "/src/",
                "a quoted include names a file of the tree, a poecal/<name>/ header or a known third-party header");
}

void check_target(const IncludeSite& site, const Target& target) {
  const Library& from = site.library;
  if (!target.library) {
    site.report(Rule::private_header, target.description + ", of no library",
                "a library includes only libraries' files");
    return;
  }
  const Library& to = *target.library;
  if (&to == &from) {
    if (target.is_private && is_public_file(from, site.file.path))
      site.report(Rule::private_header, target.description,
                  "a public header includes no private header: its includers do not see " + from.folder + "/src/");
    return;
  }
  if (target.is_private)
    site.report(Rule::private_header, target.description,
                to.name + "'s private headers are included only by " + to.name);
  if (!reachable(site.arch, from).count(to.name)) {
    const std::string rest = from.uses.empty() ? "" : " (and what they use)";
    site.report(Rule::dependency, target.description, from.name + " may use " + uses_text(from) + rest);
  }
}

// "poecal/<name>/...": a public header of library <name>.
void check_poecal_header(const IncludeSite& site) {
  const std::string_view spelling = site.include.spelling;
  const std::size_t slash = spelling.find('/', 7);
  const std::string name(spelling.substr(7, slash == std::string_view::npos ? 0 : slash - 7));
  if (const Library* library = library_named(site.arch, name)) {
    check_target(site, Target{library, false, "a header of " + name});
  } else {
    site.report(Rule::unresolved_include, "no library is named '" + name + "'",
                "a poecal/<name>/ header names a library of the architecture");
  }
}

void check_include(const IncludeSite& site) {
  if (site.include.spelling.starts_with("poecal/")) return check_poecal_header(site);
  if (const std::optional<Target> target = tree_file(site)) return check_target(site, *target);
  check_third_party(site);
}

}  // namespace

std::vector<Violation> check_includes(const Architecture& arch, const SourceTree& tree) {
  std::vector<Violation> out;
  for (const SourceFile& file : tree.files()) {
    const Library* library = library_of(arch, file.path);
    if (!library || !is_cpp_source(file.path)) continue;  // a file of no library is check_placement's
    for (const Include& include : includes_of(file.text)) check_include({arch, tree, file, *library, include, out});
  }
  return out;
}

}  // namespace poecal::architecture
