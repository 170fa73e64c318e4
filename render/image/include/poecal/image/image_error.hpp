// The error of the image module: a PNG that cannot be read or written.
#pragma once

#include <stdexcept>

namespace poecal::image {

/// The message names the file (or "PNG data") and what libpng reported.
class ImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace poecal::image
