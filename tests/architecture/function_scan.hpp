// Function bodies in C++ source, found by a brace-matching scan of the code
// with comments, literals and preprocessor directives masked (source_text.hpp).
//
// The heuristic: braces are matched; a brace block opened where declarations
// stand (the file, a namespace, a class) is
//  - a scope if its declaration starts with namespace, class, struct, union,
//    enum or extern (with no parameter list): declarations go on inside it;
//  - an initializer if its declaration has a top-level '=' (int a[] = {...},
//    auto f = [] {...}) or no parameter list (T x{...}), or it is a member's
//    brace in a constructor's initializer list (: a_{x}): skipped;
//  - otherwise, a function body if the declaration has a parameter list
//    followed only by qualifiers (const, noexcept, override, -> T, ...) or by a
//    constructor's initializer list.
// Blocks inside a function body (ifs, loops, lambdas, local classes) are part
// of that function, never functions of their own. Code in #if branches is
// all read, so a brace opened differently in two branches can confuse it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace poecal::architecture {

struct FunctionSpan {
  std::string name;        // as declared: "Scene::add", "operator==", "~Canvas"
  std::size_t line;        // of the name
  std::size_t first_line;  // of the opening brace
  std::size_t last_line;   // of the closing brace

  // The body's lines, the braces' lines included.
  std::size_t lines() const { return last_line - first_line + 1; }
};

std::vector<FunctionSpan> functions_of(std::string_view text);

}  // namespace poecal::architecture
