// The architecture the layering test holds the tree to, as data: the
// libraries with their folders and the libraries each may use, the
// third-party headers only some libraries may include, and the size limits.
// test_layering.cpp holds poecal's table; the checker's self-tests make up
// small ones, so the checker knows no library by name.
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace poecal::architecture {

struct Library {
  std::string name;               // as in the headers' poecal/<name>/ prefix
  std::string folder;             // from the source root; the longest matching folder wins
  std::vector<std::string> uses;  // libraries it may include, with everything they may include
  bool executable = false;        // no public headers: every file is private, anywhere in the folder
};

enum class Confinement { only_in, never_in };

// Headers whose spelling starts with one of `prefixes` (<GL/gl.h>: "GL/").
struct ThirdParty {
  std::string name;
  std::vector<std::string> prefixes;
  Confinement confinement;
  std::vector<std::string> libraries;
};

struct Architecture {
  std::vector<Library> libraries;
  std::vector<ThirdParty> third_party;
  std::vector<std::string> production_roots;  // folders whose every file is production code
  std::size_t max_file_lines;
  std::size_t max_function_lines;
};

const Library* library_named(const Architecture& arch, std::string_view name);

// The library whose folder holds `path` (relative to the root, '/'-separated).
const Library* library_of(const Architecture& arch, std::string_view path);

// The libraries `library` may include: its uses, theirs, and so on (not itself).
std::set<std::string> reachable(const Architecture& arch, const Library& library);

// "record, image", or "nothing": a library's uses as the rule reads.
std::string uses_text(const Library& library);

// What is wrong with the table itself: unknown names, cycles. Empty if nothing.
std::vector<std::string> table_problems(const Architecture& arch);

}  // namespace poecal::architecture
