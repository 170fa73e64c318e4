// The renderer's error: the system could not give it what it draws with.
#pragma once

#include <stdexcept>

namespace poecal::render {

/// The GL context or a GL resource could not be made (exit code 1: the
/// system, not the user's input).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace poecal::render
