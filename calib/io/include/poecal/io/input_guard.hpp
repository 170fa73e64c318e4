// Single-file outputs never replace an input: `poecal export --robot m.json
// --out m.json` would lose the model it reads if the export went wrong.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

namespace poecal {

/// An option and the file it names ("--targets", "t.csv"); empty: not given.
struct NamedFile {
  std::string_view option;
  const std::string& path;
};

/// A UsageError (exit 2) when `out` is the same file as one of `inputs`
/// (links and other spellings of it included), or as another output.
/// Existing files that are no input are replaced whole (write_file_atomically).
void refuse_overwriting_inputs(NamedFile out, std::initializer_list<NamedFile> inputs);

}  // namespace poecal
