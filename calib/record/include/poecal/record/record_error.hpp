// The one error the record's readers throw. Its message starts with the
// file's name (the `source` given to the reader) and names the key's path, so
// that a person can find what to fix without a debugger.
#pragma once

#include <stdexcept>

namespace poecal::record {

/// Not valid JSON, another schema, or a key missing or of the wrong type.
class RecordFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace poecal::record
