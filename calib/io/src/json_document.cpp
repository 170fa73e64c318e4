#include "json_document.hpp"

#include <cstddef>

namespace poecal::detail {

namespace {

struct TextPosition {
  std::size_t line = 1;
  std::size_t column = 1;
};

/// nlohmann reports the count of bytes read, the offending one included; its
/// own line/column point past a newline that ended a bad token. Columns count
/// UTF-8 characters, as an editor shows them.
TextPosition text_position(std::string_view text, std::size_t bytes_read) {
  const std::size_t offset = std::min(bytes_read > 0 ? bytes_read - 1 : 0, text.size());
  TextPosition pos;
  for (std::size_t i = 0; i < offset; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++pos.line;
      pos.column = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++pos.column;
    }
  }
  return pos;
}

/// nlohmann's message without its "[json.exception...] parse error at line
/// L, column C: " prefix, whose position we replace by our own.
std::string parser_detail(std::string_view what) {
  if (const auto i = what.find("] "); i != std::string_view::npos) what.remove_prefix(i + 2);
  if (what.starts_with("parse error"))
    if (const auto i = what.find(": "); i != std::string_view::npos) what.remove_prefix(i + 2);
  return std::string(what);
}

/// A SAX handler that builds nothing and keeps the first error with its
/// position: `json::parse` throws number overflow (out_of_range.406) without
/// any position, and the SAX interface is the public way to get one.
class ErrorLocator : public nlohmann::json_sax<json> {
 public:
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string& last_token, const json::exception& ex) override {
    overflow_ = ex.id == 406;
    // An overflowing number is reported after it was read; point at its start.
    position_ = overflow_ && last_token.size() <= position ? position - last_token.size() + 1 : position;
    token_ = last_token;
    detail_ = parser_detail(ex.what());
    return false;
  }

  std::size_t position() const { return position_; }
  std::string message() const {
    return overflow_ ? fmt::format("the number {} is not finite (out of the range of a double)", token_)
                     : fmt::format("invalid JSON: {}", detail_);
  }

 private:
  std::size_t position_ = 0;
  std::string token_;
  std::string detail_;
  bool overflow_ = false;
};

[[noreturn]] void throw_syntax_error(std::string_view text, const std::string& source) {
  ErrorLocator locator;
  json::sax_parse(text.begin(), text.end(), &locator);
  const TextPosition pos = text_position(text, locator.position());
  throw_input_error(source, pos.line, "", "column {}: {}", pos.column, locator.message());
}

}  // namespace

json parse_json(std::string_view text, const std::string& source) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::exception&) {
    throw_syntax_error(text, source);
  }
}

std::string describe(const json& v) {
  switch (v.type()) {
    case json::value_t::string: {
      const auto& s = v.get_ref<const std::string&>();
      return s.size() <= 40 ? fmt::format("the string \"{}\"", s)
                            : fmt::format("the string \"{}...\"", s.substr(0, 40));
    }
    case json::value_t::number_float: return fmt::format("the number {}", v.get<double>());
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return fmt::format("the number {}", v.dump());
    case json::value_t::boolean: return v.get<bool>() ? "true" : "false";
    case json::value_t::null: return "null";
    case json::value_t::array: return v.empty() ? "an empty array" : fmt::format("an array of {} elements", v.size());
    case json::value_t::object: return "an object";
    default: return "a binary value";
  }
}

double read_number(const Node& node) {
  if (!node.value().is_number()) node.fail_expected("a number");
  return node.value().get<double>();
}

Vec3 read_vec3(const Node& node) {
  const auto a = read_numbers<3>(node);
  return {a[0], a[1], a[2]};
}

std::string read_string(const Node& node) {
  if (!node.value().is_string()) node.fail_expected("a string");
  return node.value().get<std::string>();
}

}  // namespace poecal::detail
