// The lexer and the brace scan on made-up code: what is code, where includes
// are, and which brace blocks are functions (function_scan.hpp's heuristic).
#include "function_scan.hpp"
#include "source_text.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace poecal::architecture {
namespace {

// "name:first-last" for each function found, in order.
std::vector<std::string> spans(const std::string& text) {
  std::vector<std::string> out;
  for (const FunctionSpan& f : functions_of(text))
    out.push_back(f.name + ":" + std::to_string(f.first_line) + "-" + std::to_string(f.last_line));
  return out;
}

TEST(SourceText, MaskingKeepsOffsetsAndBlanksCommentsAndLiterals) {
  const std::string text = "a // b\nc /* d\ne */ f \"g//h\" 'i' R\"x(j\n)\" k)x\" 1'000 l\n";
  const std::string masked = mask_code(text);
  ASSERT_EQ(masked.size(), text.size());
  EXPECT_EQ(masked, "a     \nc     \n     f \"    \" ' ' R\"   \n      \" 1'000 l\n");
}

TEST(SourceText, IncludesAreFoundWithTheirLines) {
  const auto found = includes_of("// c\n#include \"a/b.hpp\"  // why\n  #  include <c>\n/* #include <d> */\n");
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].line, 2u);
  EXPECT_EQ(found[0].spelling, "a/b.hpp");
  EXPECT_FALSE(found[0].angled);
  EXPECT_EQ(found[1].line, 3u);
  EXPECT_EQ(found[1].spelling, "c");
  EXPECT_TRUE(found[1].angled);
}

TEST(SourceText, LinesAreCountedAsAnEditorDoes) {
  EXPECT_EQ(line_count(""), 0u);
  EXPECT_EQ(line_count("a\nb\n"), 2u);
  EXPECT_EQ(line_count("a\nb"), 2u);
}

TEST(FunctionScan, FunctionsAreFoundWithTheirLines) {
  EXPECT_EQ(spans("int f(int a) {\n  return a;\n}\nvoid g() const noexcept\n{\n}\nauto h() -> int { return 1; }\n"),
            (std::vector<std::string>{"f:1-3", "g:5-6", "h:7-7"}));
}

TEST(FunctionScan, ScopesHoldFunctionsAndInitializersAreNone) {
  const std::string text = "namespace a::b {\n"
                           "struct S : Base<int> {\n"
                           " public:\n"
                           "  int x_{0};\n"
                           "  bool operator==(const S& o) const { return x_ == o.x_; }\n"
                           "};\n"
                           "const int k[] = {1, 2};\n"
                           "const auto l = [](int v) {\n  return v;\n};\n"
                           "std::vector<int> v{1, 2};\n"
                           "enum class E { a, b };\n"
                           "template <typename T = int>\nT t() { return T{}; }\n"
                           "}  // namespace a::b\n";
  EXPECT_EQ(spans(text), (std::vector<std::string>{"operator==:5-5", "t:14-14"}));
}

TEST(FunctionScan, ConstructorInitializerListsAreNotBodies) {
  EXPECT_EQ(spans("S::S(int a) : a_{a}, b_(a) {\n  go();\n}\nT::T() : t_{1} {}\n"),
            (std::vector<std::string>{"S::S:1-3", "T::T:4-4"}));
}

TEST(FunctionScan, BlocksInsideAFunctionArePartOfIt) {
  const std::string text = "void f() {\n"
                           "  if (x) {\n    y();\n  }\n"
                           "  auto g = [&] {\n    return 1;\n  };\n"
                           "  struct Local { int m() { return 2; } };\n"
                           "}\n";
  EXPECT_EQ(spans(text), (std::vector<std::string>{"f:1-9"}));
}

TEST(FunctionScan, BracesInCommentsStringsCharsAndDirectivesAreNotCode) {
  const std::string text = "#define OPEN {\n"
                           "void f() {\n"
                           "  const char* s = \"}\";  // }\n"
                           "  char c = '}';\n"
                           "  /* } */ const char* r = R\"(}\n)\";\n"
                           "}\n"
                           "void g() {}\n";
  EXPECT_EQ(spans(text), (std::vector<std::string>{"f:2-7", "g:8-8"}));
}

}  // namespace
}  // namespace poecal::architecture
