// The architecture test: poecal's source tree against the table below, which
// is the architecture itself. A failure names the file, the line, what is
// there and the rule it breaks. The tree read is POECAL_SOURCE_DIR (this
// checkout), or $POECAL_ARCHITECTURE_ROOT to hold another checkout to it.
#include "architecture.hpp"
#include "checks.hpp"
#include "function_scan.hpp"
#include "source_text.hpp"
#include "source_tree.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

namespace poecal::architecture {
namespace {

// The table is the architecture, laid out to be read as one.
// clang-format off
const Architecture kPoecal{
  .libraries = {
    // name        folder            may use (and what those may use)
    {"core",     "calib/core",     {}},
    {"estimate", "calib/estimate", {"core"}},
    {"io",       "calib/io",       {"estimate", "core"}},
    {"record",   "calib/record",   {}},
    {"image",    "render/image",   {}},
    {"render",   "render",         {"core", "image"}},
    {"reports",  "reports",        {"record", "image"}},
    {"pipeline", "app/pipeline",   {"core", "estimate", "io", "record", "image", "render", "reports"}},
    {"cli",      "app/cli",        {"pipeline"}, /*executable=*/true},
  },
  .third_party = {
    // name            include prefixes     where
    {"OpenGL/OSMesa", {"GL/", "EGL/"},     Confinement::only_in,  {"render"}},
    {"assimp",        {"assimp/"},         Confinement::only_in,  {"render"}},
    {"cairo/pango",   {"cairo", "pango"},  Confinement::only_in,  {"reports"}},
    {"CLI11",         {"CLI/"},            Confinement::only_in,  {"cli"}},
    {"urdfdom",       {"urdf_", "tinyxml"}, Confinement::only_in, {"io"}},
    {"libpng",        {"png.h", "zlib.h"}, Confinement::only_in,  {"image"}},
    {"nlohmann JSON", {"nlohmann/"},       Confinement::never_in, {"core", "estimate"}},  // io and record write JSON files
  },
  .production_roots = {"calib", "render", "reports", "app"},
  .max_file_lines = 450,
  .max_function_lines = 60,
};
// clang-format on

std::filesystem::path source_root() {
  if (const char* root = std::getenv("POECAL_ARCHITECTURE_ROOT"); root && *root) return root;
  return POECAL_SOURCE_DIR;
}

class Layering : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tree_ = std::make_unique<SourceTree>(load_tree(source_root(), kPoecal.production_roots));
  }
  static void TearDownTestSuite() { tree_.reset(); }
  static const SourceTree& tree() { return *tree_; }

  static void expect_none(const std::vector<Violation>& violations, const char* heading) {
    EXPECT_TRUE(violations.empty()) << violations.size() << " " << heading << " in " << source_root().string() << ":\n"
                                    << listing(violations);
  }

 private:
  static inline std::unique_ptr<SourceTree> tree_;  // read once for all the rules
};

TEST(Architecture, TheTableIsAnArchitecture) {
  std::string problems;
  for (const std::string& problem : table_problems(kPoecal)) problems += "  " + problem + "\n";
  EXPECT_TRUE(problems.empty()) << problems;
}

// Guards against a vacuous pass: a wrong root or a scanner that finds nothing
// would break no rule.
TEST_F(Layering, TheScanSeesTheTree) {
  std::size_t includes = 0;
  std::size_t functions = 0;
  for (const SourceFile& file : tree().files()) {
    if (!is_cpp_source(file.path)) continue;
    includes += includes_of(file.text).size();
    functions += functions_of(file.text).size();
  }
  EXPECT_GT(tree().files().size(), 100u) << "too few files under " << source_root();
  EXPECT_GT(includes, 1000u);
  EXPECT_GT(functions, 500u);
  for (const std::string name :
       {"core", "estimate", "io", "record", "render", "reports", "pipeline", "cli"})  // the libraries of every checkout
    EXPECT_TRUE(tree().has_files_under(library_named(kPoecal, name)->folder)) << name;
}

TEST_F(Layering, IncludesFollowTheDependencies) {
  expect_none(of_rule(check_includes(kPoecal, tree()), Rule::dependency), "includes of libraries not used");
}

TEST_F(Layering, PrivateHeadersStayInTheirLibrary) {
  expect_none(of_rule(check_includes(kPoecal, tree()), Rule::private_header), "includes of private headers");
}

TEST_F(Layering, ThirdPartyHeadersStayInTheirLibraries) {
  expect_none(of_rule(check_includes(kPoecal, tree()), Rule::third_party), "third-party includes out of place");
}

TEST_F(Layering, EveryIncludeIsPlaced) {
  expect_none(of_rule(check_includes(kPoecal, tree()), Rule::unresolved_include), "includes the checker cannot place");
}

TEST_F(Layering, FilesLiveInTheirLibrarysFolders) {
  expect_none(of_rule(check_placement(kPoecal, tree()), Rule::file_placement), "files out of place");
}

TEST_F(Layering, EveryLibraryHasItsFolder) {
  expect_none(of_rule(check_placement(kPoecal, tree()), Rule::missing_library), "libraries without their folder");
}

TEST_F(Layering, FilesAreShort) { expect_none(check_file_lengths(kPoecal, tree()), "files too long"); }

TEST_F(Layering, FunctionsAreShort) { expect_none(check_function_lengths(kPoecal, tree()), "functions too long"); }

TEST_F(Layering, PublicHeadersStartWithAComment) {
  expect_none(check_header_comments(kPoecal, tree()), "public headers without their opening comment");
}

}  // namespace
}  // namespace poecal::architecture
