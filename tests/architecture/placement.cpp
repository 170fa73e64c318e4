// Where files live: in a library's folder, public headers under
// include/poecal/<name>/ (the prefix the include rules read a header's library
// from), private files under src/.
#include "checks.hpp"

namespace poecal::architecture {

bool is_public_file(const Library& library, std::string_view path) {
  return !library.executable && path.starts_with(library.folder + "/include/");
}

namespace {

void check_file(const Library& library, const SourceFile& file, std::vector<Violation>& out) {
  if (library.executable) return;  // an executable's files are all private, anywhere in its folder
  const std::string public_folder = library.folder + "/include/poecal/" + library.name + "/";
  const std::string private_folder = library.folder + "/src/";
  if (is_public_file(library, file.path)) {
    if (!file.path.starts_with(public_folder))
      out.push_back({Rule::file_placement, file.path, 0,
                     "a public header of " + library.name + " outside " + public_folder,
                     library.name + "'s public headers live in " + public_folder});
  } else if (!file.path.starts_with(private_folder)) {
    out.push_back({Rule::file_placement, file.path, 0, "a file of " + library.name + " outside include/ and src/",
                   library.name + "'s private files live in " + private_folder});
  }
}

}  // namespace

std::vector<Violation> check_placement(const Architecture& arch, const SourceTree& tree) {
  std::vector<Violation> out;
  for (const SourceFile& file : tree.files()) {
    if (!is_cpp_source(file.path)) continue;  // CMakeLists.txt and the like may sit anywhere
    if (const Library* library = library_of(arch, file.path)) {
      check_file(*library, file, out);
    } else {
      out.push_back({Rule::file_placement, file.path, 0, "a C++ file in no library's folder",
                     "every production C++ file belongs to a library of the architecture"});
    }
  }
  for (const Library& library : arch.libraries) {
    if (tree.has_files_under(library.folder)) continue;
    out.push_back({Rule::missing_library, library.folder, 0, "no files",
                   "every library of the architecture has its folder (" + library.name + ": " + library.folder + ")"});
  }
  return out;
}

}  // namespace poecal::architecture
