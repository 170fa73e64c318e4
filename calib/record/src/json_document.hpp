// Internal: a record's whole document, text to record and back, with the
// visitors and the describe() functions of the record's type.
#pragma once

#include "json_reader.hpp"
#include "json_writer.hpp"

#include "poecal/record/record_error.hpp"

#include <string>
#include <string_view>

namespace poecal::record::detail {

/// Throws RecordFormatError "SOURCE: not valid JSON (...)".
Json parse_document(std::string_view text, std::string_view source);

/// The files' layout: two-space indent and a final newline.
std::string dump_document(const Json& document);

/// Throws RecordFormatError naming `source`.
[[noreturn]] void rethrow_as_format_error(const nlohmann::json::exception& e, std::string_view source);

template <class Record>
std::string write_document(const Record& record) {
  return dump_document(write_value(record));
}

template <class Record>
Record read_document(std::string_view text, std::string_view source) {
  const Json document = parse_document(text, source);
  Record record;
  try {
    // Not read_value(): a document that is no object gets the schema message.
    JsonReader reader(document, Where(source));
    describe(reader, record);
  } catch (const nlohmann::json::exception& e) {
    rethrow_as_format_error(e, source);  // not expected: the reader checks every type first
  }
  return record;
}

}  // namespace poecal::record::detail
