// The checker on made-up trees: every rule it checks is broken once where a
// test can see it reported with its file and line, and kept once where a test
// can see nothing reported, so the architecture test cannot pass by finding
// nothing.
#include "architecture.hpp"
#include "checks.hpp"
#include "source_tree.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace poecal::architecture {
namespace {

// base <- top <- tool; the widget toolkit only in top, json never in base.
const Architecture kMadeUp{
    .libraries = {{"base", "lib/base", {}}, {"top", "lib/top", {"base"}}, {"tool", "app/tool", {"top"}, true}},
    .third_party = {{"Widget", {"widget/"}, Confinement::only_in, {"top"}},
                    {"JSON", {"json/"}, Confinement::never_in, {"base"}}},
    .production_roots = {"lib", "app"},
    .max_file_lines = 10,
    .max_function_lines = 3,
};

// The tree every test starts from, one header of each kind; `extra` is added.
SourceTree made_up_tree(std::vector<SourceFile> extra) {
  std::vector<SourceFile> files{
      {"lib/base/include/poecal/base/base.hpp", "// Base.\n#pragma once\n"},
      {"lib/base/src/impl.hpp", "#pragma once\n"},
      {"lib/top/include/poecal/top/top.hpp", "// Top.\n#pragma once\n#include \"poecal/base/base.hpp\"\n"},
      {"lib/top/src/detail.hpp", "#pragma once\n"},
      {"app/tool/options.hpp", "#pragma once\n"},
  };
  files.insert(files.end(), extra.begin(), extra.end());
  return SourceTree(std::move(files));
}

std::vector<Violation> includes_in(const std::string& path, const std::string& text) {
  return check_includes(kMadeUp, made_up_tree({{path, text}}));
}

TEST(Checker, AnIncludeOfAUsedLibraryIsAllowed) {
  EXPECT_EQ(listing(includes_in("lib/top/src/top.cpp", "#include \"poecal/base/base.hpp\"\n")), "");
  EXPECT_EQ(listing(includes_in("app/tool/main.cpp", "#include <poecal/base/base.hpp>\n")), "") << "transitively";
}

TEST(Checker, AnIncludeOfAnUnusedLibraryIsReportedWithItsFileAndLine) {
  const auto found =
      includes_in("lib/base/src/base.cpp", "// Base.\n#include <vector>\n#include \"poecal/top/top.hpp\"\n");
  ASSERT_EQ(found.size(), 1u) << listing(found);
  EXPECT_EQ(found[0].rule, Rule::dependency);
  EXPECT_EQ(
      to_string(found[0]),
      "lib/base/src/base.cpp:3: #include \"poecal/top/top.hpp\" (a header of top) -- breaks: base may use nothing");
}

TEST(Checker, IncludesInCommentsAndStringsAreNotIncludes) {
  const std::string text = "// #include \"poecal/top/top.hpp\"\n"
                           "/* #include \"poecal/top/top.hpp\"\n"
                           "   #include <widget/w.h> */\n"
                           "const char* s = R\"(\n#include \"poecal/top/top.hpp\"\n)\";\n";
  EXPECT_EQ(listing(includes_in("lib/base/src/base.cpp", text)), "");
}

TEST(Checker, AnotherLibrarysPrivateHeaderIsReported) {
  const auto found = includes_in("lib/top/src/top.cpp", "#include \"../../base/src/impl.hpp\"\n");
  ASSERT_EQ(found.size(), 1u) << listing(found);
  EXPECT_EQ(found[0].rule, Rule::private_header);
  EXPECT_EQ(found[0].line, 1u);
  EXPECT_NE(found[0].what.find("lib/base/src/impl.hpp"), std::string::npos) << found[0].what;
}

TEST(Checker, OwnPrivateHeadersResolveBesideTheFileOrInSrc) {
  EXPECT_EQ(listing(includes_in("lib/top/src/top.cpp", "#include \"detail.hpp\"\n")), "");
  EXPECT_EQ(listing(includes_in("lib/top/src/sub/deep.cpp", "#include \"detail.hpp\"\n")), "") << "from src/";
  EXPECT_EQ(listing(includes_in("app/tool/main.cpp", "#include \"options.hpp\"\n")), "") << "an executable's own";
}

TEST(Checker, APublicHeaderIncludingAPrivateOneIsReported) {
  const auto found =
      includes_in("lib/top/include/poecal/top/more.hpp", "// More.\n#pragma once\n#include \"detail.hpp\"\n");
  ASSERT_EQ(found.size(), 1u) << listing(found);
  EXPECT_EQ(found[0].rule, Rule::private_header);
  EXPECT_EQ(found[0].line, 3u);
}

TEST(Checker, ThirdPartyHeadersAreConfined) {
  EXPECT_EQ(listing(includes_in("lib/top/src/top.cpp", "#include <widget/w.h>\n#include <json/j.hpp>\n")), "");
  const auto found = includes_in("lib/base/src/base.cpp", "#include <widget/w.h>\n#include \"json/j.hpp\"\n");
  ASSERT_EQ(found.size(), 2u) << listing(found);
  EXPECT_EQ(to_string(found[0]),
            "lib/base/src/base.cpp:1: #include <widget/w.h> (Widget) -- breaks: only top may include Widget");
  EXPECT_EQ(to_string(found[1]),
            "lib/base/src/base.cpp:2: #include \"json/j.hpp\" (JSON) -- breaks: base may not include JSON");
}

TEST(Checker, IncludesItCannotPlaceAreReported) {
  const auto found =
      includes_in("lib/top/src/top.cpp", "#include \"poecal/nowhere/x.hpp\"\n#include \"missing.hpp\"\n");
  ASSERT_EQ(found.size(), 2u) << listing(found);
  EXPECT_EQ(found[0].rule, Rule::unresolved_include);
  EXPECT_EQ(found[1].rule, Rule::unresolved_include);
  EXPECT_EQ(found[1].line, 2u);
}

TEST(Checker, FilesOutOfPlaceAndMissingLibrariesAreReported) {
  EXPECT_EQ(listing(check_placement(kMadeUp, made_up_tree({}))), "");
  const auto found = check_placement(kMadeUp, SourceTree({{"lib/stray/x.cpp", ""},
                                                          {"lib/top/include/poecal/base/y.hpp", ""},
                                                          {"lib/top/z.cpp", ""},
                                                          {"lib/base/CMakeLists.txt", ""}}));
  ASSERT_EQ(found.size(), 4u) << listing(found);
  EXPECT_EQ(found[0].file, "lib/stray/x.cpp");
  EXPECT_EQ(found[1].file, "lib/top/include/poecal/base/y.hpp");
  EXPECT_EQ(found[2].file, "lib/top/z.cpp");
  EXPECT_EQ(found[3].rule, Rule::missing_library);  // lib/base holds a file, if no C++ one: not missing
  EXPECT_EQ(found[3].file, "app/tool");
}

TEST(Checker, LongFilesAndFunctionsAreReported) {
  const std::string ten(10, '\n');
  EXPECT_EQ(listing(check_file_lengths(kMadeUp, SourceTree({{"lib/base/src/a.cpp", ten}}))), "");
  const auto files = check_file_lengths(kMadeUp, SourceTree({{"lib/base/src/a.cpp", ten + "x"}}));
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(to_string(files[0]), "lib/base/src/a.cpp: 11 lines -- breaks: a production file has at most 10 lines");
  const std::string code = "int three() {\n  return 3;\n}\n\nint four() {\n  int x = 4;\n  return x;\n}\n";
  const auto functions = check_function_lengths(kMadeUp, SourceTree({{"lib/base/src/a.cpp", code}}));
  ASSERT_EQ(functions.size(), 1u) << listing(functions);
  EXPECT_EQ(to_string(functions[0]),
            "lib/base/src/a.cpp:5: four: 4 lines (5-8) -- breaks: a function has at most 3 lines");
}

TEST(Checker, PublicHeadersOpenWithACommentParagraph) {
  EXPECT_EQ(header_opening_problem("// What it is,\n// and why.\n\n#pragma once\n"), "");
  EXPECT_EQ(header_opening_problem("/* What it is. */\n#pragma once\n"), "");
  EXPECT_EQ(header_opening_problem("#pragma once\n// What it is.\n"), "the first line is no comment");
  EXPECT_EQ(header_opening_problem("\n// What it is.\n#pragma once\n"), "the first line is no comment");
  EXPECT_EQ(header_opening_problem("// What it is.\n#include <x>\n#pragma once\n"), "line 2 comes before #pragma once");
  EXPECT_EQ(header_opening_problem("// What it is.\n"), "no #pragma once");
  const auto found =
      check_header_comments(kMadeUp, made_up_tree({{"lib/top/include/poecal/top/bare.hpp", "#pragma once\n"},
                                                   {"lib/top/src/bare.hpp", "#pragma once\n"}}));
  ASSERT_EQ(found.size(), 1u) << listing(found);
  EXPECT_EQ(found[0].file, "lib/top/include/poecal/top/bare.hpp");
}

TEST(Checker, TableProblemsAreFound) {
  EXPECT_TRUE(table_problems(kMadeUp).empty());
  Architecture cyclic = kMadeUp;
  cyclic.libraries[0].uses = {"tool", "nowhere"};
  const auto problems = table_problems(cyclic);
  ASSERT_EQ(problems.size(), 4u);  // base: unknown and cycle; top and tool: in the cycle
  EXPECT_EQ(problems[0], "base uses an unknown library, nowhere");
  EXPECT_EQ(problems[1], "base uses itself through a cycle");
}

TEST(Checker, TheTreeIsReadFromTheDisk) {
  const auto root = std::filesystem::temp_directory_path() / ("poecal-architecture-" + std::to_string(::getpid()));
  std::filesystem::create_directories(root / "lib/base/src");
  std::ofstream(root / "lib/base/src/a.cpp") << "#include \"poecal/top/top.hpp\"\n";
  std::ofstream(root / "other.cpp") << "outside the production folders\n";
  const SourceTree tree = load_tree(root, kMadeUp.production_roots);
  std::filesystem::remove_all(root);
  ASSERT_EQ(tree.files().size(), 1u);
  EXPECT_EQ(tree.files()[0].path, "lib/base/src/a.cpp");
  EXPECT_EQ(check_includes(kMadeUp, tree).size(), 1u);
}

}  // namespace
}  // namespace poecal::architecture
