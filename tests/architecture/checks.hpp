// The checks of the architecture test, one per group of rules. Each reads the
// whole tree and returns every violation it finds, in path order; none stops
// at the first, so that one run lists all there is to fix.
#pragma once

#include "architecture.hpp"
#include "source_tree.hpp"
#include "violation.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace poecal::architecture {

// The includes of every C++ file of a library: the dependency, private-header,
// third-party and unresolved-include rules.
std::vector<Violation> check_includes(const Architecture& arch, const SourceTree& tree);

// Every C++ file in a library's folder, public headers in include/poecal/<name>/,
// private files in src/; every library with files in its folder.
std::vector<Violation> check_placement(const Architecture& arch, const SourceTree& tree);

// No file over arch.max_file_lines lines (every file of the tree, not only C++).
std::vector<Violation> check_file_lengths(const Architecture& arch, const SourceTree& tree);

// No function over arch.max_function_lines lines (function_scan.hpp).
std::vector<Violation> check_function_lengths(const Architecture& arch, const SourceTree& tree);

// Every public header starts with a comment paragraph, then #pragma once.
std::vector<Violation> check_header_comments(const Architecture& arch, const SourceTree& tree);

// Empty if `text` starts with a comment of at least one line followed by
// #pragma once (blank lines between them allowed); else what is wrong.
std::string header_opening_problem(std::string_view text);

// A file of `library` that other libraries may include: under include/.
bool is_public_file(const Library& library, std::string_view path);

}  // namespace poecal::architecture
