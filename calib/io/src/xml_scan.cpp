#include "xml_scan.hpp"

#include "poecal/core/error.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <utility>

namespace poecal::detail {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_name_char(char c) {
  return !is_space(c) && c != '=' && c != '>' && c != '/' && c != '<' && c != '"' && c != '\'';
}

class Scanner {
 public:
  Scanner(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  std::vector<XmlElement> run() {
    check_utf8();
    std::vector<int> open;  // indices of the elements not yet closed
    while ((pos_ = text_.find('<', pos_)) != std::string_view::npos) {
      if (skip_markup()) continue;
      if (text_.compare(pos_, 2, "</") == 0) {
        close(open);
      } else {
        XmlElement e = start_tag(open.empty() ? -1 : open.back());
        const bool empty = text_[e.tag_end - 2] == '/';
        elements_.push_back(std::move(e));
        if (empty) elements_.back().end = elements_.back().tag_end;
        else open.push_back(static_cast<int>(elements_.size() - 1));
      }
    }
    if (!open.empty()) fail(elements_[static_cast<std::size_t>(open.back())].begin, "element is never closed");
    return std::move(elements_);
  }

 private:
  /// tinyxml reads a UTF-8 lead byte with the bytes after it, whatever they are,
  /// and stops at a NUL: a stray one before '<' hides the rest from urdfdom but
  /// not from this scan.
  void check_utf8() const {
    for (std::size_t i = 0; i < text_.size();) {
      const auto c = static_cast<unsigned char>(text_[i]);
      const std::size_t length = c == 0             ? 0
                                 : c < 0x80         ? 1
                                 : (c >> 5) == 0x6  ? 2
                                 : (c >> 4) == 0xE  ? 3
                                 : (c >> 3) == 0x1E ? 4
                                                    : 0;
      if (length == 0 || i + length > text_.size()) fail(i, "byte {} is not UTF-8", static_cast<int>(c));
      for (std::size_t k = 1; k < length; ++k)
        if ((static_cast<unsigned char>(text_[i + k]) >> 6) != 0x2)
          fail(i, "byte {} is not UTF-8", static_cast<int>(c));
      i += length;
    }
  }

  /// Comments, <?...?>, <!DOCTYPE ...> and CDATA: true when one was skipped.
  bool skip_markup() {
    static constexpr std::array<std::pair<std::string_view, std::string_view>, 4> kMarkup{
        {{"<!--", "-->"}, {"<![CDATA[", "]]>"}, {"<?", "?>"}, {"<!", ">"}}};
    for (const auto& [open, close] : kMarkup) {
      if (text_.compare(pos_, open.size(), open) != 0) continue;
      const std::size_t stop = text_.find(close, pos_ + open.size());
      if (stop == std::string_view::npos) fail(pos_, "'{}' is never closed", open);
      pos_ = stop + close.size();
      return true;
    }
    return false;
  }

  std::string_view name_at(std::size_t& at) const {
    const std::size_t start = at;
    while (at < text_.size() && is_name_char(text_[at])) ++at;
    return text_.substr(start, at - start);
  }

  void skip_spaces(std::size_t& at) const {
    while (at < text_.size() && is_space(text_[at])) ++at;
  }

  XmlElement start_tag(int parent) {
    XmlElement e;
    e.begin = pos_;
    e.parent = parent;
    std::size_t at = pos_ + 1;
    e.name = name_at(at);
    if (e.name.empty()) fail(pos_, "'<' that starts no element");
    for (;;) {
      skip_spaces(at);
      if (at >= text_.size()) fail(e.begin, "start tag of '{}' is never closed", e.name);
      if (text_[at] == '>' || text_.compare(at, 2, "/>") == 0) break;
      XmlAttribute a;
      a.name = name_at(at);
      skip_spaces(at);
      if (a.name.empty() || at >= text_.size() || text_[at] != '=') fail(at, "malformed attribute in '{}'", e.name);
      ++at;
      skip_spaces(at);
      const char quote = at < text_.size() ? text_[at] : '\0';
      if (quote != '"' && quote != '\'') fail(at, "attribute '{}' has no quoted value", a.name);
      a.value_begin = at + 1;
      a.value_end = text_.find(quote, a.value_begin);
      if (a.value_end == std::string_view::npos) fail(at, "attribute '{}' is never closed", a.name);
      if (e.attribute(a.name)) fail(at, "attribute '{}' is given twice in '{}'", a.name, e.name);
      at = a.value_end + 1;
      e.attributes.push_back(a);
    }
    e.tag_end = (text_[at] == '>' ? at : at + 1) + 1;
    pos_ = e.tag_end;
    return e;
  }

  void close(std::vector<int>& open) {
    std::size_t at = pos_ + 2;
    const std::string_view name = name_at(at);
    skip_spaces(at);
    if (at >= text_.size() || text_[at] != '>') fail(pos_, "malformed end tag '</{}'", name);
    if (open.empty() || elements_[static_cast<std::size_t>(open.back())].name != name)
      fail(pos_, "end tag '</{}>' does not close the open element", name);
    elements_[static_cast<std::size_t>(open.back())].end = at + 1;
    open.pop_back();
    pos_ = at + 1;
  }

  template <typename... Args>
  [[noreturn]] void fail(std::size_t at, fmt::format_string<Args...> what, Args&&... args) const {
    const auto line = static_cast<std::size_t>(std::count(text_.begin(), text_.begin() + static_cast<long>(at), '\n'));
    throw_input_error(source_, line + 1, "", "not well-formed XML: {}", fmt::format(what, std::forward<Args>(args)...));
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  std::vector<XmlElement> elements_;
};

}  // namespace

const XmlAttribute* XmlElement::attribute(std::string_view attribute_name) const {
  const auto it = std::find_if(attributes.begin(), attributes.end(),
                               [&](const XmlAttribute& a) { return a.name == attribute_name; });
  return it == attributes.end() ? nullptr : &*it;
}

std::vector<XmlElement> scan_xml(std::string_view text, const std::string& source) {
  return Scanner(text, source).run();
}

std::string attribute_value(std::string_view text, const XmlAttribute& attribute) {
  static constexpr std::array<std::pair<std::string_view, char>, 5> kEntities{
      {{"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}}};
  const std::string_view raw = text.substr(attribute.value_begin, attribute.value_end - attribute.value_begin);
  std::string value;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const auto entity = std::find_if(kEntities.begin(), kEntities.end(),
                                     [&](const auto& e) { return raw.compare(i, e.first.size(), e.first) == 0; });
    if (raw[i] == '&' && entity != kEntities.end()) {
      value += entity->second;
      i += entity->first.size() - 1;
    } else if (const std::size_t semicolon = raw.find(';', i); raw.compare(i, 2, "&#") == 0 && semicolon != raw.npos) {
      // a character reference: the names here compare with tinyxml's, which decodes them
      const bool hex = raw.compare(i, 3, "&#x") == 0;
      unsigned code = 0;
      const std::string_view digits = raw.substr(i + (hex ? 3 : 2), semicolon - i - (hex ? 3 : 2));
      const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), code, hex ? 16 : 10);
      if (error != std::errc() || end != digits.data() + digits.size() || code == 0 || code > 0x7f) {
        value += raw[i];
        continue;
      }
      value += static_cast<char>(code);
      i = semicolon;
    } else {
      value += raw[i];
    }
  }
  return value;
}

std::optional<std::size_t> child_element(const std::vector<XmlElement>& elements, std::size_t parent,
                                         std::string_view name) {
  for (std::size_t i = parent + 1; i < elements.size() && elements[i].begin < elements[parent].end; ++i)
    if (elements[i].parent == static_cast<int>(parent) && elements[i].name == name) return i;
  return std::nullopt;
}

}  // namespace poecal::detail
