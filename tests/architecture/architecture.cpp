// Lookups in the architecture table and its transitive uses.
#include "architecture.hpp"

#include <functional>

namespace poecal::architecture {

const Library* library_named(const Architecture& arch, std::string_view name) {
  for (const Library& library : arch.libraries)
    if (library.name == name) return &library;
  return nullptr;
}

const Library* library_of(const Architecture& arch, std::string_view path) {
  const Library* best = nullptr;
  for (const Library& library : arch.libraries) {
    const std::string prefix = library.folder + "/";
    if (path.substr(0, prefix.size()) != prefix) continue;
    if (!best || library.folder.size() > best->folder.size()) best = &library;
  }
  return best;
}

namespace {

// Every library reachable from `library` through uses, itself too if a cycle leads back.
std::set<std::string> closure(const Architecture& arch, const Library& library) {
  std::set<std::string> seen;
  std::vector<const Library*> todo{&library};
  while (!todo.empty()) {
    const Library* next = todo.back();
    todo.pop_back();
    for (const std::string& use : next->uses) {
      if (!seen.insert(use).second) continue;
      if (const Library* used = library_named(arch, use)) todo.push_back(used);
    }
  }
  return seen;
}

}  // namespace

std::set<std::string> reachable(const Architecture& arch, const Library& library) {
  std::set<std::string> seen = closure(arch, library);
  seen.erase(library.name);
  return seen;
}

std::string uses_text(const Library& library) {
  if (library.uses.empty()) return "nothing";
  std::string text;
  for (const std::string& use : library.uses) text += (text.empty() ? "" : ", ") + use;
  return text;
}

std::vector<std::string> table_problems(const Architecture& arch) {
  std::vector<std::string> problems;
  for (const Library& library : arch.libraries) {
    for (const std::string& use : library.uses)
      if (!library_named(arch, use)) problems.push_back(library.name + " uses an unknown library, " + use);
    if (closure(arch, library).count(library.name)) problems.push_back(library.name + " uses itself through a cycle");
  }
  for (const ThirdParty& party : arch.third_party)
    for (const std::string& name : party.libraries)
      if (!library_named(arch, name)) problems.push_back(party.name + " names an unknown library, " + name);
  return problems;
}

}  // namespace poecal::architecture
